#include "Solver/Engine/BasisFactor.h"

#include "Solver/Engine/LPEngine.h"

#include <Eigen/Dense>

#include <algorithm>

namespace polycube
{
namespace qp
{

namespace
{
// Dense: refactor (O(n^3)) about every n pivots, so it costs no more than the O(n^2) updates in between.
constexpr int kMinDenseRefactorInterval = 100;
// Sparse: refactor when the etas hold more nonzeros than this many factorizations, or after this many pivots
// (the solves skip zeros, so etas cost what they hold; measured on the skyline models, benchmarks/).
constexpr double kEtaToFactorRatio = 0.5;
constexpr int kMaxSparseRefactorInterval = 500;
} // namespace

bool DenseBasisInverse::Factor(int n, const std::vector<std::vector<std::pair<int, double>>>& rows)
{
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r < n; ++r)
    for (const auto& [c, v] : rows[r])
      G(r, c) += v;
  this->Inverse = G.partialPivLu().inverse();
  return this->Inverse.allFinite();
}

void DenseBasisInverse::ReplaceRow(int r, const SparseVector& w)
{
  Eigen::VectorXd u = this->Inverse.col(r);
  Eigen::VectorXd z = w.values;
  z[r] -= 1.0;
  this->Inverse.noalias() -= (u / w.values[r]) * z.transpose();
}

// The dense inverse on sparse vectors: a dense product, the nonzeros listed.
void DenseBasisInverse::Solve(SparseVector& x) const
{
  x = Listed(this->Inverse * x.values);
}

void DenseBasisInverse::SolveTransposed(SparseVector& g) const
{
  g = Listed(this->Inverse.transpose() * g.values);
}

bool DenseBasisInverse::WantsRefactor(int pivotsSinceFactor) const
{
  return pivotsSinceFactor >= std::max<int>(kMinDenseRefactorInterval, static_cast<int>(this->Inverse.rows()));
}

bool SparseBasisFactor::Factor(int n, const std::vector<std::vector<std::pair<int, double>>>& rows)
{
  this->N = n;
  this->Etas.clear();
  this->EtaNonZeros = 0;
  this->FactorNonZeros = 0;
  if (!this->LU.Factor(n, rows))
    return false;
  this->FactorNonZeros = this->LU.NonZeros();
  // A nearly rank-deficient basis can factor with a small pivot: check that solves stay finite.
  SparseVector probe = Listed(Eigen::VectorXd::Ones(n));
  this->LU.Solve(probe);
  return probe.values.allFinite();
}

void SparseBasisFactor::Solve(SparseVector& y) const
{
  // B_k^-1 = B_0^-1 F_1^-1 ... F_k^-1: the last eta first. F^-1 y changes y_r only.
  for (auto e = this->Etas.rbegin(); e != this->Etas.rend(); ++e)
  {
    double s = y.values[e->row];
    for (size_t k = 0; k < e->index.size(); ++k)
      s -= e->value[k] * y.values[e->index[k]];
    if (s != 0.0)
      y.List(e->row);
    y.values[e->row] = s / e->pivot;
  }
  this->LU.Solve(y);
}

void SparseBasisFactor::SolveTransposed(SparseVector& v) const
{
  // B_k^-T = F_k^-T ... F_1^-T B_0^-T: the first eta first. F^-T y: v_r = y_r / w_r, v_j = y_j - w_j v_r.
  this->LU.SolveTransposed(v);
  for (const Eta& e : this->Etas)
  {
    const double vr = v.values[e.row] / e.pivot;
    v.values[e.row] = vr;
    if (vr != 0.0)
      for (size_t k = 0; k < e.index.size(); ++k)
        v.Add(e.index[k], -e.value[k] * vr);
  }
}

// Dense vectors through the sparse solves (every index listed: the LU sweeps its triangles).
Eigen::VectorXd SparseBasisFactor::Solve(const Eigen::VectorXd& h) const
{
  SparseVector y = Listed(h);
  this->Solve(y);
  return y.values;
}

Eigen::VectorXd SparseBasisFactor::SolveTransposed(const Eigen::VectorXd& g) const
{
  SparseVector v = Listed(g);
  this->SolveTransposed(v);
  return v.values;
}

void SparseBasisFactor::ReplaceRow(int r, const SparseVector& w)
{
  Eta e;
  e.row = r;
  e.pivot = w.values[r];
  std::vector<int> nonzeros;
  for (const int j : w.pattern)
    if (j != r && w.values[j] != 0.0)
      nonzeros.push_back(j);
  std::sort(nonzeros.begin(), nonzeros.end()); // in index order: the same eta whatever the pattern's order
  for (const int j : nonzeros)
  {
    e.index.push_back(j);
    e.value.push_back(w.values[j]);
  }
  this->EtaNonZeros += static_cast<long>(e.index.size()) + 1;
  this->Etas.push_back(std::move(e));
}

bool SparseBasisFactor::WantsRefactor(int pivotsSinceFactor) const
{
  return pivotsSinceFactor >= kMaxSparseRefactorInterval ||
    static_cast<double>(this->EtaNonZeros) > kEtaToFactorRatio * static_cast<double>(this->FactorNonZeros + this->N);
}

bool SparseBasisFactor::KeepFirstPivots(int pivots)
{
  if (pivots < 0 || pivots > static_cast<int>(this->Etas.size()))
    return false;
  for (size_t k = pivots; k < this->Etas.size(); ++k)
    this->EtaNonZeros -= static_cast<long>(this->Etas[k].index.size()) + 1;
  this->Etas.resize(pivots);
  return true;
}

std::unique_ptr<BasisFactor> MakeBasisFactor(BasisKind kind)
{
  if (kind == BasisKind::Dense)
    return std::make_unique<DenseBasisInverse>();
  return std::make_unique<SparseBasisFactor>();
}

} // namespace qp
} // namespace polycube
