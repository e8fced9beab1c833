#include "Solver/Search/BlockDescent.h"

#include "Common/GraphColoring.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace polycube
{
namespace qp
{

namespace
{

double Elapsed(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace

ReducedProblem Restrict(const ReducedProblem& red, const std::vector<int>& free, int n, const std::vector<double>& x)
{
  ReducedProblem sub;
  sub.n = n;
  sub.W.assign(n, 0.0);
  sub.b.assign(n, 0.0);
  sub.lower.assign(n, 0.0);
  sub.upper.assign(n, 0.0);
  for (int k = 0; k < red.n; ++k)
    if (free[k] >= 0)
    {
      sub.W[free[k]] = red.W[k];
      sub.b[free[k]] = red.b[k];
      sub.lower[free[k]] = red.lower[k];
      sub.upper[free[k]] = red.upper[k];
    }
  for (const auto& p : red.pairs)
  {
    const int i = free[p.i], j = free[p.j];
    if (i >= 0 && j >= 0)
      sub.pairs.push_back({ i, j, p.offset, p.weight });
    else if (i >= 0) // w (x_i - c)^2, c = x_j - offset
    {
      sub.W[i] += p.weight;
      sub.b[i] -= 2.0 * p.weight * (x[p.j] - p.offset);
    }
    else if (j >= 0) // w (x_j - c)^2, c = x_i + offset
    {
      sub.W[j] += p.weight;
      sub.b[j] -= 2.0 * p.weight * (x[p.i] + p.offset);
    }
  }
  for (size_t r = 0; r < red.rows.size(); ++r)
  {
    const SparseRow& row = red.rows[r];
    SparseRow part;
    part.name = row.name;
    part.origin = row.origin;
    long double fixed = 0.0;
    for (size_t c = 0; c < row.cols.size(); ++c)
      if (free[row.cols[c]] >= 0)
      {
        part.cols.push_back(free[row.cols[c]]);
        part.vals.push_back(row.vals[c]);
      }
      else
        fixed += static_cast<long double>(row.vals[c]) * x[row.cols[c]];
    if (part.cols.empty())
      continue;
    const double rhs = static_cast<double>(row.rhs - fixed);
    const bool integral = red.rowIntegral.empty() || red.rowIntegral[r];
    if (part.cols.size() == 1)
    {
      // a x >= rhs: a bound of x
      const int k = part.cols[0];
      const double a = part.vals[0];
      if (a > 0)
        sub.lower[k] = std::max(sub.lower[k], IntegerBound(a, rhs));
      else
        sub.upper[k] = std::min(sub.upper[k], IntegerBound(a, rhs));
      continue;
    }
    part.rhs = integral ? IntegerRightHandSide(rhs) : rhs;
    sub.rows.push_back(std::move(part));
    sub.rowIntegral.push_back(integral);
  }
  return sub;
}

bool ImproveOnFreeSet(const ReducedProblem& red, const std::vector<int>& free, int n, const Options& options,
  Clock::time_point start, const std::vector<double>& lower, const std::vector<double>& upper,
  std::vector<double>& x, double& value, SearchCounts& counts)
{
  const ReducedProblem part = Restrict(red, free, n, x);
  std::vector<double> seed(n);
  for (int k = 0; k < red.n; ++k)
    if (free[k] >= 0)
      seed[free[k]] = x[k];
  const SearchOutcome out = SolveReduced(part, options, start, &seed, /*heuristics=*/false);
  ++counts.solves;
  counts.Add(out.counts);
  if (!out.haveIncumbent || out.touchedBox)
    return false;
  std::vector<double> candidate = x;
  for (int k = 0; k < red.n; ++k)
    if (free[k] >= 0)
      candidate[k] = out.incumbent[free[k]];
  const double candidateValue = ReducedObjective(red, candidate);
  if (!(candidateValue < value) || !ReducedFeasible(red, candidate, lower, upper))
    return false;
  x = std::move(candidate);
  value = candidateValue;
  return true;
}

bool IsDifferenceRow(const SparseRow& row)
{
  return row.cols.size() == 2 && row.vals[0] == -row.vals[1];
}

std::vector<std::vector<int>> FreeSets(const ReducedProblem& red)
{
  // Two variables conflict when a coupling row (one that is not a difference row) holds both.
  std::vector<std::vector<int>> conflicts(red.n);
  bool coupled = false;
  for (const auto& row : red.rows)
  {
    if (IsDifferenceRow(row))
      continue;
    coupled = true;
    for (int i : row.cols)
      for (int j : row.cols)
        if (i != j)
          conflicts[i].push_back(j);
  }
  if (!coupled)
    return {}; // all rows are difference rows: the relaxation is integral already
  for (auto& c : conflicts)
  {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  // Each colour of a greedy colouring, grown to a maximal set without conflicts.
  const std::vector<int> colour = GreedyColoring(conflicts);
  const int colours = red.n > 0 ? *std::max_element(colour.begin(), colour.end()) + 1 : 0;
  std::vector<std::vector<int>> sets;
  for (int c = 0; c < colours; ++c)
  {
    std::vector<char> in(red.n, 0);
    for (int k = 0; k < red.n; ++k)
      in[k] = colour[k] == c;
    for (int k = 0; k < red.n; ++k)
      if (!in[k] && std::none_of(conflicts[k].begin(), conflicts[k].end(), [&](int j) { return in[j] != 0; }))
        in[k] = 1;
    std::vector<int> set;
    for (int k = 0; k < red.n; ++k)
      if (in[k])
        set.push_back(k);
    sets.push_back(std::move(set));
  }
  return sets;
}

SearchCounts ImproveByBlocks(
  const ReducedProblem& red, const Options& options, Clock::time_point start, std::vector<double>& x)
{
  SearchCounts counts;
  const std::vector<std::vector<int>> sets = FreeSets(red);
  const double deadline = options.timeLimitSeconds > 0 ? kBlockDescentTimeShare * options.timeLimitSeconds : 0.0;
  Options sub = options;
  sub.maxNodes = std::min<long>(options.maxNodes, kBlockDescentNodes);
  sub.progress = nullptr; // the main tree reports, not these searches
  sub.timeLimitSeconds = deadline;
  double value = ReducedObjective(red, x);
  for (int pass = 0; pass < kBlockDescentPasses && !sets.empty(); ++pass)
  {
    const double before = value;
    for (const std::vector<int>& members : sets)
    {
      if (deadline > 0 && Elapsed(start) >= deadline)
        return counts;
      std::vector<int> free(red.n, -1);
      for (size_t m = 0; m < members.size(); ++m)
        free[members[m]] = static_cast<int>(m);
      ImproveOnFreeSet(red, free, static_cast<int>(members.size()), sub, start, red.lower, red.upper, x, value, counts);
    }
    if (!(value < before - 1e-9 * std::max(1.0, std::abs(before))))
      break;
  }
  return counts;
}

} // namespace qp
} // namespace polycube
