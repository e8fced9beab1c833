// The voxel polycube generator on the real meshes of shared/data/meshes and on synthetic ones: its output is
// always a valid polycube, deterministic, and the plane offsets never change the combinatorics.
#include "Common/Error.h"
#include "Polycube/PolycubeExtraction.h"
#include "Mesh/SurfaceIO.h"
#include "TestMeshes.h"
#include "Polycube/VoxelPolycube.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace polycube;

namespace
{

std::string MeshFile(const std::string& name)
{
  return std::string(POLYCUBE_MESH_DIR) + "/" + name;
}

struct Counts
{
  size_t corners, edges, faces;
  int genus;
};

Counts CountsOf(const SurfaceMesh& surface)
{
  const ExtractionResult r = ExtractPolycube(surface, ExtractionOptions());
  return { r.polycube.corners.size(), r.polycube.edges.size(), r.polycube.faces.size(), r.polycube.genus };
}

} // namespace

TEST(VoxelPolycube, BoundaryOfOneVoxelIsACube)
{
  VoxelGrid g;
  for (int a = 0; a < 3; ++a)
    g.lines[a] = { 0.0, 1.0 };
  g.filled = { 1 };
  const SurfaceMesh s = VoxelBoundary(g, true);
  EXPECT_EQ(s.points.size(), 8u);
  EXPECT_EQ(s.polygons.size(), 12u);
  EXPECT_NEAR(SignedVolume(s), 1.0, 1e-12);
}

TEST(VoxelPolycube, RepairRemovesEdgeAndVertexContacts)
{
  // Two voxels touching along an edge, and a third touching only at a vertex.
  VoxelGrid g;
  for (int a = 0; a < 3; ++a)
    g.lines[a] = { 0, 1, 2, 3, 4, 5 };
  g.filled.assign(125, 0);
  g.filled[g.Index(1, 1, 1)] = 1;
  g.filled[g.Index(2, 2, 1)] = 1;
  g.filled[g.Index(3, 3, 2)] = 1;
  VoxelReport report;
  RepairVoxels(g, &report);
  // The three pieces are not face-connected: only the first (largest, first found) is kept.
  EXPECT_EQ(report.solidVoxels, 1);
  // Now a face-connected L whose arms create an edge contact with a diagonal voxel above.
  g.filled.assign(125, 0);
  g.filled[g.Index(1, 1, 1)] = 1;
  g.filled[g.Index(2, 1, 1)] = 1;
  g.filled[g.Index(2, 2, 1)] = 1;
  g.filled[g.Index(2, 2, 2)] = 1;
  g.filled[g.Index(1, 1, 2)] = 1; // touches (2,2,2) only along an edge
  RepairVoxels(g, &report);
  EXPECT_GT(report.repairVoxels, 0);
  EXPECT_NO_THROW(CountsOf(VoxelBoundary(g, true)));
}

TEST(VoxelPolycube, CavitiesAreFilled)
{
  VoxelGrid g;
  for (int a = 0; a < 3; ++a)
    g.lines[a] = { 0, 1, 2, 3, 4, 5 };
  g.filled.assign(125, 0);
  for (int k = 1; k <= 3; ++k)
    for (int j = 1; j <= 3; ++j)
      for (int i = 1; i <= 3; ++i)
        g.filled[g.Index(i, j, k)] = (i == 2 && j == 2 && k == 2) ? 0 : 1;
  VoxelReport report;
  RepairVoxels(g, &report);
  EXPECT_EQ(report.filledCavityVoxels, 1);
  EXPECT_EQ(report.solidVoxels, 27);
}

class RealMesh : public ::testing::TestWithParam<std::tuple<const char*, int, int>>
{
};

TEST_P(RealMesh, ValidPolycubeWithAndWithoutJitter)
{
  const char* name = std::get<0>(GetParam());
  const int resolution = std::get<1>(GetParam());
  const int genus = std::get<2>(GetParam());
  const SurfaceMesh mesh = ReadOFF(MeshFile(name));
  VoxelOptions options;
  options.resolution = resolution;
  const SurfaceMesh exact = MakeVoxelPolycube(mesh, options, nullptr);
  const Counts plain = CountsOf(exact);
  EXPECT_EQ(plain.genus, genus) << name;
  options.planeJitter = 0.3;
  options.seed = 7;
  VoxelReport report;
  const SurfaceMesh jittered = MakeVoxelPolycube(mesh, options, &report);
  EXPECT_GT(report.jitterPlanes, 0);
  const Counts moved = CountsOf(jittered);
  EXPECT_EQ(moved.corners, plain.corners);
  EXPECT_EQ(moved.edges, plain.edges);
  EXPECT_EQ(moved.faces, plain.faces);
  EXPECT_EQ(moved.genus, plain.genus);
  // Points move by less than the jitter bound, along each axis.
  const double cell = ComputeBounds(mesh.points).LongestSide() / resolution;
  ASSERT_EQ(jittered.points.size(), exact.points.size());
  for (size_t i = 0; i < exact.points.size(); ++i)
    for (int a = 0; a < 3; ++a)
      EXPECT_LT(std::abs(jittered.points[i][a] - exact.points[i][a]), 0.3 * cell + 1e-9);
  // Deterministic.
  const SurfaceMesh again = MakeVoxelPolycube(mesh, options, nullptr);
  EXPECT_EQ(again.points, jittered.points);
  EXPECT_EQ(again.polygons, jittered.polygons);
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, RealMesh,
  ::testing::Values(std::make_tuple("eight.off", 16, 2), std::make_tuple("handle.off", 12, 0),
    std::make_tuple("fandisk.off", 10, 0), std::make_tuple("bunny00.off", 12, 0),
    std::make_tuple("double-torus-example.off", 14, 2)),
  [](const ::testing::TestParamInfo<std::tuple<const char*, int, int>>& info) {
    std::string name = std::get<0>(info.param);
    name = name.substr(0, name.find('.'));
    for (char& c : name)
      if (c == '-')
        c = '_';
    return name;
  });

TEST(VoxelPolycube, BadParameters)
{
  const SurfaceMesh cube = polycube::testing::UnitCube();
  VoxelOptions o;
  o.resolution = 0;
  EXPECT_THROW(MakeVoxelPolycube(cube, o, nullptr), InputError);
  o.resolution = 4;
  o.planeJitter = 0.5;
  EXPECT_THROW(MakeVoxelPolycube(cube, o, nullptr), InputError);
  o.planeJitter = -0.1;
  EXPECT_THROW(MakeVoxelPolycube(cube, o, nullptr), InputError);
  EXPECT_THROW(MakeVoxelPolycube(SurfaceMesh(), VoxelOptions(), nullptr), InputError);
}
