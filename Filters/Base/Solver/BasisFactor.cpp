#include "Solver/BasisFactor.h"

#include "Solver/LPEngine.h"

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

Eigen::VectorXd DenseBasisInverse::SolveTransposed(const std::vector<int>& cols, const std::vector<double>& vals) const
{
  Eigen::VectorXd w = Eigen::VectorXd::Zero(this->Inverse.rows());
  for (size_t k = 0; k < cols.size(); ++k)
    w += vals[k] * this->Inverse.row(cols[k]).transpose();
  return w;
}

void DenseBasisInverse::ReplaceRow(int r, const Eigen::VectorXd& w)
{
  Eigen::VectorXd u = this->Inverse.col(r);
  Eigen::VectorXd z = w;
  z[r] -= 1.0;
  this->Inverse.noalias() -= (u / w[r]) * z.transpose();
}

// The dense inverse on sparse vectors: a dense product, the nonzeros listed.
static void ListNonZeros(const Eigen::VectorXd& v, SparseVector& x)
{
  x.Clear();
  for (int i = 0; i < v.size(); ++i)
    if (v[i] != 0.0)
      x.Add(i, v[i]);
}

void DenseBasisInverse::Solve(SparseVector& x) const
{
  ListNonZeros(this->Inverse * x.values, x);
}

void DenseBasisInverse::SolveTransposed(SparseVector& g) const
{
  ListNonZeros(this->Inverse.transpose() * g.values, g);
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
  Eigen::VectorXd probe = Eigen::VectorXd::Ones(n);
  this->LU.Solve(probe);
  return probe.allFinite();
}

Eigen::VectorXd SparseBasisFactor::Solve(const Eigen::VectorXd& h) const
{
  // B_k^-1 = B_0^-1 F_1^-1 ... F_k^-1: the last eta first. F^-1 y changes y_r only.
  Eigen::VectorXd y = h;
  for (auto e = this->Etas.rbegin(); e != this->Etas.rend(); ++e)
  {
    double s = y[e->row];
    for (size_t k = 0; k < e->index.size(); ++k)
      s -= e->value[k] * y[e->index[k]];
    y[e->row] = s / e->pivot;
  }
  this->LU.Solve(y);
  return y;
}

void SparseBasisFactor::Solve(SparseVector& y) const
{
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

Eigen::VectorXd SparseBasisFactor::SolveTransposed(const std::vector<int>& cols, const std::vector<double>& vals) const
{
  Eigen::VectorXd g = Eigen::VectorXd::Zero(this->N);
  for (size_t k = 0; k < cols.size(); ++k)
    g[cols[k]] += vals[k];
  return this->SolveTransposed(g);
}

Eigen::VectorXd SparseBasisFactor::SolveTransposed(const Eigen::VectorXd& g) const
{
  // B_k^-T = F_k^-T ... F_1^-T B_0^-T: the first eta first. F^-T y: v_r = y_r / w_r, v_j = y_j - w_j v_r.
  Eigen::VectorXd v = g;
  this->LU.SolveTransposed(v);
  for (const Eta& e : this->Etas)
  {
    const double vr = v[e.row] / e.pivot;
    v[e.row] = vr;
    if (vr != 0.0)
      for (size_t k = 0; k < e.index.size(); ++k)
        v[e.index[k]] -= e.value[k] * vr;
  }
  return v;
}

Eigen::VectorXd SparseBasisFactor::InverseColumn(int r) const
{
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(this->N);
  unit[r] = 1.0;
  return this->Solve(unit);
}

void SparseBasisFactor::ReplaceRow(int r, const Eigen::VectorXd& w)
{
  Eta e;
  e.row = r;
  e.pivot = w[r];
  for (int j = 0; j < this->N; ++j)
    if (j != r && w[j] != 0.0)
    {
      e.index.push_back(j);
      e.value.push_back(w[j]);
    }
  this->AddEta(std::move(e));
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
  std::sort(nonzeros.begin(), nonzeros.end()); // the order the dense version has
  for (const int j : nonzeros)
  {
    e.index.push_back(j);
    e.value.push_back(w.values[j]);
  }
  this->AddEta(std::move(e));
}

void SparseBasisFactor::AddEta(Eta e)
{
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
