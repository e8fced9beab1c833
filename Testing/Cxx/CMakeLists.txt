# C++ unit tests of the VTK-free core (GoogleTest); also built alone by the sanitizer configuration.
find_package(GTest REQUIRED)

set(POLYCUBE_DATA_DIR "${PROJECT_SOURCE_DIR}/Data" CACHE INTERNAL "")
# The real meshes the tests read (Testing/Data/Meshes/README.md); override with -DPOLYCUBE_MESH_DIR=...
set(POLYCUBE_MESH_DIR "${PROJECT_SOURCE_DIR}/Testing/Data/Meshes" CACHE PATH "Folder of the CGAL demo meshes")

add_executable(PolycubeBaseTests
  TestExtraction.cxx
  TestBadInput.cxx
  TestVoxelPolycube.cxx
  TestQuadLayout.cxx
  TestIntegerQP.cxx
  TestSolverSearch.cxx
  TestCandidatesAndDummies.cxx
  TestAlignment.cxx
  TestLayoutProperties.cxx
  TestPlaneMerge.cxx
  TestHexLayout.cxx
  TestLayoutTransfer.cxx
  TestChartLabeling.cxx
  TestCellSplitting.cxx
  TestLabelingRepairs.cxx
  TestParallelFor.cxx
  TestHexOnModel.cxx
  TestWorstHexahedra.cxx
  TestMinimalConflict.cxx)
target_link_libraries(PolycubeBaseTests PRIVATE PolycubeBase GTest::gtest GTest::gtest_main)
target_compile_definitions(PolycubeBaseTests PRIVATE
  POLYCUBE_DATA_DIR="${POLYCUBE_DATA_DIR}"
  POLYCUBE_BAD_DIR="${PROJECT_SOURCE_DIR}/Testing/Data/Bad"
  POLYCUBE_MESH_DIR="${POLYCUBE_MESH_DIR}")
if(POLYCUBE_SANITIZE)
  target_compile_definitions(PolycubeBaseTests PRIVATE POLYCUBE_SANITIZED_BUILD)
endif()
include(GoogleTest)
gtest_discover_tests(PolycubeBaseTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "cxx")

