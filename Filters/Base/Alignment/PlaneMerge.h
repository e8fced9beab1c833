// The coarsest layout within a distance: plane merging. A polycube's layout depends only on the order and the
// equalities of its face planes along each axis, so the decision is which neighbouring planes become one,
// while the order and the polycube's validity are kept and the surface moves at most `maxDistance`
// (symmetric Hausdorff distance to the input).
//
// Per axis the planes are levels (distinct corner coordinates, exact). Two levels may merge when a candidate
// pair joins them (VoronoiAdjacency's PlaneOrder mode: every two neighbouring planes) and no guard separates
// any two levels of the run (DummyEdges' plane guards: faces that face each other along the axis, which would
// collapse or touch); a run of merged levels takes the middle of its span, so no plane of it moves more than
// half the span. Among the partitions of each axis into runs of span at most W, a dynamic programme finds
// the one with fewest runs (then the least sum of squared spans: balanced runs, no slivers left beside a
// merge) — exact for that window. The search: W from 2 * maxDistance down, each result measured (layout
// patches, Hausdorff distance), the best kept, then neighbouring runs merged one gap at a time (smallest
// first) while the patch count falls and the distance holds; the best is validated (re-extraction, TetGen)
// and, failing that, the next best. The input itself (no merge) is always a valid answer, so the output never
// has more patches than the input and is never farther than asked.
#pragma once

#include "Alignment/AlignmentOptimizer.h"
#include "Candidates/CandidatePairs.h"
#include "Candidates/PlaneGuards.h"
#include "Polycube/Polycube.h"

#include <functional>
#include <string>
#include <vector>

namespace polycube
{

// How far plane merging may move the surface: in world units, or in % of the input's bounding-box diagonal
// (the filters' property; PlaneMergeOptions::maxDistance is in the polycube's own units). One range for both.
enum class DistanceUnit : int
{
  World = 0,
  PercentOfDiagonal = 1
};
struct DistanceLimit
{
  double value = 2.0;
  DistanceUnit unit = DistanceUnit::PercentOfDiagonal;
};
namespace DistanceRange
{
constexpr ParameterRange value{ 0.0, std::numeric_limits<double>::infinity() };
}

struct PlaneMergeOptions
{
  double maxDistance = 0.0;       // in the polycube's own units (the filters' grid units); >= 0
  double timeLimitSeconds = 0.0;  // the whole search; 0: none (reached: the best found so far)
  bool useTetGen = true;          // TetGen volume check of the result
  double relativeErrorBound = kDefaultRelativeErrorBound; // of the distance measurement, / the diagonal
};

// `candidates` (any pairs; those in state Attract allow their two levels to merge) and `guards`, when null,
// are computed (PlaneOrder pairs, ComputePlaneGuards). The result's polycube has real coordinates (merged
// planes at their runs' middles). Throws InputError on a bad option.
AlignmentResult MergePlanes(const Polycube& input, const std::vector<CandidatePair>* candidates,
  const std::vector<PlaneGuard>* guards, const PlaneMergeOptions& options,
  const std::function<void(double, const std::string&)>& progress = nullptr);

} // namespace polycube
