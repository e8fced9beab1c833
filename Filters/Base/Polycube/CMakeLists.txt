polycube_add_base_library(Polycube
  SOURCES GridMapping.cpp PolycubeExtraction.cpp PolycubeGeometry.cpp VoxelPolycube.cpp BoxUnion.cpp
    PolycubeSurface.cpp PlaneRanks.cpp
  DEPENDS PolycubeBase::Mesh
  PRIVATE_DEPENDS CGAL::CGAL)
