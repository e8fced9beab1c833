#include "Map/ChartLabeling.h"

#include "Common/Error.h"

// Boost's Boykov-Kolmogorov max flow leaves an edge descriptor unset on paths it never reads (GCC's
// -Wmaybe-uninitialized, a false positive at our instantiation).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <CGAL/boost/graph/alpha_expansion_graphcut.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace polycube
{

namespace
{
// The cost of a forbidden label: more than any labeling's whole energy can gain by it.
constexpr double kForbiddenCost = 1e12;

// Column `column` of CGAL's cost matrix (per label, then per vertex of the cut) for triangle `t`: its data
// costs, a label `banned` forbids at kForbiddenCost. Returns where the cut starts it: `start` (-1: none) when
// it is allowed, else the cheapest label it may take; a triangle with every label forbidden is an InputError.
int FillCostColumn(const LabelingCosts& costs, size_t t, const std::array<bool, kChartLabels>* banned, int start,
  std::vector<std::vector<double>>& matrix, size_t column)
{
  int best = -1;
  for (int l = 0; l < kChartLabels; ++l)
  {
    const bool no = banned && (*banned)[l];
    matrix[l][column] = no ? kForbiddenCost : costs.data[t][l];
    if (!no && (best < 0 || costs.data[t][l] < costs.data[t][best]))
      best = l;
  }
  if (best < 0)
    throw InputError(Message("triangle ", t, ": every chart label is forbidden"));
  return start >= 0 && !(banned && (*banned)[start]) ? start : best;
}

Vec3 UnitNormal(const SurfaceMesh& mesh, int t, double& area)
{
  const Vec3 n = PolygonAreaNormal(mesh, t);
  const double length = Norm(n);
  area = 0.5 * length;
  return length > 0 ? (1.0 / length) * n : Vec3{ 0, 0, 0 };
}
} // namespace

Vec3 LabelDirection(int label)
{
  Vec3 d{ 0, 0, 0 };
  d[LabelAxis(label)] = label % 2 == 0 ? 1.0 : -1.0;
  return d;
}

LabelingCosts ComputeLabelingCosts(const SurfaceMesh& mesh, const EdgeAdjacency& adjacency,
  const LabelingOptions& options)
{
  CheckParameter("Fidelity", options.fidelity, LabelingRange::fidelity);
  CheckParameter("Compactness", options.compactness, LabelingRange::compactness);
  const int n = static_cast<int>(mesh.polygons.size());
  std::vector<Vec3> normal(n);
  std::vector<double> area(n);
  double totalArea = 0.0;
  for (int t = 0; t < n; ++t)
  {
    if (mesh.polygons[t].size() != 3)
      throw InputError(Message("cell ", t, " has ", mesh.polygons[t].size(), " points: the polycube map takes "
        "triangles"));
    normal[t] = UnitNormal(mesh, t, area[t]);
    totalArea += area[t];
  }
  LabelingCosts costs;
  costs.data.resize(n);
  const double meanArea = n > 0 ? totalArea / n : 1.0;
  for (int t = 0; t < n; ++t)
    for (int l = 0; l < kChartLabels; ++l)
      costs.data[t][l] = options.fidelity * (area[t] / meanArea) * (1.0 - Dot(normal[t], LabelDirection(l)));
  double totalLength = 0.0;
  std::vector<double> length;
  for (int t = 0; t < n; ++t)
    for (size_t k = 0; k < mesh.polygons[t].size(); ++k)
    {
      const int u = adjacency.neighborCell[t][k];
      if (u <= t)
        continue;
      const Vec3& a = mesh.points[mesh.polygons[t][k]];
      const Vec3& b = mesh.points[mesh.polygons[t][(k + 1) % mesh.polygons[t].size()]];
      costs.edges.push_back({ t, u });
      length.push_back(Norm(b - a));
      totalLength += length.back();
    }
  const double meanLength = costs.edges.empty() ? 1.0 : totalLength / static_cast<double>(costs.edges.size());
  costs.weight.resize(costs.edges.size());
  for (size_t e = 0; e < costs.edges.size(); ++e)
  {
    const double cosine = std::clamp(Dot(normal[costs.edges[e].first], normal[costs.edges[e].second]), -1.0, 1.0);
    const double theta = std::acos(cosine);
    costs.weight[e] = options.compactness * (length[e] / meanLength) *
      std::exp(-theta * theta / (2.0 * kDihedralSigma * kDihedralSigma));
  }
  return costs;
}

double LabelingEnergy(const LabelingCosts& costs, const std::vector<int>& labels)
{
  double energy = 0.0;
  for (size_t t = 0; t < labels.size(); ++t)
    energy += costs.data[t][labels[t]];
  for (size_t e = 0; e < costs.edges.size(); ++e)
    if (labels[costs.edges[e].first] != labels[costs.edges[e].second])
      energy += costs.weight[e];
  return energy;
}

ChartLabeling LabelCharts(const SurfaceMesh& mesh, const EdgeAdjacency& adjacency, const LabelingOptions& options,
  const std::vector<std::array<bool, kChartLabels>>* forbidden, const std::vector<int>* warmStart)
{
  LabelingCosts costs = ComputeLabelingCosts(mesh, adjacency, options);
  const size_t n = costs.data.size();
  // CGAL's matrix is per label, then per triangle; the start is each triangle's cheapest allowed label.
  std::vector<std::vector<double>> matrix(kChartLabels, std::vector<double>(n));
  std::vector<std::size_t> labels(n);
  for (size_t t = 0; t < n; ++t)
  {
    labels[t] = static_cast<std::size_t>(FillCostColumn(costs, t, forbidden ? &(*forbidden)[t] : nullptr,
      warmStart ? (*warmStart)[t] : -1, matrix, t));
  }
  if (n > 0)
    CGAL::alpha_expansion_graphcut(costs.edges.empty() ? std::vector<std::pair<std::size_t, std::size_t>>() :
      std::vector<std::pair<std::size_t, std::size_t>>(costs.edges.begin(), costs.edges.end()),
      costs.weight, matrix, labels);
  ChartLabeling result;
  result.label.assign(labels.begin(), labels.end());
  result.energy = LabelingEnergy(costs, result.label);
  return result;
}

ChartLabeling RelabelNearForbidden(const SurfaceMesh& mesh, const EdgeAdjacency& adjacency,
  const LabelingOptions& options, const std::vector<std::array<bool, kChartLabels>>& forbidden,
  const std::vector<int>& previous)
{
  const LabelingCosts costs = ComputeLabelingCosts(mesh, adjacency, options);
  const size_t n = costs.data.size();
  if (forbidden.size() != n || previous.size() != n)
    throw std::logic_error("RelabelNearForbidden: one label and one set of forbidden labels per triangle");
  // Per triangle, its edges: the neighbour and the edge's weight.
  std::vector<std::vector<std::pair<int, double>>> around(n);
  for (size_t e = 0; e < costs.edges.size(); ++e)
  {
    around[costs.edges[e].first].push_back({ costs.edges[e].second, costs.weight[e] });
    around[costs.edges[e].second].push_back({ costs.edges[e].first, costs.weight[e] });
  }
  // The banned triangles and the rest by their rings from them.
  std::vector<int> byRing, ringOf(n, -1);
  for (size_t t = 0; t < n; ++t)
    if (forbidden[t][previous[t]])
    {
      ringOf[t] = 0;
      byRing.push_back(static_cast<int>(t));
    }
  ChartLabeling result;
  result.label = previous;
  if (byRing.empty())
  {
    result.energy = LabelingEnergy(costs, result.label);
    return result;
  }
  for (size_t i = 0; i < byRing.size(); ++i)
    for (const auto& [u, w] : around[byRing[i]])
      if (ringOf[u] < 0)
      {
        ringOf[u] = ringOf[byRing[i]] + 1;
        byRing.push_back(u);
      }
  std::vector<int> local(n, -1); // the region's index of a triangle, -1 outside
  for (int rings = kRelabelRings;; rings *= 2)
  {
    const size_t m = static_cast<size_t>(
      std::upper_bound(byRing.begin(), byRing.end(), rings, [&](int r, int t) { return r < ringOf[t]; }) -
      byRing.begin());
    if (2 * m > n) // most of the mesh: its own cut costs little more, and the doubling would pay twice
      return LabelCharts(mesh, adjacency, options, &forbidden, &result.label);
    for (size_t i = 0; i < m; ++i)
      local[byRing[i]] = static_cast<int>(i);
    // The region's own cut: its data terms, plus each edge to a triangle outside as the cost of differing from
    // that triangle's label; the start as LabelCharts' warm start.
    std::vector<std::vector<double>> matrix(kChartLabels, std::vector<double>(m));
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    std::vector<double> weights;
    std::vector<std::size_t> labels(m);
    for (size_t i = 0; i < m; ++i)
    {
      const int t = byRing[i];
      labels[i] = static_cast<std::size_t>(
        FillCostColumn(costs, static_cast<size_t>(t), &forbidden[t], result.label[t], matrix, i));
      for (const auto& [u, w] : around[t])
        if (local[u] < 0)
        {
          for (int l = 0; l < kChartLabels; ++l)
            if (l != result.label[u])
              matrix[l][i] += w;
        }
        else if (static_cast<int>(i) < local[u])
        {
          edges.push_back({ i, static_cast<std::size_t>(local[u]) });
          weights.push_back(w);
        }
    }
    CGAL::alpha_expansion_graphcut(edges, weights, matrix, labels);
    bool changed = false;
    for (size_t i = 0; i < m; ++i)
    {
      changed = changed || static_cast<int>(labels[i]) != result.label[byRing[i]];
      result.label[byRing[i]] = static_cast<int>(labels[i]);
    }
    // Settled: a cut of twice the rings, from the last one's labels, changed none.
    if (!changed && rings > kRelabelRings)
    {
      result.energy = LabelingEnergy(costs, result.label);
      return result;
    }
  }
}

} // namespace polycube
