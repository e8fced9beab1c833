#include "Layout/QuadMesh.h"

#include "Common/Error.h"
#include "Polycube/PlaneRanks.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace polycube
{

namespace
{

// Grid points are packed in 21 bits per axis.
constexpr int64_t kMaxGridIndex = (int64_t(1) << 21) - 1;

uint64_t PointKey(int64_t i, int64_t j, int64_t k)
{
  return (static_cast<uint64_t>(i) << 42) | (static_cast<uint64_t>(j) << 21) | static_cast<uint64_t>(k);
}

// The unit grid of an integer polycube (corner coordinates given as integers, shifted so the smallest is 0):
// every unit square of every face is a quad; points are integer grid indices.
struct IntegerPolycube
{
  const Polycube& pc;
  std::vector<std::array<int64_t, 3>> corner;
};

QuadMesh UnitSquares(const IntegerPolycube& ip, const std::array<int64_t, 3>& size)
{
  const Polycube& p = ip.pc;
  QuadMesh mesh;
  std::unordered_map<uint64_t, int> pointId;
  auto point = [&](const std::array<int64_t, 3>& index) {
    const auto [it, inserted] = pointId.emplace(PointKey(index[0], index[1], index[2]), 0);
    if (inserted)
    {
      it->second = static_cast<int>(mesh.points.size());
      mesh.points.push_back(
        { static_cast<double>(index[0]), static_cast<double>(index[1]), static_cast<double>(index[2]) });
    }
    return it->second;
  };
  for (size_t f = 0; f < p.faces.size(); ++f)
  {
    const PolycubeFace& face = p.faces[f];
    const int n = LabelAxis(face.label), u = (n + 1) % 3, w = (n + 2) % 3;
    const int64_t plane = ip.corner[face.loops[0][0]][n];
    // Loop edges along w, as (u, wLow, wHigh): they cross the rows of cells.
    struct Crossing
    {
      int64_t u, w0, w1;
    };
    std::vector<Crossing> crossings;
    int64_t wMin = size[w], wMax = 0;
    for (const auto& loop : face.loops)
      for (size_t i = 0; i < loop.size(); ++i)
      {
        const auto& a = ip.corner[loop[i]];
        const auto& b = ip.corner[loop[(i + 1) % loop.size()]];
        if (a[u] == b[u])
          crossings.push_back({ a[u], std::min(a[w], b[w]), std::max(a[w], b[w]) });
        wMin = std::min(wMin, a[w]);
        wMax = std::max(wMax, a[w]);
      }
    std::vector<int64_t> us;
    for (int64_t j = wMin; j < wMax; ++j)
    {
      us.clear();
      for (const auto& c : crossings)
        if (c.w0 <= j && j + 1 <= c.w1)
          us.push_back(c.u);
      std::sort(us.begin(), us.end());
      if (us.size() % 2 != 0)
        throw InputError(Message("face ", f, " is not a closed polygon (odd crossings in a row)"));
      for (size_t k = 0; k + 1 < us.size(); k += 2)
        for (int64_t i = us[k]; i < us[k + 1]; ++i)
        {
          std::array<int, 4> q;
          const int du[4] = { 0, 1, 1, 0 }, dw[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            std::array<int64_t, 3> index;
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
  // A valid polycube gives a closed, welded surface: each edge in exactly two quads, once each way.
  std::unordered_map<uint64_t, int> directed;
  directed.reserve(4 * mesh.quads.size());
  auto edgeKey = [](int a, int b) { return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b); };
  for (const auto& q : mesh.quads)
    for (int k = 0; k < 4; ++k)
      ++directed[edgeKey(q[k], q[(k + 1) % 4])];
  for (const auto& q : mesh.quads)
    for (int k = 0; k < 4; ++k)
    {
      const auto twin = directed.find(edgeKey(q[(k + 1) % 4], q[k]));
      if (directed[edgeKey(q[k], q[(k + 1) % 4])] != 1 || twin == directed.end() || twin->second != 1)
      {
        const Vec3& a = mesh.points[q[k]];
        throw InputError(Message("the quad mesh is not closed near grid point (", a[0], ", ", a[1], ", ", a[2],
          "): the polycube's faces do not meet edge to edge (an invalid or self-intersecting polycube)"));
      }
    }
  return mesh;
}

// Integer grid indices (0-based) from integer-valued coordinates; throws when one is not an integer.
IntegerPolycube UnitGridIndices(const Polycube& pc, std::array<int64_t, 3>& origin, std::array<int64_t, 3>& size)
{
  IntegerPolycube ip{ pc, {} };
  ip.corner.resize(pc.corners.size());
  origin = { INT64_MAX, INT64_MAX, INT64_MAX };
  std::array<int64_t, 3> top{ INT64_MIN, INT64_MIN, INT64_MIN };
  for (size_t i = 0; i < pc.corners.size(); ++i)
    for (int a = 0; a < 3; ++a)
    {
      const double v = pc.corners[i].position[a];
      if (!std::isfinite(v) || v != std::round(v) || std::abs(v) > 1e15)
      {
        throw InputError(Message("corner ", i, " has the non-integer grid coordinate ", AxisName(a), " = ", v,
          ": the unit grid needs an integer polycube (run AlignmentSolve first, or use GridMode CornerPlanes)"));
      }
      ip.corner[i][a] = static_cast<int64_t>(v);
      origin[a] = std::min(origin[a], ip.corner[i][a]);
      top[a] = std::max(top[a], ip.corner[i][a]);
    }
  for (int a = 0; a < 3; ++a)
  {
    size[a] = top[a] - origin[a];
    if (size[a] > kMaxGridIndex)
      throw InputError(Message("the polycube spans ", size[a], " grid cells along ", AxisName(a), "; at most ",
        kMaxGridIndex, " are supported"));
  }
  for (auto& c : ip.corner)
    for (int a = 0; a < 3; ++a)
      c[a] -= origin[a];
  return ip;
}

} // namespace

QuadMesh BuildQuadMesh(const Polycube& pc, GridMode mode)
{
  if (pc.corners.empty() || pc.faces.empty())
    throw InputError("the polycube has no corners or faces");
  // Both modes are one computation on integers: CornerPlanes is the unit grid of the ranked polycube (the
  // exact order of the planes), mapped back to the planes' coordinates.
  const PlaneRanks ranks = RankPlanes(pc); // also checks that the loops are planar and axis-aligned
  if (mode == GridMode::Graded)
  {
    // The ranked polycube stretched so that each interval between planes has its number of cells: the unit
    // grid of that, mapped back (an integer interval of n units gets n cells, so an integer polycube gives
    // exactly its unit grid).
    std::vector<int64_t> cells[3]; // per axis: grid index of each plane
    for (int a = 0; a < 3; ++a)
    {
      const auto& p = ranks.planes[a];
      cells[a].assign(p.size(), 0);
      for (size_t r = 1; r < p.size(); ++r)
        cells[a][r] = cells[a][r - 1] + std::max<int64_t>(1, static_cast<int64_t>(std::ceil(p[r] - p[r - 1])));
    }
    Polycube stretched = RankedPolycube(pc, ranks);
    for (auto& c : stretched.corners)
      for (int a = 0; a < 3; ++a)
        c.position[a] = static_cast<double>(cells[a][static_cast<size_t>(c.position[a])]);
    std::array<int64_t, 3> origin, size;
    QuadMesh mesh = UnitSquares(UnitGridIndices(stretched, origin, size), size);
    for (auto& point : mesh.points)
      for (int a = 0; a < 3; ++a)
      {
        const int64_t i = static_cast<int64_t>(point[a]);
        const size_t r = std::upper_bound(cells[a].begin(), cells[a].end(), i) - cells[a].begin() - 1;
        const auto& p = ranks.planes[a];
        point[a] = r + 1 < p.size()
          ? p[r] + static_cast<double>(i - cells[a][r]) * (p[r + 1] - p[r]) / static_cast<double>(cells[a][r + 1] - cells[a][r])
          : p[r];
      }
    return mesh;
  }
  if (mode == GridMode::CornerPlanes)
  {
    const Polycube ranked = RankedPolycube(pc, ranks);
    std::array<int64_t, 3> origin, size;
    QuadMesh mesh = UnitSquares(UnitGridIndices(ranked, origin, size), size);
    for (auto& p : mesh.points)
      for (int a = 0; a < 3; ++a)
        p[a] = ranks.planes[a][static_cast<size_t>(p[a])];
    return mesh;
  }
  std::array<int64_t, 3> origin, size;
  QuadMesh mesh = UnitSquares(UnitGridIndices(pc, origin, size), size);
  for (auto& p : mesh.points)
    for (int a = 0; a < 3; ++a)
      p[a] += static_cast<double>(origin[a]);
  return mesh;
}

} // namespace polycube
