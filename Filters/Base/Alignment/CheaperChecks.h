// Answers to the checks of which attempts conflict (MinimalConflict.h) cheaper than a whole solve: a point
// of an earlier feasible check (CheckWitnesses), and the relaxation an infeasible tree's proof names
// (ConflictFromTree).
#pragma once

#include "Alignment/AlignmentModel.h"
#include "Alignment/MinimalConflict.h"
#include "Solver/Model/QPModel.h"

#include <deque>
#include <functional>
#include <mutex>
#include <utility>
#include <vector>

namespace polycube
{

// The integer points of the latest feasible checks (the variables are the same in every check of a step:
// corners and dummies): a check whose rows one of them satisfies needs no solve.
class CheckWitnesses
{
public:
  // Some kept point satisfies every bound and row of `check`. Safe while checks run side by side (the
  // points change only in Settle).
  bool Answer(const qp::Model& check) const;
  // A feasible check's point (`on`: its attempts), kept once the checks running have settled; safe from
  // any thread.
  void Found(const std::vector<char>& on, const std::vector<long long>& x);
  // Called when no check runs: the points found since join the kept ones in the order of their checks'
  // sets, so which later checks are answered does not depend on which thread finished first.
  void Settle();

private:
  static constexpr size_t kKept = 8;
  std::deque<std::vector<long long>> Kept; // newest first
  std::vector<std::pair<std::vector<char>, std::vector<long long>>> Pending;
  std::mutex PendingLock;
};

// Where an infeasible step's contradiction is, from its proof (issue 29): the rows the Farkas certificates
// of an infeasible tree's leaves name (qp::Result::treeConflictRows) are a few dozen of the model's
// thousands. A minimal conflict of attempts is searched in the relaxation that keeps only those (its checks
// are cheap), then made minimal in the full model (FindMinimalConflictThrough): bunny00 at 40 voxels' step 1
// took 265 solves that way, most of them of the relaxation, instead of 1,265 whole ones (BENCHMARKS.md).
struct TreeConflictSearch
{
  std::function<AlignmentModel(const std::vector<char>& on)> build; // the feasibility model of these attempts
  std::function<qp::Result(const AlignmentModel& check)> solve;     // a check's solve (counted by the caller)
};

// A minimal conflict among `candidates` (the enabled attempts; the background has none of them on) found
// through the rows `treeRows` of `infeasible` name; the full model's `checks` (with `witnesses`, the points
// of its feasible checks) make it minimal there. Empty when the rows name no enabled attempt or do not
// contradict by themselves (presolve's bounds are traced, the artificial box is not): search otherwise.
std::vector<int> ConflictFromTree(const AlignmentModel& infeasible, const std::vector<int>& treeRows,
  const std::vector<char>& enabled, const std::vector<int>& candidates, const ConflictChecks& checks,
  const CheckWitnesses& witnesses, const TreeConflictSearch& search);

} // namespace polycube
