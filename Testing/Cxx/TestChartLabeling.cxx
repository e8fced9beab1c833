// The first step of the polycube map (issue 25): the graph-cut chart labeling and the charts' local rules,
// on shapes whose charts are known (a subdivided box: its six faces; a sphere: six cap-like charts meeting at
// eight corners; a torus: a square ring) and on labelings made invalid by hand.
#include "Map/ChartLabeling.h"
#include "Map/ChartLayout.h"
#include "Map/LabelFlow.h"
#include "Map/LabelingRepair.h"
#include "Map/PolycubeDeformation.h"
#include "Map/PolycubeMap.h"
#include "Map/Untangle.h"

#include "Common/Error.h"
#include "Mesh/CellSplitting.h"
#include "Mesh/SurfaceMesh.h"
#include "Mesh/SurfaceIO.h"
#include "Polycube/PolycubeExtraction.h"

#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <utility>

using namespace polycube;

namespace
{
// The box [0, 1]^3 with each face cut into n x n squares, each split in two triangles; outward oriented.
SurfaceMesh SubdividedBox(int n)
{
  SurfaceMesh m;
  std::map<std::array<int, 3>, int> index;
  auto point = [&](std::array<int, 3> g) {
    auto it = index.find(g);
    if (it != index.end())
      return it->second;
    m.points.push_back({ g[0] / double(n), g[1] / double(n), g[2] / double(n) });
    return index[g] = static_cast<int>(m.points.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
          std::array<int, 3> q[4];
          const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
          for (int k = 0; k < 4; ++k)
          {
            q[k][axis] = side * n;
            q[k][u] = i + du[k];
            q[k][v] = j + dv[k];
          }
          int ids[4];
          for (int k = 0; k < 4; ++k)
            ids[k] = point(q[k]);
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
          if (side == 1)
          {
            m.polygons.push_back({ ids[0], ids[1], ids[2] });
            m.polygons.push_back({ ids[0], ids[2], ids[3] });
          }
          else
          {
            m.polygons.push_back({ ids[0], ids[2], ids[1] });
            m.polygons.push_back({ ids[0], ids[3], ids[2] });
          }
        }
    }
  return m;
}

// Every triangle cut into four at its edges' midpoints, `levels` times (the surface does not move).
void Subdivide(SurfaceMesh& m, int levels)
{
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = middle.find(key);
      if (it != middle.end())
        return it->second;
      m.points.push_back(0.5 * (m.points[a] + m.points[b]));
      return middle[key] = static_cast<int>(m.points.size()) - 1;
    };
    std::vector<std::vector<int>> next;
    for (const auto& f : m.polygons)
    {
      const int a = mid(f[0], f[1]), b = mid(f[1], f[2]), c = mid(f[2], f[0]);
      next.push_back({ f[0], a, c });
      next.push_back({ f[1], b, a });
      next.push_back({ f[2], c, b });
      next.push_back({ a, b, c });
    }
    m.polygons = std::move(next);
  }
}

// An icosahedron subdivided `levels` times, on the unit sphere.
SurfaceMesh Icosphere(int levels)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  SurfaceMesh m;
  m.points = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t }, { 0, -1, -t },
    { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  m.polygons = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 },
    { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 },
    { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  Subdivide(m, levels);
  for (auto& p : m.points)
    p = (1.0 / Norm(p)) * p;
  return m;
}

// A pyramid on the unit square, apex at height `height` above its centre, subdivided `levels` times: four
// sides that meet at one apex, a corner of four charts of two axes.
SurfaceMesh Pyramid(double height, int levels)
{
  SurfaceMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0.5, 0.5, height } };
  m.polygons = { { 0, 2, 1 }, { 0, 3, 2 }, { 0, 1, 4 }, { 1, 2, 4 }, { 2, 3, 4 }, { 3, 0, 4 } };
  Subdivide(m, levels);
  return m;
}

int NearestLabel(const SurfaceMesh& m, int t)
{
  const Vec3 n = PolygonAreaNormal(m, t);
  int best = 0;
  for (int l = 1; l < kChartLabels; ++l)
    if (Dot(n, LabelDirection(l)) > Dot(n, LabelDirection(best)))
      best = l;
  return best;
}

std::set<LabelingDefectKind> Kinds(const std::vector<LabelingDefect>& defects)
{
  std::set<LabelingDefectKind> kinds;
  for (const auto& d : defects)
    kinds.insert(d.kind);
  return kinds;
}
} // namespace

TEST(ChartLabeling, SubdividedBoxGetsItsSixFaces)
{
  const SurfaceMesh box = SubdividedBox(4);
  const EdgeAdjacency adjacency = CheckClosedManifold(box);
  const ChartLabeling labeling = LabelCharts(box, adjacency, LabelingOptions());
  for (size_t t = 0; t < box.polygons.size(); ++t)
    EXPECT_EQ(labeling.label[t], NearestLabel(box, static_cast<int>(t))) << t;
  // No fidelity cost at all: the energy is the boundaries' alone, each edge across a right angle.
  const LabelingCosts costs = ComputeLabelingCosts(box, adjacency, LabelingOptions());
  EXPECT_NEAR(labeling.energy, LabelingEnergy(costs, labeling.label), 1e-12);
  const Charts charts = ComputeCharts(box, adjacency, labeling.label);
  EXPECT_EQ(charts.label.size(), 6u);
  EXPECT_EQ(charts.corners.size(), 8u);
  EXPECT_EQ(charts.segments.size(), 12u); // the box's edges
  for (int c = 0; c < 6; ++c)
    EXPECT_EQ(charts.segmentsOfChart[c], 4) << c;
  EXPECT_TRUE(CheckCharts(box, charts).empty());
}

TEST(ChartLabeling, SphereIsSixChartsMeetingAtEightCorners)
{
  const SurfaceMesh sphere = Icosphere(3);
  const EdgeAdjacency adjacency = CheckClosedManifold(sphere);
  const ChartLabeling labeling = LabelCharts(sphere, adjacency, LabelingOptions());
  const Charts charts = ComputeCharts(sphere, adjacency, labeling.label);
  EXPECT_EQ(charts.label.size(), 6u);
  EXPECT_EQ(std::set<int>(charts.label.begin(), charts.label.end()).size(), 6u);
  EXPECT_EQ(charts.corners.size(), 8u);
  const auto defects = CheckCharts(sphere, charts);
  for (const auto& d : defects)
    ADD_FAILURE() << d.what;
}

TEST(ChartLabeling, TheCutNeverCostsMoreThanTheNearestAxes)
{
  // Compactness pays for the boundaries: the cut's energy is at most that of the nearest-axis labels (its
  // start), and with Compactness 0 the nearest-axis labels are the optimum itself.
  const SurfaceMesh sphere = Icosphere(2);
  const EdgeAdjacency adjacency = CheckClosedManifold(sphere);
  std::vector<int> nearest(sphere.polygons.size());
  for (size_t t = 0; t < nearest.size(); ++t)
    nearest[t] = NearestLabel(sphere, static_cast<int>(t));
  for (double compactness : { 0.0, 0.5, 2.0, 10.0 })
  {
    LabelingOptions options;
    options.compactness = compactness;
    const LabelingCosts costs = ComputeLabelingCosts(sphere, adjacency, options);
    const ChartLabeling labeling = LabelCharts(sphere, adjacency, options);
    EXPECT_NEAR(labeling.energy, LabelingEnergy(costs, labeling.label), 1e-9);
    EXPECT_LE(labeling.energy, LabelingEnergy(costs, nearest) + 1e-9) << compactness;
    if (compactness == 0.0)
      EXPECT_EQ(labeling.label, nearest);
  }
  // The same input gives the same labels.
  EXPECT_EQ(LabelCharts(sphere, adjacency, LabelingOptions()).label,
    LabelCharts(sphere, adjacency, LabelingOptions()).label);
}

TEST(ChartLabeling, ForbiddenLabelsAreNeverChosen)
{
  const SurfaceMesh box = SubdividedBox(3);
  const EdgeAdjacency adjacency = CheckClosedManifold(box);
  std::vector<std::array<bool, kChartLabels>> forbidden(box.polygons.size(), { false, false, false, false, false, false });
  for (size_t t = 0; t < box.polygons.size(); ++t)
    forbidden[t][0] = true; // no +X anywhere: the +X face takes another label
  const ChartLabeling labeling = LabelCharts(box, adjacency, LabelingOptions(), &forbidden);
  for (int l : labeling.label)
    EXPECT_NE(l, 0);
  for (auto& f : forbidden)
    f.fill(true);
  EXPECT_THROW(LabelCharts(box, adjacency, LabelingOptions(), &forbidden), InputError);
  LabelingOptions bad;
  bad.fidelity = 0.0;
  EXPECT_THROW(LabelCharts(box, adjacency, bad), InputError);
  bad.fidelity = 1.0;
  bad.compactness = -1.0;
  EXPECT_THROW(LabelCharts(box, adjacency, bad), InputError);
}

TEST(ChartLabeling, AWarmStartAtTheSolutionStaysThere)
{
  // Alpha expansion only ever lowers the energy: started from its own result, it returns that result.
  const SurfaceMesh sphere = Icosphere(3);
  const EdgeAdjacency adjacency = CheckClosedManifold(sphere);
  const ChartLabeling cold = LabelCharts(sphere, adjacency, LabelingOptions());
  const ChartLabeling warm = LabelCharts(sphere, adjacency, LabelingOptions(), nullptr, &cold.label);
  EXPECT_EQ(warm.label, cold.label);
  EXPECT_EQ(warm.energy, cold.energy);
}

TEST(ChartLabeling, ARepairsRecutNearItsBannedLabelsIsTheWholeMeshsCut)
{
  // A repair round re-cuts where its labels are banned (RelabelNearForbidden): the same labels as the whole
  // mesh's cut from the same start, on a patch of a chart and on a whole chart (the change then fills the
  // chart: the region grows until the change stays inside), no banned label chosen, the rest untouched.
  const SurfaceMesh sphere = Icosphere(4);
  const EdgeAdjacency adjacency = CheckClosedManifold(sphere);
  const LabelingOptions options;
  const LabelingCosts costs = ComputeLabelingCosts(sphere, adjacency, options);
  const ChartLabeling cut = LabelCharts(sphere, adjacency, options);
  for (const bool wholeChart : { false, true })
  {
    std::vector<std::array<bool, kChartLabels>> forbidden(sphere.polygons.size());
    for (auto& f : forbidden)
      f.fill(false);
    int banned = 0;
    for (size_t t = 0; t < sphere.polygons.size(); ++t)
    {
      const Vec3 centre = (1.0 / 3.0) * (sphere.points[sphere.polygons[t][0]] + sphere.points[sphere.polygons[t][1]] +
        sphere.points[sphere.polygons[t][2]]);
      if (cut.label[t] == 0 && (wholeChart || centre[0] > 0.95))
      {
        forbidden[t][0] = true;
        ++banned;
      }
    }
    ASSERT_GT(banned, 10);
    const ChartLabeling whole = LabelCharts(sphere, adjacency, options, &forbidden, &cut.label);
    const ChartLabeling near = RelabelNearForbidden(sphere, adjacency, options, forbidden, cut.label);
    EXPECT_EQ(near.label, whole.label) << (wholeChart ? "whole chart" : "patch");
    EXPECT_NEAR(near.energy, LabelingEnergy(costs, near.label), 1e-9);
    std::vector<int> start = cut.label; // where both cuts start: a banned label replaced by the cheapest other
    for (size_t t = 0; t < start.size(); ++t)
      if (forbidden[t][start[t]])
        for (int l = 0; l < kChartLabels; ++l)
          if (!forbidden[t][l] && (forbidden[t][start[t]] || costs.data[t][l] < costs.data[t][start[t]]))
            start[t] = l;
    EXPECT_LE(near.energy, LabelingEnergy(costs, start) + 1e-9);
    int changed = 0, farChanged = 0;
    for (size_t t = 0; t < sphere.polygons.size(); ++t)
    {
      EXPECT_FALSE(forbidden[t][near.label[t]]) << t;
      if (near.label[t] != cut.label[t])
      {
        ++changed;
        farChanged += sphere.points[sphere.polygons[t][0]][0] < 0; // the -X half: away from any ban
      }
    }
    EXPECT_GE(changed, banned);
    EXPECT_EQ(farChanged, 0);
  }
  // Nothing banned: the labels stay as they are.
  std::vector<std::array<bool, kChartLabels>> none(sphere.polygons.size());
  for (auto& f : none)
    f.fill(false);
  EXPECT_EQ(RelabelNearForbidden(sphere, adjacency, options, none, cut.label).label, cut.label);
}

TEST(ChartLayout, InvalidLabelingsNameTheirDefects)
{
  const SurfaceMesh box = SubdividedBox(4);
  const EdgeAdjacency adjacency = CheckClosedManifold(box);
  std::vector<int> labels(box.polygons.size());
  for (size_t t = 0; t < labels.size(); ++t)
    labels[t] = NearestLabel(box, static_cast<int>(t));
  // An island of -X in the middle of the +X face: opposite neighbours, and a chart with one segment.
  std::vector<int> island = labels;
  int middle = -1;
  for (size_t t = 0; t < box.polygons.size() && middle < 0; ++t)
  {
    Vec3 c{ 0, 0, 0 };
    for (int p : box.polygons[t])
      c = c + (1.0 / 3.0) * box.points[p];
    if (labels[t] == 0 && std::abs(c[1] - 0.5) < 0.2 && std::abs(c[2] - 0.5) < 0.2)
      middle = static_cast<int>(t);
  }
  ASSERT_GE(middle, 0);
  island[middle] = 1;
  auto defects = CheckCharts(box, ComputeCharts(box, adjacency, island));
  EXPECT_EQ(Kinds(defects), (std::set<LabelingDefectKind>{ LabelingDefectKind::OppositeNeighbours,
                              LabelingDefectKind::TooFewSegments }));
  // The +Z face labelled +X: a corner of -X, -Y and +X (two charts of one axis), and -X beside +X.
  std::vector<int> merged = labels;
  for (int& l : merged)
    if (l == 4)
      l = 0;
  defects = CheckCharts(box, ComputeCharts(box, adjacency, merged));
  const auto kinds = Kinds(defects);
  EXPECT_TRUE(kinds.count(LabelingDefectKind::BadCorner));
  EXPECT_TRUE(kinds.count(LabelingDefectKind::OppositeNeighbours));
  for (const auto& d : defects)
    EXPECT_FALSE(d.what.empty());
}

TEST(ChartLayout, ATurningBoundaryIsFoundWhereItTurns)
{
  // One segment between a +X and a +Y chart: it becomes a Z edge, so its z must not go back.
  SurfaceMesh points;
  points.points = { { 1, 1, 0 }, { 1, 1, 1 }, { 1, 0.9, 0.5 }, { 1, 1, 2 } };
  Charts charts;
  charts.label = { 0, 2 };
  charts.segmentsOfChart = { 4, 4 };
  charts.segments.push_back({ 0, 1, { 0, 1, 2, 3 } });
  auto defects = CheckCharts(points, charts);
  ASSERT_EQ(defects.size(), 1u);
  EXPECT_EQ(defects[0].kind, LabelingDefectKind::TurningBoundary);
  EXPECT_EQ(defects[0].vertex, 1);
  EXPECT_NE(defects[0].what.find("turns back along z at vertex 1"), std::string::npos) << defects[0].what;
  charts.segments[0].vertices = { 0, 2, 1, 3 }; // z 0, 0.5, 1, 2: monotone
  EXPECT_TRUE(CheckCharts(points, charts).empty());
}

TEST(PolycubeDeformation, ABoxIsItsOwnPolycube)
{
  const SurfaceMesh box = SubdividedBox(3);
  const EdgeAdjacency adjacency = CheckClosedManifold(box);
  const ChartLabeling labeling = LabelCharts(box, adjacency, LabelingOptions());
  const PolycubeDeformation map = DeformToPolycube(box, labeling.label);
  EXPECT_EQ(map.splitTriangles, 0);
  EXPECT_EQ(map.flipped, 0);
  ASSERT_EQ(map.polycube.points.size(), box.points.size());
  for (size_t p = 0; p < box.points.size(); ++p)
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(map.polycube.points[p][a], box.points[p][a], 1e-9);
  EXPECT_EQ(map.polycube.polygons, box.polygons);
}

TEST(PolycubeDeformation, ASphereBecomesABoxThatExtracts)
{
  // The graph cut's six charts, then the planes: every triangle exactly on its plane (bit for bit), none
  // flipped, and the result a polycube PolycubeExtract accepts: 6 faces, 8 corners, 12 edges, genus 0.
  const SurfaceMesh sphere = Icosphere(3);
  const EdgeAdjacency adjacency = CheckClosedManifold(sphere);
  const ChartLabeling labeling = LabelCharts(sphere, adjacency, LabelingOptions());
  const PolycubeDeformation map = DeformToPolycube(sphere, labeling.label);
  EXPECT_EQ(map.flipped, 0);
  EXPECT_EQ(map.model.polygons.size(), map.polycube.polygons.size());
  for (size_t t = 0; t < map.polycube.polygons.size(); ++t)
  {
    const int axis = LabelAxis(map.label[t]);
    const auto& tri = map.polycube.polygons[t];
    EXPECT_EQ(map.polycube.points[tri[0]][axis], map.polycube.points[tri[1]][axis]) << t;
    EXPECT_EQ(map.polycube.points[tri[0]][axis], map.polycube.points[tri[2]][axis]) << t;
  }
  const ExtractionResult extracted = ExtractPolycube(map.polycube, ExtractionOptions());
  EXPECT_EQ(extracted.polycube.faces.size(), 6u);
  EXPECT_EQ(extracted.polycube.corners.size(), 8u);
  EXPECT_EQ(extracted.polycube.edges.size(), 12u);
  EXPECT_EQ(extracted.polycube.genus, 0);
  // The same points and triangles: vertex i of the polycube is vertex i of the model.
  EXPECT_EQ(map.model.points.size(), map.polycube.points.size());
}

TEST(PolycubeDeformation, FlippedTrianglesAreCounted)
{
  // One triangle of the box's +X face turned over in the polycube: counted, and named.
  const SurfaceMesh box = SubdividedBox(2);
  std::vector<int> labels(box.polygons.size());
  for (size_t t = 0; t < labels.size(); ++t)
    labels[t] = NearestLabel(box, static_cast<int>(t));
  EXPECT_TRUE(FlippedTriangles(box, labels).empty());
  SurfaceMesh turned = box;
  const int t = static_cast<int>(std::find(labels.begin(), labels.end(), 0) - labels.begin());
  std::swap(turned.polygons[t][1], turned.polygons[t][2]);
  EXPECT_EQ(FlippedTriangles(turned, labels), std::vector<int>{ t });
  std::vector<int> bad = labels;
  bad[0] = 6;
  EXPECT_THROW(DeformToPolycube(box, bad), InputError);
}

TEST(PolycubeDeformation, CoplanarChartsARoundingApartShareOnePlane)
{
  // A U-shaped prism (x-z profile) whose two arm tops, z = 2, are separate +Z charts; the right arm's top is
  // lifted by 1e-13 (a CAD export's rounding). In the polycube both tops are one z, bit for bit, while the
  // floor between the arms (z = 1, also +Z) stays a plane of its own, a row's gap below.
  SurfaceMesh u = polycube::testing::PrismFromProfile(
    { { 0, 0 }, { 3, 0 }, { 3, 2 }, { 2, 2 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } }, 1.0);
  TriangulatePolygons(u);
  Subdivide(u, 2);
  for (Vec3& p : u.points)
    if (p[0] > 1.5 && p[2] > 1.5)
      p[2] += 1e-13;
  std::vector<int> labels(u.polygons.size());
  for (size_t t = 0; t < labels.size(); ++t)
    labels[t] = NearestLabel(u, static_cast<int>(t));
  const PolycubeDeformation map = DeformToPolycube(u, labels);
  EXPECT_EQ(map.flipped, 0);
  std::set<double> tops, floors;
  for (size_t t = 0; t < map.polycube.polygons.size(); ++t)
    if (map.label[t] == 4)
      for (int p : map.polycube.polygons[t])
        (map.model.points[p][2] > 1.5 ? tops : floors).insert(map.polycube.points[p][2]);
  EXPECT_EQ(tops.size(), 1u);
  EXPECT_EQ(floors.size(), 1u);
  ASSERT_FALSE(tops.empty() || floors.empty());
  EXPECT_GT(*tops.begin() - *floors.begin(), 0.5);
  // The charts stay two: sharing a plane is not merging charts.
  std::set<int> topCharts;
  for (size_t t = 0; t < map.polycube.polygons.size(); ++t)
    if (map.label[t] == 4 && map.model.points[map.model.polygons[t][0]][2] > 1.5)
      topCharts.insert(map.charts.chartOf[t]);
  EXPECT_EQ(topCharts.size(), 2u);
}

TEST(LabelingRepair, AnIslandIsGivenBackToItsFace)
{
  // The nearest-axis labels of a box with a -X island in its +X face: opposite neighbours and a chart of one
  // segment; one repair (the island may not stay -X) gives the six faces back.
  const SurfaceMesh box = SubdividedBox(4);
  const EdgeAdjacency adjacency = CheckClosedManifold(box);
  ChartLabeling start;
  start.label.resize(box.polygons.size());
  for (size_t t = 0; t < box.polygons.size(); ++t)
    start.label[t] = NearestLabel(box, static_cast<int>(t));
  const std::vector<int> faces = start.label;
  const int island = static_cast<int>(std::find(faces.begin(), faces.end(), 0) - faces.begin()) + 5;
  ASSERT_EQ(faces[island], 0);
  start.label[island] = 1;
  const RepairedLabeling repaired = RepairLabeling(box, adjacency, LabelingOptions(), start);
  EXPECT_TRUE(repaired.remaining.empty());
  ASSERT_EQ(repaired.repairs.size(), 1u);
  EXPECT_EQ(repaired.repairs[0].label, 1);
  EXPECT_EQ(repaired.repairs[0].triangles, 1);
  EXPECT_FALSE(repaired.repairs[0].why.empty());
  EXPECT_EQ(repaired.labeling.label, faces);
  EXPECT_EQ(repaired.charts.label.size(), 6u);
}

TEST(LabelingRepair, ATetrahedronCannotBeRepairedAndSaysWhy)
{
  // Four triangles, four charts of three segments each: no labeling of it is a polycube's.
  SurfaceMesh tetrahedron;
  tetrahedron.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  tetrahedron.polygons = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  const EdgeAdjacency adjacency = CheckClosedManifold(tetrahedron);
  const ChartLabeling start = LabelCharts(tetrahedron, adjacency, LabelingOptions());
  const RepairedLabeling repaired = RepairLabeling(tetrahedron, adjacency, LabelingOptions(), start);
  ASSERT_FALSE(repaired.remaining.empty());
  EXPECT_FALSE(repaired.repairs.empty());
  EXPECT_NE(repaired.remaining[0].what.find("chart"), std::string::npos) << repaired.remaining[0].what;
  EXPECT_THROW(DeformToPolycube(tetrahedron, repaired.labeling.label), InputError);
}

TEST(PolycubeMap, TheHandleMeshMapsToAValidPolycube)
{
  // A real mesh (CGAL's handle, 2,326 triangles, genus 0) through the whole surface map: the cut, its
  // repairs, the deformation. Every triangle on its chart's plane, none flipped, and a polycube that
  // PolycubeExtract accepts, of the mesh's genus, with the same points and triangles as the model.
  const SurfaceMesh mesh = CleanSurface(ReadOFF(std::string(POLYCUBE_MESH_DIR) + "/handle.off"), 1e-9, nullptr);
  const EdgeAdjacency adjacency = CheckClosedManifold(mesh);
  const RepairedLabeling repaired =
    RepairLabeling(mesh, adjacency, LabelingOptions(), LabelCharts(mesh, adjacency, LabelingOptions()));
  ASSERT_TRUE(repaired.remaining.empty());
  const PolycubeDeformation map = DeformToPolycube(mesh, repaired.labeling.label);
  EXPECT_EQ(map.flipped, 0);
  ASSERT_EQ(map.model.points.size(), map.polycube.points.size());
  ASSERT_EQ(map.model.polygons, map.polycube.polygons);
  for (size_t p = 0; p < mesh.points.size(); ++p)
    EXPECT_EQ(map.model.points[p], mesh.points[p]); // the splits add points, never move one
  for (size_t t = 0; t < map.polycube.polygons.size(); ++t)
  {
    const int axis = LabelAxis(map.label[t]);
    const auto& tri = map.polycube.polygons[t];
    ASSERT_EQ(map.polycube.points[tri[0]][axis], map.polycube.points[tri[1]][axis]) << t;
    ASSERT_EQ(map.polycube.points[tri[0]][axis], map.polycube.points[tri[2]][axis]) << t;
  }
  const ExtractionResult extracted = ExtractPolycube(map.polycube, ExtractionOptions());
  EXPECT_EQ(extracted.polycube.genus, 0);
  EXPECT_EQ(extracted.polycube.faces.size(), repaired.charts.label.size());
}

TEST(PolycubeMap, FandiskMapsOnceItsLShapedChartIsCut)
{
  // CGAL's fandisk (12,946 triangles): one of its charts is L-shaped, where the mean-value embedding alone
  // folds 59 triangles; the straight cut from its reflex corner makes both pieces convex. The whole map
  // (MapToPolycube) then passes its own final check, with no flipped triangle.
  const SurfaceMesh mesh = ReadOFF(std::string(POLYCUBE_MESH_DIR) + "/fandisk.off");
  const PolycubeMapResult map = MapToPolycube(mesh, PolycubeMapOptions());
  EXPECT_EQ(map.flipped, 0);
  EXPECT_EQ(FlippedTriangles(map.polycube, map.label).size(), 0u);
  EXPECT_EQ(map.model.polygons, map.polycube.polygons);
  EXPECT_GE(map.charts, 6);
  EXPECT_GE(map.distortion.areaMax, map.distortion.areaMean);
  EXPECT_GE(map.distortion.areaMean, 1.0);
  EXPECT_GE(map.distortion.angleMean, 1.0);
  const ExtractionResult extracted = ExtractPolycube(map.polycube, ExtractionOptions());
  EXPECT_EQ(static_cast<int>(extracted.polycube.faces.size()), map.charts);
  EXPECT_EQ(extracted.polycube.genus, 0);
}

TEST(PolycubeMap, ATorusOfGenusOneBecomesASquareRing)
{
  // A round torus about z (radii 2 and 0.7, 48 x 24 quads split in two): its polycube is a square ring, the
  // top and the bottom one ring-shaped chart each (+z, -z), four charts outside and four inside (their
  // normals point at the axis), 16 corners, genus 1, no repair.
  SurfaceMesh torus;
  const int n = 48, m = 24;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      torus.points.push_back({ (2.0 + 0.7 * std::cos(v)) * std::cos(u), (2.0 + 0.7 * std::cos(v)) * std::sin(u),
        0.7 * std::sin(v) });
    }
  auto id = [&](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
    {
      torus.polygons.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      torus.polygons.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  const PolycubeMapResult map = MapToPolycube(torus, PolycubeMapOptions());
  EXPECT_EQ(map.charts, 10);
  EXPECT_EQ(map.corners, 16);
  EXPECT_TRUE(map.repairs.empty());
  std::map<int, std::set<int>> chartsOfLabel;
  for (size_t t = 0; t < map.label.size(); ++t)
    chartsOfLabel[map.label[t]].insert(map.chart[t]);
  EXPECT_EQ(chartsOfLabel[4].size(), 1u); // +z: the top ring
  EXPECT_EQ(chartsOfLabel[5].size(), 1u);
  for (int label = 0; label < 4; ++label) // +-x, +-y: one outside, one inside
    EXPECT_EQ(chartsOfLabel[label].size(), 2u) << LabelName(label);
  const ExtractionResult extracted = ExtractPolycube(map.polycube, ExtractionOptions());
  EXPECT_EQ(extracted.polycube.genus, 1);
  EXPECT_EQ(extracted.polycube.faces.size(), 10u);
}

TEST(PolycubeMap, ARoundedBoxHasItsSixFacesAsCharts)
{
  // A subdivided cube pulled half-way onto its circumscribed sphere: rounded edges and corners, six charts
  // meeting at eight corners, each chart the triangles of one face of the cube.
  SurfaceMesh box = SubdividedBox(8);
  std::vector<int> faceLabel(box.polygons.size());
  for (size_t t = 0; t < box.polygons.size(); ++t)
    faceLabel[t] = NearestLabel(box, static_cast<int>(t));
  const Vec3 centre{ 0.5, 0.5, 0.5 };
  for (auto& p : box.points)
  {
    const Vec3 d = p - centre;
    p = centre + 0.5 * d + 0.5 * (0.5 * std::sqrt(3.0) / Norm(d)) * d;
  }
  const PolycubeMapResult map = MapToPolycube(box, PolycubeMapOptions());
  EXPECT_EQ((std::make_pair(map.charts, map.corners)), std::make_pair(6, 8));
  EXPECT_EQ(map.flipped, 0);
  ASSERT_EQ(map.label.size(), faceLabel.size() + 2 * static_cast<size_t>(map.splitEdges));
  for (size_t t = 0; t < faceLabel.size(); ++t)
    EXPECT_EQ(map.label[t], faceLabel[t]) << t;
  ExtractPolycube(map.polycube, ExtractionOptions());
}

TEST(PolycubeMap, AWarpedPolycubeGetsItsOwnFacesBack)
{
  // A Data polycube (the two-block tower: 11 faces, one with a hole) bent smoothly so that no face is flat:
  // the map's charts are its faces again, each triangle labelled as its face, and the polycube extracts with
  // the same counts.
  const SurfaceMesh tower = ReadOBJ(std::string(POLYCUBE_DATA_DIR) + "/two_block_tower.obj");
  const ExtractionResult original = ExtractPolycube(tower, ExtractionOptions());
  SurfaceMesh warped = original.surface;
  const Bounds b = ComputeBounds(warped.points);
  const double size = b.Diagonal();
  for (auto& p : warped.points)
  {
    const Vec3 q = (1.0 / size) * (p - b.min);
    p = p + (0.03 * size) * Vec3{ std::sin(3.0 * q[1] + 1.0), std::sin(3.0 * q[2] + 2.0), std::sin(3.0 * q[0]) };
  }
  PolycubeMapResult map;
  ASSERT_NO_THROW(map = MapToPolycube(warped, PolycubeMapOptions()));
  EXPECT_EQ(map.charts, static_cast<int>(original.polycube.faces.size()));
  for (size_t t = 0; t < warped.polygons.size(); ++t)
    EXPECT_EQ(map.label[t], original.polycube.faces[original.cellFace[t]].label) << t;
  const ExtractionResult again = ExtractPolycube(map.polycube, ExtractionOptions());
  EXPECT_EQ(again.polycube.faces.size(), original.polycube.faces.size());
  EXPECT_EQ(again.polycube.corners.size(), original.polycube.corners.size());
  EXPECT_EQ(again.polycube.genus, original.polycube.genus);
}

TEST(LabelFlow, TurnsASphereTowardsItsCharts)
{
  // The six charts of a sphere: the flow turns every triangle towards its chart's axis (the mean angle falls
  // from about 25 degrees to a few), moves points only, and gives the same result twice, bit for bit.
  const SurfaceMesh sphere = Icosphere(3);
  const EdgeAdjacency adjacency = CheckClosedManifold(sphere);
  const ChartLabeling labeling = LabelCharts(sphere, adjacency, LabelingOptions());
  const LabelFlow start = FlowTowardsLabels(sphere, labeling.label, 0);
  EXPECT_EQ(start.iterations, 0);
  EXPECT_GT(start.meanAngle, 15.0);
  const LabelFlow flow = FlowTowardsLabels(sphere, labeling.label, 30);
  EXPECT_LT(flow.meanAngle, 0.5 * start.meanAngle);
  EXPECT_LT(flow.meanAngle, 10.0);
  EXPECT_EQ(flow.points.size(), sphere.points.size());
  EXPECT_EQ(FlowTowardsLabels(sphere, labeling.label, 30).points, flow.points);
  EXPECT_THROW(FlowTowardsLabels(sphere, std::vector<int>(3, 0), 5), InputError);
}

TEST(Untangle, TheFoldoverFreeEnergyUnfoldsWhatOneVertexCannot)
{
  // The +X face of a subdivided box with all its inner points at one point outside the face, (y, z) = (2, 2):
  // every inner triangle degenerate or turned over, and no vertex with a kernel to move into (its ring has
  // no area), so moving one vertex at a time undoes nothing.
  // The foldover-free energy unfolds all of it, moving inner points in the face's plane only.
  const SurfaceMesh box = SubdividedBox(6);
  std::vector<int> labels(box.polygons.size());
  for (size_t t = 0; t < labels.size(); ++t)
    labels[t] = NearestLabel(box, static_cast<int>(t));
  const Charts charts = ComputeCharts(box, CheckClosedManifold(box), labels);
  const std::vector<std::vector<int>> at = ChartsAtPoints(box, charts.chartOf);
  std::vector<char> inner(box.points.size(), 0);
  SurfaceMesh tangled = box;
  for (size_t p = 0; p < box.points.size(); ++p)
    if (at[p].size() == 1 && box.points[p][0] == 1.0)
    {
      inner[p] = 1;
      tangled.points[p][1] = 2.0;
      tangled.points[p][2] = 2.0;
    }
  ASSERT_GT(FlippedTriangles(tangled, labels).size(), 20u);
  SurfaceMesh byVertex = tangled;
  EXPECT_FALSE(UntangleCharts(byVertex, labels, inner).empty());
  SurfaceMesh whole = tangled;
  EXPECT_TRUE(UntangleChartsFoldoverFree(whole, labels, inner, box, charts.chartOf).empty());
  for (size_t p = 0; p < box.points.size(); ++p)
  {
    if (!inner[p])
      EXPECT_EQ(whole.points[p], tangled.points[p]) << p; // the boundary and the other charts stay
    EXPECT_EQ(whole.points[p][0], tangled.points[p][0]) << p; // in the plane x = 1
  }
}

TEST(PolycubeMap, TheEightMapsThroughTheLabelFlowsGuide)
{
  // CGAL's eight (634 triangles, genus 2): from the mesh itself the embedding keeps folds at the holes; from
  // the label flow's guide, with every triangle given a point to move and the foldover-free untangling, none.
  // A polycube of genus 2 with a face per chart; the input's points are the model's first, unmoved.
  const SurfaceMesh mesh = ReadOFF(std::string(POLYCUBE_MESH_DIR) + "/eight.off");
  const PolycubeMapResult map = MapToPolycube(mesh, PolycubeMapOptions());
  EXPECT_TRUE(map.guided);
  EXPECT_GT(map.flowIterations, 0);
  EXPECT_EQ(FlippedTriangles(map.polycube, map.label).size(), 0u);
  EXPECT_EQ(map.model.polygons, map.polycube.polygons);
  const SurfaceMesh cleaned = CleanSurface(mesh, 0.0, nullptr);
  ASSERT_GE(map.model.points.size(), cleaned.points.size());
  for (size_t p = 0; p < cleaned.points.size(); ++p)
    EXPECT_EQ(map.model.points[p], cleaned.points[p]) << p;
  const ExtractionResult extracted = ExtractPolycube(map.polycube, ExtractionOptions());
  EXPECT_EQ(extracted.polycube.genus, 2);
  EXPECT_EQ(static_cast<int>(extracted.polycube.faces.size()), map.charts);
}

TEST(LabelingRepair, APyramidsApexIsCappedByAChartOfTheThirdAxis)
{
  // The pyramid's four sides meet at its apex, a corner of two axes, and each has three segments. Forbidding
  // the sides' labels (the first rule) cannot make it a polycube's; a cap of the third axis at the apex can:
  // the repair with corner caps leaves no defect, and MapToPolycube, which tries it, maps the pyramid with a
  // +Z chart on top.
  const SurfaceMesh pyramid = Pyramid(0.6, 4);
  const EdgeAdjacency adjacency = CheckClosedManifold(pyramid);
  const ChartLabeling start = LabelCharts(pyramid, adjacency, LabelingOptions());
  EXPECT_FALSE(RepairLabeling(pyramid, adjacency, LabelingOptions(), start).remaining.empty());
  RepairStrategy caps;
  caps.cornerCaps = true;
  const RepairedLabeling capped = RepairLabeling(pyramid, adjacency, LabelingOptions(), start, kDefaultRepairRounds,
    caps);
  EXPECT_TRUE(capped.remaining.empty());
  ASSERT_FALSE(capped.repairs.empty());
  EXPECT_NE(capped.repairs[0].why.find("capped"), std::string::npos) << capped.repairs[0].why;
  const PolycubeMapResult map = MapToPolycube(pyramid, PolycubeMapOptions());
  EXPECT_NE(std::find(map.label.begin(), map.label.end(), 4), map.label.end()); // +Z, the cap
  EXPECT_EQ(FlippedTriangles(map.polycube, map.label).size(), 0u);
  ExtractPolycube(map.polycube, ExtractionOptions());
}

TEST(PolycubeMap, B20sApexIsCappedByTheRepairs)
{
  // A MAMBO part (Apache 2.0, Testing/Data/Meshes/README.md) whose top is a pyramid-like apex of four side
  // charts: the first repair rule runs out; the corner caps give it a polycube.
  const SurfaceMesh mesh = ReadOFF(std::string(POLYCUBE_MESH_DIR) + "/B20.off");
  PolycubeMapResult map;
  ASSERT_NO_THROW(map = MapToPolycube(mesh, PolycubeMapOptions()));
  EXPECT_TRUE(std::any_of(map.repairs.begin(), map.repairs.end(),
    [](const std::string& r) { return r.find("capped") != std::string::npos; }));
  EXPECT_EQ(FlippedTriangles(map.polycube, map.label).size(), 0u);
  EXPECT_EQ(ExtractPolycube(map.polycube, ExtractionOptions()).polycube.genus, 0);
}

TEST(PolycubeMap, B13TakesTheNextLabelingWhenThePlanesCannotBePlaced)
{
  // A MAMBO part of genus 1: the first repair rule gives a valid labeling whose planes cannot be placed (a
  // boundary whose two ends fall on one plane); the map goes on to the next rule's labeling and maps.
  const SurfaceMesh mesh = CleanSurface(ReadOFF(std::string(POLYCUBE_MESH_DIR) + "/B13.off"), 0.0, nullptr);
  const EdgeAdjacency adjacency = CheckClosedManifold(mesh);
  const RepairedLabeling first =
    RepairLabeling(mesh, adjacency, LabelingOptions(), LabelCharts(mesh, adjacency, LabelingOptions()));
  ASSERT_TRUE(first.remaining.empty());
  EXPECT_THROW(DeformToPolycube(mesh, first.labeling.label), PlacementError);
  PolycubeMapResult map;
  ASSERT_NO_THROW(map = MapToPolycube(mesh, PolycubeMapOptions()));
  EXPECT_NE(map.label, first.labeling.label);
  EXPECT_EQ(ExtractPolycube(map.polycube, ExtractionOptions()).polycube.genus, 1);
}
