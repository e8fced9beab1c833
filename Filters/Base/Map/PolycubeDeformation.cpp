#include "Map/PolycubeDeformation.h"

#include "Common/Error.h"
#include "Common/UnionFind.h"
#include "Map/ChartLabeling.h"
#include "Map/ChartCuts.h"
#include "Map/ChartLayout.h"
#include "Map/Untangle.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace polycube
{

namespace
{
// Per axis, the plane class of every point: points of one chart triangle of that axis are one class.
std::vector<int> PlaneClasses(const SurfaceMesh& mesh, const std::vector<int>& labels, int axis, int& classes)
{
  UnionFind sets(mesh.points.size());
  for (size_t t = 0; t < mesh.polygons.size(); ++t)
    if (LabelAxis(labels[t]) == axis)
      for (int k = 1; k < 3; ++k)
        sets.Union(mesh.polygons[t][k], mesh.polygons[t][0]);
  std::vector<int> classOf(mesh.points.size(), -1), classOfRoot(mesh.points.size(), -1);
  classes = 0;
  for (size_t p = 0; p < mesh.points.size(); ++p)
  {
    int& c = classOfRoot[sets.Find(static_cast<int>(p))];
    if (c < 0)
      c = classes++;
    classOf[p] = c;
  }
  return classOf;
}

// A triangle that would become a line: its three points share a plane class of an axis other than its own.
bool Degenerate(const std::vector<int>& triangle, int label, const std::vector<int> classOf[3])
{
  for (int axis = 0; axis < 3; ++axis)
    if (axis != LabelAxis(label) && classOf[axis][triangle[0]] == classOf[axis][triangle[1]] &&
      classOf[axis][triangle[0]] == classOf[axis][triangle[2]])
      return true;
  return false;
}
// Each directed edge of a triangle mesh -> the triangle that runs it.
std::map<std::pair<int, int>, int> TriangleOfDirectedEdge(const SurfaceMesh& mesh)
{
  std::map<std::pair<int, int>, int> triangleOf;
  for (size_t t = 0; t < mesh.polygons.size(); ++t)
    for (int k = 0; k < 3; ++k)
      triangleOf[{ mesh.polygons[t][k], mesh.polygons[t][(k + 1) % 3] }] = static_cast<int>(t);
  return triangleOf;
}

// The point of triangle `tri` that is neither a nor b.
int FarVertex(const std::vector<int>& tri, int a, int b)
{
  return tri[0] != a && tri[0] != b ? tri[0] : (tri[1] != a && tri[1] != b ? tri[1] : tri[2]);
}

// Splits edge k of triangle t (from its point k to k + 1) and of `across`, the triangle on its other side, at
// the midpoint (added to `modelPoints` too): each makes two, orientations kept; the four are `touched`.
void SplitEdge(SurfaceMesh& mesh, std::vector<int>& labels, std::vector<Vec3>& modelPoints, std::vector<char>& touched,
  int t, int k, int across)
{
  const std::vector<int> tri = mesh.polygons[t];
  const int a = tri[k], c = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
  const int w = FarVertex(mesh.polygons[across], a, c);
  const int m = static_cast<int>(mesh.points.size());
  mesh.points.push_back(0.5 * (mesh.points[a] + mesh.points[c]));
  modelPoints.push_back(0.5 * (modelPoints[a] + modelPoints[c]));
  // t = (a, c, b) -> (a, m, b), (m, c, b); across = (c, a, w) -> (c, m, w), (m, a, w).
  mesh.polygons[t] = { a, m, b };
  mesh.polygons.push_back({ m, c, b });
  mesh.polygons[across] = { c, m, w };
  mesh.polygons.push_back({ m, a, w });
  labels.push_back(labels[t]);
  labels.push_back(labels[across]);
  touched[t] = touched[across] = 1;
  touched.push_back(1);
  touched.push_back(1);
}

// Planes of one label nearer than this share of the shortest polycube edge are one plane (ShareNearPlanes);
// below 1, so no two planes a row holds apart are ever shared.
constexpr double kCoplanarShareOfGap = 0.5;
// Rounds of plane sharing at most (a shared plane pushed up by a row can come near another).
constexpr int kShareRounds = 4;

// Rounds of degenerate-triangle splits at most (each round splits every degenerate triangle once).
constexpr int kSplitRounds = 8;

// Splits every degenerate triangle (Degenerate) at the midpoint of its longest edge inside its chart whose
// triangle across has its far vertex off the line, if it has one; returns how many it split. A split edge
// makes two triangles of each of its two triangles, orientations kept; the surface does not move. The same
// midpoint is added to `modelPoints` (the model's positions when `mesh` holds a guide's).
int SplitDegenerateTriangles(SurfaceMesh& mesh, std::vector<int>& labels, const std::vector<int> classOf[3],
  std::vector<Vec3>& modelPoints)
{
  const std::map<std::pair<int, int>, int> triangleOfEdge = TriangleOfDirectedEdge(mesh);
  std::vector<char> touched(mesh.polygons.size(), 0);
  int splits = 0;
  const size_t count = mesh.polygons.size();
  for (size_t t = 0; t < count; ++t)
  {
    if (touched[t] || !Degenerate(mesh.polygons[t], labels[t], classOf))
      continue;
    const std::vector<int> tri = mesh.polygons[t];
    int best = -1, across = -1;
    double longest = -1.0;
    for (int k = 0; k < 3; ++k)
    {
      const int a = tri[k], c = tri[(k + 1) % 3];
      const auto it = triangleOfEdge.find({ c, a });
      if (it == triangleOfEdge.end() || touched[it->second] || labels[it->second] != labels[t])
        continue;
      if (Degenerate({ a, c, FarVertex(mesh.polygons[it->second], a, c) }, labels[t], classOf))
        continue; // its far vertex is on the line too
      const double length = Norm(mesh.points[c] - mesh.points[a]);
      if (length > longest)
      {
        longest = length;
        best = k;
        across = it->second;
      }
    }
    if (best < 0)
      continue;
    SplitEdge(mesh, labels, modelPoints, touched, static_cast<int>(t), best, across);
    ++splits;
  }
  return splits;
}

// Splits every edge inside a chart whose two ends lie on chart boundaries (a "dividing" edge): a triangle of
// three boundary points has no point the embedding may move, so a reflex corner or a narrow neck it spans
// stays folded; the midpoint is an inner point. Returns how many it split.
int SplitDividingEdges(SurfaceMesh& mesh, std::vector<int>& labels, std::vector<Vec3>& modelPoints)
{
  std::vector<char> onBoundary(mesh.points.size(), 0);
  std::vector<int> firstLabel(mesh.points.size(), -1);
  for (size_t t = 0; t < mesh.polygons.size(); ++t)
    for (int p : mesh.polygons[t])
    {
      if (firstLabel[p] >= 0 && firstLabel[p] != labels[t])
        onBoundary[p] = 1;
      firstLabel[p] = labels[t];
    }
  const std::map<std::pair<int, int>, int> triangleOfEdge = TriangleOfDirectedEdge(mesh);
  std::vector<char> touched(mesh.polygons.size(), 0);
  int splits = 0;
  const size_t count = mesh.polygons.size();
  for (size_t t = 0; t < count; ++t)
    for (int k = 0; k < 3 && !touched[t]; ++k)
    {
      const int a = mesh.polygons[t][k], c = mesh.polygons[t][(k + 1) % 3];
      if (!onBoundary[a] || !onBoundary[c] || a > c)
        continue; // each edge once, from the triangle that runs it upwards
      const auto it = triangleOfEdge.find({ c, a });
      if (it == triangleOfEdge.end() || touched[it->second] || labels[it->second] != labels[t])
        continue;
      SplitEdge(mesh, labels, modelPoints, touched, static_cast<int>(t), k, it->second);
      ++splits;
    }
  return splits;
}

// The direction each segment takes along its axis, walking its first chart's boundary (+1 or -1): the
// polycube's, not the mesh's corner-to-corner difference (which a curved or turning boundary can get
// wrong). Between faces of normals n_F (the chart) and n_G (across), the edge runs along n_F x n_G where
// the solid is convex there and against it where concave; the mesh tells which, by the side the triangles
// across fall on, summed over the segment's edges.
std::vector<int> SegmentDirections(const SurfaceMesh& mesh, const Charts& charts)
{
  const std::map<std::pair<int, int>, int> triangleOfEdge = TriangleOfDirectedEdge(mesh);
  std::vector<int> direction(charts.segments.size(), 1);
  for (size_t k = 0; k < charts.segments.size(); ++k)
  {
    const ChartSegment& s = charts.segments[k];
    const int axis = 3 - LabelAxis(charts.label[s.chart]) - LabelAxis(charts.label[s.other]);
    if (axis < 0 || axis > 2)
      continue; // opposite charts: a defect, reported before
    const double along = Cross(LabelDirection(charts.label[s.chart]), LabelDirection(charts.label[s.other]))[axis];
    double convexity = 0.0;
    for (size_t i = 1; i < s.vertices.size(); ++i)
    {
      const int a = s.vertices[i - 1], b = s.vertices[i];
      const auto mine = triangleOfEdge.find({ a, b }), theirs = triangleOfEdge.find({ b, a });
      if (mine == triangleOfEdge.end() || theirs == triangleOfEdge.end())
        continue;
      const Vec3 normal = PolygonAreaNormal(mesh, mine->second);
      convexity -= Dot(normal, mesh.points[FarVertex(mesh.polygons[theirs->second], a, b)] - mesh.points[a]);
    }
    direction[k] = (convexity >= 0 ? 1 : -1) * (along > 0 ? 1 : -1);
  }
  return direction;
}

// Kahn's order of a graph given as the nodes above each node; shorter than the graph when it has a cycle
// (the nodes on or after one are left out).
std::vector<int> TopologicalOrder(const std::vector<std::vector<int>>& above)
{
  std::vector<int> indegree(above.size(), 0), order;
  for (const auto& next : above)
    for (int k : next)
      ++indegree[k];
  for (size_t k = 0; k < above.size(); ++k)
    if (indegree[k] == 0)
      order.push_back(static_cast<int>(k));
  for (size_t i = 0; i < order.size(); ++i)
    for (int next : above[order[i]])
      if (--indegree[next] == 0)
        order.push_back(next);
  return order;
}

// Each value raised, in `order`, to at least `gap` above every value below it.
void PushApart(const std::vector<int>& order, const std::vector<std::vector<int>>& above, double gap,
  std::vector<double>& value)
{
  for (int k : order)
    for (int next : above[k])
      value[next] = std::max(value[next], value[k] + gap);
}

// The label of each plane class of `axis` (its charts'), or -1 when its charts disagree (opposite labels
// meeting at a point).
std::vector<int> PlaneClassLabels(const SurfaceMesh& mesh, const std::vector<int>& chartOf,
  const std::vector<int>& chartLabel, const std::vector<int>& classOf, int axis, int n)
{
  std::vector<int> label(n, -2);
  for (size_t t = 0; t < mesh.polygons.size(); ++t)
  {
    const int l = chartLabel[chartOf[t]];
    if (LabelAxis(l) != axis)
      continue;
    int& c = label[classOf[mesh.polygons[t][0]]];
    c = c == -2 || c == l ? l : -1;
  }
  return label;
}

// Planes of one label closer than `tolerance` along their axis become one coordinate (one face plane, one
// coordinate: two coplanar charts of a CAD part whose vertex means differ by a rounding would otherwise give
// the hex lattice a layer of no thickness). `tolerance` < `gap`, so no row joins two planes of a group and
// the merged rows make no cycle (a cycle would need each row's gap paid back by merges of less). Each group
// takes its highest plane, then the rows are pushed again over the groups, so every row still holds.
std::vector<double> ShareNearPlanes(const std::vector<double>& plane, const std::vector<std::vector<int>>& above,
  const std::vector<int>& classLabel, double tolerance, double gap)
{
  const int n = static_cast<int>(plane.size());
  std::vector<int> byPlace(n);
  for (int k = 0; k < n; ++k)
    byPlace[k] = k;
  std::sort(byPlace.begin(), byPlace.end(), [&](int a, int b) {
    return std::make_tuple(classLabel[a], plane[a], a) < std::make_tuple(classLabel[b], plane[b], b);
  });
  std::vector<int> group(n, -1);
  std::vector<double> value;
  for (int i = 0, first = -1; i < n; ++i)
  {
    const int k = byPlace[i];
    if (first < 0 || classLabel[k] < 0 || classLabel[k] != classLabel[first] || plane[k] - plane[first] > tolerance)
    {
      first = k; // a group spans at most `tolerance`, from its lowest plane
      value.push_back(plane[k]);
    }
    group[k] = static_cast<int>(value.size()) - 1;
    value.back() = std::max(value.back(), plane[k]);
  }
  const int groups = static_cast<int>(value.size());
  std::vector<std::vector<int>> groupAbove(groups);
  for (int k = 0; k < n; ++k)
    for (int next : above[k])
      groupAbove[group[k]].push_back(group[next]);
  const std::vector<int> order = TopologicalOrder(groupAbove);
  if (static_cast<int>(order.size()) != groups)
    return plane; // cannot happen while tolerance < gap; the planes as they were are valid
  PushApart(order, groupAbove, gap, value);
  std::vector<double> shared(n);
  for (int k = 0; k < n; ++k)
    shared[k] = value[group[k]];
  return shared;
}

// The plane values of one axis: started at their vertices' mean, then pushed apart in topological order of
// the segments' rows (each corner-to-corner segment along `axis` asks its end's plane to lie `gap` beyond
// its start's, in the mesh's direction). A cycle of rows is an InputError naming a chart on it.
std::vector<double> OrderedPlanes(const SurfaceMesh& mesh, const Charts& charts, const std::vector<int> classOf[3],
  const std::vector<char> known[3], const std::vector<int>& direction, int axis, int n, double gap)
{
  const std::vector<int> classLabel = PlaneClassLabels(mesh, charts.chartOf, charts.label, classOf[axis], axis, n);
  std::vector<double> plane(n, 0.0), count(n, 0.0);
  for (size_t p = 0; p < mesh.points.size(); ++p)
    if (known[axis][p])
    {
      plane[classOf[axis][p]] += mesh.points[p][axis];
      count[classOf[axis][p]] += 1.0;
    }
  for (int k = 0; k < n; ++k)
    plane[k] = count[k] > 0 ? plane[k] / count[k] : 0.0;
  std::vector<std::vector<int>> above(n); // above[i]: the planes that must lie gap beyond plane i
  for (size_t k = 0; k < charts.segments.size(); ++k)
  {
    const ChartSegment& s = charts.segments[k];
    if (3 - LabelAxis(charts.label[s.chart]) - LabelAxis(charts.label[s.other]) != axis)
      continue;
    const int a = s.vertices.front(), b = s.vertices.back();
    if (!known[axis][a] || !known[axis][b])
      throw PlacementError(Message("the boundary of charts ", s.chart, " and ", s.other, " does not end at corners"),
        s.chart, s.other);
    const int d = direction[k];
    const int low = d >= 0 ? classOf[axis][a] : classOf[axis][b], high = d >= 0 ? classOf[axis][b] : classOf[axis][a];
    if (low == high)
      throw PlacementError(Message("the boundary of charts ", s.chart, " and ", s.other, " would have no length: its ",
        "two ends are on one ", AxisName(axis), " plane"), s.chart, s.other);
    above[low].push_back(high);
  }
  const std::vector<int> order = TopologicalOrder(above);
  if (static_cast<int>(order.size()) != n)
  {
    // A segment both of whose planes are left over lies on a cycle or after one: name its charts.
    std::vector<char> placed(n, 0);
    for (int k : order)
      placed[k] = 1;
    int chart = -1, other = -1;
    for (const ChartSegment& s : charts.segments)
      if (3 - LabelAxis(charts.label[s.chart]) - LabelAxis(charts.label[s.other]) == axis &&
        !placed[classOf[axis][s.vertices.front()]] && !placed[classOf[axis][s.vertices.back()]])
      {
        chart = s.chart;
        other = s.other;
        break;
      }
    throw PlacementError(Message("the charts ask their ", AxisName(axis), " planes to lie above each other in a "
      "cycle (a global contradiction of the labeling), through the boundary of charts ", chart, " and ", other),
      chart, other);
  }
  PushApart(order, above, gap, plane);
  // A shared plane pushed up can come near another: again until nothing more is shared.
  for (int round = 0; round < kShareRounds; ++round)
  {
    std::vector<double> shared = ShareNearPlanes(plane, above, classLabel, kCoplanarShareOfGap * gap, gap);
    if (shared == plane)
      break;
    plane = std::move(shared);
  }
  return plane;
}

// Floater's mean-value weights of the mesh: w_ij = (tan(a/2) + tan(b/2)) / |p_i - p_j|, a and b the angles at
// i of the two triangles beside edge ij. Positive, so an embedding with a convex boundary does not fold.
std::vector<std::map<int, double>> MeanValueWeights(const SurfaceMesh& mesh)
{
  std::vector<std::map<int, double>> weights(mesh.points.size());
  for (const auto& tri : mesh.polygons)
    for (int k = 0; k < 3; ++k)
    {
      const int i = tri[k], j = tri[(k + 1) % 3], l = tri[(k + 2) % 3];
      const Vec3 eij = mesh.points[j] - mesh.points[i], eil = mesh.points[l] - mesh.points[i];
      const double lij = Norm(eij), lil = Norm(eil);
      if (!(lij > 0) || !(lil > 0))
        continue;
      const double angle = std::acos(std::clamp(Dot(eij, eil) / (lij * lil), -1.0, 1.0));
      const double t = std::tan(0.5 * angle);
      weights[i][j] += t / lij;
      weights[i][l] += t / lil;
    }
  return weights;
}

// The coordinates not yet known (a chart's inner vertices off its own axis): sum_j w_ij (x_i - x_j) = 0.
void EmbedInsides(const SurfaceMesh& mesh, std::vector<char> known[3], SurfaceMesh& polycube)
{
  const std::vector<std::map<int, double>> weights = MeanValueWeights(mesh);
  for (int axis = 0; axis < 3; ++axis)
  {
    std::vector<int> unknown(mesh.points.size(), -1);
    int n = 0;
    for (size_t p = 0; p < mesh.points.size(); ++p)
      if (!known[axis][p])
        unknown[p] = n++;
    if (n == 0)
      continue;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for (size_t p = 0; p < mesh.points.size(); ++p)
    {
      const int row = unknown[p];
      if (row < 0)
        continue;
      double sum = 0.0;
      for (const auto& [q, w] : weights[p])
      {
        sum += w;
        if (unknown[q] >= 0)
          entries.push_back({ row, unknown[q], -w });
        else
          rhs[row] += w * polycube.points[q][axis];
      }
      entries.push_back({ row, row, sum });
    }
    Eigen::SparseMatrix<double> system(n, n);
    system.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
    solver.compute(system);
    if (solver.info() != Eigen::Success)
      throw InputError(Message("the embedding of the charts' insides along ", AxisName(axis), " could not be "
        "factored (a chart without boundary?)"));
    const Eigen::VectorXd x = solver.solve(rhs);
    for (size_t p = 0; p < mesh.points.size(); ++p)
      if (unknown[p] >= 0)
      {
        polycube.points[p][axis] = x[unknown[p]];
        known[axis][p] = 1;
      }
  }
}
} // namespace

std::vector<int> FlippedTriangles(const SurfaceMesh& polycube, const std::vector<int>& labels)
{
  std::vector<int> flipped;
  for (size_t t = 0; t < polycube.polygons.size(); ++t)
  {
    const int axis = LabelAxis(labels[t]), u = (axis + 1) % 3, v = (axis + 2) % 3;
    const Vec3& a = polycube.points[polycube.polygons[t][0]];
    const Vec3 e1 = polycube.points[polycube.polygons[t][1]] - a, e2 = polycube.points[polycube.polygons[t][2]] - a;
    const double area = e1[u] * e2[v] - e1[v] * e2[u]; // (u, v, axis) right-handed: > 0 faces +axis
    if (!((labels[t] % 2 == 0 ? area : -area) > 0))
      flipped.push_back(static_cast<int>(t));
  }
  return flipped;
}

PolycubeDeformation DeformToPolycube(const SurfaceMesh& triangles, const std::vector<int>& labels,
  const std::vector<Vec3>* guide, bool foldoverFree)
{
  if (labels.size() != triangles.polygons.size())
    throw InputError(Message("the labeling has ", labels.size(), " labels for ", triangles.polygons.size(),
      " triangles"));
  for (size_t t = 0; t < labels.size(); ++t)
  {
    if (labels[t] < 0 || labels[t] >= kChartLabels)
      throw InputError(Message("triangle ", t, " has label ", labels[t], ", outside 0..5"));
    if (triangles.polygons[t].size() != 3)
      throw InputError(Message("cell ", t, " is not a triangle"));
  }
  if (guide && guide->size() != triangles.points.size())
    throw InputError(Message("the guide has ", guide->size(), " points for ", triangles.points.size()));
  PolycubeDeformation result;
  result.label = labels;
  // Every placement below is computed on `model`: the mesh, or the guide's positions of its points.
  SurfaceMesh geometry = triangles;
  if (guide)
    geometry.points = *guide;
  result.model.points = triangles.points;
  // Split the triangles that would collapse onto a line, at the midpoint of an edge inside their chart: the
  // new vertex belongs to the chart alone and has a neighbour off the line (the far vertex of the triangle
  // across). Rounds, since a split can leave a neighbour to split.
  std::vector<int> classOf[3];
  int classes[3] = { 0, 0, 0 };
  for (int round = 0; round < kSplitRounds; ++round)
  {
    for (int axis = 0; axis < 3; ++axis)
      classOf[axis] = PlaneClasses(geometry, result.label, axis, classes[axis]);
    if (SplitDegenerateTriangles(geometry, result.label, classOf, result.model.points) == 0)
      break;
  }
  // The thorough tries also give every triangle a point to move (SplitDividingEdges).
  for (int round = 0; foldoverFree && round < kSplitRounds; ++round)
    if (SplitDividingEdges(geometry, result.label, result.model.points) == 0)
      break;
  result.model.polygons = geometry.polygons;
  result.splitTriangles = static_cast<int>(geometry.points.size() - triangles.points.size());
  const SurfaceMesh& model = geometry;
  const EdgeAdjacency adjacency = CheckClosedManifold(model);
  result.charts = ComputeCharts(model, adjacency, result.label);
  const Charts& charts = result.charts;
  for (const LabelingDefect& defect : CheckCharts(model, charts))
    if (defect.kind != LabelingDefectKind::TurningBoundary)
      throw InputError(Message("the labeling is not a polycube's: ", defect.what));
  const double diagonal = ComputeBounds(model.points).Diagonal();
  std::vector<char> known[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    int n = 0;
    classOf[axis] = PlaneClasses(model, result.label, axis, n);
    known[axis].assign(model.points.size(), 0);
    for (size_t t = 0; t < model.polygons.size(); ++t)
      if (LabelAxis(result.label[t]) == axis)
        for (int p : model.polygons[t])
          known[axis][p] = 1;
    classes[axis] = n;
  }
  result.polycube = model;
  // 1. The planes, in order along each segment's axis.
  // The directions from the labels and the mesh's convexity; where they make a cycle of planes on an axis,
  // the mesh's own corner-to-corner directions are tried on that axis before it is an error.
  const std::vector<int> direction = SegmentDirections(model, charts);
  std::vector<int> meshDirection(charts.segments.size(), 1);
  for (size_t k = 0; k < charts.segments.size(); ++k)
  {
    const auto& v = charts.segments[k].vertices;
    const int axis = 3 - LabelAxis(charts.label[charts.segments[k].chart]) - LabelAxis(charts.label[charts.segments[k].other]);
    if (axis >= 0 && axis <= 2)
      meshDirection[k] = model.points[v.back()][axis] >= model.points[v.front()][axis] ? 1 : -1;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    std::vector<double> plane;
    try
    {
      plane = OrderedPlanes(model, charts, classOf, known, direction, axis, classes[axis], kMinimumPlaneGap * diagonal);
    }
    catch (const PlacementError&)
    {
      plane = OrderedPlanes(model, charts, classOf, known, meshDirection, axis, classes[axis],
        kMinimumPlaneGap * diagonal);
    }
    for (size_t p = 0; p < model.points.size(); ++p)
      if (known[axis][p])
        result.polycube.points[p][axis] = plane[classOf[axis][p]];
  }
  // 2. Each segment's inner vertices on its line, by arc length between its corners.
  for (const ChartSegment& segment : charts.segments)
  {
    const int axis = 3 - LabelAxis(charts.label[segment.chart]) - LabelAxis(charts.label[segment.other]);
    const auto& v = segment.vertices;
    std::vector<double> length(v.size(), 0.0);
    for (size_t i = 1; i < v.size(); ++i)
      length[i] = length[i - 1] + Norm(model.points[v[i]] - model.points[v[i - 1]]);
    const double from = result.polycube.points[v.front()][axis], to = result.polycube.points[v.back()][axis];
    for (size_t i = 1; i + 1 < v.size(); ++i)
    {
      result.polycube.points[v[i]][axis] = from + (to - from) * (length[i] / length.back());
      known[axis][v[i]] = 1;
    }
  }
  // 3. The charts' insides: mean-value embedding with the boundary fixed, one system per axis; 4. what it
  // folded unfolded vertex by vertex. When folds remain, again from step 2 with straight cuts from the
  // charts' reflex corners fixed too (every piece convex), and the better of the two is kept: the cuts fix
  // L-shaped charts and can hurt charts with holes, whose cuts cross.
  const std::vector<std::vector<int>> chartsAt = ChartsAtPoints(model, charts.chartOf);
  auto embed = [&](SurfaceMesh& polycube, std::vector<char> fixed[3], bool cut) {
    const std::vector<char> onCut = cut ? CutAtReflexCorners(model, charts, polycube, fixed)
                                        : std::vector<char>(model.points.size(), 0);
    EmbedInsides(model, fixed, polycube);
    std::vector<char> movable(model.points.size(), 0); // inside one chart, on no cut
    for (size_t p = 0; p < model.points.size(); ++p)
      movable[p] = chartsAt[p].size() == 1 && !onCut[p];
    const std::vector<int> left = UntangleCharts(polycube, result.label, movable);
    if (left.empty() || !foldoverFree)
      return static_cast<int>(left.size());
    // What one vertex at a time cannot unfold, the charts' inner points together (cuts freed).
    std::vector<char> inner(model.points.size(), 0);
    for (size_t p = 0; p < model.points.size(); ++p)
      inner[p] = chartsAt[p].size() == 1;
    return static_cast<int>(UntangleChartsFoldoverFree(polycube, result.label, inner, model, charts.chartOf).size());
  };
  SurfaceMesh placed = result.polycube;
  std::vector<char> placedKnown[3] = { known[0], known[1], known[2] };
  result.flipped = embed(result.polycube, known, false);
  if (result.flipped > 0)
  {
    const int flipped = embed(placed, placedKnown, true);
    if (flipped < result.flipped)
    {
      result.polycube = std::move(placed);
      result.flipped = flipped;
    }
  }
  return result;
}

} // namespace polycube
