// The worst hexahedra made better after the untangling, in two steps, each keeping a change only when it
// raises the worst and inverts nothing; then the mean raised, the worst kept.
//
// First their neighbourhood is reshaped (ReshapeAroundWorstHexahedra). The untangling's energy is a sum over
// every corner, so where a few hexahedra are poor it settles with them poor: their corners are few against the
// thousands around them. The same energy (Volume/HexUntangle) runs again over the hexahedra near the poor ones
// only, the poor ones weighing more: each pass multiplies the weight of every hexahedron below kImproveBelow
// by kImproveBelow over its scaled Jacobian (one that stays poor weighs more pass after pass), and moves the
// points whose hexahedra are all within kReshapeRings rings of a poor one (the far mesh stays as the
// untangling left it). A pass is kept only when it raises the worst scaled Jacobian and inverts nothing; the
// first that does not ends it. Unlike the pattern search below, which moves one point while its neighbours
// stay, a pass moves a neighbourhood at once (polycube-eval's B17: 0.068 -> 0.366 in three passes; BENCHMARKS.md).
//
// Then their points are moved one at a time (ImproveWorstHexahedra): a few hexahedra can stay poor (a padding
// hexahedron whose inner point is nearly in its surface quad's plane, a surface quad whose corner opens to 166
// degrees; BENCHMARKS.md). Each point of a hexahedron whose scaled Jacobian is below kImproveBelow is moved by
// a pattern search (ahead and back along three directions and their diagonals, then half the step; from a
// quarter of its shortest edge): an inner point in space, a boundary point on the model's surface (a
// straightest walk in two tangent directions) or along the sharp feature it follows; a point at a feature
// corner stays. A move is kept when it raises the smallest scaled Jacobian of the hexahedra around the point
// (counted up to kImproveBelow), or keeps it and raises their mean: so no hexahedron falls below the worst
// around it before (the mesh's worst never falls, nothing inverts), and a point's good hexahedra give no more
// than its poor ones need. The worst points go first, in a fixed order (the same input, the same result).
//
// Last, the same search at every point (RaiseMeanScaledJacobian), with the same rule for keeping a move: a point
// whose hexahedra are all above kImproveBelow moves while they stay above it and their mean rises (the mesh's
// mean rises by as much, over its size); one below, as above (the worst never falls below the smaller of itself
// and kImproveBelow). The untangling's energy is no measure of the
// scaled Jacobian, so its shapes leave some of the mean to take (polycube-eval's B40: 0.899 -> 0.919, the worst
// as it was; BENCHMARKS.md). The points go a colour at a time (points of one colour share no hexahedron), side
// by side on the machine's cores.
#pragma once

#include "Mesh/HexahedralMesh.h"
#include "Volume/HexQuality.h"
#include "Volume/ModelSurface.h"

#include <functional>
#include <vector>

namespace polycube
{

// Hexahedra with a scaled Jacobian below this are reshaped around and have their points moved. Half: the
// targets ask for a worst of 0.3 and a mean of 0.9; the hexahedra above it are left as the untangling shaped
// them.
constexpr double kImproveBelow = 0.5;

struct WorstReshapeResult
{
  int passes = 0;       // passes kept
  HexQuality quality;   // at the end (as given when none was kept)
};

// `reference`: the hex mesh in polycube space (its corners' targets, Volume/HexUntangle); `model`: its points in
// the model, moved in place; `movable`, `scale`, `surface`, `sliding`, `followsFeature`: as UntangleHexMesh's
// (the points a pass moves are those of them near the poor hexahedra). `passes`: the most passes.
// `progress(pass, worst)`: before each pass but the first.
WorstReshapeResult ReshapeAroundWorstHexahedra(const HexahedralMesh& reference, const std::vector<char>& movable,
  double scale, std::vector<Vec3>& model, int passes, const ModelSurface* surface = nullptr,
  const std::vector<int>& sliding = {}, const std::vector<char>& followsFeature = {},
  const std::function<void(int, double)>& progress = nullptr);

struct WorstImproveResult
{
  int sweeps = 0;        // sweeps over the poor hexahedra's points run
  int moves = 0;         // moves kept
  double before = 0.0;   // the smallest scaled Jacobian before and after
  double after = 0.0;
};

// `topology`: the hex mesh (its points' places are `model`, moved in place); `movable[p]`: an inner point
// (moves in space); `sliding`: boundary points that may move on `surface` (null: none moves), following a
// sharp feature when `followsFeature[p]` (empty: all) and they start on one. `sweeps`: the most sweeps; it
// stops earlier once a sweep takes less than a hundredth of what the poor hexahedra fall short of
// kImproveBelow (summed) and raises the worst by less than a thousandth. `progress(sweep, worst)` before each
// sweep but the first.
WorstImproveResult ImproveWorstHexahedra(const HexahedralMesh& topology, const std::vector<char>& movable,
  std::vector<Vec3>& model, int sweeps, const ModelSurface* surface = nullptr, const std::vector<int>& sliding = {},
  const std::vector<char>& followsFeature = {}, const std::function<void(int, double)>& progress = nullptr);

// A sweep for the mean that raises it by less ends RaiseMeanScaledJacobian: the gains fall sweep after sweep
// (polycube-eval's amogus, its points in the worst-first order: 0.0021, 0.0015, 0.0011, 0.0008, 0.0007, 0.0006,
// 0.0006, 0.0005), the last ones a few ten-thousandths of the mean each.
constexpr double kMeanGain = 5e-4;

struct MeanRaiseResult
{
  int sweeps = 0;        // sweeps over every point run
  int moves = 0;         // moves kept
  double before = 0.0;   // the mean scaled Jacobian before and after
  double after = 0.0;
};

// As ImproveWorstHexahedra's arguments; every point that may move is searched, each sweep, and it stops once a
// sweep raises the mean by less than kMeanGain or moves nothing. `progress(sweep, mean)` before each
// sweep but the first.
MeanRaiseResult RaiseMeanScaledJacobian(const HexahedralMesh& topology, const std::vector<char>& movable,
  std::vector<Vec3>& model, int sweeps, const ModelSurface* surface = nullptr, const std::vector<int>& sliding = {},
  const std::vector<char>& followsFeature = {}, const std::function<void(int, double)>& progress = nullptr);

} // namespace polycube
