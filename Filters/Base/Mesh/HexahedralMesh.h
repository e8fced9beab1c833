// A mesh of hexahedra, as written to files and handed to VTK.
#pragma once

#include "Common/Vec3.h"

#include <array>
#include <vector>

namespace polycube
{

struct HexahedralMesh
{
  std::vector<Vec3> points;
  // 0-based point ids; points 0-3 the bottom face (counter-clockwise seen from above, so from inside), 4-7
  // the top face above them: VTK_HEXAHEDRON's order, which MEDIT shares.
  std::vector<std::array<int, 8>> hexahedra;
  std::vector<int> references; // per hexahedron (the block id + 1 for a polycube's hex mesh)
};

} // namespace polycube
