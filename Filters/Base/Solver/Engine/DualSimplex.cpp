#include "Solver/Engine/DualSimplex.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace polycube
{
namespace qp
{

namespace
{
constexpr double kFeasibilityTolerance = 1e-9;
constexpr double kPivotTolerance = 1e-9;
constexpr double kDualTolerance = 1e-9;
// How far below the entering row's right-hand side a contradiction's bound must be to be believed without a
// fresh factorization (DualSimplex::ProvesInfeasible; the sums are of a few dozen terms).
constexpr double kCertificateMargin = 1e-7;
// From this many candidate rows on, the most violated row is looked for a segment at a time.
constexpr size_t kPartialPricingRows = 40000;
// When more than this share of the columns moved, the pricing evaluates every candidate again.
constexpr double kFullPricingShare = 0.25;

// Bit for bit (the incremental pricing must see every change a full scan would).
bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

double TermMinimum(const ConvexTerm& term)
{
  const double vertex = -term.b / (2.0 * term.W);
  return std::min(term.Value(std::floor(vertex)), term.Value(std::ceil(vertex)));
}
} // namespace

DualSimplex::DualSimplex(const RelaxedProblem& problem, std::unique_ptr<BasisFactor> factor)
  : P(problem)
  , Factor(factor ? std::move(factor) : MakeBasisFactor(BasisKind::Sparse))
{
  this->Lower.assign(problem.numCoordinates, 0.0);
  this->Upper.assign(problem.numCoordinates, 0.0);
  this->RowVector.Resize(problem.numColumns);
  this->Direction.Resize(problem.numColumns);
  this->Residual.assign(problem.numColumns, 0.0);
  // The explicit rows packed once (pricing scans them every iteration).
  this->RowStart.push_back(0);
  for (const SparseRow& row : problem.rows)
  {
    double norm2 = 0.0;
    for (size_t i = 0; i < row.cols.size(); ++i)
    {
      this->RowCols.push_back(row.cols[i]);
      this->RowVals.push_back(row.vals[i]);
      norm2 += row.vals[i] * row.vals[i];
    }
    this->RowStart.push_back(static_cast<int>(this->RowCols.size()));
    this->RowNorm.push_back(std::sqrt(norm2));
  }
  // Which candidates each column's value enters (incremental pricing).
  const size_t explicitRows = problem.rows.size(), nc = static_cast<size_t>(problem.numCoordinates);
  std::vector<std::vector<size_t>> dependents(problem.numColumns);
  for (size_t k = 0; k < explicitRows; ++k)
    for (int i = this->RowStart[k]; i < this->RowStart[k + 1]; ++i)
      dependents[this->RowCols[i]].push_back(k);
  for (size_t j = 0; j < nc; ++j)
  {
    dependents[j].push_back(explicitRows + j);
    dependents[j].push_back(explicitRows + nc + j);
  }
  for (size_t k = 0; k < problem.terms.size(); ++k)
  {
    const ConvexTerm& term = problem.terms[k];
    for (const int column : { term.i, term.j, term.epigraph })
      if (column >= 0)
        dependents[column].push_back(explicitRows + 2 * nc + k);
  }
  this->DependentStart.push_back(0);
  for (auto& list : dependents)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    this->Dependents.insert(this->Dependents.end(), list.begin(), list.end());
    this->DependentStart.push_back(static_cast<int>(this->Dependents.size()));
  }
}

void DualSimplex::SetBounds(const std::vector<double>& lower, const std::vector<double>& upper)
{
  // Bound values are right-hand sides: the basis (and its dual feasibility) stays and x moves by
  // B^-1 (h' - h), where only the active bound rows of the changed bounds differ (a branching: one).
  SparseVector& change = this->Direction;
  change.Clear();
  if (!this->BasisRows.empty())
    for (int r = 0; r < this->P.numColumns; ++r)
    {
      const RowRef& ref = this->BasisRows[r];
      if (ref.kind == RowRef::Lower && lower[ref.index] != this->Lower[ref.index])
        change.Add(r, lower[ref.index] - this->Lower[ref.index]);
      else if (ref.kind == RowRef::Upper && upper[ref.index] != this->Upper[ref.index])
        change.Add(r, this->Upper[ref.index] - upper[ref.index]); // the row is -x >= -upper
    }
  this->Lower = lower;
  this->Upper = upper;
  this->BoundsChanged = true;
  if (change.pattern.empty())
    return;
  this->Factor->Solve(change);
  for (const int j : change.pattern)
    if (change.values[j] != 0.0)
    {
      this->Primal[j] += change.values[j];
      this->Moved.push_back(j);
    }
}

std::vector<RowRef> DualSimplex::InitialBasis() const
{
  std::vector<RowRef> basis;
  for (int j = 0; j < this->P.numCoordinates; ++j)
    basis.push_back({ this->P.cost[j] >= 0 ? RowRef::Lower : RowRef::Upper, j, 0 });
  for (size_t k = 0; k < this->P.terms.size(); ++k)
    basis.push_back({ RowRef::TermMinimum, static_cast<int>(k), 0 });
  return basis;
}

void DualSimplex::RowOf(const RowRef& ref, std::vector<int>& cols, std::vector<double>& vals, double& rhs) const
{
  cols.clear();
  vals.clear();
  switch (ref.kind)
  {
    case RowRef::Explicit:
    {
      const SparseRow& row = this->P.rows[ref.index];
      cols = row.cols;
      vals = row.vals;
      rhs = row.rhs;
      return;
    }
    case RowRef::Lower:
      cols = { ref.index };
      vals = { 1.0 };
      rhs = this->Lower[ref.index];
      return;
    case RowRef::Upper:
      cols = { ref.index };
      vals = { -1.0 };
      rhs = -this->Upper[ref.index];
      return;
    case RowRef::TermMinimum:
    {
      const ConvexTerm& term = this->P.terms[ref.index];
      cols = { term.epigraph };
      vals = { 1.0 };
      rhs = TermMinimum(term);
      return;
    }
    default:
    {
      // t >= f(a) + s (v - a), v = x_i [- x_j] + offset, s = f(a + 1) - f(a)
      const ConvexTerm& term = this->P.terms[ref.index];
      const double a = static_cast<double>(ref.a);
      const double s = term.Value(a + 1.0) - term.Value(a);
      cols = { term.epigraph, term.i };
      vals = { 1.0, -s };
      if (term.j >= 0)
      {
        cols.push_back(term.j);
        vals.push_back(s);
      }
      rhs = term.Value(a) - s * a + s * term.offset;
      return;
    }
  }
}

Eigen::VectorXd DualSimplex::InverseRow(int column) const
{
  return this->Factor->SolveTransposed(Eigen::VectorXd::Unit(this->P.numColumns, column));
}

void DualSimplex::SetBasis(const std::vector<RowRef>& basis)
{
  this->BasisRows = basis;
  this->RefactorOrRestart();
}

void DualSimplex::RefactorOrRestart()
{
  if (this->Refactor())
    return;
  // The rank-one updates accepted a pivot that left the active rows dependent (seen on a 2300-corner
  // polycube). The bound basis (each variable at the bound its cost prefers, each term at its minimum) is
  // always regular and dual feasible, so the dual simplex restarts from it: slower, never wrong.
  ++this->Restarts;
  this->BasisRows = this->InitialBasis();
  if (!this->Refactor())
    throw std::runtime_error("the LP basis is numerically singular even after a restart; please report this model");
}

bool DualSimplex::Refactor()
{
  const int n = this->P.numColumns;
  // The buffers are members: a large tree refactors at most nodes, and n row allocations each time cost
  // more than the rows.
  std::vector<std::vector<std::pair<int, double>>>& rows = this->FactorRows;
  rows.resize(n);
  Eigen::VectorXd h(n);
  std::vector<int>& cols = this->ScratchRowCols;
  std::vector<double>& vals = this->ScratchRowVals;
  for (int r = 0; r < n; ++r)
  {
    this->RowOf(this->BasisRows[r], cols, vals, h[r]);
    rows[r].clear();
    for (size_t k = 0; k < cols.size(); ++k)
      rows[r].emplace_back(cols[k], vals[k]);
  }
  this->SinceRefactor = 0;
  ++this->Factorizations;
  if (!this->Factor->Factor(n, rows))
    return false;
  this->Primal = this->Factor->Solve(h);
  this->PrimalReset = true;
  Eigen::VectorXd c(n);
  for (int j = 0; j < n; ++j)
    c[j] = this->P.cost[j];
  this->Dual = this->Factor->SolveTransposed(c);
  return this->Primal.allFinite() && this->Dual.allFinite();
}

void DualSimplex::SaveState()
{
  this->Saved = { this->Lower, this->Upper, this->BasisRows, this->Primal, this->Dual, this->SinceRefactor,
    this->Factorizations };
}

void DualSimplex::RestoreState()
{
  this->Lower = this->Saved.lower;
  this->Upper = this->Saved.upper;
  this->BasisRows = this->Saved.basis;
  this->BoundsChanged = true;
  this->PrimalReset = true;
  // The same factorization with the later etas dropped is the saved basis exactly.
  if (this->Saved.factorizations == this->Factorizations && this->Factor->KeepFirstPivots(this->Saved.sinceRefactor))
  {
    this->Primal = this->Saved.primal;
    this->Dual = this->Saved.dual;
    this->SinceRefactor = this->Saved.sinceRefactor;
    return;
  }
  this->RefactorOrRestart();
}

double DualSimplex::Objective() const
{
  double value = 0.0;
  for (int j = 0; j < this->P.numColumns; ++j)
    value += this->P.cost[j] * this->Primal[j];
  return value;
}

double DualSimplex::ExplicitViolation(size_t k) const
{
  double lhs = 0.0;
  for (int i = this->RowStart[k]; i < this->RowStart[k + 1]; ++i)
    lhs += this->RowVals[i] * this->Primal[this->RowCols[i]];
  return this->P.rows[k].rhs - lhs;
}

// Candidate k of the row set after the explicit rows, in RowRef order: the lower bounds, the upper bounds,
// then one secant per term (the one at the current point). Returns its violation and the row's norm.
void DualSimplex::BoundOrSecantCandidate(size_t k, RowRef& ref, double& violation, double& norm) const
{
  const Eigen::VectorXd& x = this->Primal;
  const size_t nc = static_cast<size_t>(this->P.numCoordinates);
  if (k < 2 * nc)
  {
    const int j = static_cast<int>(k % nc);
    const bool lower = k < nc;
    ref = { lower ? RowRef::Lower : RowRef::Upper, j, 0 };
    violation = lower ? this->Lower[j] - x[j] : x[j] - this->Upper[j];
    norm = 1.0;
    return;
  }
  k -= 2 * nc;
  const ConvexTerm& term = this->P.terms[k];
  const double v = x[term.i] - (term.j >= 0 ? x[term.j] : 0.0) + term.offset;
  const double a = std::floor(v);
  const double s = term.Value(a + 1.0) - term.Value(a);
  const double interpolated = term.Value(a) + s * (v - a);
  ref = { RowRef::Secant, static_cast<int>(k), static_cast<int64_t>(a) };
  violation = interpolated - x[term.epigraph];
  norm = std::sqrt(1.0 + s * s * (term.j >= 0 ? 2.0 : 1.0));
}

void DualSimplex::Candidate(size_t k, RowRef& ref, double& violation, double& norm) const
{
  if (k < this->P.rows.size())
  {
    ref = { RowRef::Explicit, static_cast<int>(k), 0 };
    violation = this->ExplicitViolation(k);
    norm = this->RowNorm[k];
  }
  else
    this->BoundOrSecantCandidate(k - this->P.rows.size(), ref, violation, norm);
}

void DualSimplex::EvaluateCandidate(size_t k)
{
  RowRef ref;
  double violation, norm;
  this->Candidate(k, ref, violation, norm);
  if (violation <= kFeasibilityTolerance * (1.0 + norm))
    this->Violated.Erase(k);
  else
    this->Violated.Set(k, violation / norm);
}

// Brings Violated to the current x and bounds: the candidates of the columns whose value changed since the
// last update and the bounds that changed, or all of them when much moved.
void DualSimplex::UpdateViolations()
{
  const size_t nc = static_cast<size_t>(this->P.numCoordinates), explicitRows = this->P.rows.size();
  const size_t total = explicitRows + 2 * nc + this->P.terms.size();
  const int n = this->P.numColumns;
  // The columns that moved: from the pivots, or by comparison after x was computed anew.
  std::vector<int> moved;
  bool full = this->Violated.Total() != total || this->PricedPrimal.size() != this->Primal.size();
  if (!full && this->PrimalReset)
  {
    for (int j = 0; j < n; ++j)
      if (!SameBits(this->Primal[j], this->PricedPrimal[j]))
        moved.push_back(j);
    full = static_cast<double>(moved.size()) > kFullPricingShare * n;
  }
  else
    moved.swap(this->Moved);
  this->Moved.clear();
  this->PrimalReset = false;
  const bool boundsChanged = this->BoundsChanged;
  this->BoundsChanged = false;
  if (full)
  {
    this->Violated.Reset(total);
    this->EvaluatedAt.assign(total, 0);
    this->Update = 0;
    for (size_t k = 0; k < total; ++k)
      this->EvaluateCandidate(k);
  }
  else
  {
    if (++this->Update == 0) // wrapped around: no candidate may look evaluated already
    {
      std::fill(this->EvaluatedAt.begin(), this->EvaluatedAt.end(), 0);
      this->Update = 1;
    }
    auto evaluate = [this](size_t k) {
      if (this->EvaluatedAt[k] != this->Update)
      {
        this->EvaluatedAt[k] = this->Update;
        this->EvaluateCandidate(k);
      }
    };
    for (const int j : moved)
      for (int d = this->DependentStart[j]; d < this->DependentStart[j + 1]; ++d)
        evaluate(this->Dependents[d]);
    for (const int j : moved)
      this->PricedPrimal[j] = this->Primal[j];
    for (size_t j = 0; boundsChanged && j < nc; ++j)
    {
      if (!SameBits(this->Lower[j], this->PricedLower[j]))
      {
        evaluate(explicitRows + j);
        this->PricedLower[j] = this->Lower[j];
      }
      if (!SameBits(this->Upper[j], this->PricedUpper[j]))
      {
        evaluate(explicitRows + nc + j);
        this->PricedUpper[j] = this->Upper[j];
      }
    }
    return;
  }
  this->PricedPrimal = this->Primal;
  this->PricedLower = this->Lower;
  this->PricedUpper = this->Upper;
}

// The most violated row (violation scaled by the row's norm); in Bland mode the first violated one in the
// fixed order of RowRef, which guarantees termination under degeneracy. Large LPs price partially: from
// where the last search stopped, a segment at a time, the most violated row of the first segments that
// have one (so the rows chosen move through the whole set). Optimality: no candidate violated.
bool DualSimplex::FindViolatedRow(RowRef& best, double& bestViolation)
{
  this->UpdateViolations();
  bestViolation = 0.0;
  if (this->Violated.Empty())
    return false;
  const size_t total = this->Violated.Total();
  size_t k;
  if (this->Bland)
    k = this->Violated.First();
  else if (total >= kPartialPricingRows)
  {
    const size_t segment = std::max<size_t>(kPartialPricingRows / 4, total / 16);
    k = this->Violated.MostInFirstSegment(this->PricingCursor % total, segment, this->PricingCursor);
  }
  else
    k = this->Violated.Most();
  double violation, norm;
  this->Candidate(k, best, violation, norm);
  bestViolation = violation / norm;
  return true;
}

bool DualSimplex::ProvesInfeasible(
  const std::vector<int>& cols, const std::vector<double>& vals, double h, const SparseVector& w)
{
  // For any x' in the bounds with every active row held (g_i x' >= h_i):
  //   g x' = rho x' + sum_i w_i g_i x' <= max_box(rho x') + sum_i w_i h_i + sum_{w_i > 0} w_i max_box(g_i x' - h_i),
  // rho = g - sum_i w_i g_i. When that is below h, no such x' satisfies the entering row: infeasible, whatever
  // the accuracy of w. Epigraph columns have no upper bound: a term on one leaves the test inconclusive.
  const int nc = this->P.numCoordinates;
  auto boxMaximum = [&](int j, double a) { return a > 0 ? a * this->Upper[j] : a * this->Lower[j]; };
  std::vector<int>& touched = this->CertificateColumns;
  touched.assign(cols.begin(), cols.end());
  for (size_t k = 0; k < cols.size(); ++k)
    this->Residual[cols[k]] += vals[k];
  long double combined = 0.0, slackTerms = 0.0;
  std::vector<int>& rowCols = this->CertificateRowCols;
  std::vector<double>& rowVals = this->CertificateRowVals;
  bool conclusive = true;
  for (const int i : w.pattern)
  {
    const double wi = w.values[i];
    if (wi == 0.0)
      continue;
    double hi = 0.0;
    this->RowOf(this->BasisRows[i], rowCols, rowVals, hi);
    combined += static_cast<long double>(wi) * hi;
    long double slack = -hi;
    for (size_t k = 0; k < rowCols.size(); ++k)
    {
      this->Residual[rowCols[k]] -= wi * rowVals[k];
      touched.push_back(rowCols[k]);
      if (wi > 0)
      {
        if (rowCols[k] >= nc)
          conclusive = false;
        else
          slack += boxMaximum(rowCols[k], rowVals[k]);
      }
    }
    if (wi > 0)
      slackTerms += wi * slack;
  }
  long double residualTerm = 0.0;
  for (const int j : touched)
  {
    const double r = this->Residual[j];
    if (r != 0.0)
    {
      if (j >= nc)
        conclusive = false;
      else
        residualTerm += boxMaximum(j, r);
      this->Residual[j] = 0.0;
    }
  }
  const long double bound = residualTerm + combined + slackTerms;
  return conclusive && bound < h - kCertificateMargin * (1.0 + std::abs(h));
}

LPStatus DualSimplex::Solve(long maxIterations, const std::function<bool()>& stop, bool trial)
{
  const int n = this->P.numColumns;
  std::vector<int>& cols = this->ScratchRowCols;
  std::vector<double>& vals = this->ScratchRowVals;
  double lastObjective = -INFINITY;
  double objective = this->Objective();
  long stalled = 0;
  // A refactorization computes x anew (and after a restart from the bound basis the objective starts low
  // again).
  auto refactor = [&] {
    const long restarts = this->Restarts;
    this->RefactorOrRestart();
    objective = this->Objective();
    if (this->Restarts != restarts)
      lastObjective = -INFINITY;
  };
  this->Bland = false;
  this->Repairs = 0;
  for (long iteration = 0; iteration < maxIterations; ++iteration)
  {
    if (stop && iteration % 16 == 15 && stop())
      return LPStatus::Stopped;
    RowRef entering;
    double violation = 0.0;
    if (!this->FindViolatedRow(entering, violation))
      return LPStatus::Optimal;
    if (std::find(this->BasisRows.begin(), this->BasisRows.end(), entering) != this->BasisRows.end())
    {
      // An active row cannot be violated: the updated inverse has drifted. Refactor; give up if it persists.
      if (++this->Repairs > 3)
        throw std::runtime_error("the LP basis is numerically singular; please report this model");
      refactor();
      continue;
    }
    double h = 0.0;
    this->RowOf(entering, cols, vals, h);
    // w: the entering row in the basis rows' coordinates (w = B^-T g), sparse.
    SparseVector& w = this->RowVector;
    w.Clear();
    for (size_t k = 0; k < cols.size(); ++k)
      w.Add(cols[k], vals[k]);
    this->Factor->SolveTransposed(w);
    // Dual ratio test (Harris, two passes): keep lambda - theta w >= 0, allowing each lambda a tolerance of
    // kDualTolerance; among the rows that reach the bound first within it, take the largest pivot w_i —
    // small pivots make the basis ill-conditioned (ties: the first row).
    double thetaMax = INFINITY;
    for (const int i : w.pattern)
      if (w.values[i] > kPivotTolerance)
        thetaMax = std::min(thetaMax, (std::max(0.0, this->Dual[i]) + kDualTolerance) / w.values[i]);
    int leaving = -1;
    for (const int i : w.pattern)
    {
      const double wi = w.values[i];
      if (wi <= kPivotTolerance || std::max(0.0, this->Dual[i]) / wi > thetaMax)
        continue;
      if (leaving < 0 ||
        (this->Bland ? this->BasisRows[i] < this->BasisRows[leaving]
                     : (wi > w.values[leaving] || (wi == w.values[leaving] && i < leaving))))
        leaving = i;
    }
    const double theta = leaving >= 0 ? std::max(0.0, this->Dual[leaving]) / w.values[leaving] : 0.0;
    if (leaving < 0 && this->SinceRefactor > 0 && !trial && !this->ProvesInfeasible(cols, vals, h, w))
    {
      // A contradiction is only believed when w proves it (ProvesInfeasible) or on a fresh factorization: w
      // computed through many row updates can lose the positive entries that would have made a pivot (seen
      // on a 9,472-corner model: a node declared infeasible that a known integer point satisfies). Refactor
      // and try the iteration again.
      refactor();
      continue;
    }
    if (leaving < 0)
    {
      // g = sum w_i g_Bi with all w_i <= 0: the entering row contradicts the active rows (Farkas).
      this->InfeasibleRows.clear();
      this->InfeasibleBounds.clear();
      auto name = [&](const RowRef& row) {
        if (row.kind == RowRef::Explicit)
          this->InfeasibleRows.push_back(row.index);
        else if (row.kind == RowRef::Lower || row.kind == RowRef::Upper)
          this->InfeasibleBounds.push_back(row);
      };
      name(entering);
      std::vector<int> active(w.pattern);
      std::sort(active.begin(), active.end());
      for (const int i : active)
        if (w.values[i] < -kPivotTolerance)
          name(this->BasisRows[i]);
      return LPStatus::Infeasible;
    }
    ++this->TotalIterations;
    // Pivot: row `leaving` of the basis becomes the entering row.
    const double lhs = [&] {
      double s = 0.0;
      for (size_t k = 0; k < cols.size(); ++k)
        s += vals[k] * this->Primal[cols[k]];
      return s;
    }();
    this->Factor->ReplaceRow(leaving, w);
    for (const int i : w.pattern)
      this->Dual[i] -= theta * w.values[i];
    this->Dual[leaving] = theta;
    this->BasisRows[leaving] = entering;
    // x moves along B^-1 e_leaving (the new basis) until the entering row holds.
    SparseVector& d = this->Direction;
    d.Clear();
    d.Add(leaving, 1.0);
    this->Factor->Solve(d);
    const double step = h - lhs;
    double gain = 0.0;
    for (const int j : d.pattern)
      if (d.values[j] != 0.0)
      {
        this->Primal[j] += d.values[j] * step;
        gain += this->P.cost[j] * d.values[j] * step;
        this->Moved.push_back(j);
      }
    // The objective follows the pivots (a sum over the columns that moved, not over all columns) and is
    // summed anew whenever x is.
    objective += gain;
    if (this->Factor->WantsRefactor(++this->SinceRefactor))
      refactor();
    // Degeneracy guard: without progress for a while, switch to Bland's rule (finite termination).
    if (objective > lastObjective + 1e-12 * (1.0 + std::abs(objective)))
    {
      lastObjective = objective;
      stalled = 0;
    }
    else if (++stalled > 4L * n + 50)
    {
      this->Bland = true;
    }
  }
  return LPStatus::IterationLimit;
}

std::unique_ptr<LPEngine> MakeLPEngine(const RelaxedProblem& problem, BasisKind basis)
{
  return std::make_unique<DualSimplex>(problem, MakeBasisFactor(basis));
}

} // namespace qp
} // namespace polycube
