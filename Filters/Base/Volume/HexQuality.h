// The quality of a hex mesh: each hexahedron's scaled Jacobian, as Verdict (VTK's vtkMeshQuality,
// HexScaledJacobian) defines it: the smallest, over its eight corners and its centre, of the determinant of
// the three unit edge (or principal axis) vectors there. 1 for a box; <= 0 for an inverted or degenerate
// hexahedron.
#pragma once

#include "Mesh/HexahedralMesh.h"

#include <array>
#include <vector>

namespace polycube
{

double HexScaledJacobian(const std::array<Vec3, 8>& corners);

struct HexQuality
{
  std::vector<double> scaledJacobian; // per hexahedron
  double minimum = 0.0, mean = 0.0;
  int inverted = 0;    // hexahedra with scaled Jacobian <= 0
  int worstCell = -1;  // the hexahedron of the minimum
};

HexQuality MeasureHexQuality(const HexahedralMesh& mesh);

} // namespace polycube
