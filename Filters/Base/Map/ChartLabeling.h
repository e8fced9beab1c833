// The first step of a polycube map (issue 25): every triangle of a closed mesh gets one of six chart labels,
// the directions +X, -X, +Y, -Y, +Z, -Z numbered as polycube face labels (0..5), by a graph cut over the
// triangles solved with alpha expansion (CGAL::alpha_expansion_graphcut, CGAL's BGL package, LGPL, on Boost's
// Boykov-Kolmogorov max flow). The energy:
//   E = Fidelity * sum_t a_t (1 - n_t . d_l(t))  +  Compactness * sum_{e: l(t) != l(u)} w_e,
// with a_t the triangle's area over the mean area, n_t its unit normal, d_l the label's direction, and, for
// the edge e between triangles t and u, w_e = (|e| / mean edge length) * exp(-theta^2 / (2 sigma^2)), theta the
// dihedral angle between n_t and n_u and sigma = kDihedralSigma: cutting along a sharp feature is cheap, across
// a flat region dear. Deterministic: the same mesh and options give the same labels.
#pragma once

#include "Common/ParameterRange.h"
#include "Mesh/SurfaceMesh.h"

#include <array>
#include <vector>

namespace polycube
{

constexpr int kChartLabels = 6;

// The unit direction of a chart label (0: +X, 1: -X, ..., 5: -Z).
Vec3 LabelDirection(int label);

// The dihedral angle (radians) at which an edge's smoothness weight falls to exp(-1/2): 30 degrees, so a
// right-angle feature costs about 1% of a flat edge.
constexpr double kDihedralSigma = 0.5235987755982988;

struct LabelingOptions
{
  double fidelity = 1.0;    // weight of each triangle's distance from its label's direction
  // weight of the chart boundaries (shorter, along features); 2 mapped the most polycube-eval meshes of
  // 0.25, 0.5, 1, 2 and 4 at Fidelity 1, with the same distortion (BENCHMARKS.md, "Polycube map")
  double compactness = 2.0;
};
namespace LabelingRange
{
constexpr ParameterRange fidelity{ 0.0, 1e6, false, true };
constexpr ParameterRange compactness{ 0.0, 1e6 };
}

struct ChartLabeling
{
  std::vector<int> label; // per triangle, 0..5
  double energy = 0.0;    // E of the labels
};

// The per-triangle data costs (Fidelity's term, per label) and per-edge smoothness weights (Compactness's
// term) of a triangle mesh with its adjacency (CheckClosedManifold).
struct LabelingCosts
{
  std::vector<std::array<double, kChartLabels>> data; // per triangle
  std::vector<std::pair<int, int>> edges;             // each inner edge once: (t, u), t < u
  std::vector<double> weight;                         // per edge
};
LabelingCosts ComputeLabelingCosts(const SurfaceMesh& triangles, const EdgeAdjacency& adjacency,
  const LabelingOptions& options);

// E of `labels` under `costs`.
double LabelingEnergy(const LabelingCosts& costs, const std::vector<int>& labels);

// The graph cut from the nearest-axis labels. `forbidden`, when given, has per triangle the labels it may not
// take (a repair re-solving with a label forbidden on a region); a triangle whose six labels are all forbidden
// is an InputError. `warmStart`, when given, is where the expansion starts (a label per triangle; the cheapest
// allowed one where it is forbidden): a repair round starts from the last round's labels, which took the
// labeling repairs of CGAL's bunny from 9.5 to 6.7 s and changed no map of the benchmark. Throws InputError on
// a mesh that is not all triangles or on options out of range.
ChartLabeling LabelCharts(const SurfaceMesh& triangles, const EdgeAdjacency& adjacency, const LabelingOptions& options,
  const std::vector<std::array<bool, kChartLabels>>* forbidden = nullptr,
  const std::vector<int>* warmStart = nullptr);

// A repair round's re-solve: `previous` (a cut's labels) re-cut where `forbidden` now bans its label, with
// the triangles around them, the rest keeping theirs (their edges into the region become its data terms).
// Only a change that reaches the banned triangles can lower E from a cut's labels, but it may reach far: the
// region starts at kRelabelRings rings of triangles around them and doubles, each cut from the last one's
// labels, until a cut of the doubled region changes nothing (or the region is more than half the mesh:
// LabelCharts from the labels so far). Every map of the benchmark is the one the whole mesh's re-solve gives but
// 7connected's (a hard shape; with the region grown only while a change touched its border, four smooth
// meshes' were not), and it is cheap: the whole mesh's cut cost a second a round on a 30,000-triangle mesh,
// most of it building the graph (BENCHMARKS.md).
constexpr int kRelabelRings = 8;
ChartLabeling RelabelNearForbidden(const SurfaceMesh& triangles, const EdgeAdjacency& adjacency,
  const LabelingOptions& options, const std::vector<std::array<bool, kChartLabels>>& forbidden,
  const std::vector<int>& previous);

} // namespace polycube
