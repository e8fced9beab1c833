// libFuzzer harness: PolycubeExtract's core on raw surface data, then what the next filters compute from a
// polycube it accepts (Voronoi pairs, dummy edges, the corner-plane quad layout, the hex blocks).
//
// The first byte picks how the rest is read: 0 as OFF text, 1 as OBJ text, otherwise as a compact binary
// surface (points on a small integer lattice, so that axis-aligned faces are common and the fuzzer gets
// past the first checks; see DecodeBinarySurface). polycube::InputError is the documented answer to bad
// input; any other exception, a crash or a sanitizer report is a finding.
#include "Candidates/CandidatePairs.h"
#include "Candidates/DummyEdges.h"
#include "Common/Error.h"
#include "Polycube/GridMapping.h"
#include "Polycube/PolycubeExtraction.h"
#include "Layout/BaseComplex.h"
#include "Layout/HexBaseComplex.h"
#include "Layout/QuadLayout.h"
#include "Layout/QuadMesh.h"
#include "Mesh/SurfaceIO.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace
{

// Byte 0: number of points (1..64); then 3 bytes per point (coordinates -8..7 from the low nibble, or a
// NaN/inf/large value when the high nibble is 0xF); then polygons: a byte of size (3..6) and its point
// bytes (mod the point count), until the data ends.
polycube::SurfaceMesh DecodeBinarySurface(const uint8_t* data, size_t size)
{
  polycube::SurfaceMesh mesh;
  if (size == 0)
    return mesh;
  const int points = 1 + data[0] % 64;
  size_t at = 1;
  for (int p = 0; p < points && at + 3 <= size; ++p, at += 3)
  {
    polycube::Vec3 v;
    for (int k = 0; k < 3; ++k)
    {
      const uint8_t b = data[at + k];
      if ((b >> 4) == 0xF)
      {
        const double specials[] = { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(), 1e300, -1e300, 1e-300, 0.5, 1e9 };
        v[k] = specials[b % 8];
      }
      else
        v[k] = static_cast<double>(b & 0x0F) - 8.0;
    }
    mesh.points.push_back(v);
  }
  if (mesh.points.empty())
    return mesh;
  while (at < size)
  {
    const int n = 3 + data[at++] % 4;
    std::vector<int> polygon;
    for (int i = 0; i < n && at < size; ++i)
      polygon.push_back(data[at++] % static_cast<int>(mesh.points.size()));
    mesh.polygons.push_back(polygon);
  }
  return mesh;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  if (size == 0)
    return 0;
  try
  {
    polycube::SurfaceMesh mesh;
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    if (data[0] == 0)
      mesh = polycube::ParseOFF(text, "fuzz.off");
    else if (data[0] == 1)
      mesh = polycube::ParseOBJ(text, "fuzz.obj");
    else
      mesh = DecodeBinarySurface(data + 1, size - 1);
    const polycube::ExtractionResult r = polycube::ExtractPolycube(mesh, polycube::ExtractionOptions());
    const int resolution = 4 + data[0] % 29; // 4..32 cells
    const polycube::GridMapping grid =
      polycube::MakeGridMapping(polycube::ComputeBounds(r.surface.points), 0.0, resolution);
    const polycube::Polycube pc = polycube::PolycubeInGridCoordinates(r.polycube, grid);
    polycube::ComputeVoronoiPairs(pc);
    polycube::ComputeDummies(pc);
    // Oracle: the layout counted from the faces equals the patches of the corner-plane quad mesh.
    const int64_t patches = polycube::LayoutPatches(pc);
    if (patches != polycube::ComputeQuadLayout(polycube::BuildQuadMesh(pc, polycube::GridMode::CornerPlanes)).numberOfPatches)
      __builtin_trap();
    // And the hex blocks: every block a cuboid (a std::logic_error otherwise, which the fuzzer reports), the
    // same count on the graded grid as on the corner planes.
    if (polycube::HexBlocks(pc) !=
      polycube::ComputeHexBaseComplex(polycube::BuildHexLattice(pc, polycube::GridMode::Graded), false).numberOfBlocks)
      __builtin_trap();
  }
  catch (const polycube::InputError&)
  {
    // the documented answer to bad input
  }
  return 0;
}
