#include "Mesh/SurfaceMesh.h"

#include "Common/Error.h"
#include "Common/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace polycube
{

double Bounds::LongestSide() const
{
  return std::max({ max[0] - min[0], max[1] - min[1], max[2] - min[2] });
}

Bounds ComputeBounds(const std::vector<Vec3>& points)
{
  Bounds b;
  if (points.empty())
  {
    return b;
  }
  b.min = b.max = points[0];
  for (const Vec3& p : points)
  {
    for (int a = 0; a < 3; ++a)
    {
      b.min[a] = std::min(b.min[a], p[a]);
      b.max[a] = std::max(b.max[a], p[a]);
    }
  }
  return b;
}

namespace
{

// Key of a cubic bucket of the point-merging hash grid.
struct BucketKey
{
  int64_t i, j, k;
  bool operator==(const BucketKey& o) const { return i == o.i && j == o.j && k == o.k; }
};
struct BucketHash
{
  size_t operator()(const BucketKey& b) const
  {
    return static_cast<size_t>(b.i * 73856093LL ^ b.j * 19349663LL ^ b.k * 83492791LL);
  }
};

uint64_t EdgeKey(int a, int b)
{
  const uint32_t lo = static_cast<uint32_t>(std::min(a, b));
  const uint32_t hi = static_cast<uint32_t>(std::max(a, b));
  return (static_cast<uint64_t>(lo) << 32) | hi;
}

} // namespace

SurfaceMesh CleanSurface(const SurfaceMesh& input, double relativeTolerance, CleanReport* report)
{
  CleanReport local;
  CleanReport& rep = report ? *report : local;
  rep = CleanReport();
  if (input.points.empty() || input.polygons.empty())
  {
    throw InputError(Message("the input surface is empty (", input.points.size(), " points, ",
      input.polygons.size(), " cells)"));
  }
  if (!(relativeTolerance >= 0.0) || relativeTolerance > 0.1)
  {
    throw InputError(Message("merge tolerance ", relativeTolerance, " is out of range [0, 0.1]"));
  }
  for (size_t i = 0; i < input.points.size(); ++i)
  {
    const Vec3& p = input.points[i];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw InputError(Message("point ", i, " has a non-finite coordinate (", p[0], ", ", p[1], ", ",
        p[2], ")"));
    }
  }
  const int nInputPoints = static_cast<int>(input.points.size());
  for (size_t c = 0; c < input.polygons.size(); ++c)
  {
    for (int id : input.polygons[c])
    {
      if (id < 0 || id >= nInputPoints)
      {
        throw InputError(Message("cell ", c, " refers to point ", id, ", which does not exist"));
      }
    }
  }

  // Only points used by cells count for the bounding box: stray points must not change the tolerance.
  std::vector<char> used(input.points.size(), 0);
  for (const auto& poly : input.polygons)
  {
    for (int id : poly)
    {
      used[id] = 1;
    }
  }
  std::vector<Vec3> usedPoints;
  for (size_t i = 0; i < input.points.size(); ++i)
  {
    if (used[i])
    {
      usedPoints.push_back(input.points[i]);
    }
  }
  const Bounds bounds = ComputeBounds(usedPoints);
  const double diagonal = bounds.Diagonal();
  if (!(diagonal > 0.0))
  {
    throw InputError("the input surface has zero extent (all points coincide)");
  }
  const double tol = relativeTolerance * diagonal;

  // Merge: bucket size = tol, so a partner within tol lies in the 27 neighbouring buckets.
  SurfaceMesh out;
  std::vector<int> mergedId(input.points.size(), -1);
  std::unordered_map<BucketKey, std::vector<int>, BucketHash> buckets;
  const double bucket = tol > 0 ? tol : 1.0;
  auto keyOf = [&](const Vec3& p) {
    return BucketKey{ static_cast<int64_t>(std::floor((p[0] - bounds.min[0]) / bucket)),
      static_cast<int64_t>(std::floor((p[1] - bounds.min[1]) / bucket)),
      static_cast<int64_t>(std::floor((p[2] - bounds.min[2]) / bucket)) };
  };
  for (int i = 0; i < nInputPoints; ++i)
  {
    if (!used[i])
    {
      ++rep.unusedPoints;
      continue;
    }
    const Vec3& p = input.points[i];
    const BucketKey k = keyOf(p);
    int found = -1;
    for (int64_t di = -1; di <= 1 && found < 0; ++di)
      for (int64_t dj = -1; dj <= 1 && found < 0; ++dj)
        for (int64_t dk = -1; dk <= 1 && found < 0; ++dk)
        {
          auto it = buckets.find(BucketKey{ k.i + di, k.j + dj, k.k + dk });
          if (it == buckets.end())
            continue;
          for (int candidate : it->second)
          {
            if (Norm(out.points[candidate] - p) <= tol)
            {
              found = candidate;
              break;
            }
          }
        }
    if (found >= 0)
    {
      mergedId[i] = found;
      ++rep.mergedPoints;
    }
    else
    {
      mergedId[i] = static_cast<int>(out.points.size());
      buckets[k].push_back(mergedId[i]);
      out.points.push_back(p);
      rep.sourcePoint.push_back(i);
    }
  }

  const double minArea = std::max(tol * tol, diagonal * diagonal * 1e-24);
  for (size_t c = 0; c < input.polygons.size(); ++c)
  {
    std::vector<int> poly;
    for (int id : input.polygons[c])
    {
      const int m = mergedId[id];
      if (poly.empty() || poly.back() != m)
      {
        poly.push_back(m);
      }
    }
    while (poly.size() > 1 && poly.front() == poly.back())
    {
      poly.pop_back();
    }
    if (poly.size() < 3)
    {
      ++rep.droppedDegenerateCells;
      continue;
    }
    std::vector<int> sorted = poly;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      const int twice = *std::adjacent_find(sorted.begin(), sorted.end());
      throw InputError(Message("cell ", c, " visits point ", rep.sourcePoint[twice],
        " twice (a self-touching polygon)"));
    }
    out.polygons.push_back(std::move(poly));
    const double area = 0.5 * Norm(PolygonAreaNormal(out, static_cast<int>(out.polygons.size()) - 1));
    if (area <= minArea)
    {
      out.polygons.pop_back();
      ++rep.droppedDegenerateCells;
      continue;
    }
    rep.sourceCell.push_back(static_cast<int>(c));
  }
  if (out.polygons.empty())
  {
    throw InputError("every cell of the input is degenerate (zero area)");
  }

  // Drop points that only degenerate cells used, renumbering deterministically.
  std::vector<int> renumber(out.points.size(), -1);
  for (const auto& poly : out.polygons)
    for (int id : poly)
      renumber[id] = 0;
  SurfaceMesh compact;
  std::vector<int> compactSource;
  for (size_t i = 0; i < out.points.size(); ++i)
  {
    if (renumber[i] == 0)
    {
      renumber[i] = static_cast<int>(compact.points.size());
      compact.points.push_back(out.points[i]);
      compactSource.push_back(rep.sourcePoint[i]);
    }
  }
  for (auto& poly : out.polygons)
  {
    for (int& id : poly)
      id = renumber[id];
  }
  compact.polygons = std::move(out.polygons);
  rep.sourcePoint = std::move(compactSource);
  return compact;
}

Vec3 PolygonAreaNormal(const SurfaceMesh& mesh, int cell)
{
  const auto& poly = mesh.polygons[cell];
  // Relative to the first point: keeps precision for meshes far from the origin.
  const Vec3& o = mesh.points[poly[0]];
  Vec3 n{ 0, 0, 0 };
  for (size_t k = 1; k + 1 < poly.size(); ++k)
  {
    n = n + Cross(mesh.points[poly[k]] - o, mesh.points[poly[k + 1]] - o);
  }
  return n;
}

EdgeAdjacency CheckClosedManifold(const SurfaceMesh& mesh, const CleanReport* ids)
{
  auto cellName = [&](int c) { return ids && c < static_cast<int>(ids->sourceCell.size()) ? ids->sourceCell[c] : c; };
  auto pointName = [&](int p) { return ids && p < static_cast<int>(ids->sourcePoint.size()) ? ids->sourcePoint[p] : p; };
  struct HalfEdge
  {
    uint64_t key;
    int cell;
    int edge;
    int from;
  };
  std::vector<HalfEdge> halfEdges;
  for (size_t c = 0; c < mesh.polygons.size(); ++c)
  {
    const auto& poly = mesh.polygons[c];
    for (size_t k = 0; k < poly.size(); ++k)
    {
      const int a = poly[k];
      const int b = poly[(k + 1) % poly.size()];
      halfEdges.push_back({ EdgeKey(a, b), static_cast<int>(c), static_cast<int>(k), a });
    }
  }
  std::sort(halfEdges.begin(), halfEdges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key != y.key ? x.key < y.key : (x.cell != y.cell ? x.cell < y.cell : x.edge < y.edge);
  });

  EdgeAdjacency adj;
  adj.neighborCell.resize(mesh.polygons.size());
  adj.neighborEdge.resize(mesh.polygons.size());
  for (size_t c = 0; c < mesh.polygons.size(); ++c)
  {
    adj.neighborCell[c].assign(mesh.polygons[c].size(), -1);
    adj.neighborEdge[c].assign(mesh.polygons[c].size(), -1);
  }
  for (size_t i = 0; i < halfEdges.size();)
  {
    size_t j = i;
    while (j < halfEdges.size() && halfEdges[j].key == halfEdges[i].key)
      ++j;
    const int a = static_cast<int>(halfEdges[i].key >> 32);
    const int b = static_cast<int>(halfEdges[i].key & 0xffffffffu);
    if (j - i == 1)
    {
      throw InputError(Message("the surface is open: edge (", pointName(a), ", ", pointName(b),
        ") is used by only one cell (cell ", cellName(halfEdges[i].cell), ")"));
    }
    if (j - i > 2)
    {
      std::ostringstream cells;
      for (size_t k = i; k < j; ++k)
        cells << (k > i ? ", " : "") << cellName(halfEdges[k].cell);
      throw InputError(Message("the surface is non-manifold: edge (", pointName(a), ", ", pointName(b),
        ") is shared by ", j - i,
        " cells (", cells.str(), ")"));
    }
    const HalfEdge& h0 = halfEdges[i];
    const HalfEdge& h1 = halfEdges[i + 1];
    if (h0.from == h1.from)
    {
      throw InputError(Message("the surface is not consistently oriented: cells ", cellName(h0.cell), " and ",
        cellName(h1.cell), " both traverse edge (", pointName(a), ", ", pointName(b),
        ") in the same direction (mixed orientation)"));
    }
    adj.neighborCell[h0.cell][h0.edge] = h1.cell;
    adj.neighborEdge[h0.cell][h0.edge] = h1.edge;
    adj.neighborCell[h1.cell][h1.edge] = h0.cell;
    adj.neighborEdge[h1.cell][h1.edge] = h0.edge;
    i = j;
  }

  // Vertex manifoldness: the corners of cells around a point must form a single fan (one cycle).
  // Union-find over (cell, corner) slots, joining the two slots at each end of every interior edge.
  std::vector<int> slotStart(mesh.polygons.size() + 1, 0);
  for (size_t c = 0; c < mesh.polygons.size(); ++c)
    slotStart[c + 1] = slotStart[c] + static_cast<int>(mesh.polygons[c].size());
  UnionFind fans(slotStart.back());
  for (size_t c = 0; c < mesh.polygons.size(); ++c)
  {
    const int n = static_cast<int>(mesh.polygons[c].size());
    for (int k = 0; k < n; ++k)
    {
      const int nc = adj.neighborCell[c][k];
      const int ne = adj.neighborEdge[c][k];
      const int nn = static_cast<int>(mesh.polygons[nc].size());
      // Edge k of c goes poly[k] -> poly[k+1]; in the neighbour it goes poly'[ne+1] -> poly'[ne].
      const int s0 = slotStart[c] + k, s1 = slotStart[c] + (k + 1) % n;
      const int t0 = slotStart[nc] + (ne + 1) % nn, t1 = slotStart[nc] + ne;
      fans.Union(s0, t0);
      fans.Union(s1, t1);
    }
  }
  std::vector<int> fanOfPoint(mesh.points.size(), -1);
  for (size_t c = 0; c < mesh.polygons.size(); ++c)
  {
    for (size_t k = 0; k < mesh.polygons[c].size(); ++k)
    {
      const int p = mesh.polygons[c][k];
      const int root = fans.Find(slotStart[c] + static_cast<int>(k));
      if (fanOfPoint[p] < 0)
        fanOfPoint[p] = root;
      else if (fanOfPoint[p] != root)
        throw InputError(Message("the surface is non-manifold at point ", pointName(p),
          ": two separate fans of cells meet there (e.g. cell ", cellName(static_cast<int>(c)), ")"));
    }
  }
  // One connected component.
  std::vector<int> component(mesh.polygons.size(), -1);
  std::vector<int> stack{ 0 };
  component[0] = 0;
  while (!stack.empty())
  {
    const int c = stack.back();
    stack.pop_back();
    for (int n : adj.neighborCell[c])
    {
      if (component[n] < 0)
      {
        component[n] = 0;
        stack.push_back(n);
      }
    }
  }
  for (size_t c = 0; c < component.size(); ++c)
  {
    if (component[c] < 0)
    {
      throw InputError(Message("the surface has more than one connected component (cell ", cellName(static_cast<int>(c)),
        " is not connected to cell ", cellName(0), "); give one closed polycube per input"));
    }
  }

  return adj;
}

double SignedVolume(const SurfaceMesh& mesh)
{
  const Bounds b = ComputeBounds(mesh.points);
  const Vec3 center = 0.5 * (b.min + b.max);
  double volume = 0.0;
  for (const auto& poly : mesh.polygons)
  {
    const Vec3 o = mesh.points[poly[0]] - center;
    for (size_t k = 1; k + 1 < poly.size(); ++k)
    {
      volume += Dot(o, Cross(mesh.points[poly[k]] - center, mesh.points[poly[k + 1]] - center));
    }
  }
  return volume / 6.0;
}

void FlipOrientation(SurfaceMesh& mesh)
{
  for (auto& poly : mesh.polygons)
    std::reverse(poly.begin(), poly.end());
}

int EulerCharacteristic(const SurfaceMesh& mesh)
{
  std::vector<uint64_t> edges;
  std::vector<char> used(mesh.points.size(), 0);
  for (const auto& poly : mesh.polygons)
  {
    for (size_t k = 0; k < poly.size(); ++k)
    {
      used[poly[k]] = 1;
      edges.push_back(EdgeKey(poly[k], poly[(k + 1) % poly.size()]));
    }
  }
  std::sort(edges.begin(), edges.end());
  const long nEdges = std::unique(edges.begin(), edges.end()) - edges.begin();
  const long nPoints = std::count(used.begin(), used.end(), 1);
  return static_cast<int>(nPoints - nEdges + static_cast<long>(mesh.polygons.size()));
}

} // namespace polycube
