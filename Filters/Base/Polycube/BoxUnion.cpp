#include "Polycube/BoxUnion.h"

#include "Common/Error.h"
#include "Common/Random.h"
#include "Polycube/VoxelPolycube.h"

#include <algorithm>
#include <cmath>

namespace polycube
{

namespace
{

// Lattice lines: intervals of one cell mostly, 1% of a cell (thin slabs) or 0.4 to 2 cells otherwise.
std::vector<double> LatticeLines(int cells, double thinSlabs, SplitMix64& rng)
{
  std::vector<double> lines{ 0.0 };
  for (int i = 0; i < cells; ++i)
  {
    const double r = rng.Uniform();
    const double length = r < thinSlabs ? 0.01 : (r < 0.6 ? 1.0 : 0.4 + 1.6 * rng.Uniform());
    lines.push_back(lines.back() + length);
  }
  return lines;
}

void Fill(VoxelGrid& g, const int lo[3], const int hi[3], uint8_t value)
{
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j)
      for (int i = lo[0]; i < hi[0]; ++i)
        g.filled[g.Index(i, j, k)] = value;
}

// A box; or (one time in three) a ring, a box with a hole through it (a handle).
void AddBox(VoxelGrid& g, SplitMix64& rng)
{
  int lo[3], hi[3];
  const bool ring = rng.Uniform() < 1.0 / 3.0;
  const int through = rng.Between(0, 2);
  for (int a = 0; a < 3; ++a)
  {
    const int n = g.Size(a);
    const int minimum = ring && a != through ? std::min(n, 3) : 1;
    const int length = rng.Between(minimum, std::max(minimum, ring && a == through ? std::max(1, n / 3) : (2 * n) / 3));
    lo[a] = rng.Between(0, n - length);
    hi[a] = lo[a] + length;
  }
  Fill(g, lo, hi, 1);
  if (!ring)
    return;
  int holeLo[3], holeHi[3];
  for (int a = 0; a < 3; ++a)
  {
    if (a == through)
    {
      holeLo[a] = lo[a];
      holeHi[a] = hi[a];
      continue;
    }
    holeLo[a] = rng.Between(lo[a] + 1, hi[a] - 2);
    holeHi[a] = rng.Between(holeLo[a] + 1, hi[a] - 1);
  }
  Fill(g, holeLo, holeHi, 0);
}

int GenusOf(const SurfaceMesh& surface)
{
  return (2 - EulerCharacteristic(surface)) / 2;
}

} // namespace

SurfaceMesh MakeBoxUnion(const BoxUnionOptions& o, BoxUnionReport* report)
{
  CheckParameter("BoxUnion cells", o.cells, BoxUnionRange::cells);
  CheckParameter("BoxUnion boxes", o.boxes, BoxUnionRange::boxes);
  CheckParameter("BoxUnion genus", o.genus, BoxUnionRange::genus);
  CheckParameter("BoxUnion thin slab probability", o.thinSlabs, BoxUnionRange::thinSlabs);
  CheckParameter("BoxUnion plane jitter", o.planeJitter, BoxUnionRange::planeJitter);
  BoxUnionReport local;
  BoxUnionReport& rep = report ? *report : local;
  for (uint64_t attempt = 0; attempt < 1000; ++attempt)
  {
    const uint64_t seed = o.seed + attempt;
    SplitMix64 rng{ seed * 0x9E3779B97F4A7C15ULL + 12345 };
    VoxelGrid g;
    for (int a = 0; a < 3; ++a)
      g.lines[a] = LatticeLines(o.cells, o.thinSlabs, rng);
    g.filled.assign(static_cast<size_t>(o.cells) * o.cells * o.cells, 0);
    for (int b = 0; b < o.boxes; ++b)
      AddBox(g, rng);
    VoxelReport voxels;
    RepairVoxels(g, &voxels);
    SurfaceMesh surface = VoxelBoundary(g, false);
    const int genus = GenusOf(surface);
    if (o.genus >= 0 && genus != o.genus)
      continue;
    rep.genus = genus;
    rep.seed = seed;
    rep.solidCells = voxels.solidVoxels;
    // Each face plane moves by at most planeJitter of the smaller lattice interval beside it, so planes keep
    // their order (thin slabs stay thin, not inverted).
    rep.jitterPlanes = o.planeJitter > 0 ? JitterFacePlanes(surface, NeighbouringIntervalBound(g, o.planeJitter), seed) : 0;
    if (o.triangulate)
    {
      SurfaceMesh triangles;
      triangles.points = surface.points;
      for (const auto& q : surface.polygons)
      {
        triangles.polygons.push_back({ q[0], q[1], q[2] });
        triangles.polygons.push_back({ q[0], q[2], q[3] });
      }
      return triangles;
    }
    return surface;
  }
  throw InputError(Message("no box union of genus ", o.genus, " among 1000 seeds from ", o.seed,
    " with these options: allow more boxes (or cells)"));
}

} // namespace polycube
