// The dual simplex LP engine: the n x n basis matrix of the active rows kept by a BasisFactor (a sparse LU
// with product-form updates; an explicit inverse with rank-one updates for cross-checks); Harris ratio
// test; Bland's rule under degeneracy. Hypersparse: each iteration's vectors are sparse (a pivot moves a few
// dozen of thousands of coordinates), and the pricing re-evaluates only the rows of the moved columns.
#pragma once

#include "Solver/Engine/BasisFactor.h"
#include "Solver/Engine/LPEngine.h"
#include "Solver/Engine/ViolatedRows.h"

namespace polycube
{
namespace qp
{

class DualSimplex : public LPEngine
{
public:
  // `factor`: the basis representation (default: the sparse LU).
  explicit DualSimplex(const RelaxedProblem& problem, std::unique_ptr<BasisFactor> factor = nullptr);

  void SetBounds(const std::vector<double>& lower, const std::vector<double>& upper) override;
  std::vector<RowRef> InitialBasis() const override;
  void SetBasis(const std::vector<RowRef>& basis) override;
  const std::vector<RowRef>& Basis() const override { return this->BasisRows; }
  void SaveState() override;
  void RestoreState() override;
  LPStatus Solve(long maxIterations, const std::function<bool()>& stop = {}, bool trial = false) override;
  const Eigen::VectorXd& X() const override { return this->Primal; }
  double Objective() const override;
  long Iterations() const override { return this->TotalIterations; }
  const std::vector<int>& CertificateRows() const override { return this->InfeasibleRows; }
  const std::vector<RowRef>& CertificateBounds() const override { return this->InfeasibleBounds; }
  Eigen::VectorXd InverseRow(int column) const override;
  void ActiveRow(int position, std::vector<int>& cols, std::vector<double>& vals, double& rhs) const override
  {
    this->RowOf(this->BasisRows[position], cols, vals, rhs);
  }

private:
  void RowOf(const RowRef& ref, std::vector<int>& cols, std::vector<double>& vals, double& rhs) const;
  bool Refactor();          // false when the basis is singular
  void RefactorOrRestart(); // refactors; on a singular basis restarts from InitialBasis()
  bool FindViolatedRow(RowRef& ref, double& violation);
  // Candidate k of the pricing (explicit rows, lower bounds, upper bounds, one secant per term): its row,
  // how much x violates it and the row's norm.
  void Candidate(size_t k, RowRef& ref, double& violation, double& norm) const;
  void BoundOrSecantCandidate(size_t k, RowRef& ref, double& violation, double& norm) const;
  double ExplicitViolation(size_t k) const; // rhs - row . x of explicit row k (> 0: violated)
  void EvaluateCandidate(size_t k);         // into Violated
  void UpdateViolations();                  // Violated for the current x and bounds
  // Whether w (the entering row g, right-hand side h, in the basis rows' coordinates) proves that no point
  // in the bounds holds the active rows and g x >= h, however inaccurately w was computed.
  bool ProvesInfeasible(const std::vector<int>& cols, const std::vector<double>& vals, double h, const SparseVector& w);

  const RelaxedProblem& P;
  std::vector<int> RowStart, RowCols; // the explicit rows, compressed: row k's terms are [RowStart[k], RowStart[k+1])
  std::vector<double> RowVals, RowNorm;
  std::vector<double> Lower, Upper;
  std::vector<RowRef> BasisRows;
  std::unique_ptr<BasisFactor> Factor; // of the basis matrix (rows of the active set)
  Eigen::VectorXd Primal;   // x
  Eigen::VectorXd Dual;     // lambda per basis row
  long TotalIterations = 0;
  int SinceRefactor = 0;
  bool Bland = false;
  int Repairs = 0;
  long Restarts = 0; // restarts from the bound basis after a singular refactorization (RefactorOrRestart)
  std::vector<int> InfeasibleRows;
  std::vector<RowRef> InfeasibleBounds;
  size_t PricingCursor = 0; // partial pricing: where the next search starts
  // Incremental pricing: the violated candidates at PricedPrimal and the bounds Priced*, and per column the
  // candidates whose violation depends on it (compressed: column j's are [DependentStart[j], ...[j+1])).
  ViolatedRows Violated;
  Eigen::VectorXd PricedPrimal;
  std::vector<double> PricedLower, PricedUpper;
  std::vector<int> DependentStart;
  std::vector<size_t> Dependents;
  std::vector<unsigned> EvaluatedAt; // per candidate: the update that last evaluated it
  unsigned Update = 0;
  std::vector<int> Moved;   // the columns the pivots since the last update moved
  bool PrimalReset = true;  // x computed anew since the last update (compare it with PricedPrimal)
  bool BoundsChanged = true;
  SparseVector RowVector, Direction; // an iteration's w = B^-T g and B^-1 e_leaving
  std::vector<std::vector<std::pair<int, double>>> FactorRows; // Refactor's scratch
  // One row at a time (RowOf): Solve's entering row, Refactor's basis rows (never both in use).
  std::vector<int> ScratchRowCols;
  std::vector<double> ScratchRowVals;
  std::vector<double> Residual;           // ProvesInfeasible's scratch, zero between calls
  std::vector<int> CertificateColumns;    // and the columns it touched
  std::vector<int> CertificateRowCols;    // and one active row at a time (Solve's entering row is in use)
  std::vector<double> CertificateRowVals;
  long Factorizations = 0;  // Refactor calls so far: a saved state's etas are valid while this stays
  struct State
  {
    std::vector<double> lower, upper;
    std::vector<RowRef> basis;
    Eigen::VectorXd primal, dual;
    int sinceRefactor = 0;
    long factorizations = -1;
  } Saved;
};

} // namespace qp
} // namespace polycube
