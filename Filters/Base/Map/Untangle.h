// Flipped triangles of a polycube map fixed where a vertex can fix them (issue 25, "deformation"): a vertex
// inside one chart moves, within its chart's plane, to the centre of the kernel of its ring — the points
// from which every opposite edge of its triangles is seen turning the label's way — when that kernel is not
// empty; then every triangle around it faces its label's direction. Sweeps over the vertices of flipped
// triangles until none is left or a sweep moves nothing. The mean-value embedding flips triangles only near
// the reflex corners and holes of a chart; those are what this repairs.
#pragma once

#include "Mesh/SurfaceMesh.h"

#include <vector>

namespace polycube
{

constexpr int kUntangleSweeps = 100;

// `movable[p]`: p lies inside one chart (its two coordinates off the chart's axis are free). Moves points of
// `polycube`; returns the triangles still flipped (FlippedTriangles), ascending.
std::vector<int> UntangleCharts(SurfaceMesh& polycube, const std::vector<int>& labels,
  const std::vector<char>& movable, int sweeps = kUntangleSweeps);

} // namespace polycube
