# PolycubeBase: the VTK-free algorithm library (plain C++17; Eigen, CGAL and TetGen are private to it), in
# folders by concept; a folder includes only folders listed before it:
#   Common (errors, vectors, colouring) < Mesh (surfaces: cleaning, I/O, self-intersection)
#   < Polycube (the structure, its extraction, surface, plane order, geometry, grid mapping, generators)
#   < Layout (lattices, quad and hex meshes, their base complexes) and Candidates (Voronoi pairs, corner LUTs, dummy edges)
#   < Solver (integer QP: model, presolve, branch-and-bound, LP engine, LP format; needs Common only)
#   < Alignment (the alignment model, its optimiser, validation of results).
# The VTK filters link it privately, so none of its dependencies leak into wrapped headers.
add_library(PolycubeBase STATIC
  Common/Vec3.cpp
  Common/GraphColoring.cpp
  Common/ParameterRange.cpp
  Mesh/SurfaceMesh.cpp
  Mesh/SurfaceIO.cpp
  Mesh/SelfIntersection.cpp
  Mesh/HausdorffDistance.cpp
  Mesh/MeditFile.cpp
  Polycube/GridMapping.cpp
  Polycube/PolycubeExtraction.cpp
  Polycube/PolycubeGeometry.cpp
  Polycube/VoxelPolycube.cpp
  Polycube/BoxUnion.cpp
  Polycube/PolycubeSurface.cpp
  Polycube/PlaneRanks.cpp
  Layout/Lattice.cpp
  Layout/BaseComplex.cpp
  Layout/QuadMesh.cpp
  Layout/QuadLayout.cpp
  Layout/HexMesh.cpp
  Layout/HexBaseComplex.cpp
  Layout/LayoutTransfer.cpp
  Candidates/CornerLUT.cpp
  Candidates/CandidatePairs.cpp
  Candidates/DummyEdges.cpp
  Candidates/PlaneGuards.cpp
  Solver/QPModel.cpp
  Solver/Presolve.cpp
  Solver/SparseLU.cpp
  Solver/BasisFactor.cpp
  Solver/ViolatedRows.cpp
  Solver/DualSimplex.cpp
  Solver/GomoryCuts.cpp
  Solver/BranchAndBound.cpp
  Solver/BlockDescent.cpp
  Solver/LPWriter.cpp
  Solver/LPReader.cpp
  Alignment/AlignmentModel.cpp
  Alignment/PolycubeValidation.cpp
  Alignment/AlignmentOptimizer.cpp
  Alignment/PlaneMerge.cpp)
target_include_directories(PolycubeBase PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(PolycubeBase PUBLIC cxx_std_17)

find_package(CGAL REQUIRED)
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

target_link_libraries(PolycubeBase PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL TetGen::TetGen)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(PolycubeBase PRIVATE -Wall -Wextra)
endif()
if(POLYCUBE_FUZZ)
  # Coverage for libFuzzer (the harnesses link -fsanitize=fuzzer) and the sanitizers it reports through.
  target_compile_options(PolycubeBase PUBLIC -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(PolycubeBase PUBLIC -fsanitize=address,undefined)
elseif(POLYCUBE_SANITIZE)
  target_compile_options(PolycubeBase PUBLIC -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(PolycubeBase PUBLIC -fsanitize=address,undefined)
endif()
