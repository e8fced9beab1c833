// The dense dual simplex LP engine: keeps an explicit inverse of the n x n basis matrix, updated by rank-one
// pivots and refactorized every max(100, n) pivots; Harris ratio test; Bland's rule under degeneracy.
#pragma once

#include "Solver/LPEngine.h"

#include <Eigen/Dense>

namespace polycube
{
namespace qp
{

class DualSimplex : public LPEngine
{
public:
  explicit DualSimplex(const RelaxedProblem& problem);

  void SetBounds(const std::vector<double>& lower, const std::vector<double>& upper) override;
  std::vector<RowRef> InitialBasis() const override;
  void SetBasis(const std::vector<RowRef>& basis) override;
  const std::vector<RowRef>& Basis() const override { return this->BasisRows; }
  LPStatus Solve(long maxIterations, const std::function<bool()>& stop = {}) override;
  const Eigen::VectorXd& X() const override { return this->Primal; }
  double Objective() const override;
  long Iterations() const override { return this->TotalIterations; }
  const std::vector<int>& CertificateRows() const override { return this->InfeasibleRows; }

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
  std::vector<int> InfeasibleRows;
};

} // namespace qp
} // namespace polycube
