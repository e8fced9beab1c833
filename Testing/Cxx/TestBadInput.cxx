// Bad input gets an InputError naming what is wrong and where; never a result that looks valid.
#include "Common/Error.h"
#include "Polycube/PolycubeExtraction.h"
#include "Mesh/SurfaceIO.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace polycube;
using polycube::testing::PrismFromProfile;
using polycube::testing::UnitCube;

namespace
{

// Runs the extraction and returns the error message ("" when it did not throw).
std::string ErrorOf(const SurfaceMesh& mesh, const ExtractionOptions& options = ExtractionOptions())
{
  try
  {
    ExtractPolycube(mesh, options);
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}

#define EXPECT_ERROR_MENTIONS(mesh, text)                                                                     \
  do                                                                                                          \
  {                                                                                                           \
    const std::string message = ErrorOf(mesh);                                                                \
    EXPECT_NE(message.find(text), std::string::npos) << "message: '" << message << "'";                       \
  } while (0)

} // namespace

TEST(BadInput, UnitCubeIsFine)
{
  EXPECT_EQ(ErrorOf(UnitCube()), "");
}

TEST(BadInput, Empty)
{
  EXPECT_ERROR_MENTIONS(SurfaceMesh(), "empty");
}

TEST(BadInput, NaNAndInfinity)
{
  SurfaceMesh m = UnitCube();
  m.points[3][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_ERROR_MENTIONS(m, "point 3 has a non-finite coordinate");
  m = UnitCube();
  m.points[5][2] = std::numeric_limits<double>::infinity();
  EXPECT_ERROR_MENTIONS(m, "point 5 has a non-finite coordinate");
}

TEST(BadInput, OpenSurface)
{
  SurfaceMesh m = UnitCube();
  m.polygons.pop_back();
  EXPECT_ERROR_MENTIONS(m, "the surface is open: edge (");
}

TEST(BadInput, SingleTriangle)
{
  SurfaceMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  m.polygons = { { 0, 1, 2 } };
  EXPECT_ERROR_MENTIONS(m, "open");
}

TEST(BadInput, NonManifoldEdge)
{
  SurfaceMesh m = UnitCube();
  // A fin sharing the cube's edge between points 0 and 4 (a third cell on that edge).
  m.points.push_back({ -1, 0, -1 });
  m.polygons.push_back({ 0, 4, 8 });
  m.polygons.push_back({ 4, 0, 8 });
  EXPECT_ERROR_MENTIONS(m, "is shared by");
}

TEST(BadInput, NonManifoldVertex)
{
  // Two cubes touching at one corner: closed and edge-manifold, but not vertex-manifold.
  SurfaceMesh a = UnitCube();
  SurfaceMesh b = UnitCube();
  const int offset = static_cast<int>(a.points.size());
  for (const Vec3& p : b.points)
    a.points.push_back(p + Vec3{ 1, 1, 1 });
  for (auto poly : b.polygons)
  {
    for (int& id : poly)
      id += offset;
    a.polygons.push_back(poly);
  }
  EXPECT_ERROR_MENTIONS(a, "non-manifold at point");
}

TEST(BadInput, TwoComponents)
{
  SurfaceMesh a = UnitCube();
  const SurfaceMesh b = UnitCube();
  const int offset = static_cast<int>(a.points.size());
  for (const Vec3& p : b.points)
    a.points.push_back(p + Vec3{ 3, 0, 0 });
  for (auto poly : b.polygons)
  {
    for (int& id : poly)
      id += offset;
    a.polygons.push_back(poly);
  }
  EXPECT_ERROR_MENTIONS(a, "more than one connected component");
}

TEST(BadInput, MixedOrientation)
{
  SurfaceMesh m = UnitCube();
  std::reverse(m.polygons[3].begin(), m.polygons[3].end());
  EXPECT_ERROR_MENTIONS(m, "mixed orientation");
}

TEST(BadInput, OffAxisCell)
{
  // A prism whose profile is rotated by 10 degrees about y: every side is 10 degrees off its axis.
  const double t = 10.0 * 3.14159265358979 / 180.0;
  std::vector<std::pair<double, double>> profile;
  for (auto p : std::vector<std::pair<double, double>>{ { 0, 0 }, { 0, 1 }, { 1, 1 }, { 1, 0 } })
    profile.push_back({ std::cos(t) * p.first - std::sin(t) * p.second, std::sin(t) * p.first + std::cos(t) * p.second });
  const std::string message = ErrorOf(PrismFromProfile(profile, 1.0));
  EXPECT_NE(message.find("normal is 10 degrees from the nearest axis"), std::string::npos) << message;
}

TEST(BadInput, AngleToleranceIsAParameter)
{
  const double t = 3.0 * 3.14159265358979 / 180.0; // 3 degrees: fine at 5, rejected at 2
  std::vector<std::pair<double, double>> profile;
  for (auto p : std::vector<std::pair<double, double>>{ { 0, 0 }, { 0, 1 }, { 1, 1 }, { 1, 0 } })
    profile.push_back({ std::cos(t) * p.first - std::sin(t) * p.second, std::sin(t) * p.first + std::cos(t) * p.second });
  ExtractionOptions strict;
  strict.angleToleranceDegrees = 2.0;
  ExtractionOptions lenient;
  lenient.planarityTolerance = 0.1;
  EXPECT_NE(ErrorOf(PrismFromProfile(profile, 1.0), strict).find("from the nearest axis"), std::string::npos);
  EXPECT_EQ(ErrorOf(PrismFromProfile(profile, 1.0), lenient), "");
}

TEST(BadInput, FoldedChart)
{
  // A thin fin on a slab whose two sides (+x and -x, each 0.6 degrees off x) meet at its top edge.
  const SurfaceMesh m = PrismFromProfile(
    { { 0, 0 }, { 0, 1 }, { 0.99, 1 }, { 1.0, 2 }, { 1.01, 1 }, { 2, 1 }, { 2, 0 } }, 1.0);
  EXPECT_ERROR_MENTIONS(m, "adjacent with opposite normals (+x next to -x)");
}

TEST(BadInput, AllCellsDegenerate)
{
  SurfaceMesh m;
  m.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 0, 0, 1 } };
  m.polygons = { { 0, 1, 2 }, { 0, 1, 2 } };
  EXPECT_ERROR_MENTIONS(m, "degenerate");
}

TEST(BadInput, PointIdOutOfRange)
{
  SurfaceMesh m = UnitCube();
  m.polygons[0][0] = 99;
  EXPECT_ERROR_MENTIONS(m, "refers to point 99");
}

TEST(BadInput, AbsurdParameters)
{
  ExtractionOptions o;
  o.angleToleranceDegrees = -1;
  EXPECT_NE(ErrorOf(UnitCube(), o).find("AngleTolerance"), std::string::npos);
  o = ExtractionOptions();
  o.angleToleranceDegrees = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(ErrorOf(UnitCube(), o).find("AngleTolerance"), std::string::npos);
  o = ExtractionOptions();
  o.planarityTolerance = 5;
  EXPECT_NE(ErrorOf(UnitCube(), o).find("PlanarityTolerance"), std::string::npos);
}

TEST(BadInput, MalformedFiles)
{
  auto offError = [](const std::string& text) {
    try
    {
      ParseOFF(text, "test.off");
    }
    catch (const InputError& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(offError("").find("empty"), std::string::npos);
  EXPECT_NE(offError("OFF\n3 1 0\n0 0 0\n1 0 0\n").find("unexpected end of file"), std::string::npos);
  EXPECT_NE(offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n").find("refers to vertex 7"), std::string::npos);
  EXPECT_NE(offError("\x7f\x45LF\x01garbage").find("expected"), std::string::npos);
}

TEST(BadInput, SelfIntersecting)
{
  // Testing/Data/Bad/self_intersecting.obj: a bent strip whose last leg ends half inside its first (closed,
  // manifold, axis-aligned, connected): only the global check sees it. The cells named are its two y = 0
  // caps that overlap (input cells 0 and 12).
  const SurfaceMesh strip = ReadOBJ(std::string(POLYCUBE_BAD_DIR) + "/self_intersecting.obj");
  const std::string message = ErrorOf(strip);
  EXPECT_NE(message.find("the surface intersects itself: cells 0 and 12"), std::string::npos) << message;
}

TEST(BadInput, SelfIntersectionCheckAcceptsNonConvexCellsAndHoles)
{
  // A U-prism whose two caps are single non-convex polygons (the CGAL triangulation of the check must not
  // see its own triangles overlap), and the two-block tower (a face with a hole).
  EXPECT_EQ(ErrorOf(PrismFromProfile({ { 0, 0 }, { 3, 0 }, { 3, 2 }, { 2, 2 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } }, 1.0)), "");
  EXPECT_EQ(ErrorOf(ReadOBJ(std::string(POLYCUBE_DATA_DIR) + "/two_block_tower.obj")), "");
}
