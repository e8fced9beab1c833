#include "Volume/ModelSurface.h"

#include "Common/Error.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace polycube
{

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Segment = Kernel::Segment_3;
using SegmentIterator = std::vector<Segment>::const_iterator;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, SegmentIterator>>>;
constexpr int kMostStandingCrossings = 32;
constexpr double kCurveTurnCosine = -0.5; // two feature edges at a point: a curve when they turn by < 60 degrees

Kernel::Point_3 ToPoint(const Vec3& p)
{
  return { p[0], p[1], p[2] };
}

// Per point, the feature edges at it.
std::vector<std::vector<int>> EdgesAt(size_t points, const std::vector<std::array<int, 2>>& edges)
{
  std::vector<std::vector<int>> at(points);
  for (size_t e = 0; e < edges.size(); ++e)
    for (int p : edges[e])
      at[static_cast<size_t>(p)].push_back(static_cast<int>(e));
  return at;
}

// Per point: a feature curve passes through it (two feature edges meet there turning by less than 60 degrees).
std::vector<char> ThroughPoints(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 2>>& edges, const std::vector<std::vector<int>>& at)
{
  std::vector<char> through(points.size(), 0);
  for (size_t v = 0; v < points.size(); ++v)
  {
    if (at[v].size() != 2)
      continue;
    Vec3 away[2]; // each edge pointed away from the point
    for (int k = 0; k < 2; ++k)
    {
      const auto [a, b] = edges[static_cast<size_t>(at[v][k])];
      away[k] = points[static_cast<size_t>(a) == v ? b : a] - points[v];
    }
    const double lengths = Norm(away[0]) * Norm(away[1]);
    through[v] = lengths > 0 && Dot(away[0], away[1]) <= kCurveTurnCosine * lengths;
  }
  return through;
}

// Per edge: the length of its feature curve (the edges joined at points a curve passes through).
std::vector<double> CurveLengths(const std::vector<Vec3>& points, const std::vector<std::array<int, 2>>& edges,
  const std::vector<std::vector<int>>& at, const std::vector<char>& through)
{
  std::vector<int> curve(edges.size(), -1);
  std::vector<double> length;
  for (size_t first = 0; first < edges.size(); ++first)
  {
    if (curve[first] >= 0)
      continue;
    const int id = static_cast<int>(length.size());
    length.push_back(0.0);
    std::vector<size_t> stack{ first };
    curve[first] = id;
    while (!stack.empty())
    {
      const auto [a, b] = edges[stack.back()];
      stack.pop_back();
      length.back() += Norm(points[static_cast<size_t>(b)] - points[static_cast<size_t>(a)]);
      for (int v : { a, b })
        if (through[static_cast<size_t>(v)])
          for (int e : at[static_cast<size_t>(v)])
            if (curve[static_cast<size_t>(e)] < 0)
            {
              curve[static_cast<size_t>(e)] = id;
              stack.push_back(static_cast<size_t>(e));
            }
    }
  }
  std::vector<double> perEdge(edges.size());
  for (size_t e = 0; e < edges.size(); ++e)
    perEdge[e] = length[static_cast<size_t>(curve[e])];
  return perEdge;
}

// The distance from p to segment ab.
double SegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b)
{
  const Vec3 d = b - a;
  const double length2 = Dot(d, d);
  const double t = length2 > 0 ? std::clamp(Dot(p - a, d) / length2, 0.0, 1.0) : 0.0;
  return Norm(p - (a + t * d));
}
} // namespace

struct ModelSurface::Data
{
  std::vector<Triangle> triangles;
  std::vector<std::array<int, 3>> corners; // per triangle: its model points
  std::vector<Vec3> normals;
  std::vector<std::array<int, 3>> sharp;   // per triangle and edge k (corners k, k+1): its feature edge or -1
  std::vector<std::array<int, 3>> across;  // per triangle and edge k: the triangle on its other side, or -1
  std::vector<std::array<int, 2>> featureEdges; // model points
  std::vector<Vec3> featureDirections;
  std::vector<std::vector<int>> featureEdgesAt;  // per model point
  std::vector<char> throughPoint; // per model point: two feature edges meet there turning by < 60 degrees
  std::vector<Segment> segments;                 // the feature edges, for their tree
  SegmentTree segmentTree;
  std::vector<Vec3> points;
  double tolerance = 0.0;
  Tree tree;
};

ModelSurface::ModelSurface(const SurfaceMesh& model, double shortestFeature)
  : D(std::make_unique<Data>())
{
  D->points = model.points;
  for (const auto& poly : model.polygons)
    for (size_t k = 1; k + 1 < poly.size(); ++k)
    {
      const std::array<int, 3> t{ poly[0], poly[k], poly[k + 1] };
      const Vec3 n = Cross(model.points[t[1]] - model.points[t[0]], model.points[t[2]] - model.points[t[0]]);
      const double length = Norm(n);
      D->corners.push_back(t);
      D->normals.push_back(length > 0 ? (1.0 / length) * n : Vec3{ 0, 0, 0 });
      D->triangles.emplace_back(ToPoint(model.points[t[0]]), ToPoint(model.points[t[1]]), ToPoint(model.points[t[2]]));
    }
  if (D->triangles.empty())
    throw InputError("the model has no triangles to slide on");
  // Feature edges: the two triangles of an edge turn by more than the feature angle.
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edgeTriangles;
  for (size_t t = 0; t < D->corners.size(); ++t)
    for (int k = 0; k < 3; ++k)
      edgeTriangles[std::minmax(D->corners[t][k], D->corners[t][(k + 1) % 3])].push_back({ static_cast<int>(t), k });
  // Feature edges: the two triangles of an edge turn by more than the feature angle, on a curve no shorter
  // than `shortestFeature`.
  const double cosFeature = std::cos(kFeatureAngleDegrees * M_PI / 180.0);
  std::vector<std::array<int, 2>> sharpEdges;
  std::vector<const std::vector<std::pair<int, int>>*> sharpAround;
  D->across.assign(D->corners.size(), std::array<int, 3>{ -1, -1, -1 });
  for (const auto& [edge, around] : edgeTriangles)
  {
    if (around.size() == 2) // a walk crosses an edge of two triangles only
    {
      D->across[around[0].first][around[0].second] = around[1].first;
      D->across[around[1].first][around[1].second] = around[0].first;
    }
    if (around.size() != 2 || Dot(D->normals[around[0].first], D->normals[around[1].first]) < cosFeature)
    {
      sharpEdges.push_back({ edge.first, edge.second });
      sharpAround.push_back(&around);
    }
  }
  const auto sharpAt = EdgesAt(model.points.size(), sharpEdges);
  const std::vector<double> curveLength =
    CurveLengths(model.points, sharpEdges, sharpAt, ThroughPoints(model.points, sharpEdges, sharpAt));
  D->sharp.assign(D->corners.size(), std::array<int, 3>{ -1, -1, -1 });
  for (size_t s = 0; s < sharpEdges.size(); ++s)
  {
    if (curveLength[s] < shortestFeature)
      continue;
    const auto [a, b] = sharpEdges[s];
    const int id = static_cast<int>(D->featureEdges.size());
    D->featureEdges.push_back({ a, b });
    const Vec3 d = model.points[b] - model.points[a];
    D->featureDirections.push_back(Norm(d) > 0 ? (1.0 / Norm(d)) * d : Vec3{ 0, 0, 0 });
    D->segments.emplace_back(ToPoint(model.points[a]), ToPoint(model.points[b]));
    for (const auto& [t, k] : *sharpAround[s])
      D->sharp[t][k] = id;
  }
  // Without the short curves a point where three met may be one a curve passes through.
  D->featureEdgesAt = EdgesAt(model.points.size(), D->featureEdges);
  D->throughPoint = ThroughPoints(model.points, D->featureEdges, D->featureEdgesAt);
  if (!D->segments.empty())
  {
    D->segmentTree.insert(D->segments.begin(), D->segments.end());
    D->segmentTree.build();
    D->segmentTree.accelerate_distance_queries();
  }
  double low[3] = { INFINITY, INFINITY, INFINITY }, high[3] = { -INFINITY, -INFINITY, -INFINITY };
  for (const auto& t : D->corners) // the triangles' points: a point no triangle uses has no say
    for (int p : t)
      for (int a = 0; a < 3; ++a)
      {
        low[a] = std::min(low[a], model.points[p][a]);
        high[a] = std::max(high[a], model.points[p][a]);
      }
  D->tolerance = 1e-9 * Norm({ high[0] - low[0], high[1] - low[1], high[2] - low[2] });
  D->tree.insert(D->triangles.begin(), D->triangles.end());
  D->tree.build();
  D->tree.accelerate_distance_queries(); // now, not lazily in a first query: queries run side by side
}

ModelSurface::~ModelSurface() = default;

Vec3 ModelSurface::Closest(const Vec3& p, int* triangle) const
{
  const auto hit = D->tree.closest_point_and_primitive(ToPoint(p));
  if (triangle)
    *triangle = static_cast<int>(hit.second - D->triangles.begin());
  return { hit.first.x(), hit.first.y(), hit.first.z() };
}

Vec3 ModelSurface::Closest(const Vec3& p, const Vec3& near, int nearTriangle, int* triangle) const
{
  const auto hit = D->tree.closest_point_and_primitive(
    ToPoint(p), std::make_pair(ToPoint(near), D->triangles.cbegin() + nearTriangle));
  if (triangle)
    *triangle = static_cast<int>(hit.second - D->triangles.begin());
  return { hit.first.x(), hit.first.y(), hit.first.z() };
}

Vec3 ModelSurface::Normal(int triangle) const
{
  return D->normals[static_cast<size_t>(triangle)];
}

ModelSurface::FeaturePlace ModelSurface::Feature(const Vec3& p, Vec3* direction, int* edge) const
{
  // The feature edges at the point: those of the triangles within the tolerance (through the AABB tree).
  std::vector<Tree::Primitive_id> near;
  const Kernel::Point_3 q = ToPoint(p);
  const double r = D->tolerance;
  D->tree.all_intersected_primitives(Kernel::Iso_cuboid_3(q.x() - r, q.y() - r, q.z() - r, q.x() + r, q.y() + r, q.z() + r),
    std::back_inserter(near));
  int vertex = -1, inside = -1;
  for (const auto& id : near)
  {
    const size_t t = static_cast<size_t>(id - D->triangles.begin());
    for (int k = 0; k < 3; ++k)
    {
      const int e = D->sharp[t][k];
      if (e < 0)
        continue;
      const auto [a, b] = D->featureEdges[static_cast<size_t>(e)];
      if (SegmentDistance(p, D->points[a], D->points[b]) > r)
        continue;
      if (Norm(p - D->points[a]) <= r)
        vertex = a;
      else if (Norm(p - D->points[b]) <= r)
        vertex = b;
      else
        inside = e;
    }
  }
  auto curve = [&](int e, const Vec3& d) {
    if (direction)
      *direction = d;
    if (edge)
      *edge = e;
    return FeaturePlace::Curve;
  };
  if (inside >= 0)
    return curve(inside, D->featureDirections[static_cast<size_t>(inside)]);
  if (vertex < 0)
    return FeaturePlace::Smooth;
  if (!D->throughPoint[static_cast<size_t>(vertex)])
    return FeaturePlace::Corner;
  const auto& at = D->featureEdgesAt[static_cast<size_t>(vertex)];
  auto away = [&](int e) { // unit, from the vertex along feature edge e
    const auto [a, b] = D->featureEdges[static_cast<size_t>(e)];
    const Vec3 d = D->points[a == vertex ? b : a] - D->points[vertex];
    return (1.0 / Norm(d)) * d;
  };
  const Vec3 d = away(at[1]) - away(at[0]);
  return curve(at[0], (1.0 / Norm(d)) * d);
}

Vec3 ModelSurface::ClosestOnFeature(const Vec3& p, const Vec3& near, int nearEdge, int* edge) const
{
  const auto hit = D->segmentTree.closest_point_and_primitive(
    ToPoint(p), std::make_pair(ToPoint(near), D->segments.cbegin() + nearEdge));
  *edge = static_cast<int>(hit.second - D->segments.begin());
  return { hit.first.x(), hit.first.y(), hit.first.z() };
}

Vec3 ModelSurface::FeatureDirection(int edge) const
{
  return D->featureDirections[static_cast<size_t>(edge)];
}

Vec3 TangentDirection(const Vec3& n)
{
  int least = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(n[a]) < std::abs(n[least]))
      least = a;
  Vec3 e{ 0, 0, 0 };
  e[least] = 1.0;
  const Vec3 t = e - Dot(e, n) * n;
  return (1.0 / Norm(t)) * t;
}

Vec3 ModelSurface::WalkOnSurface(const Vec3& from, int triangle, const Vec3& move, int* endTriangle) const
{
  Vec3 p = from;
  int t = triangle;
  double left = Norm(move);
  *endTriangle = t;
  if (!(left > 0))
    return p;
  Vec3 direction = (1.0 / left) * move;
  int entered = -1; // the corner opposite the edge the walk came in by (not an exit)
  int standing = 0;
  // Each step crosses a triangle: a walk longer than the model's triangles ends (it does not happen: a move
  // is a fraction of a hex edge).
  for (size_t step = 0; step < D->corners.size(); ++step)
  {
    const auto& c = D->corners[static_cast<size_t>(t)];
    const Vec3& n = D->normals[static_cast<size_t>(t)];
    const Vec3 v[3] = { D->points[c[0]], D->points[c[1]], D->points[c[2]] };
    const double area2 = Dot(Cross(v[1] - v[0], v[2] - v[0]), n);
    if (!(area2 > 0))
      break; // a triangle of no area: the walk stops on its edge
    // Where the walk leaves the triangle: the first barycentric coordinate to fall to 0.
    int exit = -1;
    double exitAt = INFINITY;
    for (int i = 0; i < 3; ++i)
    {
      if (i == entered)
        continue;
      const Vec3 opposite = v[(i + 2) % 3] - v[(i + 1) % 3];
      const double rate = Dot(Cross(opposite, direction), n) / area2;
      if (!(rate < 0))
        continue;
      const double weight = std::max(0.0, Dot(Cross(opposite, p - v[(i + 1) % 3]), n) / area2);
      if (weight / -rate < exitAt)
      {
        exitAt = weight / -rate;
        exit = i;
      }
    }
    if (exit < 0 || exitAt >= left)
    {
      *endTriangle = t;
      return exit < 0 ? p : p + left * direction;
    }
    // Crossings where it does not advance (from a point of the mesh, around its triangles) end after a
    // round of them: a direction that fits none of them there (a cone's point) would go round for ever.
    if (!(exitAt > 0) && ++standing > kMostStandingCrossings)
      break;
    p = p + exitAt * direction;
    left -= exitAt;
    const int k = (exit + 1) % 3; // the edge crossed: corners k and k + 1
    const int next = D->across[static_cast<size_t>(t)][k];
    *endTriangle = t;
    if (next < 0)
      return p; // an edge of one triangle or of more than two: the walk stops at it
    // The direction turned about the edge into the next triangle's plane: its part along the edge kept, the
    // rest pointing into the next triangle.
    const Vec3 a = D->points[c[k]], b = D->points[c[(k + 1) % 3]];
    const Vec3 along = (1.0 / Norm(b - a)) * (b - a);
    const auto& nc = D->corners[static_cast<size_t>(next)];
    int o = 0;
    while (nc[o] == c[k] || nc[o] == c[(k + 1) % 3])
      ++o;
    Vec3 into = D->points[nc[o]] - a;
    into = into - Dot(into, along) * along;
    const double across = Norm(direction - Dot(direction, along) * along);
    if (!(Norm(into) > 0))
      return p;
    direction = Dot(direction, along) * along + (across / Norm(into)) * into;
    entered = o;
    t = next;
  }
  *endTriangle = t;
  return p;
}

Vec3 ModelSurface::WalkOnFeature(const Vec3& from, int edge, const Vec3& direction, double length, int* endEdge) const
{
  Vec3 p = from;
  int e = edge;
  *endEdge = e;
  // Toward the edge's second point when the move goes along its direction.
  bool forward = (Dot(direction, D->featureDirections[static_cast<size_t>(e)]) >= 0) == (length >= 0);
  double left = std::abs(length);
  for (size_t step = 0; step <= D->featureEdges.size(); ++step)
  {
    const auto [a, b] = D->featureEdges[static_cast<size_t>(e)];
    const int target = forward ? b : a;
    const Vec3 to = D->points[static_cast<size_t>(target)] - p;
    const double distance = Norm(to);
    if (left <= distance)
      return distance > 0 ? p + (left / distance) * to : p;
    left -= distance;
    p = D->points[static_cast<size_t>(target)];
    if (!D->throughPoint[static_cast<size_t>(target)])
      return p; // a corner, or a feature's end: the walk stops there
    const auto& at = D->featureEdgesAt[static_cast<size_t>(target)];
    e = at[0] == e ? at[1] : at[0];
    forward = D->featureEdges[static_cast<size_t>(e)][0] == target;
    *endEdge = e;
  }
  return p;
}

} // namespace polycube
