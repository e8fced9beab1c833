// Quad mesh and quad layout (base complex): hand-computed patch counts, both grid modes, rectangles.
#include "Common/Error.h"
#include "Polycube/GridMapping.h"
#include "Polycube/PolycubeExtraction.h"
#include "Layout/QuadLayout.h"
#include "Layout/QuadMesh.h"
#include "Mesh/SurfaceIO.h"
#include "TestMeshes.h"
#include "Polycube/VoxelPolycube.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace polycube;

namespace
{

using polycube::testing::PolycubeOnGrid;
Polycube OnGrid(const SurfaceMesh& mesh, double spacing) { return PolycubeOnGrid(mesh, spacing); }
Polycube DataOnGrid(const std::string& name, double spacing) { return polycube::testing::DataPolycubeOnGrid(name, spacing); }

struct LayoutCase
{
  const char* file;
  double spacing; // world units per grid cell that makes the polycube integer
  int unitQuads, patches, singular;
};

// Worked out by hand (Testing/Cxx/TestQuadLayout.cxx comments in the docs; see Data/README.md).
const LayoutCase kLayoutCases[] = {
  { "cube.obj", 1.0, 6, 6, 8 },
  { "cube.obj", 0.5, 24, 6, 8 },            // 2 x 2 quads per face, still one patch per face
  { "l_prism.obj", 2.5, 14, 14, 12 },       // 10 convex (valence 3) + 2 reflex (valence 5) corners
  { "tower_misaligned.obj", 0.2, 0, 24, 16 }, // every corner-plane cell is its own patch
  { "ring.obj", 1.0, 32, 32, 16 },
  { "two_block_tower.obj", 1.0, 0, 34, 16 },
};

} // namespace

class Layout : public ::testing::TestWithParam<LayoutCase>
{
};

TEST_P(Layout, HandComputedPatchCountsInBothModes)
{
  const LayoutCase& c = GetParam();
  const Polycube pc = DataOnGrid(c.file, c.spacing);
  const QuadMesh unit = BuildQuadMesh(pc, GridMode::UnitGrid);
  const QuadMesh planes = BuildQuadMesh(pc, GridMode::CornerPlanes);
  if (c.unitQuads > 0)
    EXPECT_EQ(static_cast<int>(unit.quads.size()), c.unitQuads);
  const QuadLayout a = ComputeQuadLayout(unit);
  const QuadLayout b = ComputeQuadLayout(planes);
  EXPECT_EQ(a.numberOfPatches, c.patches);
  EXPECT_EQ(b.numberOfPatches, c.patches);
  EXPECT_EQ(a.numberOfSingular, c.singular);
  EXPECT_EQ(b.numberOfSingular, c.singular);
  EXPECT_EQ(a.nonRectangularPatches, 0);
  EXPECT_EQ(b.nonRectangularPatches, 0);
  // Every quad's neighbour across a non-separatrix edge is in its patch: patch count <= quads.
  EXPECT_LE(a.numberOfPatches, static_cast<int>(unit.quads.size()));
}

INSTANTIATE_TEST_SUITE_P(Data, Layout, ::testing::ValuesIn(kLayoutCases),
  [](const ::testing::TestParamInfo<LayoutCase>& info) {
    std::string name = info.param.file;
    return name.substr(0, name.find('.')) + "_" + std::to_string(info.index);
  });

TEST(Layout, CubeQuadMeshIsClosedAndOriented)
{
  const QuadMesh m = BuildQuadMesh(DataOnGrid("cube.obj", 1.0 / 3.0), GridMode::UnitGrid);
  EXPECT_EQ(m.quads.size(), 54u);
  EXPECT_EQ(m.points.size(), 56u); // 6*9 quads, V = E - F + 2 = 108 - 54 + 2
  // Outward: the signed volume of the quads (split in triangles) is the cube's volume, 27.
  SurfaceMesh s;
  s.points = m.points;
  for (const auto& q : m.quads)
    s.polygons.push_back({ q[0], q[1], q[2], q[3] });
  EXPECT_NEAR(SignedVolume(s), 27.0, 1e-9);
  const QuadLayout l = ComputeQuadLayout(m);
  EXPECT_EQ(l.numberOfPatches, 6);
  EXPECT_EQ(l.separatrices.size(), 12u);
  for (const auto& chain : l.separatrices)
    EXPECT_EQ(chain.size(), 4u); // a cube edge of length 3 has 4 points
}

TEST(Layout, UnitGridRejectsAFloatPolycube)
{
  const Polycube pc = DataOnGrid("tower_misaligned.obj", 1.0);
  try
  {
    BuildQuadMesh(pc, GridMode::UnitGrid);
    FAIL() << "expected an error";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("non-integer grid coordinate"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ComputeQuadLayout(BuildQuadMesh(pc, GridMode::CornerPlanes)).numberOfPatches, 24);
}

TEST(Layout, AligningTheTowerStepsReducesPatches)
{
  // Moving the right step from z = 1.2 to z = 1 (what the optimisation is for): 24 -> 18 patches.
  Polycube pc = DataOnGrid("tower_misaligned.obj", 0.2);
  for (auto& c : pc.corners)
    if (c.position[2] == 6.0)
      c.position[2] = 5.0;
  const QuadLayout l = ComputeQuadLayout(BuildQuadMesh(pc, GridMode::CornerPlanes));
  EXPECT_EQ(l.numberOfPatches, 18);
  EXPECT_EQ(ComputeQuadLayout(BuildQuadMesh(pc, GridMode::UnitGrid)).numberOfPatches, 18);
}

class VoxelLayout : public ::testing::TestWithParam<std::pair<const char*, int>>
{
};

// Integer polycubes from real meshes (un-jittered voxels, on the voxel grid): both modes agree, every
// patch is a rectangle.
TEST_P(VoxelLayout, ModesAgreeAndPatchesAreRectangles)
{
  VoxelOptions options;
  options.resolution = GetParam().second;
  const SurfaceMesh mesh = ReadOFF(std::string(POLYCUBE_MESH_DIR) + "/" + GetParam().first);
  const SurfaceMesh voxels = MakeVoxelPolycube(mesh, options, nullptr);
  const double cell = ComputeBounds(mesh.points).LongestSide() / options.resolution;
  const Polycube pc = OnGrid(voxels, cell);
  const QuadLayout unit = ComputeQuadLayout(BuildQuadMesh(pc, GridMode::UnitGrid));
  const QuadLayout planes = ComputeQuadLayout(BuildQuadMesh(pc, GridMode::CornerPlanes));
  EXPECT_EQ(unit.numberOfPatches, planes.numberOfPatches);
  EXPECT_EQ(unit.numberOfSingular, planes.numberOfSingular);
  EXPECT_EQ(unit.nonRectangularPatches, 0);
  EXPECT_EQ(planes.nonRectangularPatches, 0);
  EXPECT_GT(unit.numberOfPatches, static_cast<int>(pc.faces.size()));
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, VoxelLayout,
  ::testing::Values(std::make_pair("eight.off", 16), std::make_pair("bunny00.off", 15),
    std::make_pair("fandisk.off", 10), std::make_pair("handle.off", 12)),
  [](const ::testing::TestParamInfo<std::pair<const char*, int>>& info) {
    std::string name = info.param.first;
    return name.substr(0, name.find('.'));
  });
