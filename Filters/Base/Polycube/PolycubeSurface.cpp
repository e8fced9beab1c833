#include "Polycube/PolycubeSurface.h"

#include "Common/Error.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <list>
#include <vector>

namespace polycube
{

namespace
{

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
struct FaceInfo
{
  int nesting = -1; // depth in the loops: odd inside the face
};
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel,
  CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

// Nesting depth of every triangle: flood from the infinite face, one more across each constrained edge
// (CGAL's "polygon with holes" recipe).
void MarkNesting(CDT& cdt)
{
  std::list<CDT::Face_handle> queue{ cdt.infinite_face() };
  cdt.infinite_face()->info().nesting = 0;
  std::list<CDT::Edge> border;
  auto flood = [&](CDT::Face_handle start, int level) {
    std::list<CDT::Face_handle> q{ start };
    while (!q.empty())
    {
      CDT::Face_handle f = q.front();
      q.pop_front();
      for (int i = 0; i < 3; ++i)
      {
        CDT::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1)
          continue;
        if (cdt.is_constrained(CDT::Edge(f, i)))
          border.push_back(CDT::Edge(f, i));
        else
        {
          n->info().nesting = level;
          q.push_back(n);
        }
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty())
  {
    const CDT::Edge e = border.front();
    border.pop_front();
    CDT::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting == -1)
    {
      n->info().nesting = e.first->info().nesting + 1;
      flood(n, n->info().nesting);
    }
  }
}

} // namespace

SurfaceMesh PolycubeSurface(const Polycube& pc, std::vector<int>* triangleFace)
{
  if (triangleFace)
    triangleFace->clear();
  SurfaceMesh surface;
  for (const auto& c : pc.corners)
    surface.points.push_back(c.position);
  for (size_t f = 0; f < pc.faces.size(); ++f)
  {
    const PolycubeFace& face = pc.faces[f];
    const int n = LabelAxis(face.label), u = (n + 1) % 3, w = (n + 2) % 3;
    if (face.loops.empty())
      throw InputError(Message("face ", f, " has no boundary loop"));
    const double plane = pc.corners[face.loops[0][0]].position[n];
    CDT cdt;
    for (const auto& loop : face.loops)
    {
      std::vector<CDT::Vertex_handle> vertices;
      for (int c : loop)
      {
        const Vec3& p = pc.corners[c].position;
        if (p[n] != plane)
          throw InputError(Message("face ", f, ": corner ", c, " is not on the face's plane"));
        CDT::Vertex_handle v = cdt.insert(Kernel::Point_2(p[u], p[w]));
        v->info() = c + 1; // 0: a point CGAL made where constraints cross (then the loops are not simple)
        vertices.push_back(v);
      }
      for (size_t i = 0; i < vertices.size(); ++i)
        cdt.insert_constraint(vertices[i], vertices[(i + 1) % vertices.size()]);
    }
    // A corner may be on a face's loops twice (a loop touching itself or a hole at that corner); any other
    // point where the loops meet, or two corners at one point, means the face is not a polygon with holes.
    std::vector<int> distinct;
    for (const auto& loop : face.loops)
      distinct.insert(distinct.end(), loop.begin(), loop.end());
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (cdt.number_of_vertices() != distinct.size())
      throw InputError(Message("face ", f, ": its loops cross each other or two of its corners are at one point (",
        cdt.number_of_vertices(), " points for ", distinct.size(), " corners)"));
    MarkNesting(cdt);
    for (auto it = cdt.finite_faces_begin(); it != cdt.finite_faces_end(); ++it)
    {
      if (it->info().nesting % 2 != 1)
        continue;
      std::vector<int> tri{ it->vertex(0)->info() - 1, it->vertex(1)->info() - 1, it->vertex(2)->info() - 1 };
      if (tri[0] < 0 || tri[1] < 0 || tri[2] < 0)
        throw InputError(Message("face ", f, ": its loops cross each other"));
      if (LabelSign(face.label) < 0)
        std::swap(tri[1], tri[2]);
      surface.polygons.push_back(std::move(tri));
      if (triangleFace)
        triangleFace->push_back(static_cast<int>(f));
    }
  }
  return surface;
}

double PolycubeDiagonal(const Polycube& pc)
{
  std::vector<Vec3> points;
  for (const auto& c : pc.corners)
    points.push_back(c.position);
  return ComputeBounds(points).Diagonal();
}

HausdorffResult PolycubeHausdorffDistance(const Polycube& a, const Polycube& b, double relativeErrorBound)
{
  return SymmetricHausdorffDistance(PolycubeSurface(a), PolycubeSurface(b), relativeErrorBound * PolycubeDiagonal(a));
}

} // namespace polycube
