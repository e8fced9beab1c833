#include "Volume/ModelSurface.h"

#include "Common/Error.h"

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
  std::vector<std::array<char, 3>> sharp;  // per triangle and edge k (corners k, k+1): a feature edge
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
  D->sharp.assign(D->corners.size(), std::array<char, 3>{ 0, 0, 0 });
  for (const auto& [edge, around] : edgeTriangles)
  {
    bool sharp = around.size() != 2;
    if (!sharp)
      sharp = Dot(D->normals[around[0].first], D->normals[around[1].first]) < cosFeature;
    if (sharp)
      for (const auto& [t, k] : around)
        D->sharp[t][k] = 1;
  }
  double low[3] = { INFINITY, INFINITY, INFINITY }, high[3] = { -INFINITY, -INFINITY, -INFINITY };
  for (const Vec3& p : model.points)
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min(low[a], p[a]);
      high[a] = std::max(high[a], p[a]);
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

Vec3 ModelSurface::Normal(int triangle) const
{
  return D->normals[static_cast<size_t>(triangle)];
}

bool ModelSurface::OnFeature(const Vec3& p) const
{
  // The triangles at the point: the closest one and, through the AABB tree, every one within the tolerance.
  std::vector<Tree::Primitive_id> near;
  const Kernel::Point_3 q = ToPoint(p);
  const double r = D->tolerance;
  D->tree.all_intersected_primitives(Kernel::Iso_cuboid_3(q.x() - r, q.y() - r, q.z() - r, q.x() + r, q.y() + r, q.z() + r),
    std::back_inserter(near));
  for (const auto& id : near)
  {
    const size_t t = static_cast<size_t>(id - D->triangles.begin());
    for (int k = 0; k < 3; ++k)
      if (D->sharp[t][k] &&
        SegmentDistance(p, D->points[D->corners[t][k]], D->points[D->corners[t][(k + 1) % 3]]) <= r)
        return true;
  }
  return false;
}

} // namespace polycube
