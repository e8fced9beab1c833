// The worst hexahedra after the untangling: reshaped around them with their corners weighing more
// (Volume/WorstHexahedra), then improved point by point (Volume/WorstHexahedra); then the mean raised point by
// point. Each raises the worst (the last, the mean, the worst kept up to 0.5), never inverts, moves only what it
// may and gives the same points twice.
#include "Volume/HexQuality.h"
#include "Volume/HexUntangle.h"
#include "Volume/ModelSurface.h"
#include "Volume/WorstHexahedra.h"
#include "TestHexMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace polycube;
using polycube::testing::BoundarySurface;
using polycube::testing::BoxHexMesh;

namespace
{
// `run(points, most)` (returning the sweeps or passes run) from `start` at `most` gives `at` again; at 0 it
// runs none and moves nothing.
template <class Run>
void ExpectRepeatableAndSkippable(const std::vector<Vec3>& start, const std::vector<Vec3>& at, int most,
  const Run& run)
{
  std::vector<Vec3> again = start;
  run(again, most);
  EXPECT_EQ(again, at);
  std::vector<Vec3> skipped = start;
  EXPECT_EQ(run(skipped, 0), 0);
  EXPECT_EQ(skipped, start);
}
} // namespace

TEST(WorstHexahedra, PoorHexahedraImproveAndNothingFalls)
{
  const HexahedralMesh box = BoxHexMesh(4, 4, 4);
  auto id = [](int i, int j, int k) { return i + 5 * (j + 5 * k); };
  std::vector<Vec3> start = box.points;
  start[id(1, 1, 1)] = { 1.32, 1.32, 1.32 };
  start[id(2, 1, 1)] = { 2.0, 1.1, 1.15 };
  start[id(2, 2, 4)] = { 2.4, 2.4, 4.0 };
  std::vector<char> movable(box.points.size(), 0);
  for (int k = 1; k < 4; ++k)
    for (int j = 1; j < 4; ++j)
      for (int i = 1; i < 4; ++i)
        movable[id(i, j, k)] = 1;
  const ModelSurface surface(BoundarySurface(box, box.points));
  const std::vector<int> sliding{ id(2, 2, 4) };
  const HexQuality before = MeasureHexQuality(HexahedralMesh{ start, box.hexahedra, {} });
  ASSERT_GT(before.minimum, 0.0);
  ASSERT_LT(before.minimum, 0.3);
  std::vector<Vec3> at = start;
  int sweepsReported = 0;
  const WorstImproveResult result = ImproveWorstHexahedra(box, movable, at, 20, &surface, sliding, {},
    [&](int sweep, double worst) {
      EXPECT_EQ(sweep, ++sweepsReported);
      EXPECT_GE(worst, before.minimum);
    });
  const HexQuality after = MeasureHexQuality(HexahedralMesh{ at, box.hexahedra, {} });
  EXPECT_EQ(result.before, before.minimum);
  EXPECT_EQ(result.after, after.minimum);
  EXPECT_GE(after.minimum, kImproveBelow) << "the worst was " << before.minimum;
  EXPECT_GT(after.mean, before.mean);
  EXPECT_GT(result.moves, 0);
  EXPECT_EQ(result.sweeps, sweepsReported + 1);
  for (size_t p = 0; p < at.size(); ++p)
    if (!movable[p] && static_cast<int>(p) != sliding[0])
      EXPECT_EQ(at[p], start[p]) << "fixed point " << p << " moved";
  for (const auto& hex : box.hexahedra) // the scaled Jacobian does not see lengths: the search keeps them
    for (int c = 0; c < 8; ++c)
      for (int n : kHexCornerNeighbours[c])
        EXPECT_GE(Norm(at[hex[n]] - at[hex[c]]), 0.5 * Norm(start[hex[n]] - start[hex[c]]));
  EXPECT_NEAR(at[sliding[0]][2], 4.0, 1e-12) << "the face point left the top face";
  EXPECT_LT(Norm(at[sliding[0]] - Vec3{ 2, 2, 4 }), Norm(start[sliding[0]] - Vec3{ 2, 2, 4 }));
  ExpectRepeatableAndSkippable(start, at, 20, [&](std::vector<Vec3>& points, int sweeps) {
    return ImproveWorstHexahedra(box, movable, points, sweeps, &surface, sliding).sweeps;
  });
}

TEST(WorstReshaping, TheNeighbourhoodOfThePoorMovesTheRestStays)
{
  // An 8-cube block: an inner point pushed along its diagonal (its eight hexahedra poor), a top-face point
  // pushed along the face (its four padding-like hexahedra poor), and a far inner point moved a little (its
  // hexahedra not poor, more than three rings from the poor ones): the pass moves the first two's
  // neighbourhoods, not the third.
  constexpr int n = 8;
  const HexahedralMesh box = BoxHexMesh(n, n, n);
  auto id = [](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  std::vector<Vec3> start = box.points;
  start[id(2, 2, 2)] = { 2.3, 2.3, 2.3 };
  start[id(2, 6, 8)] = { 2.4, 6.3, 8.0 };
  start[id(7, 7, 2)] = { 7.12, 7.0, 2.0 };
  std::vector<char> movable(box.points.size(), 0);
  for (int k = 1; k < n; ++k)
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n; ++i)
        movable[id(i, j, k)] = 1;
  std::vector<int> sliding;
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i)
      sliding.push_back(id(i, j, n));
  const ModelSurface surface(BoundarySurface(box, box.points));
  const HexQuality before = MeasureHexQuality(HexahedralMesh{ start, box.hexahedra, {} });
  ASSERT_GT(before.minimum, 0.0);
  ASSERT_LT(before.minimum, 0.3);
  const auto poorAt = [&](int p) {
    double worst = 1.0;
    for (size_t h = 0; h < box.hexahedra.size(); ++h)
      for (int q : box.hexahedra[h])
        if (q == p)
          worst = std::min(worst, before.scaledJacobian[h]);
    return worst;
  };
  ASSERT_LT(poorAt(id(2, 6, 8)), kImproveBelow);
  ASSERT_GT(poorAt(id(7, 7, 2)), kImproveBelow) << "the far point's hexahedra must not be poor";

  std::vector<Vec3> at = start;
  int reported = 0;
  const WorstReshapeResult result =
    ReshapeAroundWorstHexahedra(box, movable, 1.0, at, 5, &surface, sliding, {}, [&](int pass, double worst) {
      EXPECT_EQ(pass, ++reported);
      EXPECT_GE(worst, before.minimum);
    });
  const HexQuality after = MeasureHexQuality(HexahedralMesh{ at, box.hexahedra, {} });
  EXPECT_GE(result.passes, 1);
  EXPECT_LE(result.passes, 5);
  EXPECT_EQ(result.quality.minimum, after.minimum);
  EXPECT_EQ(after.inverted, 0);
  EXPECT_GT(after.minimum, kImproveBelow) << "the worst was " << before.minimum;
  EXPECT_EQ(at[id(7, 7, 2)], start[id(7, 7, 2)]) << "a point far from the poor hexahedra moved";
  EXPECT_EQ(at[id(8, 8, 8)], start[id(8, 8, 8)]) << "a fixed point moved";
  EXPECT_NE(at[id(2, 2, 2)], start[id(2, 2, 2)]);
  EXPECT_NEAR(at[id(2, 6, 8)][2], 8.0, 1e-12) << "the face point left the top face";
  EXPECT_LT(Norm(at[id(2, 6, 8)] - Vec3{ 2, 6, 8 }), Norm(start[id(2, 6, 8)] - Vec3{ 2, 6, 8 }));

  ExpectRepeatableAndSkippable(start, at, 5, [&](std::vector<Vec3>& points, int passes) {
    return ReshapeAroundWorstHexahedra(box, movable, 1.0, points, passes, &surface, sliding).passes;
  });
  std::vector<Vec3> good = box.points; // nothing poor: nothing to do
  const WorstReshapeResult none = ReshapeAroundWorstHexahedra(box, movable, 1.0, good, 5);
  EXPECT_EQ(none.passes, 0);
  EXPECT_EQ(good, box.points);
}

TEST(WorstReshaping, HeavierHexahedraAreShapedFirst)
{
  // The untangling's energy with one hexahedron's corners weighing a thousand times more: that hexahedron's
  // corners end closer to their targets (a unit cube's) than with equal weights, from the same sheared start.
  const HexahedralMesh box = BoxHexMesh(3, 3, 3);
  auto id = [](int i, int j, int k) { return i + 4 * (j + 4 * k); };
  std::vector<Vec3> start = box.points;
  for (int k = 0; k <= 3; ++k) // the boundary sheared: no inner place makes every hexahedron a cube
    for (int j = 0; j <= 3; ++j)
      for (int i = 0; i <= 3; ++i)
        start[id(i, j, k)][0] += 0.35 * k * (i == 0 || i == 3 || j == 0 || j == 3 || k == 0 || k == 3);
  std::vector<char> movable(box.points.size(), 0);
  for (int k = 1; k < 3; ++k)
    for (int j = 1; j < 3; ++j)
      for (int i = 1; i < 3; ++i)
        movable[id(i, j, k)] = 1;
  std::vector<Vec3> equal = start, weighted = start;
  UntangleHexMesh(box, movable, 1.0, equal, 50);
  std::vector<double> weight(box.hexahedra.size(), 1.0);
  const size_t corner = 0; // hexahedron (0, 0, 0): a corner of the block
  weight[corner] = 1000.0;
  UntangleHexMesh(box, movable, 1.0, weighted, 50, nullptr, {}, {}, nullptr, &weight);
  // The energy's shape term over the hexahedron's eight corners (its target a unit cube: J is its edges).
  const auto shape = [&](const std::vector<Vec3>& points) {
    double sum = 0.0;
    for (int c = 0; c < 8; ++c)
    {
      const auto& hex = box.hexahedra[corner];
      const Vec3 e0 = points[hex[kHexCornerNeighbours[c][0]]] - points[hex[c]];
      const Vec3 e1 = points[hex[kHexCornerNeighbours[c][1]]] - points[hex[c]];
      const Vec3 e2 = points[hex[kHexCornerNeighbours[c][2]]] - points[hex[c]];
      sum += (Dot(e0, e0) + Dot(e1, e1) + Dot(e2, e2)) / std::cbrt(std::pow(Dot(Cross(e0, e1), e2), 2));
    }
    return sum;
  };
  EXPECT_LT(shape(weighted), shape(equal) - 1e-3);
  EXPECT_EQ(MeasureHexQuality(HexahedralMesh{ weighted, box.hexahedra, {} }).inverted, 0);
}

TEST(MeanRaising, EveryPointMovesForTheMeanAndTheWorstStays)
{
  // A box whose inner points are warped by a smooth wave (every hexahedron fair, none a box), with one poor
  // hexahedron; its top face's middle point slides on the top.
  const HexahedralMesh box = BoxHexMesh(4, 4, 4);
  auto id = [](int i, int j, int k) { return i + 5 * (j + 5 * k); };
  std::vector<Vec3> start = box.points;
  std::vector<char> movable(box.points.size(), 0);
  for (int k = 1; k < 4; ++k)
    for (int j = 1; j < 4; ++j)
      for (int i = 1; i < 4; ++i)
      {
        movable[id(i, j, k)] = 1;
        Vec3& p = start[id(i, j, k)];
        p = p + Vec3{ 0.25 * std::sin(1.3 * p[1]), 0.2 * std::sin(0.9 * p[2] + 0.5), 0.15 * std::cos(1.1 * p[0]) };
      }
  start[id(1, 1, 1)] = start[id(1, 1, 1)] + Vec3{ 0.2, 0.2, 0.2 };
  start[id(2, 2, 4)] = { 2.3, 2.2, 4.0 };
  const ModelSurface surface(BoundarySurface(box, box.points));
  const std::vector<int> sliding{ id(2, 2, 4) };
  const HexQuality before = MeasureHexQuality(HexahedralMesh{ start, box.hexahedra, {} });
  ASSERT_GT(before.minimum, 0.0);
  ASSERT_LT(before.minimum, kImproveBelow);
  std::vector<Vec3> at = start;
  int sweepsReported = 0;
  double lastMean = before.mean;
  const MeanRaiseResult result = RaiseMeanScaledJacobian(box, movable, at, 20, &surface, sliding, {},
    [&](int sweep, double mean) {
      EXPECT_EQ(sweep, ++sweepsReported);
      EXPECT_GE(mean, lastMean + kMeanGain); // a sweep that gained less was the last
      lastMean = mean;
    });
  const HexQuality after = MeasureHexQuality(HexahedralMesh{ at, box.hexahedra, {} });
  EXPECT_DOUBLE_EQ(result.before, before.mean);
  EXPECT_DOUBLE_EQ(result.after, after.mean);
  EXPECT_GT(after.mean, before.mean + 0.02) << "from " << before.mean;
  EXPECT_GE(after.minimum, before.minimum); // the worst never falls, nothing inverts
  EXPECT_EQ(after.inverted, 0);
  EXPECT_GT(result.moves, 0);
  EXPECT_EQ(result.sweeps, sweepsReported + 1);
  EXPECT_GT(result.sweeps, 1);
  for (size_t p = 0; p < at.size(); ++p)
    if (!movable[p] && static_cast<int>(p) != sliding[0])
      EXPECT_EQ(at[p], start[p]) << "fixed point " << p << " moved";
  EXPECT_NEAR(at[sliding[0]][2], 4.0, 1e-12) << "the face point left the top face";
  ExpectRepeatableAndSkippable(start, at, 20, [&](std::vector<Vec3>& points, int sweeps) {
    return RaiseMeanScaledJacobian(box, movable, points, sweeps, &surface, sliding).sweeps;
  });
  // The poor hexahedra's displaced point held: it stays, the others mend them around it.
  std::vector<char> held = movable;
  held[id(1, 1, 1)] = 0;
  std::vector<Vec3> around = start;
  RaiseMeanScaledJacobian(box, held, around, 20, &surface, sliding);
  const HexQuality aroundHeld = MeasureHexQuality(HexahedralMesh{ around, box.hexahedra, {} });
  EXPECT_EQ(around[id(1, 1, 1)], start[id(1, 1, 1)]);
  EXPECT_GE(aroundHeld.minimum, before.minimum);
  EXPECT_GT(aroundHeld.mean, before.mean);
  // The box itself: every scaled Jacobian 1, nowhere to go.
  std::vector<Vec3> exact = box.points;
  const MeanRaiseResult still = RaiseMeanScaledJacobian(box, movable, exact, 20, &surface, sliding);
  EXPECT_EQ(still.moves, 0);
  EXPECT_EQ(still.sweeps, 1);
  EXPECT_EQ(exact, box.points);
}
