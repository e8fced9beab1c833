// The polycube a labeling asks for (issue 25, "deformation"): the charts' planes, then their boundaries,
// then their insides, each step keeping what the one before fixed.
//  1. Planes: per axis, the vertices of a chart's triangles are one plane (union-find: one unknown, so they
//     share the coordinate bit for bit), started at its vertices' mean. Each boundary segment of the charts
//     (Map/ChartLayout.h) becomes a polycube edge along the third axis from one corner to the other; it
//     runs the way the two charts' labels and the mesh's convexity there ask (n_F x n_G where convex, the
//     other way where concave) and is at least kMinimumPlaneGap of the diagonal long: a difference row
//     between two planes. Where those rows make a cycle on an axis, the mesh's own corner-to-corner
//     directions are tried on it; a cycle of both is a global contradiction, an error naming the charts.
//     The planes are then pushed apart in topological order until every row holds, and planes of one
//     label nearer than half that gap become one coordinate (coplanar charts, a rounding apart), the rows
//     pushed again.
//  2. Boundaries: a segment's inner vertices lie on its line, spread by their arc length on the mesh between
//     the two corners: monotone whatever the mesh's boundary did.
//  3. Insides: each chart is cut straight from its reflex corners (Map/ChartCuts.h), then its inner vertices
//     placed by Floater's mean-value embedding in the chart's plane, boundary and cuts fixed (positive
//     weights: no triangle flips where a piece's polygon is convex).
// Triangles whose three vertices would share a plane of a second axis (all on one chart boundary: a line in
// the polycube) are split first, at the midpoint of an edge inside their chart (the triangle across it too),
// which does not move the surface. `flipped` counts the
// triangles the embedding still turned over (charts with holes or non-convex polygons); the map is a
// polycube only when it is 0.
#pragma once

#include "Common/Error.h"
#include "Map/ChartLayout.h"
#include "Mesh/SurfaceMesh.h"

#include <vector>

namespace polycube
{

// The shortest polycube edge, as a fraction of the mesh's bounding-box diagonal.
constexpr double kMinimumPlaneGap = 1e-3;

struct PolycubeDeformation
{
  SurfaceMesh model;           // the input after the splits (the same surface), points in the input's order
                               //   then the added midpoints
  std::vector<int> label;      // per triangle of `model`
  SurfaceMesh polycube;        // the same points and triangles, deformed
  int splitTriangles = 0;      // edges split at their midpoint (points added; each made two triangles four)
  int flipped = 0;             // triangles of `polycube` not facing their label's direction (or degenerate)
  Charts charts;               // the charts of `model` and `label` (ComputeCharts)
};

// A labeling whose charts the deformation cannot place: the boundary of `chart` and `other` (charts as
// ComputeCharts numbers them on the labelled mesh) would have no length, or lies on a cycle of planes that
// must each lie above the next. A repair can take a label away from one of the two.
class PlacementError : public InputError
{
public:
  PlacementError(const std::string& what, int chart, int other)
    : InputError(what)
    , chart(chart)
    , other(other)
  {
  }
  int chart, other;
};

// `triangles`: a closed triangle mesh; `labels`: one chart label (0..5) per triangle. Throws InputError on
// sizes that disagree, a label out of range, a labeling that breaks a local rule (CheckCharts: opposite
// neighbours, fewer than four segments, a bad corner; turning boundaries are straightened) or planes that
// would have to be above each other in a cycle, naming the first chart or corner at fault.
// `guide` (optional, a position per point of `triangles`, e.g. FlowTowardsLabels'): the planes, the boundaries
// and the embedding are computed from it instead of the mesh; `model` keeps the mesh's own positions.
// `foldoverFree`: the edges inside a chart between two of its boundary points are split first (every triangle
// then has a point to move), and what the vertex-by-vertex untangling leaves folded, UntangleChartsFoldoverFree
// unfolds (slower; MapToPolycube tries the quick pass alone first).
PolycubeDeformation DeformToPolycube(const SurfaceMesh& triangles, const std::vector<int>& labels,
  const std::vector<Vec3>* guide = nullptr, bool foldoverFree = false);

// Triangles of `polycube` whose orientation in the plane of their label's axis disagrees with the label's
// sign (or that have no area there), ascending.
std::vector<int> FlippedTriangles(const SurfaceMesh& polycube, const std::vector<int>& labels);

} // namespace polycube
