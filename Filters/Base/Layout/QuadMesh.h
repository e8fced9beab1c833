// The quad mesh of a polycube's surface (thesis computeQuadMesh): every unit square of its lattice (the unit
// grid of an integer polycube, the corner planes, or the graded corner planes) on every face.
#pragma once

#include "Layout/Lattice.h"

#include <array>
#include <vector>

namespace polycube
{

struct QuadMesh
{
  std::vector<Vec3> points;               // same space as the polycube's corner positions
  std::vector<std::array<int, 4>> quads;  // counter-clockwise seen from outside
  std::vector<int> quadFace;              // the polycube face each quad lies on
};

// Corner positions are read as given (grid coordinates for the filters). Throws InputError when UnitGrid is
// asked of a polycube with non-integer corners, when a face loop is not axis-aligned, or when the result is
// not a closed, welded quad surface (an invalid polycube).
QuadMesh BuildQuadMesh(const Polycube& polycube, GridMode mode);
// The same on a lattice made for the polycube (MakeLattice).
QuadMesh BuildQuadMesh(const Polycube& polycube, const PolycubeLattice& lattice);

} // namespace polycube
