#include "Map/LabelingRepair.h"

#include "Common/Error.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

namespace polycube
{

namespace
{
std::vector<LabelingDefect> Blocking(const SurfaceMesh& mesh, const Charts& charts)
{
  std::vector<LabelingDefect> defects = CheckCharts(mesh, charts);
  defects.erase(std::remove_if(defects.begin(), defects.end(),
                  [](const LabelingDefect& d) { return d.kind == LabelingDefectKind::TurningBoundary; }),
    defects.end());
  return defects;
}

// The chart a defect blames: the one whose label goes.
int ChartAtFault(const LabelingDefect& defect, const std::vector<int>& size,
  const std::vector<std::vector<int>>& chartsAtVertex)
{
  switch (defect.kind)
  {
    case LabelingDefectKind::OppositeNeighbours:
      return size[defect.other] < size[defect.chart] ? defect.other : defect.chart;
    case LabelingDefectKind::BadCorner:
    {
      const auto& at = chartsAtVertex[defect.vertex];
      return *std::min_element(at.begin(), at.end(), [&](int a, int b) { return size[a] < size[b]; });
    }
    default:
      return defect.chart;
  }
}
} // namespace

namespace
{
bool HasLabelLeft(const std::array<bool, kChartLabels>& forbidden)
{
  return !std::all_of(forbidden.begin(), forbidden.end(), [](bool f) { return f; });
}
} // namespace

bool ForbidChartLabel(const Charts& charts, int chart, ForbiddenLabels& forbidden)
{
  bool left = true;
  for (size_t t = 0; t < charts.chartOf.size(); ++t)
    if (charts.chartOf[t] == chart)
    {
      forbidden[t][charts.label[chart]] = true;
      left = left && HasLabelLeft(forbidden[t]);
    }
  return left;
}

// Whether charts `a` and `b` both touch a point (chartsAtVertex's entry for it): a point of their boundary.
bool Between(const std::vector<int>& chartsAtPoint, int a, int b)
{
  return std::find(chartsAtPoint.begin(), chartsAtPoint.end(), a) != chartsAtPoint.end() &&
    std::find(chartsAtPoint.begin(), chartsAtPoint.end(), b) != chartsAtPoint.end();
}

// The triangles `within` allows that touch a point at most `hops` triangles (of those allowed) from a point of
// `seeds`, each once, ascending.
template <class Allowed>
std::vector<int> TrianglesNear(const SurfaceMesh& mesh, const std::vector<std::vector<int>>& trianglesAt,
  const std::vector<int>& seeds, int hops, const Allowed& within)
{
  std::vector<char> seen(mesh.points.size(), 0), taken(mesh.polygons.size(), 0);
  std::vector<int> ring, triangles;
  for (int p : seeds)
    if (!seen[p])
    {
      seen[p] = 1;
      ring.push_back(p);
    }
  for (int hop = 0; hop <= hops; ++hop)
  {
    std::vector<int> next;
    for (int p : ring)
      for (int t : trianglesAt[p])
      {
        if (taken[t] || !within(t))
          continue;
        taken[t] = 1;
        triangles.push_back(t);
        for (int q : mesh.polygons[t])
          if (!seen[q])
          {
            seen[q] = 1;
            next.push_back(q);
          }
      }
    ring = std::move(next);
  }
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

// Forbids both labels of opposite neighbours `a` and `b` on their triangles within kStripRings rings of their
// common boundary; false when a triangle then has no label left.
bool ForbidAlongBoundary(const SurfaceMesh& mesh, const Charts& charts, int a, int b,
  const std::vector<std::vector<int>>& chartsAtVertex, const std::vector<std::vector<int>>& trianglesAt,
  ForbiddenLabels& forbidden)
{
  std::vector<int> boundary;
  for (size_t p = 0; p < mesh.points.size(); ++p)
    if (Between(chartsAtVertex[p], a, b))
      boundary.push_back(static_cast<int>(p));
  bool left = true;
  for (int t : TrianglesNear(mesh, trianglesAt, boundary, kStripRings - 1,
         [&](int u) { return charts.chartOf[u] == a || charts.chartOf[u] == b; }))
  {
    forbidden[t][charts.label[a]] = forbidden[t][charts.label[b]] = true;
    left = left && HasLabelLeft(forbidden[t]);
  }
  return left;
}

// Forbids `chart`'s label on its triangles that have a point within `radius` of a point of `seeds` along the
// chart's edges; false when a triangle then has no label left.
bool ForbidNear(const SurfaceMesh& mesh, const Charts& charts, int chart, const std::vector<int>& seeds,
  double radius, const std::vector<std::vector<int>>& trianglesAt, ForbiddenLabels& forbidden)
{
  std::vector<double> distance(mesh.points.size(), INFINITY);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (int p : seeds)
  {
    distance[p] = 0.0;
    queue.push({ 0.0, p });
  }
  while (!queue.empty())
  {
    const auto [d, p] = queue.top();
    queue.pop();
    if (d > distance[p] || d > radius)
      continue;
    for (int t : trianglesAt[p])
      if (charts.chartOf[t] == chart)
        for (int q : mesh.polygons[t])
        {
          const double e = d + Norm(mesh.points[q] - mesh.points[p]);
          if (e < distance[q])
          {
            distance[q] = e;
            queue.push({ e, q });
          }
        }
  }
  bool left = true;
  for (size_t t = 0; t < mesh.polygons.size(); ++t)
    if (charts.chartOf[t] == chart &&
      std::any_of(mesh.polygons[t].begin(), mesh.polygons[t].end(), [&](int p) { return distance[p] <= radius; }))
    {
      forbidden[t][charts.label[chart]] = true;
      left = left && HasLabelLeft(forbidden[t]);
    }
  return left;
}

// Forbids the labels of the two axes `axes` (a bit per axis) on the triangles within two rings of it; false when a
// triangle then has no label left.
bool CapCorner(const SurfaceMesh& mesh, int corner, int axes,
  const std::vector<std::vector<int>>& trianglesAt, ForbiddenLabels& forbidden)
{
  bool left = true;
  for (int t : TrianglesNear(mesh, trianglesAt, { corner }, 1, [](int) { return true; }))
  {
    for (int axis = 0; axis < 3; ++axis)
      if (axes & (1 << axis))
        forbidden[t][2 * axis] = forbidden[t][2 * axis + 1] = true;
    left = left && HasLabelLeft(forbidden[t]);
  }
  return left;
}

namespace
{
// The vertex where a segment of `chart` turns most (by kCapTurn at least) and the label of the cap there (the
// third axis's, towards that point from the chart's middle); false when none turns that much.
bool SharpestTurn(const SurfaceMesh& mesh, const Charts& charts, int chart, int& vertex, int& label)
{
  const int axis = LabelAxis(charts.label[chart]);
  Vec3 middle{ 0, 0, 0 };
  double points = 0.0;
  for (size_t t = 0; t < charts.chartOf.size(); ++t)
    if (charts.chartOf[t] == chart)
      for (int p : mesh.polygons[t])
      {
        middle = middle + mesh.points[p];
        points += 1.0;
      }
  middle = (1.0 / points) * middle;
  const auto inPlane = [axis](Vec3 v) {
    v[axis] = 0.0;
    return v;
  };
  double sharpest = kCapTurn;
  vertex = -1;
  for (const ChartSegment& segment : charts.segments)
  {
    if (segment.chart != chart && segment.other != chart)
      continue;
    const int otherAxis = LabelAxis(charts.label[segment.chart == chart ? segment.other : segment.chart]);
    if (otherAxis == axis)
      continue; // opposite neighbours: another rule's defect
    const int third = 3 - axis - otherAxis;
    const std::vector<int>& v = segment.vertices;
    const size_t m = v.size();
    std::vector<double> arc(m, 0.0);
    for (size_t i = 1; i < m; ++i)
      arc[i] = arc[i - 1] + Norm(inPlane(mesh.points[v[i]] - mesh.points[v[i - 1]]));
    // Its direction a quarter of its length before and after a point: the shape's corner, not the
    // tessellation's noise.
    const double reach = 0.25 * arc.back();
    if (!(reach > 0))
      continue;
    size_t before = 0, after = 0;
    for (size_t i = 1; i + 1 < m; ++i)
    {
      if (arc[i] < reach)
        continue;
      while (arc[i] - arc[before + 1] >= reach)
        ++before;
      after = std::max(after, i);
      while (after < m && arc[after] - arc[i] < reach)
        ++after;
      if (after == m)
        break;
      const Vec3& p = mesh.points[v[i]];
      const Vec3 in = inPlane(p - mesh.points[v[before]]), out = inPlane(mesh.points[v[after]] - p);
      const double lengths = Norm(in) * Norm(out);
      if (!(lengths > 0))
        continue;
      const double turn = std::acos(std::clamp(Dot(in, out) / lengths, -1.0, 1.0));
      if (turn > sharpest)
      {
        sharpest = turn;
        vertex = v[i];
        label = 2 * third + (p[third] >= middle[third] ? 0 : 1);
      }
    }
  }
  return vertex >= 0;
}

// RepairStrategy::turnCaps at `chart`: true when it forbade a label it had not (a cap already there that
// made no chart is left to the other rules).
bool CapSharpestTurn(const SurfaceMesh& mesh, const Charts& charts, int chart,
  const std::vector<std::vector<int>>& trianglesAt, ForbiddenLabels& forbidden)
{
  int vertex = -1, label = -1;
  if (!SharpestTurn(mesh, charts, chart, vertex, label))
    return false;
  bool changed = false;
  for (int t : TrianglesNear(mesh, trianglesAt, { vertex }, kStripRings - 1, [](int) { return true; }))
    if (!forbidden[t][label]) // a triangle another cap keeps for the other label keeps it
      for (int l = 0; l < kChartLabels; ++l)
        if (l != label && !forbidden[t][l])
        {
          forbidden[t][l] = true;
          changed = true;
        }
  return changed;
}
} // namespace

RepairedLabeling RepairLabeling(const SurfaceMesh& mesh, const EdgeAdjacency& adjacency,
  const LabelingOptions& options, const ChartLabeling& start, int maxRounds, RepairStrategy strategy)
{
  RepairedLabeling result;
  result.labeling = start;
  ForbiddenLabels forbidden(mesh.polygons.size());
  for (auto& f : forbidden)
    f.fill(false);
  std::vector<std::vector<int>> trianglesAt(mesh.points.size()); // the strips', caps' and walks' rings
  for (size_t t = 0; t < mesh.polygons.size(); ++t)
    for (int p : mesh.polygons[t])
      trianglesAt[p].push_back(static_cast<int>(t));
  const double diagonal = ComputeBounds(mesh.points).Diagonal();
  for (int round = 1;; ++round)
  {
    result.charts = ComputeCharts(mesh, adjacency, result.labeling.label);
    result.remaining = Blocking(mesh, result.charts);
    if (result.remaining.empty() || round > maxRounds)
      return result;
    const Charts& charts = result.charts;
    std::vector<int> size(charts.label.size(), 0);
    for (int c : charts.chartOf)
      ++size[c];
    const std::vector<std::vector<int>> chartsAtVertex = ChartsAtPoints(mesh, charts.chartOf);
    std::vector<char> blamed(charts.label.size(), 0);
    bool exhausted = false;
    if (strategy.cornerCaps)
      for (const LabelingDefect& defect : result.remaining)
      {
        if (defect.kind != LabelingDefectKind::BadCorner)
          continue;
        int axes = 0;
        for (int c : chartsAtVertex[defect.vertex])
          axes |= 1 << LabelAxis(charts.label[c]);
        if (axes != 3 && axes != 5 && axes != 6)
          continue; // not two axes
        for (int c : chartsAtVertex[defect.vertex])
          blamed[c] = 1; // capped, not relabelled
        result.repairs.push_back({ round, defect.chart, charts.label[defect.chart], size[defect.chart],
          defect.what + "; capped by a chart of the third axis", true });
        exhausted = !CapCorner(mesh, defect.vertex, axes, trianglesAt, forbidden) || exhausted;
      }
    std::vector<char> capped = blamed;
    for (const LabelingDefect& defect : result.remaining)
    {
      if (defect.kind != LabelingDefectKind::OppositeNeighbours && capped[defect.chart])
        continue;
      if (strategy.sideStrips && defect.kind == LabelingDefectKind::OppositeNeighbours)
      {
        const int smaller = ChartAtFault(defect, size, chartsAtVertex);
        result.repairs.push_back({ round, smaller, charts.label[smaller], size[smaller],
          defect.what + "; a strip of a side label put between them" });
        exhausted =
          !ForbidAlongBoundary(mesh, charts, defect.chart, defect.other, chartsAtVertex, trianglesAt, forbidden) ||
          exhausted;
        continue;
      }
      const int chart = ChartAtFault(defect, size, chartsAtVertex);
      if (strategy.turnCaps && defect.kind == LabelingDefectKind::TooFewSegments &&
        charts.segmentsOfChart[chart] >= 2 && CapSharpestTurn(mesh, charts, chart, trianglesAt, forbidden))
      {
        result.repairs.push_back(
          { round, chart, charts.label[chart], size[chart], defect.what + "; capped where a segment turns", true });
        ++result.turnCaps;
        continue;
      }
      if (strategy.nearDefects && defect.kind != LabelingDefectKind::TooFewSegments)
      {
        std::vector<int> seeds; // the corner, or the two charts' common boundary
        if (defect.kind == LabelingDefectKind::BadCorner)
          seeds.push_back(defect.vertex);
        else
          for (size_t p = 0; p < mesh.points.size(); ++p)
            if (Between(chartsAtVertex[p], defect.chart, defect.other))
              seeds.push_back(static_cast<int>(p));
        result.repairs.push_back({ round, chart, charts.label[chart], size[chart], defect.what + "; near it only" });
        exhausted = !ForbidNear(mesh, charts, chart, seeds, kNearDefectRadius * diagonal, trianglesAt, forbidden) ||
          exhausted;
        continue;
      }
      if (blamed[chart])
        continue;
      blamed[chart] = 1;
      result.repairs.push_back({ round, chart, charts.label[chart], size[chart], defect.what });
    }
    for (int c = 0; c < static_cast<int>(charts.label.size()); ++c)
      if (blamed[c] && !capped[c])
        exhausted = !ForbidChartLabel(charts, c, forbidden) || exhausted;
    if (exhausted)
      return result; // some triangle has no label left: what remains cannot be repaired this way
    const std::vector<int> previous = std::move(result.labeling.label);
    result.labeling = RelabelNearForbidden(mesh, adjacency, options, forbidden, previous);
  }
}

} // namespace polycube
