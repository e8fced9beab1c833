polycube_add_base_library(Alignment
  SOURCES AlignmentModel.cpp PolycubeValidation.cpp AlignmentOptimizer.cpp PlaneMerge.cpp AlignmentRequest.cpp
  MinimalConflict.cpp StepModelFiles.cpp CheaperChecks.cpp
  DEPENDS PolycubeBase::Layout PolycubeBase::Candidates PolycubeBase::SolverSearch PolycubeBase::SolverFormat
  PRIVATE_DEPENDS CGAL::CGAL TetGen::TetGen)
