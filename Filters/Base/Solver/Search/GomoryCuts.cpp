#include "Solver/Search/GomoryCuts.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace polycube
{
namespace qp
{

namespace
{

// A cut counts when x violates it by this much per unit of its norm.
constexpr double kMinCutEfficacy = 1e-4;
// Coordinates closer than this to an integer are not cut on; tableau entries closer than this to an integer
// count as integers.
constexpr double kFractional = 1e-3;
constexpr double kIntegral = 1e-9;
// Coefficients spanning more than this ratio make a cut numerically unsafe: it is dropped.
constexpr double kMaxDynamism = 1e6;
// A tableau row whose y B differs from e_j by more than this is not cut on; a cut is relaxed by this times the
// magnitude of its terms.
constexpr double kMaxResidual = 1e-9;
constexpr double kRoundingMargin = 1e-12;
// Rounds stop when one raises the bound by less than this (relative).
constexpr double kCutStall = 1e-5;

bool IsIntegral(double v)
{
  return v == std::round(v);
}

double Fraction(double v)
{
  const double f = v - std::floor(v);
  return f < kIntegral || f > 1.0 - kIntegral ? 0.0 : f;
}

} // namespace

std::vector<SparseRow> GomoryCuts(const RelaxedProblem& problem, const LPEngine& engine,
  const std::vector<double>& lower, const std::vector<double>& upper, int maxCuts)
{
  const int n = problem.numColumns, nc = problem.numCoordinates;
  const Eigen::VectorXd& x = engine.X();
  // The most fractional coordinates first (ties: the lower index).
  std::vector<int> fractional;
  for (int j = 0; j < nc; ++j)
  {
    const double f = x[j] - std::floor(x[j]);
    if (f > kFractional && f < 1.0 - kFractional)
      fractional.push_back(j);
  }
  auto distance = [&](int j) { return std::abs(x[j] - std::floor(x[j]) - 0.5); };
  std::stable_sort(fractional.begin(), fractional.end(), [&](int a, int b) { return distance(a) < distance(b); });
  if (fractional.empty() || maxCuts <= 0)
    return {}; // an integral point (common at the root of later steps): no rows to read

  // Per basis position: the active row, and whether its slack is integral at integer points.
  std::vector<std::vector<int>> rowCols(n);
  std::vector<std::vector<double>> rowVals(n);
  std::vector<double> rowRhs(n);
  std::vector<char> integralSlack(n), fixedSlack(n);
  for (int r = 0; r < n; ++r)
  {
    engine.ActiveRow(r, rowCols[r], rowVals[r], rowRhs[r]);
    bool integral = IsIntegral(rowRhs[r]);
    for (size_t k = 0; k < rowCols[r].size() && integral; ++k)
      integral = rowCols[r][k] < nc && IsIntegral(rowVals[r][k]);
    integralSlack[r] = integral;
    // A bound row of a fixed coordinate: its slack is zero at every point.
    if (rowCols[r].size() == 1 && rowCols[r][0] < nc && lower[rowCols[r][0]] == upper[rowCols[r][0]])
      fixedSlack[r] = 1;
  }

  std::vector<SparseRow> cuts;
  Eigen::VectorXd coefficients = Eigen::VectorXd::Zero(n);
  std::vector<int> touched, residualTouched;
  Eigen::VectorXd residual = Eigen::VectorXd::Zero(n);
  for (const int j : fractional)
  {
    if (static_cast<int>(cuts.size()) >= maxCuts)
      break;
    // x_j = X_j + sum_r y_r s_r, i.e. x_j + sum_r abar_r s_r = X_j with abar = -y.
    const Eigen::VectorXd y = engine.InverseRow(j);
    const double f0 = x[j] - std::floor(x[j]);
    double rhs = 1.0, scale = 1.0;
    touched.clear();
    residualTouched.clear();
    for (int r = 0; r < n; ++r)
    {
      if (y[r] == 0.0)
        continue;
      // y B = e_j, checked below: the tableau row is only as good as the factorization's solve.
      for (size_t k = 0; k < rowCols[r].size(); ++k)
      {
        const int c = rowCols[r][k];
        if (residual[c] == 0.0)
          residualTouched.push_back(c);
        residual[c] += y[r] * rowVals[r][k];
      }
      if (fixedSlack[r])
        continue;
      const double abar = -y[r];
      double phi;
      if (integralSlack[r])
      {
        const double f = Fraction(abar);
        phi = f <= f0 ? f / f0 : (1.0 - f) / (1.0 - f0);
      }
      else
        phi = abar >= 0 ? abar / f0 : -abar / (1.0 - f0);
      if (phi == 0.0)
        continue;
      // phi s_r = phi (g_r x - h_r)
      rhs += phi * rowRhs[r];
      scale += std::abs(phi * rowRhs[r]);
      for (size_t k = 0; k < rowCols[r].size(); ++k)
      {
        const int c = rowCols[r][k];
        if (coefficients[c] == 0.0)
          touched.push_back(c);
        coefficients[c] += phi * rowVals[r][k];
      }
    }
    double worst = 0.0;
    for (const int c : residualTouched)
    {
      worst = std::max(worst, std::abs(residual[c] - (c == j ? 1.0 : 0.0)));
      residual[c] = 0.0;
    }
    if (worst > kMaxResidual)
    {
      for (const int c : touched)
        coefficients[c] = 0.0;
      continue;
    }
    SparseRow cut;
    std::sort(touched.begin(), touched.end());
    double largest = 0.0, smallest = INFINITY, lhs = 0.0, norm2 = 0.0;
    for (const int c : touched)
    {
      const double v = coefficients[c];
      coefficients[c] = 0.0;
      if (v == 0.0)
        continue;
      cut.cols.push_back(c);
      cut.vals.push_back(v);
      largest = std::max(largest, std::abs(v));
      smallest = std::min(smallest, std::abs(v));
      lhs += v * x[c];
      norm2 += v * v;
      scale += std::abs(v * x[c]);
    }
    if (cut.cols.empty() || largest > kMaxDynamism * smallest)
      continue;
    // The rounding of the sums above: the cut is relaxed by more than they can have erred.
    rhs -= kRoundingMargin * scale;
    cut.rhs = rhs;
    if ((rhs - lhs) < kMinCutEfficacy * std::sqrt(norm2))
      continue;
    cut.name = "gomory_x" + std::to_string(j);
    cuts.push_back(std::move(cut));
  }
  return cuts;
}

RootCuts AddRootCuts(RelaxedProblem& lp, const std::vector<double>& lower, const std::vector<double>& upper,
  int rounds, BasisKind basis, long iterationLimit, const std::function<bool()>& stop,
  const std::vector<double>* known, const std::function<void(int round, int cuts)>& beginRound)
{
  RootCuts out;
  // The known solution as an LP point: each epigraph column at its term's value.
  std::vector<double> point;
  if (known)
  {
    point.assign(lp.numColumns, 0.0);
    std::copy(known->begin(), known->end(), point.begin());
    for (const ConvexTerm& term : lp.terms)
      point[term.epigraph] = term.Value(point[term.i] - (term.j >= 0 ? point[term.j] : 0.0) + term.offset);
  }
  for (int round = 0;; ++round)
  {
    if (beginRound)
      beginRound(round, out.cuts);
    std::unique_ptr<LPEngine> engine = MakeLPEngine(lp, basis);
    engine->SetBounds(lower, upper);
    engine->SetBasis(out.basis.empty() ? engine->InitialBasis() : out.basis);
    const LPStatus status = engine->Solve(iterationLimit, stop);
    out.lpIterations += engine->Iterations();
    if (status != LPStatus::Optimal)
    {
      out.basis.clear(); // the tree's root solves it again (and explains an infeasibility)
      return out;
    }
    const double bound = engine->Objective();
    out.basis = engine->Basis();
    if (round == 0)
      out.boundBefore = bound;
    const bool stalled = round > 0 && bound - out.boundAfter < kCutStall * std::max(1.0, std::abs(bound));
    out.boundAfter = bound;
    if (round == rounds || stalled)
      return out;
    std::vector<SparseRow> cuts = GomoryCuts(lp, *engine, lower, upper, kCutsPerRound);
    size_t kept = 0;
    for (SparseRow& cut : cuts)
    {
      double lhs = 0.0;
      for (size_t k = 0; known && k < cut.cols.size(); ++k)
        lhs += cut.vals[k] * point[cut.cols[k]];
      if (known && lhs < cut.rhs - 1e-9 * (1.0 + std::abs(cut.rhs)))
        continue;
      lp.rows.push_back(std::move(cut));
      ++kept;
    }
    if (kept == 0)
      return out;
    out.cuts += static_cast<int>(kept);
    ++out.rounds;
  }
}

} // namespace qp
} // namespace polycube
