#include "Solver/Search/Presolve.h"

#include "Common/Error.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace polycube
{
namespace qp
{

PresolveInfeasible::PresolveInfeasible(const std::string& why, std::vector<int> conflictRows)
  : std::runtime_error(why)
  , rows(std::move(conflictRows))
{
  std::sort(this->rows.begin(), this->rows.end());
  this->rows.erase(std::unique(this->rows.begin(), this->rows.end()), this->rows.end());
}

namespace
{

// Equalities x_i = x_j + k merged: each variable is its class's representative plus an integer offset.
struct Classes
{
  std::vector<int> parent;
  std::vector<double> offset; // x_i = x_parent + offset
  std::pair<int, double> Find(int i)
  {
    double total = 0.0;
    int r = i;
    while (this->parent[r] != r)
    {
      total += this->offset[r];
      r = this->parent[r];
    }
    // path compression
    double acc = total;
    int k = i;
    while (this->parent[k] != k)
    {
      const int next = this->parent[k];
      const double step = this->offset[k];
      this->parent[k] = r;
      this->offset[k] = acc;
      acc -= step;
      k = next;
    }
    return { r, total };
  }
};

bool IsIntegral(double v)
{
  return std::isfinite(v) && v == std::floor(v);
}

// `row` (integer coefficients and right-hand side) divided by the gcd of its coefficients, the right-hand
// side rounded up: the same integer points. Left alone beyond 2^52, where doubles stop being exact integers.
void DivideByCommonFactor(SparseRow& row)
{
  long long g = 0;
  for (double a : row.vals)
  {
    if (!(std::abs(a) <= kMaxIntegerBound))
      return;
    g = std::gcd(g, static_cast<long long>(std::abs(a)));
  }
  if (g <= 1 || !(std::abs(row.rhs) <= kMaxIntegerBound))
    return;
  for (double& a : row.vals)
    a = static_cast<double>(static_cast<long long>(a) / g);
  const long long rhs = static_cast<long long>(row.rhs);
  // ceil(rhs / g) for either sign (integer division truncates towards zero)
  row.rhs = static_cast<double>(rhs / g + ((rhs % g != 0 && rhs > 0) ? 1 : 0));
}

} // namespace

double IntegerBound(double a, double value)
{
  return a > 0 ? std::ceil(value / a - 1e-9) : std::floor(value / a + 1e-9);
}

double IntegerRightHandSide(double value)
{
  return std::ceil(value - 1e-9);
}

namespace
{

// Rows with the same columns and coefficients differ only in their right-hand sides: the largest is the
// only one that counts (and its row the one a contradiction names). The others go: the alignment model has
// many (BENCHMARKS.md: about half of a large step-1 model's rows), and every row costs the LP
// engine's pricing whenever one of its columns moves. Kept rows stay in their first one's place.
void KeepTightestParallelRows(ReducedProblem& red)
{
  std::map<std::pair<std::vector<int>, std::vector<double>>, size_t> first; // pattern -> its kept row
  std::vector<SparseRow> rows;
  std::vector<bool> rowIntegral;
  for (size_t r = 0; r < red.rows.size(); ++r)
  {
    SparseRow& row = red.rows[r];
    const auto [it, added] = first.try_emplace({ row.cols, row.vals }, rows.size());
    if (added)
    {
      rows.push_back(std::move(row));
      rowIntegral.push_back(red.rowIntegral[r]);
    }
    else if (row.rhs > rows[it->second].rhs)
    {
      rows[it->second] = std::move(row);
      rowIntegral[it->second] = red.rowIntegral[r];
    }
  }
  red.rows = std::move(rows);
  red.rowIntegral = std::move(rowIntegral);
}

} // namespace

ReducedProblem Presolve(const Model& model)
{
  const int nOriginal = static_cast<int>(model.variables.size());
  Classes classes;
  classes.parent.resize(nOriginal);
  std::iota(classes.parent.begin(), classes.parent.end(), 0);
  classes.offset.assign(nOriginal, 0.0);
  // The equality graph, to explain a contradiction by the rows that caused it.
  std::vector<std::vector<std::pair<int, int>>> equalityEdges(nOriginal); // (neighbour, row)
  auto explainPath = [&](int from, int to) {
    std::vector<int> previousRow(nOriginal, -2), previous(nOriginal, -1);
    std::vector<int> queue{ from };
    previousRow[from] = -1;
    for (size_t q = 0; q < queue.size(); ++q)
      for (const auto& e : equalityEdges[queue[q]])
        if (previousRow[e.first] == -2)
        {
          previousRow[e.first] = e.second;
          previous[e.first] = queue[q];
          queue.push_back(e.first);
        }
    std::string names;
    for (int v = to; v != from && v >= 0 && previousRow[v] >= 0; v = previous[v])
      names += (names.empty() ? "" : ", ") + model.rows[previousRow[v]].name;
    return names;
  };

  std::vector<char> mergedRow(model.rows.size(), 0);
  for (size_t r = 0; r < model.rows.size(); ++r)
  {
    const Row& row = model.rows[r];
    if (row.sense != Sense::Equal || row.terms.size() != 2)
      continue;
    const auto& [i, a] = row.terms[0];
    const auto& [j, c] = row.terms[1];
    if (a != -c || a == 0 || i == j || !IsIntegral(row.rhs / a))
      continue;
    // a x_i - a x_j = rhs  ->  x_i = x_j + rhs / a
    const double k = row.rhs / a;
    const auto [ri, oi] = classes.Find(i);
    const auto [rj, oj] = classes.Find(j);
    if (ri == rj)
    {
      if (oi - oj != k)
      {
        throw PresolveInfeasible(Message("row ", row.name, " asks ", model.variables[i].name, " - ",
          model.variables[j].name, " = ", k, " but rows ", explainPath(i, j), " already make it ", oi - oj),
          { static_cast<int>(r) });
      }
    }
    else
    {
      // x_ri + oi = x_rj + oj + k  ->  x_ri = x_rj + (oj + k - oi)
      classes.parent[ri] = rj;
      classes.offset[ri] = oj + k - oi;
    }
    equalityEdges[i].push_back({ j, static_cast<int>(r) });
    equalityEdges[j].push_back({ i, static_cast<int>(r) });
    mergedRow[r] = 1;
  }

  ReducedProblem red;
  red.classOf.assign(nOriginal, -1);
  red.offsetOf.assign(nOriginal, 0.0);
  std::vector<int> reducedOfRoot(nOriginal, -1);
  for (int i = 0; i < nOriginal; ++i)
  {
    const auto [root, off] = classes.Find(i);
    if (reducedOfRoot[root] < 0)
      reducedOfRoot[root] = red.n++;
    red.classOf[i] = reducedOfRoot[root];
    red.offsetOf[i] = off;
  }
  red.lower.assign(red.n, -kInfinity);
  red.upper.assign(red.n, kInfinity);
  red.W.assign(red.n, 0.0);
  red.b.assign(red.n, 0.0);
  red.constant = model.constant;
  std::vector<std::string> lowerWhy(red.n), upperWhy(red.n);
  std::vector<int> lowerRow(red.n, -1), upperRow(red.n, -1); // the model row behind a bound, if any
  auto tightenLower = [&](int k, double value, const std::string& why, int row) {
    if (value > red.lower[k])
    {
      red.lower[k] = value;
      lowerWhy[k] = why;
      lowerRow[k] = row;
    }
  };
  auto tightenUpper = [&](int k, double value, const std::string& why, int row) {
    if (value < red.upper[k])
    {
      red.upper[k] = value;
      upperWhy[k] = why;
      upperRow[k] = row;
    }
  };
  // Per class: sum of w (X - t)^2 (targets, shifted by the member's offset) plus q X^2 + l X.
  std::vector<double> targetWeight(red.n, 0.0), targetSum(red.n, 0.0), quadratic(red.n, 0.0), linear(red.n, 0.0);
  for (int i = 0; i < nOriginal; ++i)
  {
    const Variable& v = model.variables[i];
    const int k = red.classOf[i];
    const double o = red.offsetOf[i];
    tightenLower(k, std::ceil(v.lower - o), "the bounds of " + v.name, -1);
    tightenUpper(k, std::floor(v.upper - o), "the bounds of " + v.name, -1);
    // q (X + o)^2 + l (X + o)
    quadratic[k] += v.quadratic;
    linear[k] += 2.0 * v.quadratic * o + v.linear;
    red.constant += v.quadratic * o * o + v.linear * o;
  }
  for (const auto& t : model.targets)
  {
    targetWeight[red.classOf[t.i]] += t.weight;
    targetSum[red.classOf[t.i]] += t.weight * (t.value - red.offsetOf[t.i]);
  }
  // Centre each class on its rounded minimiser, X = X' + centre, so the LP sees small numbers even for huge
  // coordinates; the targets stay in (X' - (t - centre))^2 form, whose constant is computed without
  // cancellation.
  red.centre.assign(red.n, 0.0);
  for (int k = 0; k < red.n; ++k)
  {
    const double W = targetWeight[k] + quadratic[k];
    double centre = 0.0;
    if (W > 0)
      centre = std::round((targetSum[k] - 0.5 * linear[k]) / W);
    else if (std::isfinite(red.lower[k]))
      centre = red.lower[k];
    else if (std::isfinite(red.upper[k]))
      centre = red.upper[k];
    if (std::isfinite(red.lower[k]))
      centre = std::max(centre, red.lower[k]);
    if (std::isfinite(red.upper[k]))
      centre = std::min(centre, red.upper[k]);
    if (!std::isfinite(centre) || std::abs(centre) > 4e15)
      centre = 0.0;
    red.centre[k] = centre;
  }
  for (const auto& t : model.targets)
  {
    const int k = red.classOf[t.i];
    const double shifted = t.value - red.offsetOf[t.i] - red.centre[k]; // w (X' - shifted)^2
    red.W[k] += t.weight;
    red.b[k] += -2.0 * t.weight * shifted;
    red.constant += t.weight * shifted * shifted;
  }
  for (int k = 0; k < red.n; ++k)
  {
    // q (X' + c)^2 + l (X' + c)
    const double c = red.centre[k];
    red.W[k] += quadratic[k];
    red.b[k] += 2.0 * quadratic[k] * c + linear[k];
    red.constant += quadratic[k] * c * c + linear[k] * c;
  }
  for (const auto& p : model.pairs)
  {
    const int ki = red.classOf[p.i], kj = red.classOf[p.j];
    const double d = red.offsetOf[p.i] - red.offsetOf[p.j];
    if (p.weight == 0.0)
      continue;
    if (ki == kj)
      red.constant += p.weight * d * d;
    else
      red.pairs.push_back({ ki, kj, d, p.weight });
  }
  for (size_t r = 0; r < model.rows.size(); ++r)
  {
    if (mergedRow[r])
      continue;
    const Row& row = model.rows[r];
    std::map<int, double> coefficient;
    double shift = 0.0;
    for (const auto& [i, a] : row.terms)
    {
      coefficient[red.classOf[i]] += a;
      shift += a * red.offsetOf[i];
    }
    for (auto it = coefficient.begin(); it != coefficient.end();)
      it = (it->second == 0.0) ? coefficient.erase(it) : std::next(it);
    const double rhs = row.rhs - shift;
    std::vector<std::pair<double, double>> senses; // (sign, rhs) of >= rows
    if (row.sense != Sense::LessEqual)
      senses.push_back({ 1.0, rhs });
    if (row.sense != Sense::GreaterEqual)
      senses.push_back({ -1.0, -rhs });
    for (const auto& [sign, value] : senses)
    {
      if (coefficient.empty())
      {
        if (0.0 < value - 1e-9 * (1.0 + std::abs(value)))
        {
          throw PresolveInfeasible(Message("row ", row.name, " reduces to 0 >= ", value,
            " once the equal variables are merged (its variables are made equal by other rows)"), { static_cast<int>(r) });
        }
        continue;
      }
      if (coefficient.size() == 1)
      {
        const int k = coefficient.begin()->first;
        const double a = sign * coefficient.begin()->second;
        if (a > 0)
          tightenLower(k, IntegerBound(a, value), "row " + row.name, static_cast<int>(r));
        else
          tightenUpper(k, IntegerBound(a, value), "row " + row.name, static_cast<int>(r));
        continue;
      }
      SparseRow sparse;
      sparse.name = row.name;
      sparse.origin = static_cast<int>(r);
      bool coefficientsIntegral = true;
      for (const auto& [k, a] : coefficient)
      {
        sparse.cols.push_back(k);
        sparse.vals.push_back(sign * a);
        coefficientsIntegral = coefficientsIntegral && IsIntegral(sign * a);
      }
      // With integer coefficients the right-hand side rounds up; and with g the gcd of the coefficients,
      // sum >= r iff (sum / g) >= ceil(r / g): a stronger row for the LP, the same integers.
      sparse.rhs = coefficientsIntegral ? IntegerRightHandSide(value) : value;
      if (coefficientsIntegral)
        DivideByCommonFactor(sparse);
      red.rows.push_back(std::move(sparse));
      red.rowIntegral.push_back(coefficientsIntegral);
    }
  }
  KeepTightestParallelRows(red);
  for (int k = 0; k < red.n; ++k)
  {
    if (red.lower[k] > red.upper[k])
    {
      // The two rows behind the bounds (a variable's own bound has none), with the equalities that merged
      // their variables.
      std::vector<int> rows;
      for (int r : { lowerRow[k], upperRow[k] })
        if (r >= 0 && std::find(rows.begin(), rows.end(), r) == rows.end())
          rows.push_back(r);
      std::sort(rows.begin(), rows.end());
      throw PresolveInfeasible(Message("no integer value fits ", lowerWhy[k], " (>= ", red.lower[k], ") and ", upperWhy[k],
        " (<= ", red.upper[k], ")"), rows);
    }
  }

  // Difference rows x_j - x_i >= c and finite bounds form a graph; a positive cycle is a contradiction.
  struct Arc
  {
    int from, to;
    double weight;
    std::string why;
    int row; // the model row behind the arc (a difference row, or a row that became a bound), or -1
  };
  std::vector<Arc> arcs;
  const int source = red.n;
  for (const auto& row : red.rows)
  {
    if (row.cols.size() == 2 && row.vals[0] == -row.vals[1] && std::abs(row.vals[0]) == 1.0)
    {
      const int plus = row.vals[0] > 0 ? row.cols[0] : row.cols[1];
      const int minus = row.vals[0] > 0 ? row.cols[1] : row.cols[0];
      arcs.push_back({ minus, plus, row.rhs, "row " + row.name, row.origin }); // x_plus >= x_minus + rhs
    }
  }
  for (int k = 0; k < red.n; ++k)
  {
    if (std::isfinite(red.lower[k]))
      arcs.push_back({ source, k, red.lower[k], lowerWhy[k], lowerRow[k] });
    if (std::isfinite(red.upper[k]))
      arcs.push_back({ k, source, -red.upper[k], upperWhy[k], upperRow[k] });
  }
  std::vector<double> longest(red.n + 1, 0.0);
  std::vector<int> via(red.n + 1, -1);
  int changed = -1;
  for (int pass = 0; pass <= red.n + 1; ++pass)
  {
    changed = -1;
    for (size_t a = 0; a < arcs.size(); ++a)
    {
      const Arc& arc = arcs[a];
      if (longest[arc.from] + arc.weight > longest[arc.to] + 1e-9)
      {
        longest[arc.to] = longest[arc.from] + arc.weight;
        via[arc.to] = static_cast<int>(a);
        changed = arc.to;
      }
    }
    if (changed < 0)
      break;
  }
  if (changed >= 0)
  {
    int v = changed;
    for (int step = 0; step <= red.n + 1; ++step)
      v = arcs[via[v]].from; // walk back onto the cycle
    std::vector<std::string> names;
    std::vector<int> rows;
    int u = v;
    do
    {
      names.push_back(arcs[via[u]].why);
      if (arcs[via[u]].row >= 0)
        rows.push_back(arcs[via[u]].row);
      u = arcs[via[u]].from;
    } while (u != v && names.size() <= static_cast<size_t>(red.n + 1));
    std::reverse(names.begin(), names.end());
    std::string list;
    for (size_t k = 0; k < names.size() && k < 12; ++k)
      list += (k ? ", " : "") + names[k];
    if (names.size() > 12)
      list += Message(", ... (", names.size(), " in all)");
    throw PresolveInfeasible("a cycle of difference constraints asks for a positive total: " + list, rows);
  }
  // Move bounds, rows and pair offsets into the centred variables.
  for (int k = 0; k < red.n; ++k)
  {
    red.lower[k] -= red.centre[k];
    red.upper[k] -= red.centre[k];
  }
  for (auto& row : red.rows)
    for (size_t c = 0; c < row.cols.size(); ++c)
      row.rhs -= row.vals[c] * red.centre[row.cols[c]];
  for (auto& p : red.pairs)
    p.offset += red.centre[p.i] - red.centre[p.j];
  red.lowerRow = std::move(lowerRow);
  red.upperRow = std::move(upperRow);
  return red;
}

} // namespace qp
} // namespace polycube
