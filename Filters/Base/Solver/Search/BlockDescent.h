// A primal heuristic for the alignment model's structure. Its difference rows and pair terms alone make
// the relaxation integral (a network matrix); only the coupling rows (for the alignment, the anti-collapse
// half-space rows, which tie a corner's axes together) make it fractional. With every variable but a set
// that no coupling row holds twice fixed at a feasible point, each coupling row bounds one free variable and
// the rest is a network problem again, solved exactly in a node or a few. So from a feasible point, each
// such set in turn (a colour of the conflict graph, grown to a maximal set) is solved with the others fixed,
// and its solution kept when it is better: coordinate descent, every step feasible and never worse. It finds
// good incumbents where branch-and-bound's dives are too deep to reach a leaf (models of thousands of
// corners), so more of the tree is pruned; it proves nothing (the search after it does).
#pragma once

#include "Solver/Search/ReducedSearch.h"

#include <vector>

namespace polycube
{
namespace qp
{

// a x_i - a x_j >= r: a row of the network part; every other row is a coupling row.
bool IsDifferenceRow(const SparseRow& row);

// The free sets of `red` (variable indices, ascending); none when no row couples variables other than by a
// difference.
std::vector<std::vector<int>> FreeSets(const ReducedProblem& red);

// Improves the feasible point `x` (reduced, centred) in place: at most kBlockDescentPasses passes over the
// free sets, each solve at most kBlockDescentNodes nodes, and with a time limit at most
// kBlockDescentTimeShare of it (counted from `start`).
SearchCounts ImproveByBlocks(
  const ReducedProblem& red, const Options& options, Clock::time_point start, std::vector<double>& x);

constexpr int kBlockDescentPasses = 4;
constexpr long kBlockDescentNodes = 2000;
constexpr double kBlockDescentTimeShare = 0.25;

} // namespace qp
} // namespace polycube
