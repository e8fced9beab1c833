// The padding layer of a hex mesh (pillowing): every boundary point gets a copy, and every boundary quad a
// new hexahedron between it and its copies, so each hexahedron of the new boundary layer has exactly one face
// on the boundary. Without it a hexahedron at a convex polycube edge has two faces on the surface, and where
// the model is smooth there the map flattens it (scaled Jacobian near 0): no placement of inner points helps.
#pragma once

#include "Mesh/HexahedralMesh.h"

#include <vector>

namespace polycube
{

// Boundary quads of a hex mesh: the hexahedron faces no other hexahedron has, each ordered so its normal
// (right-hand rule) points out of its hexahedron; in hexahedron then face order.
struct BoundaryQuad
{
  std::array<int, 4> points;
  int hexahedron;
};
std::vector<BoundaryQuad> BoundaryQuads(const HexahedralMesh& mesh);

// Per point: 1 when it lies on a boundary quad.
std::vector<char> BoundaryPoints(const HexahedralMesh& mesh);

// Per point of `points` (a hex mesh in polycube space), which of the six axis directions (+x, -x, +y, -y, +z,
// -z) the boundary quads at it face: one inside a face of the polycube, two or more on its edges and corners.
std::vector<std::array<char, 6>> BoundaryFaceDirections(
  const std::vector<BoundaryQuad>& quads, const std::vector<Vec3>& points);

struct PaddedHexMesh
{
  HexahedralMesh mesh;         // the old points and hexahedra first, then the copies and the new layer
  std::vector<int> copyOf;     // per new point (index - old point count): the old boundary point it copies
};

// `mesh` in polycube space (its boundary on axis-aligned planes). The copies take the old boundary points'
// positions (they are the boundary now); the old boundary points move inwards by a quarter of their shortest edge
// along each distinct face normal there, so the layer has a shape to aim at. New hexahedra take the
// reference of the hexahedron whose face they cover.
PaddedHexMesh PadBoundary(const HexahedralMesh& mesh);

} // namespace polycube
