// Plane merging (the coarsest layout within a distance): its candidates and guards, the alignment Voronoi
// adjacency misses (the thesis's figure 8.1), a distance that forbids it, D = 0, a large D, the measured
// distance against an independent sampling, determinism; and the Graded quad mesh.
#include "Alignment/AlignmentOptimizer.h"
#include "Alignment/PlaneMerge.h"
#include "Alignment/PolycubeValidation.h"
#include "Candidates/CandidatePairs.h"
#include "Candidates/PlaneGuards.h"
#include "Common/Error.h"
#include "Layout/BaseComplex.h"
#include "Layout/QuadLayout.h"
#include "Layout/QuadMesh.h"
#include "Mesh/SurfaceIO.h"
#include "Polycube/BoxUnion.h"
#include "Polycube/PlaneRanks.h"
#include "Polycube/PolycubeExtraction.h"
#include "Polycube/PolycubeSurface.h"
#include "Polycube/VoxelPolycube.h"
#include "TestMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace polycube;

namespace
{

Polycube Extracted(const SurfaceMesh& surface)
{
  return ExtractPolycube(surface, ExtractionOptions()).polycube;
}

// A block (x 0..10, y 0..3, z 0..3) whose front top edge is notched at both ends, the left notch down to
// z = 2, the right one down to z = 2 + gap, with a column (x 4..6) rising to z = 4 between them. The notches'
// inner corners send separatrices across the whole front face at z = 2 and z = 2 + gap: a sliver of patches
// that aligning the two notches removes. They are far apart across x with the column's corners between them:
// no Voronoi face joins them (the thesis's figure 8.1), yet they are neighbouring z planes.
Polycube NotchedBlock(double gap)
{
  VoxelGrid g;
  g.lines[0] = { 0, 1, 4, 6, 9, 10 };
  g.lines[1] = { 0, 1, 3 };
  g.lines[2] = { 0, 2, 2 + gap, 3, 4 };
  g.filled.assign(5 * 2 * 4, 0);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 3; ++k)
        g.filled[g.Index(i, j, k)] = 1;
  g.filled[g.Index(0, 0, 1)] = g.filled[g.Index(0, 0, 2)] = 0; // left notch: x 0..1, y 0..1, z 2..3
  g.filled[g.Index(4, 0, 2)] = 0;                               // right notch: x 9..10, y 0..1, z 2+gap..3
  g.filled[g.Index(2, 0, 3)] = 1;                               // the column: x 4..6, y 0..1, z 3..4
  return Extracted(VoxelBoundary(g, true));
}

std::vector<int> CornersAtZ(const Polycube& pc, double z, double xMin, double xMax)
{
  std::vector<int> ids;
  for (size_t i = 0; i < pc.corners.size(); ++i)
  {
    const Vec3& p = pc.corners[i].position;
    if (p[2] == z && p[0] >= xMin && p[0] <= xMax)
      ids.push_back(static_cast<int>(i));
  }
  return ids;
}

// Distance from point p to triangle abc (Ericson's closest point).
double PointTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0 && d2 <= 0)
    return Norm(ap);
  const Vec3 bp = p - b;
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0 && d4 <= d3)
    return Norm(bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return Norm(p - (a + (d1 / (d1 - d3)) * ab));
  const Vec3 cp = p - c;
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0 && d5 <= d6)
    return Norm(cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return Norm(p - (a + (d2 / (d2 - d6)) * ac));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return Norm(p - (b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)));
  const double denom = 1.0 / (va + vb + vc);
  return Norm(p - (a + (vb * denom) * ab + (vc * denom) * ac));
}

// The largest distance from a dense sample of `from` to the surface `to` (brute force).
double SampledOneSided(const SurfaceMesh& from, const SurfaceMesh& to, int n)
{
  double worst = 0;
  for (const auto& t : from.polygons)
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
      {
        const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
        const Vec3 p = from.points[t[0]] + u * (from.points[t[1]] - from.points[t[0]]) +
          v * (from.points[t[2]] - from.points[t[0]]);
        double nearest = INFINITY;
        for (const auto& s : to.polygons)
          nearest = std::min(nearest, PointTriangle(p, to.points[s[0]], to.points[s[1]], to.points[s[2]]));
        worst = std::max(worst, nearest);
      }
  return worst;
}

PlaneMergeOptions Within(double d)
{
  PlaneMergeOptions o;
  o.maxDistance = d;
  return o;
}

} // namespace

TEST(PlaneGuards, CubeAndTwoBlockTowerCountedByHand)
{
  // A cube: each pair of opposite faces faces each other along its axis.
  EXPECT_EQ(ComputePlaneGuards(Extracted(polycube::testing::UnitCube())).size(), 3u);
  // The two-block tower: along z the base's bottom faces its top (beside the small block) and the small
  // block's top (through the hole), and the base's top faces the small block's top along the hole's rim;
  // along x (and y) the base's two sides, the small block's two sides, and each base side its nearer small
  // side along the rim where the blocks meet: 3 + 4 + 4.
  const Polycube tower = polycube::testing::DataPolycubeOnGrid("two_block_tower.obj", 1.0);
  EXPECT_EQ(ComputePlaneGuards(tower).size(), 11u);
}

TEST(PlaneGuards, ThinSlabAndEdgeEndsAreGuarded)
{
  // Every edge along an axis joins two planes of that axis: they are always guarded.
  const Polycube pc = polycube::testing::DataPolycubeOnGrid("two_block_tower.obj", 1.0);
  const std::vector<PlaneGuard> guards = ComputePlaneGuards(pc);
  auto guarded = [&](int axis, double a, double b) {
    for (const auto& g : guards)
    {
      const double ca = pc.faces[g.faces[0]].coordinate, cb = pc.faces[g.faces[1]].coordinate;
      if (g.axis == axis && ((ca == a && cb == b) || (ca == b && cb == a)))
        return true;
    }
    return false;
  };
  for (const auto& e : pc.edges)
    EXPECT_TRUE(guarded(e.axis, pc.corners[e.corners[0]].position[e.axis], pc.corners[e.corners[1]].position[e.axis]));
}

TEST(PlaneMerge, FindsTheAlignmentVoronoiAdjacencyMisses)
{
  const Polycube pc = NotchedBlock(0.05);
  const std::vector<int> aTop = CornersAtZ(pc, 2.0, 0.0, 1.0), bTop = CornersAtZ(pc, 2.05, 9.0, 10.0);
  ASSERT_EQ(aTop.size(), 4u);
  ASSERT_EQ(bTop.size(), 4u);
  // The thesis's candidates: no Voronoi pair joins the two notches' floors.
  for (const CandidatePair& p : ComputeVoronoiPairs(pc).pairs)
    for (int a : aTop)
      for (int b : bTop)
        EXPECT_FALSE((p.a == a && p.b == b) || (p.a == b && p.b == a)) << "corners " << a << " and " << b;
  // The plane order has them as neighbouring planes, and plane merging aligns them within 0.05.
  const AlignmentResult r = MergePlanes(pc, nullptr, nullptr, Within(0.05));
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.polycube.corners[aTop[0]].position[2], r.polycube.corners[bTop[0]].position[2]);
  EXPECT_LT(r.outputPatches, r.inputPatches);
  EXPECT_LE(r.distance.UpperBound(), 0.05);
  EXPECT_TRUE(ValidatePolycube(r.polycube, pc).valid);
}

TEST(PlaneMerge, ADistanceThatForbidsTheAlignmentKeepsIt)
{
  const Polycube pc = NotchedBlock(0.05);
  // Moving either notch to the other, or both half way, moves the surface 0.025 at least.
  const AlignmentResult r = MergePlanes(pc, nullptr, nullptr, Within(0.02));
  ASSERT_TRUE(r.valid);
  const std::vector<int> aTop = CornersAtZ(pc, 2.0, 0.0, 1.0), bTop = CornersAtZ(pc, 2.05, 9.0, 10.0);
  EXPECT_NE(r.polycube.corners[aTop[0]].position[2], r.polycube.corners[bTop[0]].position[2]);
  EXPECT_LE(r.distance.UpperBound(), 0.02);
}

TEST(PlaneMerge, ZeroDistanceGivesTheInputsOwnLayout)
{
  const Polycube pc = polycube::testing::DataPolycubeOnGrid("bunny_polycube.obj", 0.0, 32);
  const AlignmentResult r = MergePlanes(pc, nullptr, nullptr, Within(0.0));
  ASSERT_TRUE(r.valid);
  for (size_t i = 0; i < pc.corners.size(); ++i)
    EXPECT_EQ(r.polycube.corners[i].position, pc.corners[i].position);
  EXPECT_EQ(r.outputPatches, r.inputPatches);
  EXPECT_EQ(r.distance.estimate, 0.0);
  EXPECT_THROW(MergePlanes(pc, nullptr, nullptr, Within(-1.0)), InputError);
  EXPECT_THROW(MergePlanes(pc, nullptr, nullptr, Within(NAN)), InputError);
}

TEST(PlaneMerge, ALargeDistanceStillGivesAValidPolycubeOfTheInputsGenus)
{
  for (const char* name : { "eight_polycube.obj", "boxes_genus3_polycube.obj", "ring.obj" })
  {
    SCOPED_TRACE(name);
    const Polycube pc = polycube::testing::DataPolycubeOnGrid(name, 0.0, 32);
    const AlignmentResult r = MergePlanes(pc, nullptr, nullptr, Within(0.5 * PolycubeDiagonal(pc)));
    ASSERT_TRUE(r.valid);
    const ValidationResult v = ValidatePolycube(r.polycube, pc);
    EXPECT_TRUE(v.valid) << v.failedCheck;
    EXPECT_EQ(ExtractPolycube(PolycubeSurface(r.polycube), ExtractionOptions()).polycube.genus, pc.genus);
    EXPECT_LE(r.outputPatches, r.inputPatches);
  }
}

TEST(PlaneMerge, ReportedDistanceAgreesWithAnIndependentSampling)
{
  const Polycube pc = polycube::testing::DataPolycubeOnGrid("fandisk_polycube.obj", 0.0, 32);
  const AlignmentResult r = MergePlanes(pc, nullptr, nullptr, Within(0.02 * PolycubeDiagonal(pc)));
  ASSERT_TRUE(r.valid);
  const SurfaceMesh a = PolycubeSurface(pc), b = PolycubeSurface(r.polycube);
  const double sampled = std::max(SampledOneSided(a, b, 12), SampledOneSided(b, a, 12));
  // The sampling sees no farther point than the bound, and comes close to the estimate (its step is at
  // most 1/12 of a triangle's sides).
  EXPECT_LE(sampled, r.distance.UpperBound() + 1e-12);
  EXPECT_GE(sampled, 0.9 * r.distance.estimate);
  EXPECT_GT(r.distance.estimate, 0.0);
}

TEST(PlaneMerge, DeterministicAndNoWorseThanTheInput)
{
#ifdef POLYCUBE_SANITIZED_BUILD
  const char* models[] = { "boxes_genus1_polycube.obj" }; // the small one: sanitizers run 30 times slower
#else
  const char* models[] = { "handle_polycube.obj", "boxes_genus1_polycube.obj" };
#endif
  for (const char* name : models)
  {
    SCOPED_TRACE(name);
    const Polycube pc = polycube::testing::DataPolycubeOnGrid(name, 0.0, 32);
    const PlaneMergeOptions o = Within(0.02 * PolycubeDiagonal(pc));
    const AlignmentResult r1 = MergePlanes(pc, nullptr, nullptr, o), r2 = MergePlanes(pc, nullptr, nullptr, o);
    for (size_t i = 0; i < pc.corners.size(); ++i)
      ASSERT_EQ(r1.polycube.corners[i].position, r2.polycube.corners[i].position);
    EXPECT_LE(r1.outputPatches, r1.inputPatches);
    EXPECT_EQ(r1.outputPatches, LayoutPatches(r1.polycube));
  }
}

// Under the sanitizers everything runs about 30 times slower: the first cases of the same sample.
#ifdef POLYCUBE_SANITIZED_BUILD
constexpr int kGeneratedCases = 3;
#else
constexpr int kGeneratedCases = 14;
#endif

// Polycubes the method was not developed on — box unions of genus 0-3 on uneven lattices with thin slabs,
// extra vertices and jittered planes, and coarse voxel polycubes on quantile lattices — each checked by
// recomputing everything from the output's surface alone: it re-extracts to the input's corners, edges,
// faces and genus with every face one exact plane; its count is the quad mesh's patches of the
// rank-renumbered polycube; a dense sampling of both surfaces finds no point farther than D; and the
// output has no more patches than the input.
TEST(PlaneMerge, GeneratedPolycubesCheckedIndependently)
{
  for (int i = 0; i < kGeneratedCases; ++i)
  {
    SCOPED_TRACE("case " + std::to_string(i));
    SurfaceMesh surface;
    if (i % 7 < 5)
    {
      BoxUnionOptions o;
      o.cells = 5 + i % 3;
      o.boxes = 5 + i % 4;
      o.genus = i % 4;
      o.seed = 11 + 97 * static_cast<uint64_t>(i);
      surface = MakeBoxUnion(o);
    }
    else
    {
      VoxelOptions o;
      o.lattice = VoxelLattice::Quantiles;
      o.resolution = 5 + i % 4;
      o.planeJitter = 0.3;
      o.seed = static_cast<uint64_t>(i);
      surface = MakeVoxelPolycube(ReadSurface(std::string(POLYCUBE_DATA_DIR) +
                                    (i % 2 ? "/fandisk_polycube.obj" : "/eight_polycube.obj")),
        o, nullptr);
    }
    const Polycube pc = polycube::testing::PolycubeOnGrid(surface, 0.0, 32);
    const double d = 0.02 * PolycubeDiagonal(pc);
    const AlignmentResult r = MergePlanes(pc, nullptr, nullptr, Within(d));
    ASSERT_TRUE(r.valid);
    EXPECT_LE(r.outputPatches, r.inputPatches);

    // Validity and counts, from the output surface alone.
    const SurfaceMesh out = PolycubeSurface(r.polycube);
    const Polycube again = ExtractPolycube(out, ExtractionOptions()).polycube;
    EXPECT_EQ(again.corners.size(), pc.corners.size());
    EXPECT_EQ(again.edges.size(), pc.edges.size());
    EXPECT_EQ(again.faces.size(), pc.faces.size());
    EXPECT_EQ(again.genus, pc.genus);
    for (size_t f = 0; f < again.faces.size(); ++f)
      for (const auto& loop : again.faces[f].loops)
        for (int c : loop)
          ASSERT_EQ(again.corners[c].position[LabelAxis(again.faces[f].label)], again.faces[f].coordinate);
    const QuadLayout quads = ComputeQuadLayout(BuildQuadMesh(RankedPolycube(again, RankPlanes(again)), GridMode::UnitGrid));
    EXPECT_EQ(quads.nonRectangularPatches, 0);
    EXPECT_EQ(quads.numberOfPatches, r.outputPatches);

    // The distance, by brute-force sampling (a lower bound of the true one, up to the sampler's rounding):
    // within D.
    const SurfaceMesh in = PolycubeSurface(pc);
    const double sampled = std::max(SampledOneSided(in, out, 4), SampledOneSided(out, in, 4));
    const double rounding = 1e-12 * PolycubeDiagonal(pc);
    EXPECT_LE(sampled, d + rounding);
    EXPECT_LE(sampled, r.distance.UpperBound() + rounding);
  }
}

TEST(QuadMeshGraded, IsTheUnitGridOnAnIntegerPolycube)
{
  for (double spacing : { 1.0, 0.5 })
  {
    const Polycube pc = polycube::testing::DataPolycubeOnGrid("two_block_tower.obj", spacing);
    const QuadMesh unit = BuildQuadMesh(pc, GridMode::UnitGrid), graded = BuildQuadMesh(pc, GridMode::Graded);
    EXPECT_EQ(unit.points, graded.points);
    EXPECT_EQ(unit.quads, graded.quads);
  }
  // On a float polycube: the corner planes, each interval in cells of at most one unit.
  const Polycube jittered = polycube::testing::DataPolycubeOnGrid("bunny_polycube.obj", 0.0, 32);
  const QuadMesh graded = BuildQuadMesh(jittered, GridMode::Graded);
  EXPECT_GT(graded.quads.size(), BuildQuadMesh(jittered, GridMode::CornerPlanes).quads.size());
}
