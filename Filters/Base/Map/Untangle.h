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

// The charts that keep flipped triangles, untangled as a whole: each chart's inner points move in its plane to
// minimise the foldover-free energy of Garanzha et al. 2021 ("Foldover-free maps in 50 lines of code"),
//   sum_t a_t [(1 - theta) |J_t|^2 / chi(det J_t, eps) + theta (det J_t^2 + 1) / chi(det J_t, eps)],
// chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2, J_t the map from the triangle's shape in `reference` (scaled to the
// chart's area) to its place on the polycube, eps lowered round by round as the smallest det J grows (their
// schedule), each round by L-BFGS. Finite for folded triangles, and it grows without bound as a triangle's
// det J goes to 0 from above once eps is small: it unfolds whole regions that moving one vertex cannot. The
// boundary stays (the chart's outline must be simple). Returns the triangles still flipped, ascending.
std::vector<int> UntangleChartsFoldoverFree(SurfaceMesh& polycube, const std::vector<int>& labels,
  const std::vector<char>& movable, const SurfaceMesh& reference, const std::vector<int>& chartOf);

} // namespace polycube
