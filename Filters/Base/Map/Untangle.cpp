#include "Map/Untangle.h"

#include "Map/PolycubeDeformation.h"

#include <algorithm>
#include <array>

namespace polycube
{

namespace
{
using Point2 = std::array<double, 2>;

double Orient(const Point2& a, const Point2& b, const Point2& p)
{
  return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
}

// The convex polygon `poly` cut to the side of a -> b where Orient > 0 (Sutherland-Hodgman, one edge).
std::vector<Point2> ClipLeftOf(const std::vector<Point2>& poly, const Point2& a, const Point2& b)
{
  std::vector<Point2> out;
  for (size_t i = 0; i < poly.size(); ++i)
  {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % poly.size()];
    const double op = Orient(a, b, p), oq = Orient(a, b, q);
    if (op > 0)
      out.push_back(p);
    if ((op > 0) != (oq > 0) && op != oq)
    {
      const double s = op / (op - oq);
      out.push_back({ p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]) });
    }
  }
  return out;
}

// The area centroid of a convex polygon (its vertex mean when it has no area).
Point2 Centroid(const std::vector<Point2>& poly)
{
  double area = 0.0, cx = 0.0, cy = 0.0;
  for (size_t i = 0; i < poly.size(); ++i)
  {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % poly.size()];
    const double cross = p[0] * q[1] - q[0] * p[1];
    area += cross;
    cx += (p[0] + q[0]) * cross;
    cy += (p[1] + q[1]) * cross;
  }
  if (area == 0.0)
  {
    Point2 mean{ 0.0, 0.0 };
    for (const Point2& p : poly)
      mean = { mean[0] + p[0] / poly.size(), mean[1] + p[1] / poly.size() };
    return mean;
  }
  return { cx / (3.0 * area), cy / (3.0 * area) };
}
} // namespace

std::vector<int> UntangleCharts(SurfaceMesh& polycube, const std::vector<int>& labels,
  const std::vector<char>& movable, int sweeps)
{
  std::vector<std::vector<int>> around(polycube.points.size());
  for (size_t t = 0; t < polycube.polygons.size(); ++t)
    for (int p : polycube.polygons[t])
      around[p].push_back(static_cast<int>(t));
  std::vector<int> flipped = FlippedTriangles(polycube, labels);
  for (int sweep = 0; sweep < sweeps && !flipped.empty(); ++sweep)
  {
    std::vector<int> candidates;
    for (int t : flipped)
      for (int p : polycube.polygons[t])
        if (movable[p])
          candidates.push_back(p);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    bool moved = false;
    for (int p : candidates)
    {
      const int label = labels[around[p].front()];
      const int axis = LabelAxis(label), u = (axis + 1) % 3, v = (axis + 2) % 3;
      const double sign = label % 2 == 0 ? 1.0 : -1.0;
      auto flat = [&](int q) { return Point2{ polycube.points[q][u], sign * polycube.points[q][v] }; };
      // The kernel, from a box around the ring: each triangle (p, a, b) wants p left of a -> b.
      double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
      for (int t : around[p])
        for (int q : polycube.polygons[t])
          for (int k = 0; k < 2; ++k)
          {
            lo[k] = std::min(lo[k], flat(q)[k]);
            hi[k] = std::max(hi[k], flat(q)[k]);
          }
      std::vector<Point2> kernel{ { lo[0], lo[1] }, { hi[0], lo[1] }, { hi[0], hi[1] }, { lo[0], hi[1] } };
      for (int t : around[p])
      {
        const auto& tri = polycube.polygons[t];
        const int k = static_cast<int>(std::find(tri.begin(), tri.end(), p) - tri.begin());
        kernel = ClipLeftOf(kernel, flat(tri[(k + 1) % 3]), flat(tri[(k + 2) % 3]));
        if (kernel.size() < 3)
          break;
      }
      if (kernel.size() < 3)
        continue; // no place inside its ring: not fixable by this vertex alone
      const Point2 c = Centroid(kernel);
      polycube.points[p][u] = c[0];
      polycube.points[p][v] = sign * c[1];
      moved = true;
    }
    flipped = FlippedTriangles(polycube, labels);
    if (!moved)
      break;
  }
  return flipped;
}

} // namespace polycube
