#include "Layout/QuadMesh.h"

#include "Common/Error.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace polycube
{

namespace
{

// Sorted distinct values; for the unit grid, every integer between the extremes.
std::vector<double> GridLines(const Polycube& pc, int axis, GridMode mode)
{
  std::vector<double> values;
  for (const auto& c : pc.corners)
    values.push_back(c.position[axis]);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  if (mode == GridMode::CornerPlanes || values.empty())
    return values;
  std::vector<double> integers;
  for (double v = values.front(); v <= values.back(); v += 1.0)
    integers.push_back(v);
  return integers;
}

int LineIndex(const std::vector<double>& lines, double value)
{
  const auto it = std::lower_bound(lines.begin(), lines.end(), value);
  if (it == lines.end() || *it != value)
    return -1;
  return static_cast<int>(it - lines.begin());
}

} // namespace

QuadMesh BuildQuadMesh(const Polycube& pc, GridMode mode)
{
  if (pc.corners.empty() || pc.faces.empty())
  {
    throw InputError("the polycube has no corners or faces");
  }
  if (mode == GridMode::UnitGrid)
  {
    for (size_t i = 0; i < pc.corners.size(); ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        const double v = pc.corners[i].position[a];
        if (!std::isfinite(v) || std::abs(v - std::round(v)) > 1e-9 || std::abs(v) > 1e7)
        {
          throw InputError(Message("corner ", i, " has the non-integer grid coordinate ", AxisName(a), " = ", v,
            ": the unit grid needs an integer polycube (run AlignmentSolve first, or use GridMode CornerPlanes)"));
        }
      }
    }
  }
  // Integer polycubes are compared exactly after rounding away any 1e-9 noise.
  Polycube rounded;
  const Polycube* source = &pc;
  if (mode == GridMode::UnitGrid)
  {
    rounded = pc;
    for (auto& c : rounded.corners)
      for (double& v : c.position)
        v = std::round(v);
    source = &rounded;
  }
  const Polycube& p = *source;
  std::vector<double> lines[3];
  for (int a = 0; a < 3; ++a)
    lines[a] = GridLines(p, a, mode);

  QuadMesh mesh;
  std::map<std::array<int, 3>, int> pointId;
  auto point = [&](const std::array<int, 3>& index) {
    auto it = pointId.find(index);
    if (it != pointId.end())
      return it->second;
    const int id = static_cast<int>(mesh.points.size());
    pointId.emplace(index, id);
    mesh.points.push_back({ lines[0][index[0]], lines[1][index[1]], lines[2][index[2]] });
    return id;
  };

  for (size_t f = 0; f < p.faces.size(); ++f)
  {
    const PolycubeFace& face = p.faces[f];
    const int n = LabelAxis(face.label), u = (n + 1) % 3, w = (n + 2) % 3;
    if (face.loops.empty() || face.loops[0].empty())
      throw InputError(Message("face ", f, " has no boundary loop"));
    const int plane = LineIndex(lines[n], p.corners[face.loops[0][0]].position[n]);
    // Loop edges along w, as (u, wLow, wHigh): they cross the rows of cells.
    struct Crossing
    {
      double u, w0, w1;
    };
    std::vector<Crossing> crossings;
    double wMin = INFINITY, wMax = -INFINITY;
    for (const auto& loop : face.loops)
    {
      for (size_t i = 0; i < loop.size(); ++i)
      {
        const Vec3& a = p.corners[loop[i]].position;
        const Vec3& b = p.corners[loop[(i + 1) % loop.size()]].position;
        if (a[n] != p.corners[face.loops[0][0]].position[n] || b[n] != a[n])
          throw InputError(Message("face ", f, ": corner ", loop[i], " is not on the face's plane"));
        if (a[u] != b[u] && a[w] != b[w])
          throw InputError(Message("face ", f, ": the loop edge from corner ", loop[i], " to corner ",
            loop[(i + 1) % loop.size()], " is not axis-aligned"));
        if (a[u] == b[u])
          crossings.push_back({ a[u], std::min(a[w], b[w]), std::max(a[w], b[w]) });
        wMin = std::min(wMin, a[w]);
        wMax = std::max(wMax, a[w]);
      }
    }
    const int w0 = LineIndex(lines[w], wMin), w1 = LineIndex(lines[w], wMax);
    for (int j = w0; j < w1; ++j)
    {
      const double wc = 0.5 * (lines[w][j] + lines[w][j + 1]);
      std::vector<double> us;
      for (const auto& c : crossings)
        if (c.w0 < wc && wc < c.w1)
          us.push_back(c.u);
      std::sort(us.begin(), us.end());
      if (us.size() % 2 != 0)
        throw InputError(Message("face ", f, " is not a closed polygon (odd crossings in a row)"));
      for (size_t k = 0; k + 1 < us.size(); k += 2)
      {
        const int i0 = LineIndex(lines[u], us[k]), i1 = LineIndex(lines[u], us[k + 1]);
        for (int i = i0; i < i1; ++i)
        {
          std::array<int, 4> q;
          const int du[4] = { 0, 1, 1, 0 }, dw[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int, 3> index;
            index[n] = plane;
            index[u] = i + du[c];
            index[w] = j + dw[c];
            q[c] = point(index);
          }
          if (LabelSign(face.label) < 0)
            std::reverse(q.begin(), q.end());
          mesh.quads.push_back(q);
          mesh.quadFace.push_back(static_cast<int>(f));
        }
      }
    }
  }

  // A valid polycube gives a closed, welded surface: each edge in exactly two quads, once each way.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& q : mesh.quads)
    for (int k = 0; k < 4; ++k)
      ++directed[{ q[k], q[(k + 1) % 4] }];
  for (const auto& entry : directed)
  {
    const auto twin = directed.find({ entry.first.second, entry.first.first });
    if (entry.second != 1 || twin == directed.end() || twin->second != 1)
    {
      const Vec3& a = mesh.points[entry.first.first];
      throw InputError(Message("the quad mesh is not closed near (", a[0], ", ", a[1], ", ", a[2],
        "): the polycube's faces do not meet edge to edge (an invalid or self-intersecting polycube)"));
    }
  }
  return mesh;
}

} // namespace polycube
