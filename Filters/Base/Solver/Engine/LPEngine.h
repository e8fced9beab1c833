// The LP engine of the integer QP solver, behind a small interface: it solves
//   min c^T x  s.t.  G x >= h (explicit rows),  lo <= x <= hi (coordinates),
//                    t_k >= f_k(a) + s_k(a) (v_k - a) for every integer a (implicit secant rows),
// where v_k = x_i - x_j + offset (or x_i + offset) and f_k(v) = W v^2 + b v is convex; the secant rows of
// f_k at consecutive integers make t_k >= the piecewise-linear interpolation of f_k. Secant rows are never
// stored: the most violated one is generated when needed (lazy cuts).
//
// The engine works in row-active-set form: a basis is a set of n active rows (n = columns). Adding rows or
// changing bounds keeps the current basis dual feasible, so branch-and-bound nodes warm-start from their
// parent's basis (Basis / SetBasis).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <memory>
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
  int origin = -1;  // the model row it comes from (conflicts are reported as model rows)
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

class LPEngine
{
public:
  virtual ~LPEngine() = default;

  // Bounds of the coordinates (finite). Keeps the basis.
  virtual void SetBounds(const std::vector<double>& lower, const std::vector<double>& upper) = 0;
  // The all-bounds basis: dual feasible for any costs, since epigraph costs are 1 and each coordinate sits
  // at the bound its cost's sign prefers.
  virtual std::vector<RowRef> InitialBasis() const = 0;
  virtual void SetBasis(const std::vector<RowRef>& basis) = 0;
  virtual const std::vector<RowRef>& Basis() const = 0;
  // Remember the bounds, basis and point; RestoreState goes back to them (without refactoring the basis
  // when it can), for trial solves such as strong branching.
  virtual void SaveState() = 0;
  virtual void RestoreState() = 0;

  // `stop`, when given, is asked every few iterations (a time limit reached inside one LP solve).
  // Infeasible is reported only when a fresh factorization of the basis confirms it; with `trial`, as it is
  // found (faster: for trial solves whose infeasibility decides nothing, e.g. strong branching's).
  virtual LPStatus Solve(long maxIterations, const std::function<bool()>& stop = {}, bool trial = false) = 0;

  virtual const Eigen::VectorXd& X() const = 0;
  virtual double Objective() const = 0; // c^T x
  virtual long Iterations() const = 0;
  // After Infeasible: the explicit rows (indices into the problem's rows) of the Farkas certificate.
  virtual const std::vector<int>& CertificateRows() const = 0;
  // And its coordinate bounds (RowRef Lower or Upper, index: the column).
  virtual const std::vector<RowRef>& CertificateBounds() const = 0;

  // The basis's tableau, for cuts: at the basis's point x, every point holding the rows has
  // x = X() + B^-1 s, where s_r >= 0 is the slack of basis row r (ActiveRow). InverseRow(j): row j of B^-1
  // (per basis position).
  virtual Eigen::VectorXd InverseRow(int column) const = 0;
  virtual void ActiveRow(int position, std::vector<int>& cols, std::vector<double>& vals, double& rhs) const = 0;
};

// How the engine keeps its basis (BasisFactor.h). Sparse is faster at every size measured (benchmarks/
// solver_benchmark.py) and gives the same answers; the dense inverse stays for cross-checks.
enum class BasisKind : int
{
  Sparse = 0,
  Dense = 1
};

// The engine the solver uses for `problem` (which must outlive it).
std::unique_ptr<LPEngine> MakeLPEngine(const RelaxedProblem& problem, BasisKind basis = BasisKind::Sparse);

} // namespace qp
} // namespace polycube
