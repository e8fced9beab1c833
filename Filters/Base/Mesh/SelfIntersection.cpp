#include "Mesh/SelfIntersection.h"

#include "Common/Error.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <iterator>
#include <vector>

namespace polycube
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Face = Mesh::Face_index;

// Keeps each triangle's source cell through CGAL's triangulation of the polygon cells.
struct KeepSourceCell : public CGAL::Polygon_mesh_processing::Triangulate_faces::Default_visitor<Mesh>
{
  Mesh::Property_map<Face, int>* cell = nullptr;
  int current = -1;
  void before_subface_creations(Face split) { this->current = (*this->cell)[split]; }
  void after_subface_created(Face created) { (*this->cell)[created] = this->current; }
};
} // namespace

std::optional<std::pair<int, int>> FindSelfIntersection(const SurfaceMesh& surface)
{
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(surface.points.size());
  for (const Vec3& p : surface.points)
    vertices.push_back(mesh.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  auto cell = mesh.add_property_map<Face, int>("f:cell", -1).first;
  for (size_t c = 0; c < surface.polygons.size(); ++c)
  {
    std::vector<Mesh::Vertex_index> ring;
    for (int p : surface.polygons[c])
      ring.push_back(vertices[p]);
    const Face f = mesh.add_face(ring);
    if (f == Mesh::null_face())
      throw InputError(Message("cell ", c, " cannot be added to a manifold surface (internal check)"));
    cell[f] = static_cast<int>(c);
  }
  KeepSourceCell visitor;
  visitor.cell = &cell;
  if (!CGAL::Polygon_mesh_processing::triangulate_faces(mesh, CGAL::parameters::visitor(visitor)))
    throw InputError("a polygon cell of the surface could not be triangulated (it crosses itself)");
  std::vector<std::pair<Face, Face>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(faces(mesh), mesh, std::back_inserter(pairs));
  if (pairs.empty())
    return std::nullopt;
  std::vector<std::pair<int, int>> cells;
  for (const auto& [a, b] : pairs)
    cells.emplace_back(std::min(cell[a], cell[b]), std::max(cell[a], cell[b]));
  return *std::min_element(cells.begin(), cells.end());
}

} // namespace polycube
