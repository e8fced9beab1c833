// Branch-and-bound on a presolved problem (BranchAndBound.cpp; its relaxation: Relaxation.cpp), for the
// solver's entry point (qp::Solve, IntegerQP.cpp) and its primal heuristics (BlockDescent.h; the tree's
// neighbourhood search), which solve sub-problems of the same form.
#pragma once

#include "Solver/Search/IntegerQP.h"
#include "Solver/Search/Presolve.h"

#include <chrono>
#include <string>
#include <vector>

namespace polycube
{
namespace qp
{

using Clock = std::chrono::steady_clock;

// Whether the time limit of `options` (0: none), counted from `start`, has passed.
inline bool TimeUp(const Options& options, Clock::time_point start)
{
  return options.timeLimitSeconds > 0 &&
    std::chrono::duration<double>(Clock::now() - start).count() > options.timeLimitSeconds;
}

// What searches cost: sub-problem searches (a primal heuristic's), nodes, LP iterations, strong branchings.
struct SearchCounts
{
  long solves = 0, nodes = 0, lpIterations = 0, strongBranchings = 0;
  void Add(const SearchCounts& other)
  {
    solves += other.solves;
    nodes += other.nodes;
    lpIterations += other.lpIterations;
    strongBranchings += other.strongBranchings;
  }
};

// What one search of a reduced problem ended with.
struct SearchOutcome
{
  Status stop = Status::Optimal;   // Optimal: the tree was exhausted; else the limit that stopped it
  bool haveIncumbent = false;
  std::vector<double> incumbent;   // reduced, centred variables
  double closedBound = kInfinity;  // min LP bound of the nodes pruned by bound
  double openBound = kInfinity;    // min bound of the nodes left open by a limit
  double rootBound = -kInfinity;   // the root LP's value (with the root's cuts)
  double uncutRootBound = -kInfinity; // and before them
  int cuts = 0;                    // the root's cuts (GomoryCuts.h), in the last box
  bool touchedBox = false;         // the incumbent sits on the artificial box (after the widest box: unbounded)
  std::string infeasibleWhy;       // the root LP's contradiction, when it had one
  std::vector<int> conflictRows;   // its model rows
  std::vector<int> treeConflictRows; // the model rows of every infeasible node's certificate (Result's)
  bool treeRowsTraced = true;        // false once a node closed without a certificate of explicit rows
  bool seeded = false;             // the search started from the given solution
  SearchCounts counts; // over all boxes, the heuristics' included (solves: the neighbourhood searches)
  int lpColumns = 0;
};

// Searches `red` within an artificial box for its unbounded variables, widened while the incumbent touches
// it. `seed` (reduced, centred), when given and feasible, is the first incumbent. The time limit of
// `options` counts from `start`. `heuristics`: the tree's neighbourhood search (BranchAndBound.cpp; off
// for the sub-problems of the heuristics themselves).
SearchOutcome SolveReduced(const ReducedProblem& red, const Options& options, Clock::time_point start,
  const std::vector<double>* seed, bool heuristics = true);

// The problem over the variables with free[k] >= 0 (free[k]: their index in it, n of them), every other
// variable fixed at x: rows with one free variable become its bounds, rows without any are dropped (x
// satisfies them), pair terms with one free variable become its own quadratic terms. The constant is left
// out. The sub-problems of the primal heuristics (BlockDescent.h, the tree's neighbourhood search).
ReducedProblem Restrict(const ReducedProblem& red, const std::vector<int>& free, int n, const std::vector<double>& x);

// The primal heuristics' step (the block descent, the neighbourhood search): the variables with free[k] >= 0
// (n of them) solved with the others fixed at x (Restrict), from x as the seed, within the nodes and time of
// `options`. x takes that solution when its objective is below `value` and it satisfies red's rows within
// [lower, upper] (the rows were rewritten in floating point); `value` then is its objective. Returns whether
// x changed.
bool ImproveOnFreeSet(const ReducedProblem& red, const std::vector<int>& free, int n, const Options& options,
  Clock::time_point start, const std::vector<double>& lower, const std::vector<double>& upper,
  std::vector<double>& x, double& value, SearchCounts& counts);

// The relaxation branch-and-bound solves: one epigraph column per convex term of `red`.
RelaxedProblem BuildRelaxation(const ReducedProblem& red);

// The reduced objective at x, and whether x satisfies the rows and the given bounds.
double ReducedObjective(const ReducedProblem& red, const std::vector<double>& x);
bool ReducedFeasible(
  const ReducedProblem& red, const std::vector<double>& x, const std::vector<double>& lower, const std::vector<double>& upper);

} // namespace qp
} // namespace polycube
