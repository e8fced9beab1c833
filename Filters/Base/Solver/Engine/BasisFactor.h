// The basis matrix of the dual simplex (its n active rows, n = columns) as the simplex needs it: solves with
// it and with its transpose, and the replacement of one row at a pivot. Two representations:
//   SparseBasisFactor  a sparse LU of the basis (SparseLU.h) with product-form row etas between
//                      refactorizations (memory proportional to the nonzeros): the solver's;
//   DenseBasisInverse  the explicit inverse, rank-one updates (O(n^2) memory and per pivot): the solver's
//                      first engine, kept to cross-check the sparse one.
#pragma once

#include "Solver/Engine/SparseLU.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace polycube
{
namespace qp
{

class BasisFactor
{
public:
  virtual ~BasisFactor() = default;
  // B from its rows (rows[r]: (column, value) pairs). False when B is singular (numerically).
  virtual bool Factor(int n, const std::vector<std::vector<std::pair<int, double>>>& rows) = 0;
  // Dense vectors (a refactorization's point and duals): x = B^-1 h, w = B^-T g.
  virtual Eigen::VectorXd Solve(const Eigen::VectorXd& h) const = 0;
  virtual Eigen::VectorXd SolveTransposed(const Eigen::VectorXd& g) const = 0;
  // Sparse vectors, what the simplex iterates with (a pivot touches a few dozen entries of thousands).
  virtual void Solve(SparseVector& x) const = 0;           // x := B^-1 x
  virtual void SolveTransposed(SparseVector& g) const = 0; // g := B^-T g
  // Row r of B replaced by g, where w = B^-T g (so w_r, the pivot, is not 0).
  virtual void ReplaceRow(int r, const SparseVector& w) = 0;
  // Whether the updates since the last Factor call for a refactorization now.
  virtual bool WantsRefactor(int pivotsSinceFactor) const = 0;
  // Undo the row replacements after the first `pivots` since the last Factor call; false when this
  // representation cannot (the caller then factors again).
  virtual bool KeepFirstPivots(int pivots) = 0;
};

class DenseBasisInverse : public BasisFactor
{
public:
  bool Factor(int n, const std::vector<std::vector<std::pair<int, double>>>& rows) override;
  Eigen::VectorXd Solve(const Eigen::VectorXd& h) const override { return this->Inverse * h; }
  Eigen::VectorXd SolveTransposed(const Eigen::VectorXd& g) const override { return this->Inverse.transpose() * g; }
  void Solve(SparseVector& x) const override;
  void SolveTransposed(SparseVector& g) const override;
  void ReplaceRow(int r, const SparseVector& w) override;
  bool WantsRefactor(int pivotsSinceFactor) const override;
  bool KeepFirstPivots(int) override { return false; } // the updates overwrite the inverse

private:
  Eigen::MatrixXd Inverse;
};

class SparseBasisFactor : public BasisFactor
{
public:
  bool Factor(int n, const std::vector<std::vector<std::pair<int, double>>>& rows) override;
  Eigen::VectorXd Solve(const Eigen::VectorXd& h) const override;
  Eigen::VectorXd SolveTransposed(const Eigen::VectorXd& g) const override;
  void Solve(SparseVector& x) const override;
  void SolveTransposed(SparseVector& g) const override;
  void ReplaceRow(int r, const SparseVector& w) override;
  bool WantsRefactor(int pivotsSinceFactor) const override;
  bool KeepFirstPivots(int pivots) override; // drops the later etas

private:
  // After k pivots B_k = F_k ... F_1 B_0, F_i the identity but for row r_i = w_i^T.
  struct Eta
  {
    int row;
    double pivot;               // w_r
    std::vector<int> index;     // the other nonzeros of w
    std::vector<double> value;
  };
  int N = 0;
  SparseLU LU;
  long FactorNonZeros = 0;
  long EtaNonZeros = 0;
  std::vector<Eta> Etas;
};

enum class BasisKind : int;
std::unique_ptr<BasisFactor> MakeBasisFactor(BasisKind kind);

} // namespace qp
} // namespace polycube
