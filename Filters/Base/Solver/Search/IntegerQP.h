// An exact integer quadratic programming solver for the alignment model (thesis chapter 4), our own, on Eigen.
//
// Problem class: integer variables with bounds; a convex objective that is a sum of
//   W_i x_i^2 + b_i x_i            (per variable, W_i >= 0; w (x - t)^2 is added as a target)
//   w_ij (x_i - x_j)^2             (pair terms, w_ij >= 0)
// plus a constant; linear rows (<=, >=, =). Strict rows are turned into exact non-strict integer rows
// (AddStrictRow; the model is QPModel.h). Method: exact presolve (Presolve.h: equalities merged, positive
// cycles of difference rows detected, rows divided by their coefficients' gcd), then branch-and-bound
// (BranchAndBound.cpp: reliability branching) on the relaxation that replaces every convex term by its
// piecewise-linear interpolation at the integers — whose matrix is totally unimodular when no row couples
// variables other than by differences, so the root is usually already integral — solved by a warm-started
// dual simplex with lazily generated secant rows (an LPEngine, LPEngine.h; DualSimplex.h), with Gomory cuts
// added at the root for the rows that couple more (GomoryCuts.h). A given start is
// first improved by block descent (BlockDescent.h), a heuristic that only ever gives a better incumbent.
//
// The answer is exact: either proven optimal (objective and lower bound equal within `relativeGap`), or, at
// a node/time limit, the best solution found with its bound and gap flagged as not proven; infeasible
// models are reported as infeasible with a reason. Deterministic: same model, same answer.
#pragma once

#include "Solver/Engine/LPEngine.h"
#include "Solver/Model/QPModel.h"

#include <functional>
#include <string>
#include <vector>

namespace polycube
{
namespace qp
{

enum class Status : int
{
  Optimal,    // proven: objective == bound within relativeGap
  Infeasible, // proven: no integer point satisfies the rows
  Unbounded,  // the objective decreases without limit
  NodeLimit,  // stopped by maxNodes: best solution (if any), bound and gap reported
  TimeLimit   // stopped by timeLimitSeconds
};
const char* StatusName(Status status);

// A dense basis inverse takes lpColumns^2 doubles: asked for (BasisKind::Dense) past this many columns the
// solver stops with an error saying so instead of allocating gigabytes.
constexpr int kMaxDenseLPColumns = 12000;

// Branch-and-bound nodes per solve unless told otherwise (the solver's command line and the alignment).
constexpr long kDefaultNodeLimit = 1000000;

// Nodes between the tree's neighbourhood searches (BranchAndBound.cpp), after the root's (why this many:
// BENCHMARKS.md).
constexpr long kDefaultNeighbourhoodInterval = 500;

// Rounds of Gomory cuts at the root (GomoryCuts.h), unless they stall first (what they close: BENCHMARKS.md,
// "Root cuts").
constexpr int kDefaultCutRounds = 20;

// How branch-and-bound picks the variable it branches on (BranchAndBound.cpp): by pseudo-costs, the average
// bound gain per unit of rounding each variable has shown so far.
enum class Branching : int
{
  Reliability = 0, // pseudo-costs learnt first by strong branching (trial solves of both children)
  PseudoCost = 1   // pseudo-costs learnt only from the nodes solved (fewer LP iterations per node, more nodes)
};

// What a solve reports while it runs (Options::progress): the stage ("root cuts" as each round of them
// begins, with its number from 0 and the cuts so far; then "tree"), the tree's nodes so far and open ones,
// the seconds since the solve began, whether it has a solution yet.
struct SearchProgress
{
  long nodes = 0;
  long open = 0;
  double seconds = 0.0;
  bool haveSolution = false;
  const char* stage = "tree";
  int cutRound = 0, cuts = 0;
};

struct Options
{
  long maxNodes = kDefaultNodeLimit; // branch-and-bound nodes at most
  double timeLimitSeconds = 0.0;  // 0: no limit
  double relativeGap = 1e-9;      // proof tolerance: (objective - bound) / max(1, |objective|)
  BasisKind basis = BasisKind::Sparse; // the LP's basis representation (LPEngine.h)
  Branching branching = Branching::Reliability;
  // Open nodes keep their parent's LP basis while these bases take at most this much memory; beyond it a
  // node starts from the engine's current basis (valid for any node, only farther): bounded memory on trees
  // of any size.
  double openBasisMegabytes = 128.0;
  // A neighbourhood search every this many nodes (a primal heuristic: better incumbents, never a bound);
  // 0: at the root only.
  long neighbourhoodInterval = kDefaultNeighbourhoodInterval;
  // Rounds of Gomory cuts at the root (GomoryCuts.h); 0: none.
  int cutRounds = kDefaultCutRounds;
  // Called as each round of the root's cuts begins, then every progressSeconds while the tree search runs (not in its
  // neighbourhood searches), so a long solve is not silent; null: never. It only watches: the search is the
  // same with or without it.
  std::function<void(const SearchProgress&)> progress;
  double progressSeconds = 5.0;
};

struct Result
{
  Status status = Status::Infeasible;
  bool hasSolution = false;
  std::vector<long long> x;
  double objective = kInfinity;
  double bound = -kInfinity;
  double gap = kInfinity;   // relative; 0 when proven optimal
  double rootBound = -kInfinity; // the root LP's bound with its cuts: how much the tree had to close
  double uncutRootBound = -kInfinity; // the root LP's bound before its cuts (Options::cutRounds)
  int cuts = 0;              // the root's Gomory cuts (GomoryCuts.h)
  long nodes = 0;
  long lpIterations = 0;     // of the nodes' and the strong branching's LPs
  long strongBranchings = 0; // candidates tried on both sides (Branching::Reliability)
  long blockSolves = 0;      // sub-problems the start was improved by (BlockDescent.h)
  long neighbourhoodSolves = 0; // the tree's neighbourhood searches (BranchAndBound.cpp)
  int lpColumns = 0;        // columns of the LP relaxation after presolve
  double seconds = 0.0;
  std::string message;      // for Infeasible/Unbounded: the reason; for limits: what stopped it
  // Infeasible: the rows that cannot hold together, when known (indices into the model's rows, ascending).
  std::vector<int> conflictRows;
  // Infeasible with the LP relaxation feasible: the rows of every leaf's Farkas certificate together (with
  // the branching they leave no integer point), when each leaf had one of explicit rows only (no cut, no
  // point closed otherwise); empty else. Presolve's bounds are not traced: the set is a good guess at a
  // contradiction, to be checked (ascending model rows).
  std::vector<int> treeConflictRows;
  bool startUsed = false;   // the starting point satisfied the model and was the first incumbent

  bool Proven() const { return this->status == Status::Optimal || this->status == Status::Infeasible; }
};

// `start`, when given (one value per model variable), is a known solution: when it satisfies every bound and
// row it is the first incumbent, so a limit never leaves the search without a solution and nodes are pruned
// against it from the first; otherwise it is ignored. The answer at the end is exact either way.
Result Solve(const Model& model, const Options& options = Options(), const std::vector<long long>* start = nullptr);

} // namespace qp
} // namespace polycube
