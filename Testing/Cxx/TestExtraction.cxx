// Extraction on the hand-made Data polycubes: counts worked out by hand (see Data/README.md).
#include "Common/Error.h"
#include "Polycube/PolycubeExtraction.h"
#include "Polycube/PolycubeGeometry.h"
#include "Mesh/SurfaceIO.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace polycube;

namespace
{

std::string DataFile(const std::string& name)
{
  return std::string(POLYCUBE_DATA_DIR) + "/" + name;
}

struct Expected
{
  const char* file;
  int corners, edges, faces, loops, genus;
  int type1, type2, type3, type4, other; // corner types
};

// Worked out by hand: V - E + sum over faces of (2 - loops of the face) = 2 - 2 genus.
const Expected kCases[] = {
  { "cube.obj", 8, 12, 6, 6, 0, 8, 0, 0, 0, 0 },
  { "l_prism.obj", 12, 18, 8, 8, 0, 10, 0, 2, 0, 0 },
  { "t_prism.obj", 16, 24, 10, 10, 0, 12, 0, 4, 0, 0 },
  { "u_prism.obj", 16, 24, 10, 10, 0, 12, 0, 4, 0, 0 },
  { "stairs.obj", 16, 24, 10, 10, 0, 12, 0, 4, 0, 0 },
  { "tower_misaligned.obj", 16, 24, 10, 10, 0, 12, 0, 4, 0, 0 },
  // bottom block 8 three-convex; top block's 4 top corners three-convex; its 4 foot corners have three
  // concave edges? No: two vertical convex edges... each foot corner has its vertical edge convex and two
  // concave edges along the large top face: one convex, two concave.
  { "two_block_tower.obj", 16, 24, 11, 12, 0, 12, 0, 0, 4, 0 },
  { "ring.obj", 16, 24, 10, 12, 1, 8, 0, 8, 0, 0 },
};

} // namespace

class HandMade : public ::testing::TestWithParam<Expected>
{
};

TEST_P(HandMade, ExactCounts)
{
  const Expected& e = GetParam();
  const ExtractionResult r = ExtractPolycube(ReadOBJ(DataFile(e.file)), ExtractionOptions());
  const Polycube& p = r.polycube;
  EXPECT_EQ(static_cast<int>(p.corners.size()), e.corners);
  EXPECT_EQ(static_cast<int>(p.edges.size()), e.edges);
  EXPECT_EQ(static_cast<int>(p.faces.size()), e.faces);
  int loops = 0;
  for (const auto& f : p.faces)
    loops += static_cast<int>(f.loops.size());
  EXPECT_EQ(loops, e.loops);
  EXPECT_EQ(p.genus, e.genus);
  std::map<CornerType, int> types;
  for (const auto& c : p.corners)
    ++types[c.type];
  EXPECT_EQ(types[CornerType::ThreeConvex], e.type1);
  EXPECT_EQ(types[CornerType::ThreeConcave], e.type2);
  EXPECT_EQ(types[CornerType::TwoConvexOneConcave], e.type3);
  EXPECT_EQ(types[CornerType::OneConvexTwoConcave], e.type4);
  EXPECT_EQ(types[CornerType::Other], e.other);
  EXPECT_FALSE(r.flippedOrientation);
  // Euler relation of the structure itself.
  int faceTerm = 0;
  for (const auto& f : p.faces)
    faceTerm += 2 - static_cast<int>(f.loops.size());
  EXPECT_EQ(e.corners - e.edges + faceTerm, 2 - 2 * e.genus);
}

INSTANTIATE_TEST_SUITE_P(Data, HandMade, ::testing::ValuesIn(kCases),
  [](const ::testing::TestParamInfo<Expected>& info) {
    std::string name = info.param.file;
    return name.substr(0, name.find('.'));
  });

TEST(Extraction, CubeStructureIsConsistent)
{
  const ExtractionResult r = ExtractPolycube(ReadOBJ(DataFile("cube.obj")), ExtractionOptions());
  const Polycube& p = r.polycube;
  for (const auto& edge : p.edges)
  {
    const Vec3 a = p.corners[edge.corners[0]].position, b = p.corners[edge.corners[1]].position;
    for (int axis = 0; axis < 3; ++axis)
    {
      if (axis == edge.axis)
        EXPECT_NE(a[axis], b[axis]);
      else
        EXPECT_EQ(a[axis], b[axis]);
    }
    EXPECT_TRUE(edge.convex);
    EXPECT_NE(LabelAxis(p.faces[edge.faces[0]].label), LabelAxis(p.faces[edge.faces[1]].label));
  }
  for (const auto& corner : p.corners)
  {
    EXPECT_EQ(corner.faces.size(), 3u);
    EXPECT_EQ(corner.edges.size(), 3u);
  }
  // Each face's single loop has 4 corners lying on the face's plane.
  for (const auto& face : p.faces)
  {
    ASSERT_EQ(face.loops.size(), 1u);
    EXPECT_EQ(face.loops[0].size(), 4u);
    for (int c : face.loops[0])
      EXPECT_DOUBLE_EQ(p.corners[c].position[LabelAxis(face.label)], face.coordinate);
  }
}

TEST(Extraction, InvertedSurfaceIsReorientedAndSaysSo)
{
  SurfaceMesh mesh = ReadOBJ(DataFile("l_prism.obj"));
  FlipOrientation(mesh);
  const ExtractionResult r = ExtractPolycube(mesh, ExtractionOptions());
  EXPECT_TRUE(r.flippedOrientation);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("reoriented"), std::string::npos);
  EXPECT_EQ(r.polycube.corners.size(), 12u);
  EXPECT_GT(SignedVolume(r.surface), 0.0);
}

TEST(Extraction, TwoBlockTowerHasAFaceWithAHole)
{
  const ExtractionResult r = ExtractPolycube(ReadOBJ(DataFile("two_block_tower.obj")), ExtractionOptions());
  int withHole = 0;
  for (const auto& f : r.polycube.faces)
  {
    if (f.loops.size() == 2)
    {
      ++withHole;
      EXPECT_EQ(f.label, MakeLabel(2, +1)); // the large block's top
      EXPECT_EQ(f.loops[0].size(), 4u);
      EXPECT_EQ(f.loops[1].size(), 4u);
    }
  }
  EXPECT_EQ(withHole, 1);
}

TEST(Extraction, DeterministicAndIndependentOfScale)
{
  const SurfaceMesh mesh = ReadOBJ(DataFile("stairs.obj"));
  const ExtractionResult a = ExtractPolycube(mesh, ExtractionOptions());
  const ExtractionResult b = ExtractPolycube(mesh, ExtractionOptions());
  ASSERT_EQ(a.polycube.corners.size(), b.polycube.corners.size());
  for (size_t i = 0; i < a.polycube.corners.size(); ++i)
    EXPECT_EQ(a.polycube.corners[i].position, b.polycube.corners[i].position);
  SurfaceMesh scaled = mesh;
  for (auto& p : scaled.points)
    p = 1e5 * p + Vec3{ 3e6, -2e6, 1e6 };
  const ExtractionResult c = ExtractPolycube(scaled, ExtractionOptions());
  EXPECT_EQ(c.polycube.corners.size(), a.polycube.corners.size());
  EXPECT_EQ(c.polycube.edges.size(), a.polycube.edges.size());
  EXPECT_EQ(c.polycube.faces.size(), a.polycube.faces.size());
}

TEST(Extraction, SmallOffAxisNoiseWithinToleranceIsSnapped)
{
  SurfaceMesh mesh = ReadOBJ(DataFile("cube.obj"));
  mesh.points[0][0] += 1e-5; // tilts a few cells by a tiny angle
  const ExtractionResult r = ExtractPolycube(mesh, ExtractionOptions());
  EXPECT_EQ(r.polycube.corners.size(), 8u);
  EXPECT_GT(r.maxSnapDistance, 0.0);
  EXPECT_LT(r.maxSnapDistance, 1e-4);
}

// The collapse the alignment's guards look for besides coincident corners: a corner pressed on to an edge it
// does not end (jittered planes rounded together make collinear edges overlap; every corner stays apart).
TEST(PolycubeGeometry, CornerOnAnEdgeItDoesNotEndIsFound)
{
  Polycube pc = ExtractPolycube(ReadOBJ(DataFile("l_prism.obj")), ExtractionOptions()).polycube;
  EXPECT_TRUE(CornersOnEdges(pc).empty());
  EXPECT_TRUE(CoincidentCorners(pc).empty());
  // An edge along x and a corner it does not end; that corner moved to the edge's middle.
  const PolycubeEdge* along = nullptr;
  for (const PolycubeEdge& e : pc.edges)
    if (e.axis == 0)
    {
      along = &e;
      break;
    }
  ASSERT_NE(along, nullptr);
  int moved = -1;
  for (const PolycubeEdge& e : pc.edges) // a corner sharing no edge with the chosen edge's ends
  {
    for (int c : e.corners)
    {
      bool neighbour = c == along->corners[0] || c == along->corners[1];
      for (const PolycubeEdge& f : pc.edges)
        for (int end : along->corners)
          neighbour = neighbour || (f.corners[0] == c && f.corners[1] == end) || (f.corners[1] == c && f.corners[0] == end);
      if (!neighbour)
        moved = c;
    }
    if (moved >= 0)
      break;
  }
  ASSERT_GE(moved, 0);
  const int a = along->corners[0], b = along->corners[1];
  pc.corners[moved].position = 0.5 * (pc.corners[a].position + pc.corners[b].position);
  std::vector<std::pair<int, int>> expected{ { std::min(moved, a), std::max(moved, a) },
    { std::min(moved, b), std::max(moved, b) } };
  std::sort(expected.begin(), expected.end());
  EXPECT_TRUE(CoincidentCorners(pc).empty()); // every corner is still apart
  EXPECT_EQ(CornersOnEdges(pc), expected);
  // Stretched along x instead (the far x plane moved out: every edge stays on its line): nothing.
  pc = ExtractPolycube(ReadOBJ(DataFile("l_prism.obj")), ExtractionOptions()).polycube;
  double far = -1e300;
  for (const PolycubeCorner& c : pc.corners)
    far = std::max(far, c.position[0]);
  for (PolycubeCorner& c : pc.corners)
    if (c.position[0] == far)
      c.position[0] += 2.0;
  EXPECT_TRUE(CornersOnEdges(pc).empty());
}

TEST(PolycubeGeometry, NoCornerOnAnotherEdgeInTheDataPolycubes)
{
  const int files = polycube::testing::ForEachDataFile([](const std::string&, const std::string& path) {
    const Polycube pc = ExtractPolycube(ReadOBJ(path), ExtractionOptions()).polycube;
    EXPECT_TRUE(CornersOnEdges(pc).empty());
  });
  EXPECT_GT(files, 5);
}
