# PolycubeCore: the VTK-free algorithm library (C++17; Eigen, CGAL and TetGen are private to it).
# The VTK filters link it privately, so none of its dependencies leak into wrapped headers.
add_library(PolycubeCore STATIC
  Vec3.cpp
  SurfaceMesh.cpp
  GridMapping.cpp
  PolycubeExtraction.cpp
  VoxelPolycube.cpp
  SurfaceIO.cpp
  GraphColoring.cpp
  QuadMesh.cpp
  QuadLayout.cpp
  DualSimplex.cpp
  IntegerQP.cpp
  LPFormat.cpp
  PolycubeGeometry.cpp
  CornerLUT.cpp
  CandidatePairs.cpp
  DummyEdges.cpp
  AlignmentModel.cpp
  PolycubeValidation.cpp
  SelfIntersection.cpp
  AlignmentOptimizer.cpp)
target_include_directories(PolycubeCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(PolycubeCore PUBLIC cxx_std_17)
find_package(CGAL REQUIRED)
target_link_libraries(PolycubeCore PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL tet)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(PolycubeCore PRIVATE -Wall -Wextra)
endif()
if(POLYCUBE_FUZZ)
  # Coverage for libFuzzer (the harnesses link -fsanitize=fuzzer) and the sanitizers it reports through.
  target_compile_options(PolycubeCore PUBLIC -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(PolycubeCore PUBLIC -fsanitize=address,undefined)
elseif(POLYCUBE_SANITIZE)
  target_compile_options(PolycubeCore PUBLIC -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(PolycubeCore PUBLIC -fsanitize=address,undefined)
endif()

# The solver's command line: polycube-solve MODEL.lp
add_executable(polycube-solve SolveCommand.cpp)
target_link_libraries(polycube-solve PRIVATE PolycubeCore)
