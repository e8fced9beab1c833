#include "Candidates/CandidatePairs.h"

#include "Candidates/CornerLUT.h"
#include "Common/Error.h"
#include "Polycube/PlaneRanks.h"
#include "Polycube/PolycubeGeometry.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace polycube
{

const char* PairStateName(PairState state)
{
  switch (state)
  {
    case PairState::Attract:
      return "attract";
    case PairState::Aligned:
      return "already aligned";
    case PairState::NotChosen:
      return "not chosen (a closer partner on its axis)";
    case PairState::DroppedEdge:
      return "dropped: ends of one edge";
    case PairState::DroppedNeighbour:
      return "dropped: ends share an edge-neighbour";
    default:
      return "dropped: external";
  }
}

namespace
{

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<int, Kernel>;
using CellBase = CGAL::Delaunay_triangulation_cell_base_3<Kernel>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

// Two cells around an edge share a Voronoi vertex when their five points are co-spherical (exact test).
bool SameVoronoiVertex(const Delaunay& dt, Delaunay::Cell_handle c, Delaunay::Cell_handle n)
{
  const Delaunay::Vertex_handle mirrorOfN = n->vertex(n->index(c));
  if (!dt.is_infinite(mirrorOfN))
    return dt.side_of_sphere(c, mirrorOfN->point()) == CGAL::ON_BOUNDARY;
  const Delaunay::Vertex_handle mirrorOfC = c->vertex(c->index(n));
  return dt.side_of_sphere(n, mirrorOfC->point()) == CGAL::ON_BOUNDARY;
}

// A finite cell by its corners (their indices, sorted): the same key whatever the cell's place in memory.
std::array<int, 4> CornerKey(Delaunay::Cell_handle c)
{
  std::array<int, 4> key{ c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info() };
  std::sort(key.begin(), key.end());
  return key;
}

// The points of a cell's vertices (indices `order` of it), sorted by corner index.
std::vector<Kernel::Point_3> PointsInIndexOrder(Delaunay::Cell_handle c, std::vector<int> order)
{
  std::sort(order.begin(), order.end(), [&](int i, int j) { return c->vertex(i)->info() < c->vertex(j)->info(); });
  std::vector<Kernel::Point_3> points;
  for (int i : order)
    points.push_back(c->vertex(i)->point());
  return points;
}

Vec3 ToVec3(const Kernel::Point_3& p) { return { p.x(), p.y(), p.z() }; }

Vec3 Circumcentre(Delaunay::Cell_handle c)
{
  const std::vector<Kernel::Point_3> p = PointsInIndexOrder(c, { 0, 1, 2, 3 });
  return ToVec3(CGAL::circumcenter(p[0], p[1], p[2], p[3]));
}

// The normal of facet `i` of finite cell `c` (a hull facet), away from the cell.
Vec3 OutwardNormal(Delaunay::Cell_handle c, int i)
{
  std::vector<int> facet;
  for (int k = 0; k < 4; ++k)
    if (k != i)
      facet.push_back(k);
  const std::vector<Kernel::Point_3> p = PointsInIndexOrder(c, facet);
  const Vec3 a = ToVec3(p[0]);
  Vec3 n = Cross(ToVec3(p[1]) - a, ToVec3(p[2]) - a);
  if (Dot(n, ToVec3(c->vertex(i)->point()) - a) > 0.0)
    n = -1.0 * n;
  return n;
}

// Liang-Barsky clipping of segment p + t (q - p), t in [t0, t1], to a box.
bool Clip(const Vec3& lo, const Vec3& hi, Vec3 p, Vec3 d, double t0, double t1, Vec3& a, Vec3& b)
{
  for (int k = 0; k < 3; ++k)
  {
    if (d[k] == 0.0)
    {
      if (p[k] < lo[k] || p[k] > hi[k])
        return false;
      continue;
    }
    double ta = (lo[k] - p[k]) / d[k], tb = (hi[k] - p[k]) / d[k];
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1)
      return false;
  }
  a = p + t0 * d;
  b = p + t1 * d;
  return true;
}

} // namespace

VoronoiResult ComputeVoronoiPairs(const Polycube& pc, double boxPadding)
{
  CheckParameter("BoxPadding", boxPadding, kBoxPaddingRange);
  VoronoiResult result;
  const int n = static_cast<int>(pc.corners.size());
  if (n < 4)
    throw InputError(Message("the polycube has ", n, " corners; at least 4 are needed for a 3D Voronoi diagram"));
  std::vector<std::pair<Kernel::Point_3, int>> points;
  for (int i = 0; i < n; ++i)
  {
    const Vec3& p = pc.corners[i].position;
    points.push_back({ Kernel::Point_3(p[0], p[1], p[2]), i });
  }
  Delaunay dt(points.begin(), points.end());
  if (dt.number_of_vertices() != static_cast<size_t>(n))
    throw InputError("two corners have the same position");
  if (dt.dimension() < 3)
    throw InputError("the corners are coplanar: no 3D Voronoi diagram");

  // Voronoi adjacencies: Delaunay edges whose dual face has at least three distinct Voronoi vertices.
  std::vector<std::pair<int, int>> adjacent;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e)
  {
    ++result.delaunayEdges;
    std::vector<Delaunay::Cell_handle> ring;
    Delaunay::Cell_circulator cc = dt.incident_cells(*e), done = cc;
    do
    {
      ring.push_back(cc);
      ++cc;
    } while (cc != done);
    int groups = 0;
    for (size_t k = 0; k < ring.size(); ++k)
      if (!SameVoronoiVertex(dt, ring[k], ring[(k + 1) % ring.size()]))
        ++groups;
    if (groups < 3)
    {
      ++result.zeroAreaDuals;
      continue;
    }
    int a = e->first->vertex(e->second)->info(), b = e->first->vertex(e->third)->info();
    adjacent.push_back({ std::min(a, b), std::max(a, b) });
  }
  std::sort(adjacent.begin(), adjacent.end());

  // Voronoi edges (duals of facets between two distinct circumcentres), clipped to the padded box.
  Vec3 lo = pc.corners[0].position, hi = lo;
  for (const auto& c : pc.corners)
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], c.position[k]);
      hi[k] = std::max(hi[k], c.position[k]);
    }
  const double pad = boxPadding * Norm(hi - lo);
  for (int k = 0; k < 3; ++k)
  {
    lo[k] -= pad;
    hi[k] += pad;
  }
  // CGAL gives each facet from the cell of the lower address, so the facet's side, and with it a segment's
  // direction and the rounding of its clipped ends, followed the process's memory layout: here every segment
  // starts at the circumcentre of the cell whose corners come first, computed from its corners in index order.
  for (auto f = dt.finite_facets_begin(); f != dt.finite_facets_end(); ++f)
  {
    Delaunay::Cell_handle c = f->first, m = c->neighbor(f->second);
    if (SameVoronoiVertex(dt, c, m))
      continue;
    if (!dt.is_infinite(c) && !dt.is_infinite(m) && CornerKey(m) < CornerKey(c))
      std::swap(c, m);
    if (dt.is_infinite(c))
      std::swap(c, m);
    Vec3 a, b;
    const Vec3 p = Circumcentre(c);
    if (!dt.is_infinite(m))
    {
      if (Clip(lo, hi, p, Circumcentre(m) - p, 0.0, 1.0, a, b))
        result.voronoiEdges.push_back({ a, b });
    }
    else if (Clip(lo, hi, p, OutwardNormal(c, c->index(m)), 0.0, 1e300, a, b))
      result.voronoiEdges.push_back({ a, b });
  }
  std::sort(result.voronoiEdges.begin(), result.voronoiEdges.end());

  // Selection (thesis 4.1.2).
  std::set<std::pair<int, int>> edgeEnds;
  std::vector<std::set<int>> neighbours(n);
  for (const auto& e : pc.edges)
  {
    const int a = e.corners[0], b = e.corners[1];
    edgeEnds.insert({ std::min(a, b), std::max(a, b) });
    neighbours[a].insert(b);
    neighbours[b].insert(a);
  }
  const double step = 1e-3 * ShortestEdge(pc);
  for (const auto& [a, b] : adjacent)
  {
    CandidatePair pair;
    pair.a = a;
    pair.b = b;
    const Vec3 d = pc.corners[b].position - pc.corners[a].position;
    // Equal coordinates are kept equal (A'); the attraction is on the smallest non-zero delta, unless the
    // pair is level on two axes already (aligning the third would collapse it).
    int levelAxes = 0;
    for (int k = 0; k < 3; ++k)
    {
      if (d[k] == 0.0)
      {
        pair.alignedAxes |= 1 << k;
        ++levelAxes;
      }
      else if (pair.axis < 0 || std::abs(d[k]) < std::abs(d[pair.axis]))
        pair.axis = k;
    }
    if (levelAxes >= 2)
      pair.axis = -1;
    pair.delta = pair.axis >= 0 ? std::abs(d[pair.axis]) : 0.0;
    bool sharedNeighbour = false;
    for (int c : neighbours[a])
      if (neighbours[b].count(c))
        sharedNeighbour = true;
    if (edgeEnds.count({ a, b }))
      pair.state = PairState::DroppedEdge;
    else if (sharedNeighbour)
      pair.state = PairState::DroppedNeighbour;
    else if (!DirectionInternal(pc, a, d, step) || !DirectionInternal(pc, b, -1.0 * d, step))
      pair.state = PairState::DroppedExternal;
    else
      pair.state = pair.axis >= 0 ? PairState::NotChosen : PairState::Aligned; // NotChosen: decided below
    result.pairs.push_back(pair);
  }

  // One partner per corner and coordinate, the one with the smallest delta; a partner used on a coordinate is
  // not reused on it. Greedy over the pairs of each coordinate in (delta, a, b) order.
  for (int axis = 0; axis < 3; ++axis)
  {
    std::vector<int> order;
    // (a pair pending here is internal and has `axis` as its attraction axis)
    for (size_t p = 0; p < result.pairs.size(); ++p)
      if (result.pairs[p].state == PairState::NotChosen && result.pairs[p].axis == axis)
        order.push_back(static_cast<int>(p));
    // Ties broken by the endpoints' positions (lexicographic), not their ids: the choice does not depend on
    // how the corners are numbered, nor on a translation.
    auto ends = [&](const CandidatePair& p) {
      const Vec3 &a = pc.corners[p.a].position, &b = pc.corners[p.b].position;
      return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
    };
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      const CandidatePair &px = result.pairs[x], &py = result.pairs[y];
      if (px.delta != py.delta)
        return px.delta < py.delta;
      return ends(px) < ends(py);
    });
    std::vector<char> used(n, 0);
    for (int p : order)
    {
      CandidatePair& pair = result.pairs[p];
      if (used[pair.a] || used[pair.b])
        continue;
      used[pair.a] = used[pair.b] = 1;
      pair.state = PairState::Attract;
    }
  }
  for (auto& pair : result.pairs)
    if (pair.state == PairState::NotChosen && pair.alignedAxes != 0)
      pair.state = PairState::Aligned; // still kept level where it is level
  return result;
}

std::vector<CandidatePair> ComputePlaneOrderPairs(const Polycube& pc)
{
  const PlaneRanks ranks = RankPlanes(pc);
  std::vector<CandidatePair> pairs;
  for (int axis = 0; axis < 3; ++axis)
  {
    const size_t levels = ranks.planes[axis].size();
    std::vector<std::vector<int>> onLevel(levels);
    for (size_t i = 0; i < pc.corners.size(); ++i)
      onLevel[ranks.corner[i][axis]].push_back(static_cast<int>(i));
    for (size_t level = 0; level + 1 < levels; ++level)
    {
      const int a = onLevel[level].front();
      int b = -1;
      double best = INFINITY;
      for (int candidate : onLevel[level + 1])
      {
        const Vec3 d = pc.corners[candidate].position - pc.corners[a].position;
        if (Dot(d, d) < best)
        {
          best = Dot(d, d);
          b = candidate;
        }
      }
      CandidatePair p;
      p.a = a;
      p.b = b;
      p.state = PairState::Attract;
      p.axis = axis;
      p.delta = ranks.planes[axis][level + 1] - ranks.planes[axis][level];
      for (int k = 0; k < 3; ++k)
        if (k != axis && pc.corners[a].position[k] == pc.corners[b].position[k])
          p.alignedAxes |= 1 << k;
      pairs.push_back(p);
    }
  }
  return pairs;
}

} // namespace polycube
