// The LP engine of the integer QP solver: a dual simplex in row-active-set form for
//   min c^T x  s.t.  G x >= h (explicit rows),  lo <= x <= hi (coordinates),
//                    t_k >= f_k(a) + s_k(a) (v_k - a) for every integer a (implicit secant rows),
// where v_k = x_i - x_j + offset (or x_i + offset) and f_k(v) = W v^2 + b v is convex; the secant rows of
// f_k at consecutive integers make t_k >= the piecewise-linear interpolation of f_k. Secant rows are never
// stored: the most violated one is generated when needed (lazy cuts).
//
// Why this form: the problems have few columns (one per distinct face plane and per convex term) and many
// rows, most of them inactive; the basis is n x n (n = columns) and adding rows or changing bounds keeps the
// current basis dual feasible, so branch-and-bound nodes warm-start from their parent's basis.
#pragma once

#include <Eigen/Dense>

#include <functional>

#include <cstdint>
#include <string>
#include <vector>

namespace polycube
{
namespace qp
{

struct SparseRow
{
  std::vector<int> cols;
  std::vector<double> vals;
  double rhs = 0.0; // sum vals * x[cols] >= rhs
  std::string name;
};

struct ConvexTerm
{
  int i = -1, j = -1;   // v = x_i - x_j + offset, or x_i + offset when j < 0
  double offset = 0.0;  // integer
  double W = 0.0, b = 0.0; // f(v) = W v^2 + b v
  int epigraph = -1;    // the column t_k
  double Value(double v) const { return this->W * v * v + this->b * v; }
};

struct RelaxedProblem
{
  int numCoordinates = 0;        // columns 0 .. numCoordinates-1: the integer variables
  int numColumns = 0;            // then one epigraph column per convex term
  std::vector<double> cost;      // per column (epigraph columns: 1)
  std::vector<SparseRow> rows;
  std::vector<ConvexTerm> terms;
};

// A row of the LP: an explicit row, a bound of a coordinate, a secant of a term at breakpoint `a`, or a
// term's minimum over the integers (t_k >= min f_k, used by the initial basis).
struct RowRef
{
  enum Kind : int
  {
    Explicit = 0,
    Lower = 1,
    Upper = 2,
    Secant = 3,
    TermMinimum = 4
  };
  int kind = Explicit;
  int index = 0;
  int64_t a = 0;
  bool operator==(const RowRef& o) const { return kind == o.kind && index == o.index && a == o.a; }
  bool operator<(const RowRef& o) const
  {
    return kind != o.kind ? kind < o.kind : (index != o.index ? index < o.index : a < o.a);
  }
};

enum class LPStatus
{
  Optimal,
  Infeasible,
  IterationLimit,
  Stopped // the caller's stop test said so (a time limit)
};

class DualSimplex
{
public:
  explicit DualSimplex(const RelaxedProblem& problem);

  // Bounds of the coordinates (finite). Keeps the basis.
  void SetBounds(const std::vector<double>& lower, const std::vector<double>& upper);
  // The all-bounds basis: dual feasible for any costs, since epigraph costs are 1 and each coordinate sits
  // at the bound its cost's sign prefers.
  std::vector<RowRef> InitialBasis() const;
  void SetBasis(const std::vector<RowRef>& basis);
  const std::vector<RowRef>& Basis() const { return this->BasisRows; }

  // `stop`, when given, is asked every few iterations (a time limit reached inside one LP solve).
  LPStatus Solve(long maxIterations, const std::function<bool()>& stop = {});

  const Eigen::VectorXd& X() const { return this->Primal; }
  double Objective() const; // c^T x
  long Iterations() const { return this->TotalIterations; }
  // After Infeasible: names of the explicit rows of the Farkas certificate.
  const std::vector<std::string>& Certificate() const { return this->InfeasibleRows; }

private:
  void RowOf(const RowRef& ref, std::vector<int>& cols, std::vector<double>& vals, double& rhs) const;
  bool Refactor();          // false when the basis is singular (non-finite inverse)
  void RefactorOrRestart(); // refactors; on a singular basis restarts from InitialBasis()
  bool FindViolatedRow(RowRef& ref, double& violation) const;

  const RelaxedProblem& P;
  std::vector<double> Lower, Upper;
  std::vector<RowRef> BasisRows;
  Eigen::MatrixXd Inverse;  // of the basis matrix (rows of the active set)
  Eigen::VectorXd Primal;   // x
  Eigen::VectorXd Dual;     // lambda per basis row
  long TotalIterations = 0;
  int SinceRefactor = 0;
  bool Bland = false;
  int Repairs = 0;
  long Restarts = 0; // restarts from the bound basis after a singular refactorization (RefactorOrRestart)
  std::vector<std::string> InfeasibleRows;
};

} // namespace qp
} // namespace polycube
