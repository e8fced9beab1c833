// Voronoi adjacencies, the selection of candidate pairs, the corner look-up tables and the dummy edges.
#include "Candidates/CandidatePairs.h"
#include "Candidates/CornerLUT.h"
#include "Candidates/DummyEdges.h"
#include "Polycube/GridMapping.h"
#include "Polycube/PolycubeExtraction.h"
#include "Polycube/PolycubeGeometry.h"
#include "Mesh/SurfaceIO.h"
#include "TestMeshes.h"
#include "Polycube/VoxelPolycube.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>

using namespace polycube;

namespace
{

Polycube OnGrid(const SurfaceMesh& mesh, double spacing)
{
  return polycube::testing::PolycubeOnGrid(mesh, spacing);
}

Polycube Data(const std::string& name, double spacing)
{
  return polycube::testing::DataPolycubeOnGrid(name, spacing);
}

std::map<PairState, int> CountStates(const VoronoiResult& v)
{
  std::map<PairState, int> counts;
  for (const auto& p : v.pairs)
    ++counts[p.state];
  return counts;
}

bool HasPair(const VoronoiResult& v, const Polycube& pc, Vec3 a, Vec3 b, PairState state, int axis)
{
  for (const auto& p : v.pairs)
  {
    const Vec3 &pa = pc.corners[p.a].position, &pb = pc.corners[p.b].position;
    if (((pa == a && pb == b) || (pa == b && pb == a)) && p.state == state && (axis < 0 || p.axis == axis))
      return true;
  }
  return false;
}

} // namespace

TEST(CandidatePairs, LPrismCountedByHand)
{
  // 26 adjacencies: per cap the 10 edges of the L profile's 2D Delaunay triangulation, plus 6 y-edges.
  // Cross pairs between the caps have zero-area Voronoi faces (co-spherical rectangles).
  const Polycube pc = Data("l_prism.obj", 2.5);
  const VoronoiResult v = ComputeVoronoiPairs(pc);
  auto n = CountStates(v);
  EXPECT_EQ(v.pairs.size(), 26u);
  EXPECT_EQ(n[PairState::DroppedEdge], 18);
  EXPECT_EQ(n[PairState::DroppedNeighbour], 6);
  // The reflex corner and the far corner of each cap: level in y (kept), 1 apart in x and z: they attract
  // on x (the lower axis on a tie). The dummy edges then keep them apart.
  EXPECT_EQ(n[PairState::Attract], 2);
  EXPECT_EQ(n[PairState::Aligned], 0);
  for (const auto& p : v.pairs)
    if (p.state == PairState::Attract)
    {
      EXPECT_EQ(p.axis, 0);
      EXPECT_EQ(p.alignedAxes, 1 << 1);
    }
  EXPECT_GT(v.zeroAreaDuals, 0);
}

TEST(CandidatePairs, UPrismCountedByHand)
{
  // Profile A(0,0) B(3,0) C(3,2) D(2,2) E(2,1) F(1,1) G(1,2) H(0,2). Its 2D Delaunay has two co-circular
  // quads (the trapezoid ABEF and the notch square FEDG, whose diagonals have zero-length duals) and four
  // triangles: 13 edges per cap, 26 + 8 y-edges = 34 adjacencies. Per cap: the 8 profile edges are polycube
  // edges; FH (shares G) and EC (shares D) share an edge-neighbour; DG crosses the notch (external); BE and
  // FA are internal, level in y, 1 apart in x and z: they attract on x.
  const Polycube pc = Data("u_prism.obj", 1.0);
  const VoronoiResult v = ComputeVoronoiPairs(pc);
  auto n = CountStates(v);
  EXPECT_EQ(v.pairs.size(), 34u);
  EXPECT_EQ(n[PairState::DroppedEdge], 24);
  EXPECT_EQ(n[PairState::DroppedNeighbour], 4);
  EXPECT_EQ(n[PairState::DroppedExternal], 2);
  EXPECT_EQ(n[PairState::Attract], 4);
  EXPECT_EQ(n[PairState::Aligned], 0);
  for (const auto& p : v.pairs)
    if (p.state == PairState::Attract)
      EXPECT_EQ(p.axis, 0);
}

TEST(CandidatePairs, MisalignedTowerStepsAttractOnZ)
{
  // Profile corners (2, 1) and (4, 1.2) of each cap: the two steps, 0.2 apart in z (1 grid cell at 0.2).
  const Polycube pc = Data("tower_misaligned.obj", 0.2);
  const VoronoiResult v = ComputeVoronoiPairs(pc);
  for (double y : { 0.0, 15.0 })
    EXPECT_TRUE(HasPair(v, pc, { 10, y, 5 }, { 20, y, 6 }, PairState::Attract, 2)) << "cap y = " << y;
  for (const auto& p : v.pairs)
    if (p.state == PairState::Attract)
    {
      const Vec3 d = pc.corners[p.b].position - pc.corners[p.a].position;
      EXPECT_EQ(p.delta, std::abs(d[p.axis]));
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_EQ(d[k] == 0.0, ((p.alignedAxes >> k) & 1) == 1);
        if (d[k] != 0.0)
          EXPECT_GE(std::abs(d[k]), p.delta); // the attraction is on the smallest non-zero delta
      }
    }
}

TEST(CandidatePairs, OnePartnerPerCornerAndAxis)
{
  const Polycube pc = Data("bunny_polycube.obj", 41.3 * 0.08);
  const VoronoiResult v = ComputeVoronoiPairs(pc);
  std::set<std::pair<int, int>> used; // (corner, axis)
  int attract = 0;
  for (const auto& p : v.pairs)
  {
    if (p.state != PairState::Attract)
      continue;
    ++attract;
    EXPECT_TRUE(used.insert({ p.a, p.axis }).second);
    EXPECT_TRUE(used.insert({ p.b, p.axis }).second);
  }
  EXPECT_GT(attract, 10);
}

TEST(CandidatePairs, InvariantUnderPermutationAndTranslation)
{
  const Polycube pc = Data("two_block_tower.obj", 1.0);
  const VoronoiResult reference = ComputeVoronoiPairs(pc);
  auto key = [](const Polycube& p, const VoronoiResult& v, Vec3 shift) {
    std::multiset<std::tuple<Vec3, Vec3, int, int>> s;
    for (const auto& q : v.pairs)
    {
      Vec3 a = p.corners[q.a].position - shift, b = p.corners[q.b].position - shift;
      if (b < a)
        std::swap(a, b);
      s.insert({ a, b, static_cast<int>(q.state), q.axis });
    }
    return s;
  };
  const auto expected = key(pc, reference, { 0, 0, 0 });
  // Renumber the corners by a random permutation (faces, edges and loops follow).
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial)
  {
    std::vector<int> perm(pc.corners.size());
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    Polycube q = pc;
    for (size_t i = 0; i < pc.corners.size(); ++i)
      q.corners[perm[i]] = pc.corners[i];
    for (auto& e : q.edges)
      for (int& c : e.corners)
        c = perm[c];
    for (auto& f : q.faces)
      for (auto& loop : f.loops)
        for (int& c : loop)
          c = perm[c];
    EXPECT_EQ(key(q, ComputeVoronoiPairs(q), { 0, 0, 0 }), expected);
  }
  Polycube moved = pc;
  const Vec3 shift{ 17, -5, 1024 };
  for (auto& c : moved.corners)
    c.position = c.position + shift;
  EXPECT_EQ(key(moved, ComputeVoronoiPairs(moved), shift), expected);
}

TEST(CornerLUT, TablesAgreeWithTheLocalTestForAllTypesAndPatterns)
{
  // One corner of each type: cube (1), a 2x2x2 block missing a voxel (2, its inner corner), the L-prism's
  // reflex corner (3), the small block's foot on the large one (4).
  VoxelGrid notch;
  for (int a = 0; a < 3; ++a)
    notch.lines[a] = { 0, 1, 2 };
  notch.filled.assign(8, 1);
  notch.filled[notch.Index(1, 1, 1)] = 0;
  const Polycube notched = OnGrid(VoxelBoundary(notch, true), 1.0);
  const Polycube cases[] = { Data("cube.obj", 1.0), notched, Data("l_prism.obj", 2.5), Data("two_block_tower.obj", 1.0) };
  const CornerType types[] = { CornerType::ThreeConvex, CornerType::ThreeConcave, CornerType::TwoConvexOneConcave,
    CornerType::OneConvexTwoConcave };
  for (int t = 0; t < 4; ++t)
  {
    const Polycube& pc = cases[t];
    int tested = 0;
    for (size_t c = 0; c < pc.corners.size(); ++c)
    {
      if (pc.corners[c].type != types[t])
        continue;
      ++tested;
      int internal = 0;
      for (int pattern = 0; pattern < 8; ++pattern)
      {
        const Vec3 d{ (pattern & 1 ? 1.0 : -1.0) * 0.93, (pattern & 2 ? 1.0 : -1.0) * 1.37, (pattern & 4 ? 1.0 : -1.0) * 0.61 };
        const bool lut = DirectionInternal(pc, static_cast<int>(c), d, 1e-3);
        const bool local = DirectionInternalLocal(pc, static_cast<int>(c), d, 1e-3);
        EXPECT_EQ(lut, local) << "type " << t + 1 << " corner " << c << " pattern " << pattern;
        internal += lut ? 1 : 0;
      }
      // The solid fills 1, 7, 3 and 5 of the 8 octants around corners of types 1 to 4.
      const int octants[] = { 1, 7, 3, 5 };
      EXPECT_EQ(internal, octants[t]) << "type " << t + 1;
    }
    EXPECT_GT(tested, 0) << "no corner of type " << t + 1;
  }
}

TEST(CornerLUT, DerivedTable43)
{
  // A B C -> internal: only - + -, - - +, - - -.
  const bool expected[8] = { true, true, true, false, false, false, false, false }; // index: A<<2 | B<<1 | C
  for (int i = 0; i < 8; ++i)
    EXPECT_EQ(LUTInternal(CornerType::TwoConvexOneConcave, { (i & 4) != 0, (i & 2) != 0, (i & 1) != 0 }), expected[i]) << i;
}

struct DummyCase
{
  const char* file;
  double spacing;
  int dummies, outside;
};

TEST(DummyEdges, CountedByHand)
{
  // L: per cap the reflex corner's two edges run inside to the far faces. U: per cap 4 inside and 2 across
  // the notch (outside). Two-block tower: 4 down through the big block, 8 along its top face to its edges.
  const DummyCase cases[] = { { "l_prism.obj", 2.5, 4, 0 }, { "u_prism.obj", 1.0, 12, 4 },
    { "two_block_tower.obj", 1.0, 12, 0 }, { "cube.obj", 1.0, 0, 0 } };
  for (const auto& c : cases)
  {
    const Polycube pc = Data(c.file, c.spacing);
    const std::vector<DummyVertex> d = ComputeDummies(pc);
    EXPECT_EQ(static_cast<int>(d.size()), c.dummies) << c.file;
    int outside = 0;
    for (const auto& v : d)
    {
      EXPECT_GT(v.length, 0);
      EXPECT_EQ(LabelAxis(pc.faces[v.face].label), v.axis);
      Vec3 mid = pc.corners[v.corner].position;
      mid[v.axis] += 0.5 * v.sign * v.length;
      // outside: neither strictly inside nor on a face (dummies may run along a face)
      bool onFace = false;
      for (size_t f = 0; f < pc.faces.size(); ++f)
      {
        const int n = LabelAxis(pc.faces[f].label);
        onFace = onFace || (pc.corners[pc.faces[f].loops[0][0]].position[n] == mid[n] &&
          FaceContains(pc, static_cast<int>(f), mid[(n + 1) % 3], mid[(n + 2) % 3]));
      }
      outside += (SolidContains(pc, mid) || onFace) ? 0 : 1;
    }
    EXPECT_EQ(outside, c.outside) << c.file;
  }
  // The tower's foot edges end on the big block's top edges: those dummies lie on an edge.
  const Polycube tower = Data("two_block_tower.obj", 1.0);
  int onEdge = 0;
  for (const auto& v : ComputeDummies(tower))
    onEdge += v.onEdge >= 0 ? 1 : 0;
  EXPECT_EQ(onEdge, 8);
}

TEST(DummyEdges, AABBTreeMatchesBruteForceOnAllData)
{
  const char* files[] = { "cube.obj", "l_prism.obj", "t_prism.obj", "u_prism.obj", "stairs.obj", "tower_misaligned.obj",
    "two_block_tower.obj", "ring.obj", "bunny_polycube.obj", "fandisk_polycube.obj", "eight_polycube.obj",
    "handle_polycube.obj", "bear_polycube.obj", "man_polycube.obj", "double_torus_polycube.obj" };
  for (const char* file : files)
  {
    const Polycube pc = Data(file, 1.0);
    const auto fast = ComputeDummies(pc);
    const auto slow = ComputeDummiesBruteForce(pc);
    ASSERT_EQ(fast.size(), slow.size()) << file;
    for (size_t i = 0; i < fast.size(); ++i)
    {
      EXPECT_EQ(fast[i].corner, slow[i].corner) << file;
      EXPECT_EQ(fast[i].face, slow[i].face) << file;
      EXPECT_EQ(fast[i].length, slow[i].length) << file;
      EXPECT_EQ(fast[i].onEdge, slow[i].onEdge) << file;
    }
  }
}
