#include "Polycube/PolycubeGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace polycube
{

bool FaceContains(const Polycube& pc, int face, double u0, double w0)
{
  const PolycubeFace& f = pc.faces[face];
  const int n = LabelAxis(f.label), u = (n + 1) % 3, w = (n + 2) % 3;
  bool inside = false;
  for (const auto& loop : f.loops)
  {
    for (size_t i = 0; i < loop.size(); ++i)
    {
      const Vec3& a = pc.corners[loop[i]].position;
      const Vec3& b = pc.corners[loop[(i + 1) % loop.size()]].position;
      // On the boundary: an axis-aligned segment containing the point.
      if (a[u] == b[u] && a[u] == u0 && std::min(a[w], b[w]) <= w0 && w0 <= std::max(a[w], b[w]))
        return true;
      if (a[w] == b[w] && a[w] == w0 && std::min(a[u], b[u]) <= u0 && u0 <= std::max(a[u], b[u]))
        return true;
      // Even-odd: segments along w crossing the horizontal line through w0, to the right of u0.
      if (a[u] == b[u] && a[u] > u0 && ((a[w] <= w0) != (b[w] <= w0)))
        inside = !inside;
    }
  }
  return inside;
}

bool SolidContains(const Polycube& pc, const Vec3& p)
{
  // A direction with no zero component and irrational ratios: never parallel to a face, and in practice
  // never through a face's boundary.
  const Vec3 r{ 0.8234124017, 0.4472135955, 0.3490658504 };
  int crossings = 0;
  for (size_t f = 0; f < pc.faces.size(); ++f)
  {
    const PolycubeFace& face = pc.faces[f];
    if (face.loops.empty())
      continue;
    const int n = LabelAxis(face.label), u = (n + 1) % 3, w = (n + 2) % 3;
    const double plane = pc.corners[face.loops[0][0]].position[n];
    const double t = (plane - p[n]) / r[n];
    if (t <= 0)
      continue;
    if (FaceContains(pc, static_cast<int>(f), p[u] + t * r[u], p[w] + t * r[w]))
      ++crossings;
  }
  return crossings % 2 == 1;
}

double ShortestEdge(const Polycube& pc)
{
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& e : pc.edges)
  {
    const double length = std::abs(pc.corners[e.corners[1]].position[e.axis] - pc.corners[e.corners[0]].position[e.axis]);
    shortest = std::min(shortest, length);
  }
  return shortest;
}

std::vector<std::pair<int, int>> CoincidentCorners(const Polycube& pc)
{
  std::vector<std::pair<Vec3, int>> sorted;
  for (size_t i = 0; i < pc.corners.size(); ++i)
    sorted.push_back({ pc.corners[i].position, static_cast<int>(i) });
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::pair<int, int>> same;
  for (size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].first == sorted[i - 1].first)
      same.push_back({ std::min(sorted[i].second, sorted[i - 1].second), std::max(sorted[i].second, sorted[i - 1].second) });
  return same;
}

std::vector<std::pair<int, int>> CornersOnEdges(const Polycube& pc)
{
  // Corners and edges by the line they lie on: the axis and the two other coordinates.
  using Line = std::tuple<int, double, double>;
  auto lineOf = [](const Vec3& p, int axis) { return Line{ axis, p[(axis + 1) % 3], p[(axis + 2) % 3] }; };
  std::map<Line, std::vector<int>> cornersOn;
  for (size_t c = 0; c < pc.corners.size(); ++c)
    for (int axis = 0; axis < 3; ++axis)
      cornersOn[lineOf(pc.corners[c].position, axis)].push_back(static_cast<int>(c));
  std::vector<std::pair<int, int>> pairs;
  for (const PolycubeEdge& e : pc.edges)
  {
    const Vec3& a = pc.corners[e.corners[0]].position;
    const Vec3& b = pc.corners[e.corners[1]].position;
    const auto on = cornersOn.find(lineOf(a, e.axis));
    if (on == cornersOn.end())
      continue;
    const double low = std::min(a[e.axis], b[e.axis]), high = std::max(a[e.axis], b[e.axis]);
    for (int c : on->second)
    {
      const double t = pc.corners[c].position[e.axis];
      if (c == e.corners[0] || c == e.corners[1] || t < low || t > high)
        continue;
      for (int end : e.corners)
        pairs.push_back({ std::min(c, end), std::max(c, end) });
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

} // namespace polycube
