#include "Candidates/DummyEdges.h"

#include "Polycube/PolycubeGeometry.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace polycube
{

namespace
{

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

double FacePlane(const Polycube& pc, int f)
{
  return pc.corners[pc.faces[f].loops[0][0]].position[LabelAxis(pc.faces[f].label)];
}

// A ray from an edge end: returns false when the edge end has no extension to make.
struct Ray
{
  int corner, edge, axis, sign;
};

std::vector<Ray> Rays(const Polycube& pc)
{
  std::vector<Ray> rays;
  for (size_t e = 0; e < pc.edges.size(); ++e)
  {
    const PolycubeEdge& edge = pc.edges[e];
    const int a = edge.corners[0], b = edge.corners[1];
    const int forward = pc.corners[b].position[edge.axis] > pc.corners[a].position[edge.axis] ? 1 : -1;
    rays.push_back({ b, static_cast<int>(e), edge.axis, forward });  // past b, away from a
    rays.push_back({ a, static_cast<int>(e), edge.axis, -forward }); // past a, away from b
  }
  return rays;
}

// The polycube edge on face f's boundary through in-plane point (u, w), or -1.
int BoundaryEdge(const Polycube& pc, const std::map<std::pair<int, int>, int>& edgeOf, int f, double u0, double w0)
{
  const PolycubeFace& face = pc.faces[f];
  const int n = LabelAxis(face.label), u = (n + 1) % 3, w = (n + 2) % 3;
  for (const auto& loop : face.loops)
    for (size_t i = 0; i < loop.size(); ++i)
    {
      const int c0 = loop[i], c1 = loop[(i + 1) % loop.size()];
      const Vec3& a = pc.corners[c0].position;
      const Vec3& b = pc.corners[c1].position;
      const bool on = (a[u] == b[u] && a[u] == u0 && std::min(a[w], b[w]) <= w0 && w0 <= std::max(a[w], b[w])) ||
        (a[w] == b[w] && a[w] == w0 && std::min(a[u], b[u]) <= u0 && u0 <= std::max(a[u], b[u]));
      if (on)
      {
        const auto it = edgeOf.find({ std::min(c0, c1), std::max(c0, c1) });
        return it == edgeOf.end() ? -1 : it->second;
      }
    }
  return -1;
}

DummyVertex MakeDummy(const Polycube& pc, const std::map<std::pair<int, int>, int>& edgeOf, const Ray& ray, int face, double t)
{
  DummyVertex d;
  d.corner = ray.corner;
  d.edge = ray.edge;
  d.axis = ray.axis;
  d.sign = ray.sign;
  d.face = face;
  d.length = t;
  d.position = pc.corners[ray.corner].position;
  d.position[ray.axis] += ray.sign * t;
  const int n = ray.axis, u = (n + 1) % 3, w = (n + 2) % 3;
  d.onEdge = BoundaryEdge(pc, edgeOf, face, d.position[u], d.position[w]);
  return d;
}

std::map<std::pair<int, int>, int> EdgeIndex(const Polycube& pc)
{
  std::map<std::pair<int, int>, int> edgeOf;
  for (size_t e = 0; e < pc.edges.size(); ++e)
  {
    const int a = pc.edges[e].corners[0], b = pc.edges[e].corners[1];
    edgeOf[{ std::min(a, b), std::max(a, b) }] = static_cast<int>(e);
  }
  return edgeOf;
}

} // namespace

std::vector<DummyVertex> ComputeDummies(const Polycube& pc)
{
  // Each face as strips: for every band between consecutive corner coordinates along w, the inside
  // intervals along u (from the loop segments crossing the band's middle) -> rectangles -> two triangles.
  std::vector<Triangle> triangles;
  std::vector<int> triangleFace;
  for (size_t f = 0; f < pc.faces.size(); ++f)
  {
    const PolycubeFace& face = pc.faces[f];
    const int n = LabelAxis(face.label), u = (n + 1) % 3, w = (n + 2) % 3;
    const double plane = FacePlane(pc, static_cast<int>(f));
    std::vector<double> ws;
    for (const auto& loop : face.loops)
      for (int c : loop)
        ws.push_back(pc.corners[c].position[w]);
    std::sort(ws.begin(), ws.end());
    ws.erase(std::unique(ws.begin(), ws.end()), ws.end());
    for (size_t j = 0; j + 1 < ws.size(); ++j)
    {
      const double mid = 0.5 * (ws[j] + ws[j + 1]);
      std::vector<double> us;
      for (const auto& loop : face.loops)
        for (size_t i = 0; i < loop.size(); ++i)
        {
          const Vec3& a = pc.corners[loop[i]].position;
          const Vec3& b = pc.corners[loop[(i + 1) % loop.size()]].position;
          if (a[u] == b[u] && (a[w] < mid) != (b[w] < mid))
            us.push_back(a[u]);
        }
      std::sort(us.begin(), us.end());
      for (size_t k = 0; k + 1 < us.size(); k += 2)
      {
        auto point = [&](double pu, double pw) {
          Vec3 p;
          p[n] = plane;
          p[u] = pu;
          p[w] = pw;
          return Kernel::Point_3(p[0], p[1], p[2]);
        };
        const auto p00 = point(us[k], ws[j]), p10 = point(us[k + 1], ws[j]);
        const auto p11 = point(us[k + 1], ws[j + 1]), p01 = point(us[k], ws[j + 1]);
        triangles.emplace_back(p00, p10, p11);
        triangles.emplace_back(p00, p11, p01);
        triangleFace.push_back(static_cast<int>(f));
        triangleFace.push_back(static_cast<int>(f));
      }
    }
  }
  const auto edgeOf = EdgeIndex(pc);
  std::vector<DummyVertex> dummies;
  if (triangles.empty())
    return dummies;
  Tree tree(triangles.begin(), triangles.end());
  using Hit = Tree::Intersection_and_primitive_id<Kernel::Ray_3>::Type;
  std::vector<Hit> hits;
  for (const Ray& ray : Rays(pc))
  {
    const Vec3& s = pc.corners[ray.corner].position;
    Vec3 dir{ 0, 0, 0 };
    dir[ray.axis] = ray.sign;
    hits.clear();
    tree.all_intersections(Kernel::Ray_3(Kernel::Point_3(s[0], s[1], s[2]), Kernel::Vector_3(dir[0], dir[1], dir[2])),
      std::back_inserter(hits));
    int bestFace = -1;
    double bestT = 0;
    for (const Hit& hit : hits)
    {
      const int f = triangleFace[static_cast<size_t>(hit.second - triangles.begin())];
      if (LabelAxis(pc.faces[f].label) != ray.axis)
        continue; // a face parallel to the ray: not a hit
      const double t = ray.sign * (FacePlane(pc, f) - s[ray.axis]);
      if (t <= 0)
        continue; // the faces the ray starts on
      if (bestFace < 0 || t < bestT || (t == bestT && f < bestFace))
      {
        bestFace = f;
        bestT = t;
      }
    }
    if (bestFace >= 0)
      dummies.push_back(MakeDummy(pc, edgeOf, ray, bestFace, bestT));
  }
  return dummies;
}

std::vector<DummyVertex> ComputeDummiesBruteForce(const Polycube& pc)
{
  const auto edgeOf = EdgeIndex(pc);
  std::vector<DummyVertex> dummies;
  for (const Ray& ray : Rays(pc))
  {
    const Vec3& s = pc.corners[ray.corner].position;
    const int u = (ray.axis + 1) % 3, w = (ray.axis + 2) % 3;
    int bestFace = -1;
    double bestT = 0;
    for (size_t f = 0; f < pc.faces.size(); ++f)
    {
      if (LabelAxis(pc.faces[f].label) != ray.axis)
        continue;
      const double t = ray.sign * (FacePlane(pc, static_cast<int>(f)) - s[ray.axis]);
      if (t <= 0 || !FaceContains(pc, static_cast<int>(f), s[u], s[w]))
        continue;
      if (bestFace < 0 || t < bestT)
      {
        bestFace = static_cast<int>(f);
        bestT = t;
      }
    }
    if (bestFace >= 0)
      dummies.push_back(MakeDummy(pc, edgeOf, ray, bestFace, bestT));
  }
  return dummies;
}

} // namespace polycube
