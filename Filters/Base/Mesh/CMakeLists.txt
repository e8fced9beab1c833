polycube_add_base_library(Mesh
  SOURCES SurfaceMesh.cpp SurfaceIO.cpp SelfIntersection.cpp HausdorffDistance.cpp MeditFile.cpp CellSplitting.cpp
  DEPENDS PolycubeBase::Common
  PRIVATE_DEPENDS CGAL::CGAL)
