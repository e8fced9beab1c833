// The hex mesh of a polycube's volume and its base complex: blocks counted by hand, the same count on every
// lattice and refinement, the hex mesh filling the polycube exactly (volume, boundary = the quad mesh), every
// block a cuboid, non-manifold and invalid input refused.
#include "Common/Error.h"
#include "Layout/HexBaseComplex.h"
#include "Layout/HexLattice.h"
#include "Layout/QuadMesh.h"
#include "Mesh/MeditFile.h"
#include "Mesh/SurfaceIO.h"
#include "Polycube/PlaneRanks.h"
#include "Polycube/PolycubeSurface.h"
#include "Polycube/VoxelPolycube.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

using namespace polycube;

namespace
{

struct BlockCase
{
  const char* file;
  double spacing; // world units per grid cell that makes the polycube integer
  int64_t blocks;
};

// Worked out by hand: each concave edge sends a sheet into the solid on both sides, in its two planes,
// across the whole connected region of inner faces of that plane.
const BlockCase kBlockCases[] = {
  { "cube.obj", 1.0, 1 },            // no concave edge
  { "l_prism.obj", 2.5, 3 },         // one concave edge: two half-planes
  { "t_prism.obj", 1.0, 4 },         // two concave edges: the bar cut in three, the stem
  { "u_prism.obj", 1.0, 5 },         // two concave edges: the base in three, two arms
  { "stairs.obj", 0.4, 6 },          // two concave edges: every one of the six unit cells of the profile
  { "two_block_tower.obj", 1.0, 10 }, // a 3 x 3 x 1 slab with a block on its middle: nine columns + the block
  { "ring.obj", 1.0, 8 },            // four concave edges around the hole: the frame in eight
};

std::vector<HexBlock> Sorted(std::vector<HexBlock> blocks)
{
  std::sort(blocks.begin(), blocks.end(), [](const HexBlock& a, const HexBlock& b) { return a.low < b.low; });
  return blocks;
}

// The boundary faces of the hex mesh, as sorted point-coordinate keys (each face: its four points sorted).
std::set<std::array<Vec3, 4>> HexBoundary(const HexLattice& m)
{
  std::set<std::array<Vec3, 4>> faces;
  const auto& n = m.lattice.size;
  for (int64_t k = 0; k < n[2]; ++k)
    for (int64_t j = 0; j < n[1]; ++j)
      for (int64_t i = 0; i < n[0]; ++i)
        for (int a = 0; a < 3; ++a)
          for (int side = 0; side < 2; ++side)
          {
            int64_t c[3] = { i, j, k };
            int64_t d[3] = { i, j, k };
            d[a] += side ? 1 : -1;
            if (!m.Solid(c[0], c[1], c[2]) || m.Solid(d[0], d[1], d[2]))
              continue;
            const int u = (a + 1) % 3, w = (a + 2) % 3;
            std::array<Vec3, 4> face;
            for (int q = 0; q < 4; ++q)
            {
              int64_t p[3] = { i, j, k };
              p[a] += side;
              p[u] += q & 1;
              p[w] += q >> 1;
              face[q] = m.lattice.Point(p[0], p[1], p[2]);
            }
            std::sort(face.begin(), face.end());
            faces.insert(face);
          }
  return faces;
}

std::set<std::array<Vec3, 4>> QuadFaces(const QuadMesh& q)
{
  std::set<std::array<Vec3, 4>> faces;
  for (const auto& quad : q.quads)
  {
    std::array<Vec3, 4> face;
    for (int c = 0; c < 4; ++c)
      face[c] = q.points[quad[c]];
    std::sort(face.begin(), face.end());
    faces.insert(face);
  }
  return faces;
}

double HexVolume(const HexLattice& m)
{
  double volume = 0;
  const auto& n = m.lattice.size;
  for (int64_t k = 0; k < n[2]; ++k)
    for (int64_t j = 0; j < n[1]; ++j)
      for (int64_t i = 0; i < n[0]; ++i)
        if (m.Solid(i, j, k))
          volume += (m.lattice.lines[0][i + 1] - m.lattice.lines[0][i]) *
            (m.lattice.lines[1][j + 1] - m.lattice.lines[1][j]) * (m.lattice.lines[2][k + 1] - m.lattice.lines[2][k]);
  return volume;
}

// Every block is a cuboid of cells and the blocks partition the hexahedra.
void ExpectCuboidPartition(const HexLattice& m, const HexBaseComplex& c)
{
  int64_t cells = 0;
  for (const auto& b : c.blocks)
  {
    EXPECT_EQ(b.cells, (b.high[0] - b.low[0]) * (b.high[1] - b.low[1]) * (b.high[2] - b.low[2]));
    cells += b.cells;
  }
  EXPECT_EQ(cells, m.numberOfHexahedra);
  if (!c.blockOfCell.empty())
    for (int64_t k = 0; k < m.lattice.size[2]; ++k)
      for (int64_t j = 0; j < m.lattice.size[1]; ++j)
        for (int64_t i = 0; i < m.lattice.size[0]; ++i)
        {
          const int32_t b = c.blockOfCell[m.Index(i, j, k)];
          ASSERT_EQ(b >= 0, m.Solid(i, j, k));
          if (b >= 0)
          {
            const HexBlock& block = c.blocks[static_cast<size_t>(b)];
            ASSERT_TRUE(i >= block.low[0] && i < block.high[0] && j >= block.low[1] && j < block.high[1] &&
              k >= block.low[2] && k < block.high[2]);
          }
        }
}

} // namespace

class HandCountedBlocks : public ::testing::TestWithParam<BlockCase>
{
};

TEST_P(HandCountedBlocks, OnEveryLatticeAndRefinement)
{
  const BlockCase& c = GetParam();
  for (double refine : { 1.0, 0.5, 0.25 })
  {
    SCOPED_TRACE("spacing x " + std::to_string(refine));
    const Polycube pc = polycube::testing::DataPolycubeOnGrid(c.file, c.spacing * refine);
    for (GridMode mode : { GridMode::UnitGrid, GridMode::CornerPlanes, GridMode::Graded })
    {
      const HexLattice mesh = BuildHexLattice(pc, mode);
      const HexBaseComplex complex = ComputeHexBaseComplex(mesh, true);
      EXPECT_EQ(complex.numberOfBlocks, c.blocks) << "mode " << static_cast<int>(mode);
      ExpectCuboidPartition(mesh, complex);
    }
    EXPECT_EQ(polycube::HexBlocks(pc), c.blocks);
  }
}

INSTANTIATE_TEST_SUITE_P(Data, HandCountedBlocks, ::testing::ValuesIn(kBlockCases),
  [](const ::testing::TestParamInfo<BlockCase>& info) {
    std::string name = info.param.file;
    return name.substr(0, name.find('.'));
  });

TEST(HexLattice, CubeRefinedIsEightHexahedraWithTwelveSingularEdgeRuns)
{
  const Polycube pc = polycube::testing::DataPolycubeOnGrid("cube.obj", 0.5);
  const HexLattice mesh = BuildHexLattice(pc, GridMode::UnitGrid);
  EXPECT_EQ(mesh.numberOfHexahedra, 8);
  const HexBaseComplex c = ComputeHexBaseComplex(mesh, false);
  EXPECT_EQ(c.numberOfSingularEdges, 24); // 12 cube edges of 2 hex-mesh edges each, valence 1
  ASSERT_EQ(c.singularRuns.size(), 12u);
  for (const auto& run : c.singularRuns)
  {
    EXPECT_EQ(run.valence, 1);
    EXPECT_EQ(run.length, 2);
  }
  EXPECT_EQ(c.numberOfSheets, 0);
  EXPECT_TRUE(c.blockOfCell.empty());
  // The L-prism's one concave edge: valence 3, and two sheets.
  const HexBaseComplex l = ComputeHexBaseComplex(
    BuildHexLattice(polycube::testing::DataPolycubeOnGrid("l_prism.obj", 2.5), GridMode::UnitGrid), false);
  EXPECT_EQ(std::count_if(l.singularRuns.begin(), l.singularRuns.end(), [](const SingularRun& r) { return r.valence == 3; }), 1);
  EXPECT_EQ(l.numberOfSheets, 2);
}

// Every Data polycube: the hex mesh fills it (volume, and its boundary is the quad mesh of the same
// lattice, face for face), the blocks are cuboids partitioning it, and every lattice gives the same blocks
// (the corner planes, the graded grid, and the unit grid of the rank-renumbered polycube, also refined).
TEST(HexLattice, FillsEveryDataPolycubeAndEveryLatticeAgrees)
{
  const int files = polycube::testing::ForEachDataFile([&](const std::string& name, const std::string& path) {
    const Polycube pc = polycube::testing::DataPolycubeOnGrid(name, 0.0, 32);
    const HexLattice graded = BuildHexLattice(pc, GridMode::Graded);
    EXPECT_NEAR(HexVolume(graded), SignedVolume(PolycubeSurface(pc)), 1e-9 * HexVolume(graded));
    EXPECT_EQ(HexBoundary(graded), QuadFaces(BuildQuadMesh(pc, GridMode::Graded)));
    const HexBaseComplex g = ComputeHexBaseComplex(graded, true);
    ExpectCuboidPartition(graded, g);
    const HexBaseComplex planes = ComputeHexBaseComplex(BuildHexLattice(pc, GridMode::CornerPlanes), false);
    EXPECT_EQ(planes.numberOfBlocks, g.numberOfBlocks);
    EXPECT_EQ(planes.numberOfSheets, g.numberOfSheets);
    Polycube ranked = RankedPolycube(pc, RankPlanes(pc));
    EXPECT_EQ(ComputeHexBaseComplex(BuildHexLattice(ranked, GridMode::UnitGrid), false).numberOfBlocks, g.numberOfBlocks);
    for (auto& corner : ranked.corners)
      for (double& v : corner.position)
        v *= 3;
    for (auto& f : ranked.faces)
      f.coordinate *= 3;
    EXPECT_EQ(ComputeHexBaseComplex(BuildHexLattice(ranked, GridMode::UnitGrid), false).numberOfBlocks, g.numberOfBlocks);
    EXPECT_GE(g.numberOfBlocks, 1);
  });
  EXPECT_GE(files, 20);
}

TEST(HexLattice, RefusesHexahedraMeetingOnlyAlongAnEdge)
{
  // Two cells sharing only an edge (the extraction refuses such a surface; the base complex refuses such
  // cells too, from whatever they come).
  HexLattice m;
  m.lattice.size = { 2, 2, 1 };
  m.lattice.lines[0] = m.lattice.lines[1] = { 0, 1, 2 };
  m.lattice.lines[2] = { 0, 1 };
  m.solid = { 1, 0, 0, 1 };
  m.numberOfHexahedra = 2;
  try
  {
    ComputeHexBaseComplex(m, false);
    ADD_FAILURE() << "accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("meet only along the edge at (1, 1, 0) along z"), std::string::npos) << e.what();
  }
}

TEST(HexLattice, RefusesALatticeTooLargeAndAFloatPolycubeOnTheUnitGrid)
{
  Polycube pc = polycube::testing::DataPolycubeOnGrid("cube.obj", 1.0);
  for (auto& c : pc.corners)
    for (double& v : c.position)
      v *= 1000;
  for (auto& f : pc.faces)
    f.coordinate *= 1000;
  try
  {
    BuildHexLattice(pc, GridMode::UnitGrid);
    ADD_FAILURE() << "a 1000^3 lattice was accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("CornerPlanes"), std::string::npos) << e.what();
  }
  EXPECT_EQ(polycube::HexBlocks(pc), 1);
  const Polycube jittered = polycube::testing::DataPolycubeOnGrid("bunny_polycube.obj", 0.0, 32);
  EXPECT_THROW(BuildHexLattice(jittered, GridMode::UnitGrid), InputError);
}

// The hexahedra in VTK/MEDIT order (right-handed: 1-0 along +x, 3-0 along +y, 4-0 along +z), written as
// MEDIT and read back bit for bit with their block references.
TEST(HexLattice, HexahedraAreRightHandedAndTheMeditFileReadsBack)
{
  const Polycube pc = polycube::testing::DataPolycubeOnGrid("two_block_tower.obj", 0.0, 8);
  const HexLattice mesh = BuildHexLattice(pc, GridMode::Graded);
  const HexBaseComplex complex = ComputeHexBaseComplex(mesh, true);
  const HexahedralMesh hexes = Hexahedra(mesh, &complex.blockOfCell);
  ASSERT_EQ(static_cast<int64_t>(hexes.hexahedra.size()), mesh.numberOfHexahedra);
  for (const auto& h : hexes.hexahedra)
  {
    const Vec3 o = hexes.points[h[0]];
    const Vec3 x = hexes.points[h[1]] - o, y = hexes.points[h[3]] - o, z = hexes.points[h[4]] - o;
    ASSERT_GT(Dot(Cross(x, y), z), 0.0);
    ASSERT_EQ(hexes.points[h[6]] - o, x + y + z);
  }
  std::set<int> references(hexes.references.begin(), hexes.references.end());
  EXPECT_EQ(static_cast<int64_t>(references.size()), complex.numberOfBlocks);
  EXPECT_EQ(*references.begin(), 1);

  const std::string path = (std::filesystem::temp_directory_path() / "polycube_hex_test.mesh").string();
  WriteMedit(path, hexes);
  const HexahedralMesh back = ReadMedit(path);
  EXPECT_EQ(back.points, hexes.points);
  EXPECT_EQ(back.hexahedra, hexes.hexahedra);
  EXPECT_EQ(back.references, hexes.references);
  std::filesystem::remove(path);
  EXPECT_THROW(ReadMedit(POLYCUBE_DATA_DIR "/cube.obj"), InputError);
}
