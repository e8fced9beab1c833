// A mesh of hexahedra, as written to files and handed to VTK.
#pragma once

#include "Common/Vec3.h"

#include <array>
#include <vector>

namespace polycube
{

// VTK_HEXAHEDRON's twelve edges: each bottom edge, the top edge above it and the vertical edge at its start.
constexpr int kHexEdges[12][2] = { { 0, 1 }, { 4, 5 }, { 0, 4 }, { 1, 2 }, { 5, 6 }, { 1, 5 }, { 2, 3 }, { 6, 7 },
  { 2, 6 }, { 3, 0 }, { 7, 4 }, { 3, 7 } };

// The three neighbours of each corner of a VTK_HEXAHEDRON, in the order whose edge vectors make a
// right-handed frame on a positively oriented hexahedron.
constexpr int kHexCornerNeighbours[8][3] = { { 1, 3, 4 }, { 2, 0, 5 }, { 3, 1, 6 }, { 0, 2, 7 }, { 7, 5, 0 },
  { 4, 6, 1 }, { 5, 7, 2 }, { 6, 4, 3 } };

struct HexahedralMesh
{
  std::vector<Vec3> points;
  // 0-based point ids; points 0-3 the bottom face (counter-clockwise seen from above, so from inside), 4-7
  // the top face above them: VTK_HEXAHEDRON's order, which MEDIT shares.
  std::vector<std::array<int, 8>> hexahedra;
  std::vector<int> references; // per hexahedron (the block id + 1 for a polycube's hex mesh)
};

} // namespace polycube
