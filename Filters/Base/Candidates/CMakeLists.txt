polycube_add_base_library(Candidates
  SOURCES CornerLUT.cpp CandidatePairs.cpp DummyEdges.cpp PlaneGuards.cpp
  DEPENDS PolycubeBase::Polycube
  PRIVATE_DEPENDS CGAL::CGAL)
