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
constexpr double kCurveTurnCosine = -0.5; // two feature edges at a point: a curve when they turn by < 60 degrees

Kernel::Point_3 ToPoint(const Vec3& p)
{
  return { p[0], p[1], p[2] };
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
  std::vector<std::array<int, 2>> featureEdges; // model points
  std::vector<Vec3> featureDirections;
  std::vector<std::vector<int>> featureEdgesAt;  // per model point
  std::vector<Segment> segments;                 // the feature edges, for their tree
  SegmentTree segmentTree;
  std::vector<Vec3> points;
  double tolerance = 0.0;
  Tree tree;
};

ModelSurface::ModelSurface(const SurfaceMesh& model)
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
  const double cosFeature = std::cos(kFeatureAngleDegrees * M_PI / 180.0);
  D->sharp.assign(D->corners.size(), std::array<int, 3>{ -1, -1, -1 });
  D->featureEdgesAt.resize(model.points.size());
  for (const auto& [edge, around] : edgeTriangles)
  {
    bool sharp = around.size() != 2;
    if (!sharp)
      sharp = Dot(D->normals[around[0].first], D->normals[around[1].first]) < cosFeature;
    if (!sharp)
      continue;
    const int id = static_cast<int>(D->featureEdges.size());
    D->featureEdges.push_back({ edge.first, edge.second });
    const Vec3 d = model.points[edge.second] - model.points[edge.first];
    D->featureDirections.push_back(Norm(d) > 0 ? (1.0 / Norm(d)) * d : Vec3{ 0, 0, 0 });
    D->segments.emplace_back(ToPoint(model.points[edge.first]), ToPoint(model.points[edge.second]));
    D->featureEdgesAt[edge.first].push_back(id);
    D->featureEdgesAt[edge.second].push_back(id);
    for (const auto& [t, k] : around)
      D->sharp[t][k] = id;
  }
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
  const auto& at = D->featureEdgesAt[static_cast<size_t>(vertex)];
  if (at.size() != 2)
    return FeaturePlace::Corner;
  // The two edges, each pointed away from the vertex: a curve through it when they are nearly opposite.
  Vec3 away[2];
  for (int k = 0; k < 2; ++k)
  {
    const auto [a, b] = D->featureEdges[static_cast<size_t>(at[k])];
    away[k] = D->points[a == vertex ? b : a] - D->points[vertex];
    if (!(Norm(away[k]) > 0))
      return FeaturePlace::Corner;
    away[k] = (1.0 / Norm(away[k])) * away[k];
  }
  if (Dot(away[0], away[1]) > kCurveTurnCosine)
    return FeaturePlace::Corner;
  const Vec3 d = away[1] - away[0];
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

} // namespace polycube
