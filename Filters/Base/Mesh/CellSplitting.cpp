#include "Mesh/CellSplitting.h"

#include "Common/Error.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace polycube
{

namespace
{
struct Point2
{
  double x, y;
};

double Orient(const Point2& a, const Point2& b, const Point2& c)
{
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// The smallest angle of triangle abc (radians); 0 when degenerate.
double SmallestAngle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3* p[3] = { &a, &b, &c };
  double smallest = M_PI;
  for (int k = 0; k < 3; ++k)
  {
    const Vec3 u = *p[(k + 1) % 3] - *p[k], v = *p[(k + 2) % 3] - *p[k];
    const double nu = Norm(u), nv = Norm(v);
    if (!(nu > 0) || !(nv > 0))
      return 0.0;
    smallest = std::min(smallest, std::atan2(Norm(Cross(u, v)), Dot(u, v)));
  }
  return smallest;
}

// The triangles of one polygon (point ids), by ear clipping in the plane normal to `normal`.
bool ClipEars(const SurfaceMesh& mesh, const std::vector<int>& polygon, const Vec3& normal,
  std::vector<std::vector<int>>& triangles)
{
  // An orthonormal frame (u, v) of the plane with u x v along the normal, so counter-clockwise stays so.
  const Vec3 unit = (1.0 / Norm(normal)) * normal;
  const int minor = std::abs(unit[0]) < std::abs(unit[1]) ? (std::abs(unit[0]) < std::abs(unit[2]) ? 0 : 2)
                                                          : (std::abs(unit[1]) < std::abs(unit[2]) ? 1 : 2);
  Vec3 e{ 0, 0, 0 };
  e[minor] = 1.0; // the axis least along the normal, so the cross product below is well conditioned
  const Vec3 u0 = Cross(e, unit);
  const Vec3 u = (1.0 / Norm(u0)) * u0, v = Cross(unit, u);
  std::vector<int> ring = polygon;
  std::vector<Point2> flat;
  for (int id : ring)
    flat.push_back({ Dot(mesh.points[id], u), Dot(mesh.points[id], v) });
  while (ring.size() > 3)
  {
    const size_t n = ring.size();
    int best = -1;
    double bestAngle = -1.0;
    for (size_t i = 0; i < n; ++i)
    {
      const size_t a = (i + n - 1) % n, c = (i + 1) % n;
      if (!(Orient(flat[a], flat[i], flat[c]) > 0))
        continue; // reflex or flat: no ear
      bool empty = true;
      for (size_t j = 0; j < n && empty; ++j)
        if (j != a && j != i && j != c && Orient(flat[a], flat[i], flat[j]) >= 0 &&
          Orient(flat[i], flat[c], flat[j]) >= 0 && Orient(flat[c], flat[a], flat[j]) >= 0)
          empty = false;
      if (!empty)
        continue;
      const double angle =
        SmallestAngle(mesh.points[ring[a]], mesh.points[ring[i]], mesh.points[ring[c]]);
      if (angle > bestAngle)
      {
        bestAngle = angle;
        best = static_cast<int>(i);
      }
    }
    if (best < 0)
      return false;
    const size_t a = (best + n - 1) % n, c = (best + 1) % n;
    triangles.push_back({ ring[a], ring[best], ring[c] });
    ring.erase(ring.begin() + best);
    flat.erase(flat.begin() + best);
  }
  triangles.push_back(ring);
  return true;
}
} // namespace

TriangulationReport TriangulatePolygons(SurfaceMesh& mesh, std::vector<int>* sourceCell)
{
  TriangulationReport report;
  std::vector<std::vector<int>> out;
  std::vector<int> source;
  out.reserve(mesh.polygons.size());
  for (size_t c = 0; c < mesh.polygons.size(); ++c)
  {
    const std::vector<int>& polygon = mesh.polygons[c];
    const int original = sourceCell && c < sourceCell->size() ? (*sourceCell)[c] : static_cast<int>(c);
    if (polygon.size() <= 3)
    {
      out.push_back(polygon);
      source.push_back(original);
      continue;
    }
    const Vec3 normal = PolygonAreaNormal(mesh, static_cast<int>(c));
    std::vector<std::vector<int>> triangles;
    if (!(Norm(normal) > 0) || !ClipEars(mesh, polygon, normal, triangles))
      throw InputError(Message("cell ", original, " (", polygon.size(),
        " points) cannot be split into triangles: it folds onto itself in its own plane"));
    report.polygons += 1;
    report.triangles += static_cast<int>(triangles.size());
    report.largest = std::max(report.largest, static_cast<int>(polygon.size()));
    for (auto& t : triangles)
    {
      out.push_back(std::move(t));
      source.push_back(original);
    }
  }
  mesh.polygons = std::move(out);
  if (sourceCell)
    *sourceCell = std::move(source);
  return report;
}

void SplitTrianglesInFour(SurfaceMesh& mesh)
{
  std::map<std::pair<int, int>, int> midpoint;
  auto middle = [&](int a, int b) {
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    const auto it = midpoint.find(key);
    if (it != midpoint.end())
      return it->second;
    const int id = static_cast<int>(mesh.points.size());
    mesh.points.push_back(0.5 * (mesh.points[a] + mesh.points[b]));
    midpoint.emplace(key, id);
    return id;
  };
  std::vector<std::vector<int>> out;
  out.reserve(4 * mesh.polygons.size());
  for (size_t c = 0; c < mesh.polygons.size(); ++c)
  {
    const std::vector<int>& t = mesh.polygons[c];
    if (t.size() != 3)
      throw InputError(Message("cell ", c, " has ", t.size(), " points: only triangles are split in four"));
    const int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
    out.push_back({ t[0], ab, ca });
    out.push_back({ ab, t[1], bc });
    out.push_back({ ca, bc, t[2] });
    out.push_back({ ab, bc, ca });
  }
  mesh.polygons = std::move(out);
}

} // namespace polycube
