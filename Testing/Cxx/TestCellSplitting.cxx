// Cells split without moving the surface (Mesh/CellSplitting.h): polygons into triangles and triangles into
// four keep the points, the orientation and the area; a quad-dominant mesh that is no polycube, and a coarse
// one, map through vtkPolycubeMap's core.
#include "Common/Error.h"
#include "Map/PolycubeDeformation.h"
#include "Map/PolycubeMap.h"
#include "Mesh/CellSplitting.h"
#include "Mesh/SurfaceIO.h"
#include "Polycube/PolycubeExtraction.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace polycube;
using polycube::testing::PrismFromProfile;

namespace
{
// The L-shaped profile: its caps are hexagons with a reflex corner, where a fan from a corner would fold.
SurfaceMesh LPrism()
{
  return PrismFromProfile({ { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } }, 1.0);
}

// The mesh turned by `degrees` about the axis (1, 1, 1) / sqrt 3, so no face is axis-aligned.
SurfaceMesh Turned(SurfaceMesh mesh, double degrees)
{
  const double a = degrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a), k = 1.0 / std::sqrt(3.0);
  const Vec3 axis{ k, k, k };
  for (Vec3& p : mesh.points)
    p = c * p + s * Cross(axis, p) + ((1 - c) * Dot(axis, p)) * axis; // Rodrigues
  return mesh;
}
} // namespace

TEST(CellSplitting, TheLPrismKeepsItsPointsOrientationAndArea)
{
  const SurfaceMesh polygons = LPrism();
  SurfaceMesh triangles = polygons;
  std::vector<int> source;
  const TriangulationReport report = TriangulatePolygons(triangles, &source);
  EXPECT_EQ(report.polygons, 8); // two hexagons, six quads
  EXPECT_EQ(report.largest, 6);
  EXPECT_EQ(report.triangles, 2 * 4 + 6 * 2);
  ASSERT_EQ(triangles.polygons.size(), 20u);
  EXPECT_EQ(triangles.points, polygons.points);
  EXPECT_NO_THROW(CheckClosedManifold(triangles));
  EXPECT_DOUBLE_EQ(SignedVolume(triangles), SignedVolume(polygons));
  EXPECT_NEAR(SignedVolume(triangles), 3.0, 1e-12);
  // Each triangle faces the way its polygon does and uses the polygon's own points (no triangle folds
  // across the reflex corner: the areas add up to the polygon's).
  std::vector<double> area(polygons.polygons.size(), 0.0);
  for (size_t t = 0; t < triangles.polygons.size(); ++t)
  {
    ASSERT_EQ(triangles.polygons[t].size(), 3u);
    const int c = source[t];
    const Vec3 n = PolygonAreaNormal(triangles, static_cast<int>(t));
    EXPECT_GT(Dot(n, PolygonAreaNormal(polygons, c)), 0.0) << "triangle " << t;
    for (int p : triangles.polygons[t])
      EXPECT_NE(std::find(polygons.polygons[c].begin(), polygons.polygons[c].end(), p), polygons.polygons[c].end());
    area[c] += 0.5 * Norm(n);
  }
  for (size_t c = 0; c < polygons.polygons.size(); ++c)
    EXPECT_NEAR(area[c], 0.5 * Norm(PolygonAreaNormal(polygons, static_cast<int>(c))), 1e-12) << "cell " << c;
}

TEST(CellSplitting, AQuadIsCutAlongTheDiagonalThatGivesTheBetterTriangles)
{
  // A flat rhombus, long along x: cutting the short diagonal (points 1-3) gives two fat triangles, the long
  // one (0-2) two slivers.
  SurfaceMesh m;
  m.points = { { -4, 0, 0 }, { 0, -1, 0 }, { 4, 0, 0 }, { 0, 1, 0 } };
  m.polygons = { { 0, 1, 2, 3 } };
  TriangulatePolygons(m);
  ASSERT_EQ(m.polygons.size(), 2u);
  for (const auto& t : m.polygons)
  {
    EXPECT_NE(std::find(t.begin(), t.end(), 1), t.end());
    EXPECT_NE(std::find(t.begin(), t.end(), 3), t.end());
  }
}

TEST(CellSplitting, APolygonWithNoAreaIsAnErrorNamingItsCell)
{
  SurfaceMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } };
  m.polygons = { { 0, 1, 2 }, { 0, 1, 2, 3 } };
  try
  {
    TriangulatePolygons(m);
    FAIL() << "no error";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("cell 1 (4 points)"), std::string::npos) << e.what();
  }
}

TEST(CellSplitting, ATurnedLPrismOfQuadsAndHexagonsMaps)
{
  // Every face 20 degrees off its axis, made of polygons: the map splits them (a repair it reports) and
  // finds the prism's eight faces as charts.
  const PolycubeMapResult r = MapToPolycube(Turned(LPrism(), 20.0), PolycubeMapOptions());
  EXPECT_EQ(r.charts, 8);
  EXPECT_EQ(r.corners, 12);
  EXPECT_EQ(r.model.polygons.size(), r.polycube.polygons.size());
  ASSERT_FALSE(r.repairs.empty());
  EXPECT_NE(r.repairs.front().find("8 polygons of up to 6 points split into 20 triangles"), std::string::npos)
    << r.repairs.front();
}

TEST(CellSplitting, TrianglesSplitInFourKeepTheSurface)
{
  SurfaceMesh mesh = LPrism();
  TriangulatePolygons(mesh);
  const SurfaceMesh before = mesh;
  SplitTrianglesInFour(mesh);
  ASSERT_EQ(mesh.polygons.size(), 4 * before.polygons.size());
  // The old points first and unmoved, one new point per edge (V + E), closed and with the same volume.
  EXPECT_EQ(mesh.points.size(), before.points.size() + 3 * before.polygons.size() / 2);
  for (size_t p = 0; p < before.points.size(); ++p)
    EXPECT_EQ(mesh.points[p], before.points[p]);
  EXPECT_NO_THROW(CheckClosedManifold(mesh));
  EXPECT_NEAR(SignedVolume(mesh), SignedVolume(before), 1e-12);
  for (size_t t = 0; t < before.polygons.size(); ++t) // the four pieces of triangle t are 4t..4t+3, facing its way
    for (int k = 0; k < 4; ++k)
      EXPECT_GT(Dot(PolygonAreaNormal(mesh, static_cast<int>(4 * t + k)), PolygonAreaNormal(before, static_cast<int>(t))), 0);
  SurfaceMesh quads = LPrism();
  EXPECT_THROW(SplitTrianglesInFour(quads), InputError);
}

TEST(CellSplitting, TheCoarseDoubleTorusMapsOnceSplit)
{
  // CGAL's polygonal double torus: 220 quads and larger polygons, 466 triangles once split, too few for a
  // labeling whose planes can be ordered at any Compactness; each triangle split in four, it maps (genus 2).
  const SurfaceMesh mesh = ReadOFF(std::string(POLYCUBE_MESH_DIR) + "/double-torus-example.off");
  const PolycubeMapResult map = MapToPolycube(mesh, PolycubeMapOptions());
  ASSERT_GE(map.repairs.size(), 2u);
  EXPECT_EQ(map.repairs[0], "input: 220 polygons of up to 7 points split into 466 triangles");
  EXPECT_EQ(map.repairs[1],
    "input: no map of its 466 triangles: each split in four (the surface unmoved), 1864 triangles");
  EXPECT_GE(map.model.polygons.size(), 1864u);
  EXPECT_EQ(FlippedTriangles(map.polycube, map.label).size(), 0u);
  const ExtractionResult extracted = ExtractPolycube(map.polycube, ExtractionOptions());
  EXPECT_EQ(extracted.polycube.genus, 2);
  EXPECT_EQ(static_cast<int>(extracted.polycube.faces.size()), map.charts);
  // Without the search over Compactness, split twice (7,456 triangles, above kRefineBelowTriangles) it does
  // not map: the error says the first reason and the splits.
  PolycubeMapOptions fixed;
  fixed.searchCompactness = false;
  try
  {
    MapToPolycube(mesh, fixed);
    FAIL() << "mapped";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("; its triangles split in four 2 times, 7456 triangles: no map either"), std::string::npos)
      << e.what();
  }
}
