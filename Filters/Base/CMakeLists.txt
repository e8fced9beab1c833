# PolycubeBase: the VTK-free algorithm library (plain C++17; Eigen, CGAL and TetGen are private to it), one
# static library per folder (TTK's ttk_add_base_library(... DEPENDS ...) is the model). A folder's code
# includes only its own folder and the folders its library DEPENDS on, which Testing/Python/test_layering.py
# checks against every #include:
#   Common (errors, vectors, ranges, colouring)
#   < Mesh (surfaces: cleaning, I/O, self-intersection, distance; hexahedral meshes, MEDIT)
#   < Polycube (the structure, its extraction, surface, plane order, geometry, grid mapping, generators)
#   < Layout (lattices, quad and hex meshes, their base complexes, the layout on the model)
#     and Candidates (Voronoi and plane-order pairs, corner LUTs, dummy edges, plane guards)
#   Map (the polycube map of an ordinary mesh: chart labeling by graph cut, the charts' rules; Mesh)
#   Volume (the hex mesh carried into the model: padding, untangling, sliding on the model, quality; Mesh)
#   Solver/Model (the integer QP model; Common) < Solver/Engine (the LP engine: dual simplex, sparse LU,
#     basis, pricing; Eigen only) < Solver/Search (presolve, branch and bound, cuts, block descent: the
#     solver) and Solver/Format (LP files)
#   < Alignment (the alignment model, its optimiser, plane merging, validation of results).
# PolycubeBase is all of them; the VTK filters link it privately, so none of its dependencies leak into
# wrapped headers. polycube-solve links the solver's libraries alone.
set(POLYCUBE_BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

find_package(CGAL REQUIRED)
find_package(Threads REQUIRED) # Common/ParallelFor.h
# TetGen (Debian's libtet1.5-dev) has no CMake config: an imported target from its header and library.
find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY NAMES tet tetgen)
if(NOT TETGEN_INCLUDE_DIR OR NOT TETGEN_LIBRARY)
  message(FATAL_ERROR "TetGen not found (tetgen.h, libtet): install libtet1.5-dev (scripts/install-deps.sh) "
    "or set TETGEN_INCLUDE_DIR and TETGEN_LIBRARY")
endif()
add_library(TetGen::TetGen UNKNOWN IMPORTED)
set_target_properties(TetGen::TetGen PROPERTIES
  IMPORTED_LOCATION "${TETGEN_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}")

# polycube_add_base_library(<Name> SOURCES ... [DEPENDS <base libraries and public packages>]
#                           [PRIVATE_DEPENDS <packages used only inside its sources>])
# Makes PolycubeBase<Name> (alias PolycubeBase::<Name>).
function(polycube_add_base_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  set(target "PolycubeBase${name}")
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(PolycubeBase::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC "${POLYCUBE_BASE_DIR}")
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endif()
  if(POLYCUBE_FUZZ)
    # Coverage for libFuzzer (the harnesses link -fsanitize=fuzzer) and the sanitizers it reports through.
    target_compile_options(${target} PUBLIC -fsanitize=fuzzer-no-link,address,undefined
      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  elseif(POLYCUBE_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()

add_subdirectory(Common)
add_subdirectory(Mesh)
add_subdirectory(Polycube)
add_subdirectory(Layout)
add_subdirectory(Candidates)
add_subdirectory(Map)
add_subdirectory(Volume)
add_subdirectory(Solver/Model)
add_subdirectory(Solver/Engine)
add_subdirectory(Solver/Search)
add_subdirectory(Solver/Format)
add_subdirectory(Alignment)

add_library(PolycubeBase INTERFACE)
target_link_libraries(PolycubeBase INTERFACE PolycubeBase::Alignment PolycubeBase::Layout PolycubeBase::SolverFormat
  PolycubeBase::Map PolycubeBase::Volume)
