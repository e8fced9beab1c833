// Properties of the layout count on generated box-union polycubes (genus 0-3, uneven lattices, thin slabs,
// extra vertices, plane jitter): one plane, one coordinate, bit for bit, after extraction and on the grid; the
// count on the corner planes equals the unit-grid quad mesh's patches of the rank-renumbered polycube; empty
// planes inserted, scaling, translating and grid spacings change nothing.
#include "Common/Error.h"
#include "Common/Random.h"
#include "Layout/BaseComplex.h"
#include "Polycube/PlaneRanks.h"
#include "Layout/QuadLayout.h"
#include "Layout/QuadMesh.h"
#include "Polycube/BoxUnion.h"
#include "Polycube/GridMapping.h"
#include "Polycube/PolycubeExtraction.h"

#include "Mesh/SurfaceIO.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>


using namespace polycube;

namespace
{

// Under the sanitizers everything runs about 30 times slower: a fixed sample of the same cases.
#ifdef POLYCUBE_SANITIZED_BUILD
constexpr int kCases = 120;
#else
constexpr int kCases = 1200;
#endif

BoxUnionOptions CaseOptions(int i)
{
  BoxUnionOptions o;
  const bool anyGenus = i % 7 >= 4;
  o.cells = anyGenus ? 3 + i % 6 : 5 + i % 4;
  o.boxes = anyGenus ? 2 + (i / 7) % 8 : 5 + (i / 4) % 4;
  o.genus = anyGenus ? -1 : i % 4;
  o.planeJitter = (i % 11 == 0) ? 0.0 : 0.2;
  o.triangulate = i % 2 == 0;
  o.seed = 1 + 1000 * static_cast<uint64_t>(i);
  return o;
}

// Every corner of every face has the face's coordinate on its axis, bit for bit.
void ExpectExactPlanes(const Polycube& pc, const std::string& where)
{
  for (size_t f = 0; f < pc.faces.size(); ++f)
  {
    const int axis = LabelAxis(pc.faces[f].label);
    for (const auto& loop : pc.faces[f].loops)
      for (int c : loop)
        ASSERT_EQ(pc.corners[c].position[axis], pc.faces[f].coordinate)
          << where << ": face " << f << " corner " << c;
  }
}

int QuadPatches(const Polycube& integerPolycube)
{
  const QuadLayout layout = ComputeQuadLayout(BuildQuadMesh(integerPolycube, GridMode::UnitGrid));
  EXPECT_EQ(layout.nonRectangularPatches, 0);
  return layout.numberOfPatches;
}

// The ranked polycube with empty planes inserted: rank r of each axis goes to a position with random gaps.
Polycube Stretched(const Polycube& ranked, SplitMix64& rng)
{
  Polycube out = ranked;
  for (int a = 0; a < 3; ++a)
  {
    int top = 0;
    for (const auto& c : ranked.corners)
      top = std::max(top, static_cast<int>(c.position[a]));
    std::vector<double> position(top + 1, 0.0);
    for (int r = 1; r <= top; ++r)
      position[r] = position[r - 1] + rng.Between(1, 3);
    for (auto& c : out.corners)
      c.position[a] = position[static_cast<int>(c.position[a])];
  }
  for (auto& f : out.faces)
    f.coordinate = out.corners[f.loops[0][0]].position[LabelAxis(f.label)];
  return out;
}

} // namespace

TEST(LayoutProperties, BoxUnionsAreGeneratedWithTheAskedGenus)
{
  for (int genus = 0; genus <= 3; ++genus)
  {
    BoxUnionOptions o;
    o.genus = genus;
    o.boxes = 6;
    BoxUnionReport report;
    const ExtractionResult e = ExtractPolycube(MakeBoxUnion(o, &report), ExtractionOptions());
    EXPECT_EQ(e.polycube.genus, genus);
    EXPECT_EQ(report.genus, genus);
  }
  BoxUnionOptions bad;
  bad.planeJitter = 0.5;
  EXPECT_THROW(MakeBoxUnion(bad), InputError);
}

TEST(LayoutProperties, ExactPlanesAndOneCountOnEveryGrid)
{
  const double scales[] = { 1e-3, 0.37, 1.0, 7.3, 1e4 };
  int genusSeen[4] = { 0, 0, 0, 0 };
  long thinOrHoled = 0;
  for (int i = 0; i < kCases; ++i)
  {
    SCOPED_TRACE("case " + std::to_string(i));
    BoxUnionOptions options = CaseOptions(i);
    SurfaceMesh surface = MakeBoxUnion(options);
    const ExtractionResult e = ExtractPolycube(surface, ExtractionOptions());
    const Polycube& pc = e.polycube;
    ++genusSeen[std::min(pc.genus, 3)];
    for (const auto& f : pc.faces)
      thinOrHoled += f.loops.size() > 1 ? 1 : 0;
    ExpectExactPlanes(pc, "extracted");

    // The count on the corner planes is the unit grid's on the rank-renumbered polycube, and stays so
    // when empty planes are inserted.
    const int64_t patches = LayoutPatches(pc);
    const Polycube ranked = RankedPolycube(pc, RankPlanes(pc));
    ASSERT_EQ(patches, QuadPatches(ranked));
    SplitMix64 rng{ static_cast<uint64_t>(i) };
    ASSERT_EQ(patches, LayoutPatches(Stretched(ranked, rng)));
    ASSERT_EQ(patches, QuadPatches(Stretched(ranked, rng)));

    // Scaled, translated and put on a grid of a spacing that is no power of two: the same planes, the
    // same count, every plane still one coordinate.
    const double scale = scales[i % 5];
    const Vec3 shift{ 1000.0 * rng.Uniform() - 500.0, 3.7e3 * rng.Uniform(), -17.0 };
    for (auto& p : surface.points)
      p = scale * p + scale * shift;
    const ExtractionResult moved = ExtractPolycube(surface, ExtractionOptions());
    const GridMapping grid = MakeGridMapping(ComputeBounds(moved.surface.points), 0.0, 7 + i % 23);
    const Polycube onGrid = PolycubeInGridCoordinates(moved.polycube, grid);
    ExpectExactPlanes(onGrid, "on the grid");
    ASSERT_EQ(patches, LayoutPatches(moved.polycube));
    ASSERT_EQ(patches, LayoutPatches(onGrid));
  }
  // The sample has every genus and faces with holes.
  for (int g = 0; g < 4; ++g)
    EXPECT_GT(genusSeen[g], 0) << "genus " << g;
  EXPECT_GT(thinOrHoled, 0);
}

// Every Data polycube (the box unions among them): exact planes, and the count equals the unit-grid quad
// mesh's patches of the rank-renumbered polycube.
TEST(LayoutProperties, DataPolycubes)
{
  const int files = polycube::testing::ForEachDataFile([&](const std::string& name, const std::string& path) {
    const ExtractionResult e = ExtractPolycube(ReadSurface(path), ExtractionOptions());
    ExpectExactPlanes(e.polycube, "extracted");
    const GridMapping grid = MakeGridMapping(ComputeBounds(e.surface.points), 0.0, GridOptions().resolution);
    ExpectExactPlanes(PolycubeInGridCoordinates(e.polycube, grid), "on the grid");
    EXPECT_EQ(LayoutPatches(e.polycube), QuadPatches(RankedPolycube(e.polycube, RankPlanes(e.polycube))));
  });
  EXPECT_GE(files, 20);
}
