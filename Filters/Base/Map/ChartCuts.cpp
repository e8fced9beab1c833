#include "Map/ChartCuts.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace polycube
{

namespace
{
// A segment as one chart walks it: the vertices in the chart's own order (its inside on the left).
struct Side
{
  const ChartSegment* segment = nullptr;
  bool reversed = false;
  int Front() const { return reversed ? segment->vertices.back() : segment->vertices.front(); }
  int Back() const { return reversed ? segment->vertices.front() : segment->vertices.back(); }
};
} // namespace

std::vector<char> CutAtReflexCorners(const SurfaceMesh& model, const Charts& charts, SurfaceMesh& polycube,
  std::vector<char> known[3])
{
  std::vector<char> onCut(model.points.size(), 0);
  const std::vector<std::vector<int>> chartsAt = ChartsAtPoints(model, charts.chartOf);
  std::vector<std::vector<Side>> sides(charts.label.size());
  for (const ChartSegment& s : charts.segments)
  {
    sides[s.chart].push_back({ &s, false });
    sides[s.other].push_back({ &s, true });
  }
  std::vector<std::vector<std::pair<int, double>>> neighbours(model.points.size());
  for (const auto& tri : model.polygons)
    for (int k = 0; k < 3; ++k)
    {
      const int a = tri[k], b = tri[(k + 1) % 3];
      neighbours[a].push_back({ b, Norm(model.points[b] - model.points[a]) });
    }
  for (int c = 0; c < static_cast<int>(charts.label.size()); ++c)
  {
    const int label = charts.label[c], axis = LabelAxis(label), u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double sign = label % 2 == 0 ? 1.0 : -1.0; // in (u, sign v) the chart's inside is on the left
    auto flat = [&](int p) { return std::array<double, 2>{ polycube.points[p][u], sign * polycube.points[p][v] }; };
    for (const Side& in : sides[c])
    {
      const int corner = in.Back();
      const auto out = std::find_if(sides[c].begin(), sides[c].end(), [&](const Side& s) { return s.Front() == corner; });
      if (out == sides[c].end() || in.Front() == corner || out->Back() == corner)
        continue;
      const auto a = flat(in.Front()), k = flat(corner), b = flat(out->Back());
      const double din[2] = { k[0] - a[0], k[1] - a[1] }, dout[2] = { b[0] - k[0], b[1] - k[1] };
      if (!(din[0] * dout[1] - din[1] * dout[0] < 0))
        continue; // a left turn: a convex corner
      // The ray from the corner along the side that ends there: along flat axis r, positive or not.
      const int r = std::abs(din[0]) > std::abs(din[1]) ? 0 : 1;
      const double direction = din[r] > 0 ? 1.0 : -1.0;
      // The first side across (perpendicular: constant in r) that the ray meets.
      double best = std::numeric_limits<double>::infinity();
      const Side* hit = nullptr;
      for (const Side& s : sides[c])
      {
        const auto p = flat(s.Front()), q = flat(s.Back());
        if (p[r] != q[r] || s.Front() == corner || s.Back() == corner)
          continue;
        const double distance = (p[r] - k[r]) * direction;
        const double low = std::min(p[1 - r], q[1 - r]), high = std::max(p[1 - r], q[1 - r]);
        if (distance > 0 && distance < best && k[1 - r] > low && k[1 - r] < high)
        {
          best = distance;
          hit = &s;
        }
      }
      if (!hit)
        continue;
      // The boundary point of that side nearest the hit, which moves onto the cut's line if it stays
      // strictly between its neighbours on the side.
      const auto& along = hit->segment->vertices;
      size_t nearest = 0;
      for (size_t i = 1; i + 1 < along.size(); ++i)
        if (nearest == 0 || std::abs(flat(along[i])[1 - r] - k[1 - r]) < std::abs(flat(along[nearest])[1 - r] - k[1 - r]))
          nearest = i;
      if (nearest == 0)
        continue; // the side has no inner point to end the cut at
      const double before = flat(along[nearest - 1])[1 - r], after = flat(along[nearest + 1])[1 - r];
      if (!(k[1 - r] > std::min(before, after) && k[1 - r] < std::max(before, after)))
        continue;
      const int target = along[nearest];
      // Dijkstra from the corner to the target through the chart's inner points not on a cut yet.
      std::vector<double> dist(model.points.size(), std::numeric_limits<double>::infinity());
      std::vector<int> previous(model.points.size(), -1);
      using Item = std::pair<double, int>;
      std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
      dist[corner] = 0.0;
      queue.push({ 0.0, corner });
      while (!queue.empty())
      {
        const auto [d, p] = queue.top();
        queue.pop();
        if (d > dist[p] || p == target)
          continue;
        for (const auto& [q, length] : neighbours[p])
        {
          const bool inside = chartsAt[q].size() == 1 && chartsAt[q][0] == c && !onCut[q];
          if ((inside || q == target) && d + length < dist[q])
          {
            dist[q] = d + length;
            previous[q] = p;
            queue.push({ dist[q], q });
          }
        }
      }
      if (previous[target] < 0 || previous[target] == corner)
        continue; // no path, or one without an inner point (the cut is an edge already)
      std::vector<int> path;
      for (int p = target; p >= 0; p = previous[p])
        path.push_back(p);
      std::reverse(path.begin(), path.end()); // corner ... target
      // The line: flat coordinate 1 - r fixed at the corner's, r by arc length from the corner to the hit.
      const int axisFixed = r == 0 ? v : u, axisAlong = r == 0 ? u : v;
      const double fixed = polycube.points[corner][axisFixed];
      polycube.points[target][axisFixed] = fixed;
      const double from = polycube.points[corner][axisAlong], to = polycube.points[target][axisAlong];
      for (size_t i = 1; i + 1 < path.size(); ++i)
      {
        const int p = path[i];
        polycube.points[p][axisFixed] = fixed;
        polycube.points[p][axisAlong] = from + (to - from) * (dist[p] / dist[target]);
        known[u][p] = known[v][p] = 1;
        onCut[p] = 1;
      }
    }
  }
  return onCut;
}

} // namespace polycube
