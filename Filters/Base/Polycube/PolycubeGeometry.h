// Geometric queries on a polycube structure (corner positions and face loops), in the structure's own
// coordinates: point-in-face and point-in-solid tests, loop bounds. Exact for axis-aligned faces.
#pragma once

#include "Polycube/Polycube.h"

#include <utility>
#include <vector>

namespace polycube
{

// Is (u, w) inside the closed face polygon (outer loop minus holes, boundary included)? u, w are the face's
// in-plane coordinates: u = (axis + 1) % 3, w = (axis + 2) % 3.
bool FaceContains(const Polycube& pc, int face, double u, double w);

// Strictly inside the solid bounded by the polycube? Even-odd count of crossings of a ray in a fixed
// generic direction (no axis-aligned degeneracies); points on the surface give either answer.
bool SolidContains(const Polycube& pc, const Vec3& p);

// Pairs of corners (smaller id first) at exactly the same position: a collapse.
std::vector<std::pair<int, int>> CoincidentCorners(const Polycube& pc);

// Pairs of corners (smaller id first) where a corner lies on the closed segment of an edge it does not end:
// the corner with each end of that edge. A collapse that leaves every corner apart (two collinear edges
// made to overlap, a corner pressed into an edge) but no surface.
std::vector<std::pair<int, int>> CornersOnEdges(const Polycube& pc);

// Shortest polycube edge (in the structure's coordinates): the scale of local tests.
double ShortestEdge(const Polycube& pc);

} // namespace polycube
