// An exact integer quadratic programming solver for the alignment model (thesis chapter 4), our own, on Eigen.
//
// Problem class: integer variables with bounds; a convex objective that is a sum of
//   W_i x_i^2 + b_i x_i            (per variable, W_i >= 0; w (x - t)^2 is added as a target)
//   w_ij (x_i - x_j)^2             (pair terms, w_ij >= 0)
// plus a constant; linear rows (<=, >=, =). Strict rows are turned into exact non-strict integer rows
// (AddStrictRow). Method (see IntegerQP.cpp): exact presolve (equalities merged, positive cycles of
// difference rows detected), then branch-and-bound on the relaxation that replaces every convex term by its
// piecewise-linear interpolation at the integers — whose matrix is totally unimodular when no row couples
// variables other than by differences, so the root is usually already integral — solved by a warm-started
// dual simplex with lazily generated secant rows.
//
// The answer is exact: either proven optimal (objective and lower bound equal within `relativeGap`), or, at
// a node/time limit, the best solution found with its bound and gap flagged as not proven; infeasible
// models are reported as infeasible with a reason. Deterministic: same model, same answer.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace polycube
{
namespace qp
{

constexpr double kInfinity = std::numeric_limits<double>::infinity();

enum class Sense : int
{
  LessEqual,
  GreaterEqual,
  Equal
};

struct Variable
{
  std::string name;
  double lower = -kInfinity;
  double upper = kInfinity;
  double quadratic = 0.0; // W: coefficient of x^2 (>= 0)
  double linear = 0.0;    // b: coefficient of x
};

struct TargetTerm
{
  int i = -1;
  double weight = 0.0; // weight * (x_i - value)^2, kept in this form: exact for huge coordinates
  double value = 0.0;
};

struct PairTerm
{
  int i = -1, j = -1;
  double weight = 0.0; // weight * (x_i - x_j)^2
};

struct Row
{
  std::string name;
  std::vector<std::pair<int, double>> terms; // (variable, coefficient)
  Sense sense = Sense::GreaterEqual;
  double rhs = 0.0;
};

struct Model
{
  std::vector<Variable> variables;
  std::vector<TargetTerm> targets;
  std::vector<PairTerm> pairs;
  std::vector<Row> rows;
  double constant = 0.0;

  int AddVariable(const std::string& name, double lower = -kInfinity, double upper = kInfinity);
  // weight * (x_i - target)^2
  void AddTarget(int i, double weight, double target);
  void AddPair(int i, int j, double weight);
  void AddRow(const std::string& name, std::vector<std::pair<int, double>> terms, Sense sense, double rhs);
  // sum(terms) < rhs (strictLess) or > rhs: coefficients are scaled by the smallest power of two that makes
  // them integers (throws InputError past 2^30), then the row is the exact integer row
  // sum <= ceil(rhs) - 1 (or sum >= floor(rhs) + 1).
  void AddStrictRow(const std::string& name, std::vector<std::pair<int, double>> terms, bool strictLess, double rhs);

  double Objective(const std::vector<long long>& x) const;
  // "" when x satisfies every bound and row, else the first violated one's name.
  std::string FirstViolation(const std::vector<long long>& x) const;
  // Throws InputError when the model is outside the solver's class (negative weights, bad ids, NaN).
  void Validate() const;
};

enum class Status : int
{
  Optimal,    // proven: objective == bound within relativeGap
  Infeasible, // proven: no integer point satisfies the rows
  Unbounded,  // the objective decreases without limit
  NodeLimit,  // stopped by maxNodes: best solution (if any), bound and gap reported
  TimeLimit   // stopped by timeLimitSeconds
};
const char* StatusName(Status status);

// The LP relaxation keeps a dense inverse of its basis (lpColumns^2 doubles): past this many columns the
// solver stops with an error saying so instead of allocating gigabytes and refactoring for hours. A
// sparse factorization would lift it (README, "Limits").
constexpr int kMaxDenseLPColumns = 12000;

// Finite variable bounds must lie within +-2^52, where doubles hold every integer exactly.
constexpr double kMaxIntegerBound = 4503599627370496.0;

struct Options
{
  long maxNodes = 2000000;        // branch-and-bound nodes at most
  double timeLimitSeconds = 0.0;  // 0: no limit
  double relativeGap = 1e-9;      // proof tolerance: (objective - bound) / max(1, |objective|)
};

struct Result
{
  Status status = Status::Infeasible;
  bool hasSolution = false;
  std::vector<long long> x;
  double objective = kInfinity;
  double bound = -kInfinity;
  double gap = kInfinity;   // relative; 0 when proven optimal
  long nodes = 0;
  long lpIterations = 0;
  int lpColumns = 0;        // columns of the LP relaxation after presolve (its basis is dense: n x n)
  double seconds = 0.0;
  std::string message;      // for Infeasible/Unbounded: the reason; for limits: what stopped it
  std::vector<std::string> conflict; // Infeasible: names of rows that cannot hold together, when known

  bool Proven() const { return this->status == Status::Optimal || this->status == Status::Infeasible; }
};

Result Solve(const Model& model, const Options& options = Options());

} // namespace qp
} // namespace polycube
