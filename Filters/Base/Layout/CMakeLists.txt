polycube_add_base_library(Layout
  SOURCES Lattice.cpp BaseComplex.cpp QuadMesh.cpp QuadLayout.cpp HexLattice.cpp HexBaseComplex.cpp
    LayoutTransfer.cpp
  DEPENDS PolycubeBase::Polycube)
