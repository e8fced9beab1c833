#include "Alignment/PolycubeValidation.h"

#include "Common/Error.h"
#include "Polycube/PolycubeExtraction.h"
#include "Polycube/PolycubeSurface.h"

#define TETLIBRARY // TetGen reports errors by throwing an int instead of calling exit()
#include <tetgen.h>

#include <cmath>

namespace polycube
{

namespace
{

// The surface as TetGen's piecewise linear complex: one facet per triangle.
void FillTetGenInput(const SurfaceMesh& s, tetgenio& in)
{
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(s.points.size());
  in.pointlist = new REAL[3 * s.points.size()];
  for (size_t i = 0; i < s.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      in.pointlist[3 * i + k] = s.points[i][k];
  in.numberoffacets = static_cast<int>(s.polygons.size());
  in.facetlist = new tetgenio::facet[s.polygons.size()];
  for (size_t f = 0; f < s.polygons.size(); ++f)
  {
    tetgenio::facet& facet = in.facetlist[f];
    tetgenio::init(&facet);
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&facet.polygonlist[0]);
    facet.polygonlist[0].numberofvertices = 3;
    facet.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
      facet.polygonlist[0].vertexlist[k] = s.polygons[f][k];
  }
}

// Returns "" or what TetGen found wrong. The surface has passed the exact self-intersection test
// (FindSelfIntersection, in ExtractPolycube) by then, so TetGen's own detection ("d", most of its time) is
// not run again: it tetrahedralizes the complex as given and the tetrahedra must fill the enclosed volume.
std::string CheckWithTetGen(const SurfaceMesh& s, ValidationResult& r)
{
  try
  {
    tetgenio in, out;
    FillTetGenInput(s, in);
    char mesh[] = "pYQ"; // tetrahedralize the piecewise linear complex, keep the surface as given
    tetrahedralize(mesh, &in, &out);
    r.tetrahedra = out.numberoftetrahedra;
    long double volume = 0.0;
    for (int t = 0; t < out.numberoftetrahedra; ++t)
    {
      const int* v = out.tetrahedronlist + 4 * t;
      const REAL* p0 = out.pointlist + 3 * v[0];
      Vec3 a{ out.pointlist[3 * v[1]] - p0[0], out.pointlist[3 * v[1] + 1] - p0[1], out.pointlist[3 * v[1] + 2] - p0[2] };
      Vec3 b{ out.pointlist[3 * v[2]] - p0[0], out.pointlist[3 * v[2] + 1] - p0[1], out.pointlist[3 * v[2] + 2] - p0[2] };
      Vec3 c{ out.pointlist[3 * v[3]] - p0[0], out.pointlist[3 * v[3] + 1] - p0[1], out.pointlist[3 * v[3] + 2] - p0[2] };
      volume += std::abs(Dot(a, Cross(b, c))) / 6.0;
    }
    r.tetrahedraVolume = static_cast<double>(volume);
  }
  catch (int code)
  {
    return Message("TetGen could not tetrahedralize the interior (error ", code, ")");
  }
  if (r.tetrahedra == 0)
    return "TetGen produced no tetrahedra";
  if (std::abs(r.tetrahedraVolume - r.surfaceVolume) > 1e-9 * std::max(1.0, std::abs(r.surfaceVolume)))
    return Message("TetGen's tetrahedra volume ", r.tetrahedraVolume, " differs from the enclosed volume ", r.surfaceVolume);
  return "";
}

} // namespace

ValidationResult ValidatePolycube(const Polycube& candidate, const Polycube& reference, bool useTetGen)
{
  ValidationResult r;
  SurfaceMesh surface;
  try
  {
    surface = PolycubeSurface(candidate);
  }
  catch (const InputError& e)
  {
    r.failedCheck = std::string("closed surface: ") + e.what();
    return r;
  }
  r.surfaceVolume = SignedVolume(surface);
  if (!(r.surfaceVolume > 0))
  {
    r.failedCheck = Message("orientation: the enclosed volume is ", r.surfaceVolume);
    return r;
  }
  try
  {
    const ExtractionResult e = ExtractPolycube(surface, ExtractionOptions());
    const Polycube& p = e.polycube;
    if (p.corners.size() != reference.corners.size() || p.edges.size() != reference.edges.size() ||
      p.faces.size() != reference.faces.size() || p.genus != reference.genus)
    {
      r.failedCheck = Message("combinatorics: ", p.corners.size(), " corners, ", p.edges.size(), " edges, ",
        p.faces.size(), " faces, genus ", p.genus, " instead of ", reference.corners.size(), ", ",
        reference.edges.size(), ", ", reference.faces.size(), ", ", reference.genus);
      return r;
    }
  }
  catch (const InputError& e)
  {
    r.failedCheck = std::string("polycube: ") + e.what();
    return r;
  }
  if (useTetGen)
  {
    r.failedCheck = CheckWithTetGen(surface, r);
    if (!r.failedCheck.empty())
      return r;
  }
  r.valid = true;
  return r;
}

} // namespace polycube
