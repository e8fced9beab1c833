// The labeling repairs' other rules on real parts, each where the first rule runs out (MAMBO parts, Apache
// 2.0, and Keenan Crane's blub, CC0: Testing/Data/Meshes/README.md).
#include "Map/ChartLabeling.h"
#include "Map/ChartLayout.h"
#include "Map/LabelingRepair.h"
#include "Map/PolycubeDeformation.h"
#include "Map/PolycubeMap.h"

#include "Common/Error.h"
#include "Mesh/SurfaceIO.h"
#include "Mesh/SurfaceMesh.h"
#include "Polycube/PolycubeExtraction.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

using namespace polycube;

namespace
{
SurfaceMesh TestMesh(const std::string& name)
{
  return CleanSurface(ReadOFF(std::string(POLYCUBE_MESH_DIR) + "/" + name), 0.0, nullptr);
}

// The map at the default options: one of its repairs says `repair`, no flip, a polycube of genus 0.
void ExpectAPolycubeAtTheDefaultCompactness(const SurfaceMesh& mesh, const std::string& repair)
{
  PolycubeMapResult map;
  ASSERT_NO_THROW(map = MapToPolycube(mesh, PolycubeMapOptions()));
  EXPECT_EQ(map.compactness, LabelingOptions().compactness);
  EXPECT_TRUE(std::any_of(map.repairs.begin(), map.repairs.end(),
    [&](const std::string& r) { return r.find(repair) != std::string::npos; }))
    << repair;
  EXPECT_EQ(FlippedTriangles(map.polycube, map.label).size(), 0u);
  EXPECT_EQ(ExtractPolycube(map.polycube, ExtractionOptions()).polycube.genus, 0);
}
} // namespace

TEST(LabelingRepair, B30sPlatesArePartedByStripsThreeRingsWide)
{
  // A MAMBO part whose thin plates put opposite charts side by side: the first rule runs out of repairs
  // (opposite charts still meet); side strips of kStripRings rings part them and the map is a polycube.
  const SurfaceMesh mesh = TestMesh("B30.off");
  const EdgeAdjacency adjacency = CheckClosedManifold(mesh);
  const ChartLabeling start = LabelCharts(mesh, adjacency, LabelingOptions());
  const RepairedLabeling first = RepairLabeling(mesh, adjacency, LabelingOptions(), start);
  ASSERT_FALSE(first.remaining.empty());
  EXPECT_EQ(first.remaining.front().kind, LabelingDefectKind::OppositeNeighbours);
  const RepairedLabeling strips =
    RepairLabeling(mesh, adjacency, LabelingOptions(), start, kDefaultRepairRounds, RepairStrategy{ true, false });
  EXPECT_TRUE(strips.remaining.empty()) << strips.remaining.front().what;
  EXPECT_TRUE(std::any_of(strips.repairs.begin(), strips.repairs.end(),
    [](const LabelingRepair& r) { return r.why.find("a strip of a side label") != std::string::npos; }));
}

#ifndef POLYCUBE_SANITIZED_BUILD // four repair rules' labelings and a map: the main suite's
TEST(LabelingRepair, B30MapsWithTheValidLabelingOfLeastEnergy)
{
  // With turn caps (the map's first rules), B30's side strips are valid only once most of the part is labelled
  // against its normals (6 charts: a box, area distortion 88.9 mean); its corner caps' labeling is valid too,
  // and near the cut (14 charts). The map deforms the valid labelings by their energy, the least first.
  const SurfaceMesh mesh = TestMesh("B30.off");
  const EdgeAdjacency adjacency = CheckClosedManifold(mesh);
  const ChartLabeling start = LabelCharts(mesh, adjacency, LabelingOptions());
  const RepairedLabeling strips = RepairLabeling(mesh, adjacency, LabelingOptions(), start, kDefaultRepairRounds,
    RepairStrategy{ true, false, false, true });
  const RepairedLabeling caps = RepairLabeling(mesh, adjacency, LabelingOptions(), start, kDefaultRepairRounds,
    RepairStrategy{ false, true, false, true });
  ASSERT_TRUE(strips.remaining.empty()) << strips.remaining.front().what;
  ASSERT_TRUE(caps.remaining.empty()) << caps.remaining.front().what;
  EXPECT_LT(caps.labeling.energy, 0.5 * strips.labeling.energy);
  EXPECT_GT(caps.charts.label.size(), strips.charts.label.size());

  PolycubeMapResult map;
  ASSERT_NO_THROW(map = MapToPolycube(mesh, PolycubeMapOptions()));
  EXPECT_EQ(map.compactness, LabelingOptions().compactness);
  EXPECT_EQ(map.charts, static_cast<int>(caps.charts.label.size()));
  const auto says = [&](const std::string& what) {
    return std::any_of(map.repairs.begin(), map.repairs.end(),
      [&](const std::string& r) { return r.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(says("capped by a chart of the third axis"));
  EXPECT_FALSE(says("a strip of a side label"));
  EXPECT_LT(map.distortion.areaMean, 2.0); // the strips': 88.9
  EXPECT_EQ(FlippedTriangles(map.polycube, map.label).size(), 0u);
  EXPECT_EQ(ExtractPolycube(map.polycube, ExtractionOptions()).polycube.genus, 0);
}
#endif

#ifndef POLYCUBE_SANITIZED_BUILD // 14,208 triangles, every repair rule at least once: the main suite's
TEST(LabelingRepair, BlubsFinsLoseTheirLabelsNearTheirRimsOnly)
{
  // A fish whose thin fins and tail put +x and -x side by side: the first rule blames the whole -x side of
  // the body (the smaller of the two) and strips it of its label, and so on until no label is left; side
  // strips and caps do no better. Forbidding the label only within a tenth of the diagonal of the rim, the
  // labeling is valid and the map a polycube, at the default Compactness.
  const SurfaceMesh mesh = TestMesh("blub.off");
  const EdgeAdjacency adjacency = CheckClosedManifold(mesh);
  const ChartLabeling start = LabelCharts(mesh, adjacency, LabelingOptions());
  for (const RepairStrategy strategy : { RepairStrategy{}, RepairStrategy{ true, false },
         RepairStrategy{ false, true }, RepairStrategy{ true, true } })
    EXPECT_FALSE(
      RepairLabeling(mesh, adjacency, LabelingOptions(), start, kDefaultRepairRounds, strategy).remaining.empty());
  const RepairedLabeling near = RepairLabeling(mesh, adjacency, LabelingOptions(), start, kDefaultRepairRounds,
    RepairStrategy{ false, false, true });
  EXPECT_TRUE(near.remaining.empty()) << near.remaining.front().what;
  ExpectAPolycubeAtTheDefaultCompactness(mesh, "; near it only");
}
#endif

#ifndef POLYCUBE_SANITIZED_BUILD // 18,944 triangles and a map at five Compactness values
TEST(LabelingRepair, B38sRibsAreCappedAtTheirTopsNotRelabelledWhole)
{
  // A MAMBO part: a cylinder on a base with four triangular ribs. The two sides of each rib along one axis have
  // two segments: the base, and one chart that runs along the rib's slanted edge and back down its root (the
  // slanted face and the cylinder have one label). The first rule takes the sides' label away and the part
  // becomes a box; a turn cap at each rib's top, where that segment turns, gives the sides four segments.
  const SurfaceMesh mesh = TestMesh("B38.off");
  const EdgeAdjacency adjacency = CheckClosedManifold(mesh);
  const ChartLabeling start = LabelCharts(mesh, adjacency, LabelingOptions());
  int fewSegments = 0;
  for (const LabelingDefect& d : CheckCharts(mesh, ComputeCharts(mesh, adjacency, start.label)))
  {
    EXPECT_NE(d.kind, LabelingDefectKind::OppositeNeighbours) << d.what;
    EXPECT_NE(d.kind, LabelingDefectKind::BadCorner) << d.what;
    fewSegments += d.kind == LabelingDefectKind::TooFewSegments;
  }
  EXPECT_EQ(fewSegments, 4); // the four sides (turning boundaries are the deformation's to straighten)

  const RepairedLabeling whole = RepairLabeling(mesh, adjacency, LabelingOptions(), start);
  EXPECT_TRUE(whole.remaining.empty());
  EXPECT_EQ(whole.charts.label.size(), 6u); // a box
  EXPECT_EQ(whole.turnCaps, 0);

  const RepairedLabeling capped = RepairLabeling(mesh, adjacency, LabelingOptions(), start, kDefaultRepairRounds,
    RepairStrategy{ false, false, false, true });
  EXPECT_TRUE(capped.remaining.empty()) << capped.remaining.front().what;
  EXPECT_EQ(capped.turnCaps, 4);
  // The first cut's 10 charts, 4 caps, and 4 more: the caps part each of the two charts that ran round the
  // ribs (slanted faces and cylinder in one) into three.
  EXPECT_EQ(capped.charts.label.size(), 18u);
  // Every repair was a cap: no chart lost its label.
  for (const LabelingRepair& r : capped.repairs)
    EXPECT_TRUE(r.cap) << r.why;

  // The map takes the caps (at a Compactness where they deform) over the box, and it is far less distorted.
  PolycubeMapResult map;
  ASSERT_NO_THROW(map = MapToPolycube(mesh, PolycubeMapOptions()));
  EXPECT_GT(map.charts, 6);
  EXPECT_TRUE(std::any_of(map.repairs.begin(), map.repairs.end(),
    [](const std::string& r) { return r.find("capped where a segment turns") != std::string::npos; }));
  EXPECT_LT(map.distortion.areaMean, 5.0); // the box's: 368
  EXPECT_EQ(FlippedTriangles(map.polycube, map.label).size(), 0u);
  EXPECT_EQ(ExtractPolycube(map.polycube, ExtractionOptions()).polycube.genus, 0);
}
#endif
