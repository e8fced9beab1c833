// The worst hexahedra made better, one point at a time, after the untangling: the untangling's energy is a sum
// over all corners, so it settles where a few hexahedra stay poor (a padding hexahedron whose inner point is
// nearly in its surface quad's plane, a surface quad whose corner opens to 166 degrees; BENCHMARKS.md). Each
// point of a hexahedron whose scaled Jacobian is below kImproveBelow is moved by a pattern search (ahead and
// back along three directions and their diagonals, then half the step; from a quarter of its shortest edge):
// an inner point in space, a boundary point on the model's surface (a straightest walk in two tangent
// directions) or along the sharp feature it follows; a point at a feature corner stays. A move is kept when
// it raises the smallest scaled Jacobian of the hexahedra around the point (counted up to kImproveBelow), or
// keeps it and raises their mean: so no hexahedron falls below the worst around it before (the mesh's worst
// never falls, nothing inverts), and a point's good hexahedra give no more than its poor ones need. The worst
// points go first, in a fixed order (the same input, the same result).
#pragma once

#include "Mesh/HexahedralMesh.h"
#include "Volume/ModelSurface.h"

#include <functional>
#include <vector>

namespace polycube
{

// Hexahedra with a scaled Jacobian below this have their points moved. Half: the targets ask for a worst of
// 0.3 and a mean of 0.9; the hexahedra above it are left as the untangling shaped them.
constexpr double kImproveBelow = 0.5;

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

} // namespace polycube
