#include "Mesh/HausdorffDistance.h"

#include "Common/Error.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>

namespace polycube
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

Mesh ToCGAL(const SurfaceMesh& s, const char* which)
{
  if (s.polygons.empty())
    throw InputError(Message("the ", which, " surface is empty: no distance to measure"));
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  v.reserve(s.points.size());
  for (const Vec3& p : s.points)
    v.push_back(m.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  for (const auto& poly : s.polygons)
  {
    if (poly.size() != 3)
      throw InputError(Message("the ", which, " surface has a cell that is not a triangle"));
    if (m.add_face(v[poly[0]], v[poly[1]], v[poly[2]]) == Mesh::null_face())
      throw InputError(Message("the ", which, " surface is not an oriented 2-manifold"));
  }
  return m;
}
} // namespace

HausdorffResult SymmetricHausdorffDistance(const SurfaceMesh& a, const SurfaceMesh& b, double errorBound)
{
  if (!(errorBound > 0) || !std::isfinite(errorBound))
    throw InputError(Message("the Hausdorff distance's error bound must be positive; got ", errorBound));
  const Mesh ma = ToCGAL(a, "first"), mb = ToCGAL(b, "second");
  HausdorffResult r;
  r.errorBound = errorBound;
  // The realizing face pairs: CGAL writes the pair of the lower bound, then that of the upper bound.
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairsA, pairsB;
  namespace PMP = CGAL::Polygon_mesh_processing;
  r.estimate = PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(ma, mb, errorBound,
    CGAL::parameters::output_iterator(std::back_inserter(pairsA)),
    CGAL::parameters::output_iterator(std::back_inserter(pairsB)));
  auto store = [](const auto& pairs, int out[2]) {
    if (pairs.size() >= 2 && pairs[1].first != Mesh::null_face() && pairs[1].second != Mesh::null_face())
    {
      out[0] = static_cast<int>(pairs[1].first);
      out[1] = static_cast<int>(pairs[1].second);
    }
  };
  store(pairsA, r.fromA);
  store(pairsB, r.fromB);
  return r;
}

} // namespace polycube
