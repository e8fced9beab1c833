#include "Map/ChartLayout.h"

#include "Common/Error.h"
#include "Common/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace polycube
{

namespace
{
// A boundary edge of a chart as its triangle runs it (from -> to), with the chart across it.
struct BoundaryEdge
{
  int from = -1, to = -1, across = -1;
  bool used = false;
};
} // namespace

const char* LabelingDefectName(LabelingDefectKind kind)
{
  switch (kind)
  {
    case LabelingDefectKind::OppositeNeighbours:
      return "opposite neighbours";
    case LabelingDefectKind::TooFewSegments:
      return "too few boundary segments";
    case LabelingDefectKind::BadCorner:
      return "bad corner";
    default:
      return "turning boundary";
  }
}

std::vector<std::vector<int>> ChartsAtPoints(const SurfaceMesh& mesh, const std::vector<int>& chartOf)
{
  std::vector<std::vector<int>> at(mesh.points.size());
  for (size_t t = 0; t < mesh.polygons.size(); ++t)
    for (int p : mesh.polygons[t])
      if (std::find(at[p].begin(), at[p].end(), chartOf[t]) == at[p].end())
        at[p].push_back(chartOf[t]);
  return at;
}

Charts ComputeCharts(const SurfaceMesh& mesh, const EdgeAdjacency& adjacency, const std::vector<int>& labels)
{
  const int n = static_cast<int>(mesh.polygons.size());
  if (static_cast<int>(labels.size()) != n)
    throw InputError(Message("the labeling has ", labels.size(), " labels for ", n, " triangles"));
  UnionFind sets(n);
  for (int t = 0; t < n; ++t)
    for (int u : adjacency.neighborCell[t])
      if (u > t && labels[u] == labels[t])
        sets.Union(u, t);
  Charts charts;
  charts.chartOf.assign(n, -1);
  std::vector<int> chartOfRoot(n, -1);
  for (int t = 0; t < n; ++t) // charts numbered by their first triangle: deterministic
  {
    int& chart = chartOfRoot[sets.Find(t)];
    if (chart < 0)
    {
      chart = static_cast<int>(charts.label.size());
      charts.label.push_back(labels[t]);
    }
    charts.chartOf[t] = chart;
  }
  // Corners: vertices around which three or more charts meet.
  const std::vector<std::vector<int>> chartsAt = ChartsAtPoints(mesh, charts.chartOf);
  std::vector<char> corner(mesh.points.size(), 0);
  for (size_t p = 0; p < chartsAt.size(); ++p)
    if (chartsAt[p].size() >= 3)
    {
      corner[p] = 1;
      charts.corners.push_back(static_cast<int>(p));
    }
  // Each chart's boundary edges, chained into loops and cut at corners and where the chart across changes.
  const int nCharts = static_cast<int>(charts.label.size());
  std::vector<std::vector<BoundaryEdge>> boundary(nCharts);
  for (int t = 0; t < n; ++t)
    for (size_t k = 0; k < mesh.polygons[t].size(); ++k)
    {
      const int u = adjacency.neighborCell[t][k];
      if (charts.chartOf[u] != charts.chartOf[t])
        boundary[charts.chartOf[t]].push_back({ mesh.polygons[t][k],
          mesh.polygons[t][(k + 1) % mesh.polygons[t].size()], charts.chartOf[u] });
    }
  charts.segmentsOfChart.assign(nCharts, 0);
  for (int c = 0; c < nCharts; ++c)
  {
    auto& edges = boundary[c];
    std::multimap<int, int> leaving; // vertex -> boundary edges of c that start there
    for (size_t e = 0; e < edges.size(); ++e)
      leaving.insert({ edges[e].from, static_cast<int>(e) });
    auto next = [&](int vertex) {
      auto range = leaving.equal_range(vertex);
      for (auto it = range.first; it != range.second; ++it)
        if (!edges[it->second].used)
          return it->second;
      return -1;
    };
    for (size_t first = 0; first < edges.size(); ++first)
    {
      if (edges[first].used)
        continue;
      // One loop, from `first`.
      std::vector<int> loop;
      for (int e = static_cast<int>(first); e >= 0; e = next(edges[e].to))
      {
        edges[e].used = true;
        loop.push_back(e);
      }
      // Rotate so that it starts where a segment starts (a corner, or a change of the chart across).
      const size_t m = loop.size();
      size_t start = m;
      for (size_t i = 0; i < m && start == m; ++i)
      {
        const BoundaryEdge& before = edges[loop[(i + m - 1) % m]];
        const BoundaryEdge& edge = edges[loop[i]];
        if (corner[edge.from] || before.across != edge.across)
          start = i;
      }
      const bool closed = start == m; // one neighbour all around, no corner: one segment
      if (closed)
        start = 0;
      ChartSegment segment;
      for (size_t i = 0; i < m; ++i)
      {
        const BoundaryEdge& edge = edges[loop[(start + i) % m]];
        const bool cut = i > 0 && (corner[edge.from] || edge.across != segment.other);
        if (cut)
        {
          ++charts.segmentsOfChart[c];
          if (c < segment.other)
            charts.segments.push_back(segment);
          segment = ChartSegment();
        }
        if (segment.vertices.empty())
        {
          segment.chart = c;
          segment.other = edge.across;
          segment.vertices.push_back(edge.from);
        }
        segment.vertices.push_back(edge.to);
      }
      ++charts.segmentsOfChart[c];
      if (c < segment.other)
        charts.segments.push_back(segment);
    }
  }
  return charts;
}

std::vector<LabelingDefect> CheckCharts(const SurfaceMesh& mesh, const Charts& charts)
{
  std::vector<LabelingDefect> defects;
  auto chartName = [&](int c) { return Message("chart ", c, " (", LabelName(charts.label[c]), ")"); };
  for (const ChartSegment& s : charts.segments)
    if (LabelAxis(charts.label[s.chart]) == LabelAxis(charts.label[s.other]))
      defects.push_back({ LabelingDefectKind::OppositeNeighbours, s.chart, s.other, s.vertices.front(),
        Message(chartName(s.chart), " and ", chartName(s.other), " have opposite labels and share a boundary at "
          "vertex ", s.vertices.front()) });
  for (int c = 0; c < static_cast<int>(charts.label.size()); ++c)
    if (charts.segmentsOfChart[c] < 4)
      defects.push_back({ LabelingDefectKind::TooFewSegments, c, -1, -1,
        Message(chartName(c), " has ", charts.segmentsOfChart[c], " boundary segments (a polycube face has at "
          "least 4)") });
  const std::vector<std::vector<int>> chartsAt = ChartsAtPoints(mesh, charts.chartOf);
  for (int p : charts.corners)
  {
    const auto& at = chartsAt[p];
    int axes = 0;
    for (int c : at)
      axes |= 1 << LabelAxis(charts.label[c]);
    if (at.size() != 3 || axes != 7)
      defects.push_back({ LabelingDefectKind::BadCorner, at.front(), -1, p,
        Message("corner at vertex ", p, " joins ", at.size(), " charts", axes != 7 ? " not of three axes" : "",
          " (a polycube corner joins three, one per axis)") });
  }
  // Monotone along the edge's axis: the coordinate changes sign nowhere along the segment (steps below
  // 1e-12 of the diagonal are no direction).
  const Bounds bounds = ComputeBounds(mesh.points);
  const double tolerance = 1e-12 * bounds.Diagonal();
  for (const ChartSegment& s : charts.segments)
  {
    const int a = LabelAxis(charts.label[s.chart]), b = LabelAxis(charts.label[s.other]);
    if (a == b || s.vertices.front() == s.vertices.back())
      continue; // opposite charts and closed loops are defects of their own
    const int axis = 3 - a - b;
    int direction = 0;
    for (size_t i = 1; i < s.vertices.size(); ++i)
    {
      const double step = mesh.points[s.vertices[i]][axis] - mesh.points[s.vertices[i - 1]][axis];
      const int sign = step > tolerance ? 1 : (step < -tolerance ? -1 : 0);
      if (sign != 0 && direction != 0 && sign != direction)
      {
        defects.push_back({ LabelingDefectKind::TurningBoundary, s.chart, s.other, s.vertices[i - 1],
          Message("the boundary of ", chartName(s.chart), " and ", chartName(s.other), " turns back along ",
            AxisName(axis), " at vertex ", s.vertices[i - 1]) });
        break;
      }
      if (sign != 0)
        direction = sign;
    }
  }
  return defects;
}

} // namespace polycube
