// The piecewise-linear relaxation of a presolved problem (ReducedSearch.h) and the reduced objective and
// feasibility that the tree and its heuristics evaluate candidates with.
#include "Solver/Search/ReducedSearch.h"

#include <cmath>

namespace polycube
{
namespace qp
{

RelaxedProblem BuildRelaxation(const ReducedProblem& red)
{
  RelaxedProblem lp;
  lp.numCoordinates = red.n;
  lp.cost.assign(red.n, 0.0);
  for (int k = 0; k < red.n; ++k)
  {
    if (red.W[k] > 0)
      lp.terms.push_back({ k, -1, 0.0, red.W[k], red.b[k], -1 });
    else
      lp.cost[k] = red.b[k];
  }
  for (const auto& p : red.pairs)
    lp.terms.push_back({ p.i, p.j, p.offset, p.weight, 0.0, -1 });
  lp.numColumns = red.n + static_cast<int>(lp.terms.size());
  for (size_t t = 0; t < lp.terms.size(); ++t)
  {
    lp.terms[t].epigraph = red.n + static_cast<int>(t);
    lp.cost.push_back(1.0);
  }
  lp.rows = red.rows;
  return lp;
}

double ReducedObjective(const ReducedProblem& red, const std::vector<double>& x)
{
  long double value = red.constant;
  for (int k = 0; k < red.n; ++k)
    value += red.W[k] * x[k] * x[k] + red.b[k] * x[k];
  for (const auto& p : red.pairs)
  {
    const long double d = x[p.i] - x[p.j] + p.offset;
    value += p.weight * d * d;
  }
  return static_cast<double>(value);
}

bool ReducedFeasible(
  const ReducedProblem& red, const std::vector<double>& x, const std::vector<double>& lower, const std::vector<double>& upper)
{
  for (int k = 0; k < red.n; ++k)
    if (x[k] < lower[k] || x[k] > upper[k])
      return false;
  for (const auto& row : red.rows)
  {
    long double lhs = 0.0;
    for (size_t c = 0; c < row.cols.size(); ++c)
      lhs += static_cast<long double>(row.vals[c]) * x[row.cols[c]];
    if (lhs < row.rhs - 1e-9 * (1.0 + std::abs(row.rhs)))
      return false;
  }
  return true;
}

} // namespace qp
} // namespace polycube
