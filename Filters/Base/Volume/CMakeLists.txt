# The hex mesh of the model's own solid (issue 26): the polycube's hex mesh carried into the model, its padding
# layer, the untangling of its inner points, its worst hexahedra reshaped and improved, its quality.
polycube_add_base_library(Volume
  SOURCES HexQuality.cpp HexPadding.cpp SurfaceSliding.cpp BoundaryRelax.cpp HexUntangle.cpp HexMeshOnModel.cpp
    ModelSurface.cpp WorstHexahedra.cpp
  DEPENDS PolycubeBase::Mesh
  PRIVATE_DEPENDS CGAL::CGAL Eigen3::Eigen)
