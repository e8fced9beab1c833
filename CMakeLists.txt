cmake_minimum_required(VERSION 3.16)
# C is required: ParaView's FindHDF5 runs a C test compile while VTK's config is loaded.
project(PolycubeLayout VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(POLYCUBE_ENABLE_TESTING "Build the ctest suite" ON)
option(POLYCUBE_SANITIZE "Build the VTK-free core and its tests with ASan+UBSan" OFF)
option(POLYCUBE_CORE_ONLY "Build only the VTK-free core, its command line and C++ tests (no ParaView)" OFF)
option(POLYCUBE_FUZZ "Build the libFuzzer harnesses (clang; with POLYCUBE_CORE_ONLY; scripts/fuzz.sh)" OFF)
if(POLYCUBE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "POLYCUBE_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14 CC=clang-14")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(POLYCUBE_CORE_ONLY)
  # The sanitizer configuration (scripts/test-sanitizers.sh): the core and its C++ tests only.
  enable_testing()
  add_subdirectory(Filters/Base)
  add_subdirectory(Filters/Tools)
  if(NOT POLYCUBE_FUZZ)
    add_subdirectory(Testing/Cxx)
  endif()
  add_subdirectory(Testing/Fuzz)
  return()
endif()
# ParaView 5.11's SDK brings its own VTK 9.2 (module system, Python wrapping, plugin macros).
find_package(ParaView 5.11 REQUIRED)
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

if(POLYCUBE_ENABLE_TESTING)
  enable_testing()
endif()

# The VTK-free algorithm library (plain C++17): unit-tested on its own; and its command-line tools.
add_subdirectory(Filters/Base)
add_subdirectory(Filters/Tools)

# The VTK module with the filters (thin wrappers over the core).
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES PolycubeLayout::Filters
  PROVIDES_MODULES polycube_modules
  ENABLE_TESTS OFF)
vtk_module_build(MODULES ${polycube_modules}
  INSTALL_HEADERS OFF)

# Python wrapping: `import polycubelayout` from pvpython or /usr/bin/python3.
vtk_module_python_default_destination(polycube_python_destination)
vtk_module_wrap_python(
  MODULES ${polycube_modules}
  PYTHON_PACKAGE "polycubelayout"
  MODULE_DESTINATION "${polycube_python_destination}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF
  TARGET PolycubeLayout::Python)
set(POLYCUBE_PYTHON_DIR "${CMAKE_BINARY_DIR}/${polycube_python_destination}")
# Pure-Python parts of the package (rendering helpers, the pipeline builder) beside the wrapped module; the
# chain's wiring is the plugin's own Python module (Plugin/polycube_chain.py), the same file in both places.
set(POLYCUBE_PYTHON_FILES __init__.py rendering.py io.py cli.py pipeline.py report.py outputs.py messages.py
  batch.py batchsummary.py modelrun.py)
foreach(py_file IN LISTS POLYCUBE_PYTHON_FILES)
  configure_file("Filters/Python/${py_file}" "${POLYCUBE_PYTHON_DIR}/polycubelayout/${py_file}" COPYONLY)
endforeach()
configure_file("Plugin/polycube_chain.py" "${POLYCUBE_PYTHON_DIR}/polycubelayout/chain.py" COPYONLY)
# polycubelayout.arraynames: the array names of Filters/PolycubeArrayNames.h, generated (never retyped).
include(Filters/PolycubeArrayNames.cmake)
polycube_generate_array_names("${CMAKE_CURRENT_SOURCE_DIR}/Filters/PolycubeArrayNames.h"
  "${POLYCUBE_PYTHON_DIR}/polycubelayout/arraynames.py")

# The ParaView plugin (server-manager XML, menu "Polycube Layout").
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS polycube_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS ${polycube_plugins}
  RUNTIME_DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY_DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY_SUBDIRECTORY "paraview-plugins")
set(POLYCUBE_PLUGIN_FILE
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/PolycubeLayout/PolycubeLayout.so")

# Installation (`cmake --install build --prefix PREFIX`): the plugin (PREFIX/lib/paraview-plugins, loadable
# from there), the Python package (PREFIX/lib/python3.X/site-packages/polycubelayout) and the command-line
# tools (PREFIX/bin/polycube-layout, PREFIX/bin/polycube-solve). The wrapped module finds the filters'
# library through its run path.
set_target_properties(PolycubeLayoutFiltersPython PROPERTIES INSTALL_RPATH "$ORIGIN/../../..")
set(POLYCUBE_INSTALL_PYTHON_DIR "${polycube_python_destination}/polycubelayout")
foreach(py_file IN LISTS POLYCUBE_PYTHON_FILES)
  install(FILES "Filters/Python/${py_file}" DESTINATION "${POLYCUBE_INSTALL_PYTHON_DIR}")
endforeach()
install(FILES "Plugin/polycube_chain.py" DESTINATION "${POLYCUBE_INSTALL_PYTHON_DIR}" RENAME chain.py)
install(FILES "${POLYCUBE_PYTHON_DIR}/polycubelayout/arraynames.py" DESTINATION "${POLYCUBE_INSTALL_PYTHON_DIR}")
install(TARGETS polycube-solve RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES "Plugin/Macros/PolycubeLayoutPipeline.py" DESTINATION "${CMAKE_INSTALL_DATADIR}/polycubelayout/macros")
configure_file(Filters/Python/polycube-layout.in "${CMAKE_BINARY_DIR}/install/polycube-layout" @ONLY)
install(PROGRAMS "${CMAKE_BINARY_DIR}/install/polycube-layout" DESTINATION "${CMAKE_INSTALL_BINDIR}")

if(POLYCUBE_ENABLE_TESTING)
  add_subdirectory(Testing)
endif()
