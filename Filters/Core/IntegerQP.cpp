#include "IntegerQP.h"

#include "DualSimplex.h"
#include "Error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <set>

namespace polycube
{
namespace qp
{

const char* StatusName(Status status)
{
  switch (status)
  {
    case Status::Optimal:
      return "optimal";
    case Status::Infeasible:
      return "infeasible";
    case Status::Unbounded:
      return "unbounded";
    case Status::NodeLimit:
      return "node limit";
    default:
      return "time limit";
  }
}

// ---------------------------------------------------------------------------------------------- Model

int Model::AddVariable(const std::string& name, double lower, double upper)
{
  Variable v;
  v.name = name;
  v.lower = lower;
  v.upper = upper;
  this->variables.push_back(v);
  return static_cast<int>(this->variables.size()) - 1;
}

void Model::AddTarget(int i, double weight, double target)
{
  this->targets.push_back({ i, weight, target });
}

void Model::AddPair(int i, int j, double weight)
{
  this->pairs.push_back({ i, j, weight });
}

void Model::AddRow(const std::string& name, std::vector<std::pair<int, double>> terms, Sense sense, double rhs)
{
  this->rows.push_back({ name, std::move(terms), sense, rhs });
}

void Model::AddStrictRow(const std::string& name, std::vector<std::pair<int, double>> terms, bool strictLess, double rhs)
{
  // Doubles are dyadic rationals: a power of two makes every coefficient an integer.
  double scale = 1.0;
  auto integral = [&](double s) {
    for (const auto& t : terms)
    {
      const double v = t.second * s;
      if (v != std::floor(v))
        return false;
    }
    return true;
  };
  while (!integral(scale))
  {
    scale *= 2.0;
    if (scale > 1073741824.0)
      throw InputError(Message("row ", name, ": coefficients cannot be scaled to integers below 2^30"));
  }
  for (auto& t : terms)
    t.second *= scale;
  const double r = rhs * scale;
  // sum < r  <=>  sum <= ceil(r) - 1 for an integer sum; sum > r  <=>  sum >= floor(r) + 1.
  if (strictLess)
    this->AddRow(name, std::move(terms), Sense::LessEqual, std::ceil(r) - 1.0);
  else
    this->AddRow(name, std::move(terms), Sense::GreaterEqual, std::floor(r) + 1.0);
}

double Model::Objective(const std::vector<long long>& x) const
{
  long double value = this->constant;
  for (size_t i = 0; i < this->variables.size(); ++i)
  {
    const long double v = static_cast<long double>(x[i]);
    value += this->variables[i].quadratic * v * v + this->variables[i].linear * v;
  }
  for (const auto& t : this->targets)
  {
    const long double d = static_cast<long double>(x[t.i]) - static_cast<long double>(t.value);
    value += t.weight * d * d;
  }
  for (const auto& p : this->pairs)
  {
    const long double d = static_cast<long double>(x[p.i] - x[p.j]);
    value += p.weight * d * d;
  }
  return static_cast<double>(value);
}

std::string Model::FirstViolation(const std::vector<long long>& x) const
{
  for (size_t i = 0; i < this->variables.size(); ++i)
  {
    if (x[i] < this->variables[i].lower || x[i] > this->variables[i].upper)
      return "bounds of " + this->variables[i].name;
  }
  for (const auto& row : this->rows)
  {
    long double lhs = 0.0;
    for (const auto& t : row.terms)
      lhs += static_cast<long double>(t.second) * static_cast<long double>(x[t.first]);
    const long double slack = 1e-9L * (1.0L + std::abs(static_cast<long double>(row.rhs)));
    const bool ok = row.sense == Sense::LessEqual ? lhs <= row.rhs + slack
      : row.sense == Sense::GreaterEqual          ? lhs >= row.rhs - slack
                                                  : std::abs(lhs - row.rhs) <= slack;
    if (!ok)
      return row.name;
  }
  return "";
}

void Model::Validate() const
{
  const int n = static_cast<int>(this->variables.size());
  for (const auto& v : this->variables)
  {
    if (std::isnan(v.lower) || std::isnan(v.upper) || !std::isfinite(v.quadratic) || !std::isfinite(v.linear))
      throw InputError(Message("variable ", v.name, " has a NaN or infinite coefficient"));
    if (v.quadratic < 0)
      throw InputError(Message("variable ", v.name, " has a negative quadratic coefficient: the objective is not convex"));
    // Solutions are 64-bit integers computed in doubles: finite bounds past 2^52 would not round-trip (found
    // by the LP reader's fuzz harness: a variable fixed to 1e97 overflowed the conversion).
    for (double bound : { v.lower, v.upper })
      if (std::isfinite(bound) && std::abs(bound) > kMaxIntegerBound)
        throw InputError(Message("variable ", v.name, " has the bound ", bound, ", beyond the solver's integer range (|x| <= 2^52)"));
  }
  for (const auto& t : this->targets)
  {
    if (t.i < 0 || t.i >= n)
      throw InputError("a target term refers to a variable that does not exist");
    if (!(t.weight >= 0) || !std::isfinite(t.weight) || !std::isfinite(t.value))
      throw InputError(Message("the target term of ", this->variables[t.i].name,
        " has a negative or non-finite weight or value"));
    if (std::abs(t.value) > kMaxIntegerBound)
      throw InputError(Message("the target of ", this->variables[t.i].name, " is ", t.value,
        ", beyond the solver's integer range (|x| <= 2^52)"));
  }
  for (const auto& p : this->pairs)
  {
    if (p.i < 0 || p.j < 0 || p.i >= n || p.j >= n)
      throw InputError("a pair term refers to a variable that does not exist");
    if (!(p.weight >= 0) || !std::isfinite(p.weight))
      throw InputError(Message("the pair term (", this->variables[p.i].name, ", ", this->variables[p.j].name,
        ") has a negative or non-finite weight: the objective is not convex"));
  }
  for (const auto& row : this->rows)
  {
    if (!std::isfinite(row.rhs))
      throw InputError(Message("row ", row.name, " has a non-finite right-hand side"));
    for (const auto& t : row.terms)
    {
      if (t.first < 0 || t.first >= n)
        throw InputError(Message("row ", row.name, " refers to a variable that does not exist"));
      if (!std::isfinite(t.second))
        throw InputError(Message("row ", row.name, " has a non-finite coefficient"));
    }
  }
  if (!std::isfinite(this->constant))
    throw InputError("the objective constant is not finite");
}

// ------------------------------------------------------------------------------------------- Presolve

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

// The reduced problem the LP engine works on, and how to map its solution back.
struct Reduced
{
  int n = 0;                      // reduced integer variables (classes)
  std::vector<int> classOf;       // original variable -> reduced index
  std::vector<double> offsetOf;   // original variable -> offset
  std::vector<double> lower, upper;
  std::vector<bool> artificialLower, artificialUpper;
  std::vector<double> W, b;       // per reduced variable
  std::vector<double> centre;     // reduced variable = X' + centre (X' is what the LP sees)
  struct Pair
  {
    int i, j;
    double offset, weight;
  };
  std::vector<Pair> pairs;        // weight * (x_i - x_j + offset)^2
  std::vector<SparseRow> rows;    // >= rows
  std::vector<bool> rowIntegral;
  double constant = 0.0;
};

class Infeasible : public std::runtime_error
{
public:
  explicit Infeasible(const std::string& why, std::vector<std::string> rows = {})
    : std::runtime_error(why)
    , Rows(std::move(rows))
  {
  }
  std::vector<std::string> Rows; // the rows of the contradiction
};

bool IsIntegral(double v)
{
  return std::isfinite(v) && v == std::floor(v);
}

Reduced Presolve(const Model& model)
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
        throw Infeasible(Message("row ", row.name, " asks ", model.variables[i].name, " - ",
          model.variables[j].name, " = ", k, " but rows ", explainPath(i, j), " already make it ", oi - oj),
          { row.name });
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

  Reduced red;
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
  auto tightenLower = [&](int k, double value, const std::string& why) {
    if (value > red.lower[k])
    {
      red.lower[k] = value;
      lowerWhy[k] = why;
    }
  };
  auto tightenUpper = [&](int k, double value, const std::string& why) {
    if (value < red.upper[k])
    {
      red.upper[k] = value;
      upperWhy[k] = why;
    }
  };
  // Per class: sum of w (X - t)^2 (targets, shifted by the member's offset) plus q X^2 + l X.
  std::vector<double> targetWeight(red.n, 0.0), targetSum(red.n, 0.0), quadratic(red.n, 0.0), linear(red.n, 0.0);
  for (int i = 0; i < nOriginal; ++i)
  {
    const Variable& v = model.variables[i];
    const int k = red.classOf[i];
    const double o = red.offsetOf[i];
    tightenLower(k, std::ceil(v.lower - o), "the bounds of " + v.name);
    tightenUpper(k, std::floor(v.upper - o), "the bounds of " + v.name);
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
          throw Infeasible(Message("row ", row.name, " reduces to 0 >= ", value,
            " once the equal variables are merged (its variables are made equal by other rows)"), { row.name });
        }
        continue;
      }
      if (coefficient.size() == 1)
      {
        const int k = coefficient.begin()->first;
        const double a = sign * coefficient.begin()->second;
        if (a > 0)
          tightenLower(k, std::ceil(value / a - 1e-9), "row " + row.name);
        else
          tightenUpper(k, std::floor(value / a + 1e-9), "row " + row.name);
        continue;
      }
      SparseRow sparse;
      sparse.name = row.name;
      bool integral = IsIntegral(value);
      for (const auto& [k, a] : coefficient)
      {
        sparse.cols.push_back(k);
        sparse.vals.push_back(sign * a);
        integral = integral && IsIntegral(a);
      }
      bool coefficientsIntegral = true;
      for (double a : sparse.vals)
        coefficientsIntegral = coefficientsIntegral && IsIntegral(a);
      // An integer combination of integers is >= value iff it is >= ceil(value).
      sparse.rhs = coefficientsIntegral ? std::ceil(value - 1e-9) : value;
      red.rows.push_back(std::move(sparse));
      red.rowIntegral.push_back(coefficientsIntegral);
    }
  }
  for (int k = 0; k < red.n; ++k)
  {
    if (red.lower[k] > red.upper[k])
    {
      throw Infeasible(Message("no integer value fits ", lowerWhy[k], " (>= ", red.lower[k], ") and ", upperWhy[k],
        " (<= ", red.upper[k], ")"));
    }
  }

  // Difference rows x_j - x_i >= c and finite bounds form a graph; a positive cycle is a contradiction.
  struct Arc
  {
    int from, to;
    double weight;
    std::string why;
  };
  std::vector<Arc> arcs;
  const int source = red.n;
  for (const auto& row : red.rows)
  {
    if (row.cols.size() == 2 && row.vals[0] == -row.vals[1] && std::abs(row.vals[0]) == 1.0)
    {
      const int plus = row.vals[0] > 0 ? row.cols[0] : row.cols[1];
      const int minus = row.vals[0] > 0 ? row.cols[1] : row.cols[0];
      arcs.push_back({ minus, plus, row.rhs, "row " + row.name }); // x_plus >= x_minus + rhs
    }
  }
  for (int k = 0; k < red.n; ++k)
  {
    if (std::isfinite(red.lower[k]))
      arcs.push_back({ source, k, red.lower[k], lowerWhy[k] });
    if (std::isfinite(red.upper[k]))
      arcs.push_back({ k, source, -red.upper[k], upperWhy[k] });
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
    int u = v;
    do
    {
      names.push_back(arcs[via[u]].why);
      u = arcs[via[u]].from;
    } while (u != v && names.size() <= static_cast<size_t>(red.n + 1));
    std::reverse(names.begin(), names.end());
    std::string list;
    for (size_t k = 0; k < names.size() && k < 12; ++k)
      list += (k ? ", " : "") + names[k];
    if (names.size() > 12)
      list += Message(", ... (", names.size(), " in all)");
    std::vector<std::string> rows;
    for (const auto& why : names)
      if (why.rfind("row ", 0) == 0)
        rows.push_back(why.substr(4));
    throw Infeasible("a cycle of difference constraints asks for a positive total: " + list, rows);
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
  return red;
}

// --------------------------------------------------------------------------------------- Branch & bound

struct Node
{
  std::vector<double> lower, upper;
  std::vector<RowRef> basis;
  double bound;
  long id;
  int depth;
  int branchVariable = -1; // how this node was made from its parent (for the pseudo-costs)
  bool branchUp = false;
  double branchDistance = 0; // how far the parent's value moved to the new bound
};

// Pseudo-costs: per variable, the average LP bound increase per unit of rounding down and up, learnt from
// the children solved so far; the branching variable maximises the product of the two estimated gains.
struct PseudoCosts
{
  std::vector<double> sum[2];
  std::vector<int> count[2];
  explicit PseudoCosts(int n)
  {
    for (int d = 0; d < 2; ++d)
    {
      sum[d].assign(n, 0.0);
      count[d].assign(n, 0);
    }
  }
  void Update(int k, bool up, double distance, double gain)
  {
    if (distance <= 1e-9 || !std::isfinite(gain))
      return;
    sum[up][k] += std::max(0.0, gain) / distance;
    ++count[up][k];
  }
  double Estimate(int k, bool up) const
  {
    if (count[up][k] > 0)
      return sum[up][k] / count[up][k];
    double total = 0;
    int n = 0;
    for (size_t i = 0; i < sum[up].size(); ++i)
      if (count[up][i] > 0)
      {
        total += sum[up][i] / count[up][i];
        ++n;
      }
    return n > 0 ? total / n : 1.0;
  }
};

struct NodeOrder
{
  bool operator()(const Node& a, const Node& b) const
  {
    if (a.bound != b.bound)
      return a.bound > b.bound; // lowest bound first
    if (a.depth != b.depth)
      return a.depth < b.depth;
    return a.id > b.id;
  }
};

} // namespace

Result Solve(const Model& model, const Options& options)
{
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  Result result;
  model.Validate();
  Reduced red;
  try
  {
    red = Presolve(model);
  }
  catch (const Infeasible& e)
  {
    result.status = Status::Infeasible;
    result.message = e.what();
    result.conflict = e.Rows;
    result.seconds = elapsed();
    return result;
  }

  // Artificial box for unbounded variables, widened while the optimum touches it.
  double targetLow = 0.0, targetHigh = 0.0, pushes = 10.0;
  for (int k = 0; k < red.n; ++k)
  {
    if (red.W[k] > 0)
    {
      const double t = -red.b[k] / (2.0 * red.W[k]);
      targetLow = std::min(targetLow, t);
      targetHigh = std::max(targetHigh, t);
    }
    for (double v : { red.lower[k], red.upper[k] })
      if (std::isfinite(v))
      {
        targetLow = std::min(targetLow, v);
        targetHigh = std::max(targetHigh, v);
      }
  }
  // Unit-step chains through every variable reach at most ~n beyond the targets; a solution that touches
  // the box makes it 16 times wider and solves again. A tight box keeps the LP's numbers small.
  pushes += 2.0 * red.n;
  double margin = pushes;

  for (int widening = 0;; ++widening)
  {
    std::vector<double> lower(red.n), upper(red.n);
    std::vector<bool> artificialLower(red.n), artificialUpper(red.n);
    for (int k = 0; k < red.n; ++k)
    {
      artificialLower[k] = !std::isfinite(red.lower[k]);
      artificialUpper[k] = !std::isfinite(red.upper[k]);
      lower[k] = artificialLower[k] ? std::floor(targetLow - margin) : red.lower[k];
      upper[k] = artificialUpper[k] ? std::ceil(targetHigh + margin) : red.upper[k];
    }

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
    result.lpColumns = lp.numColumns;
    if (lp.numColumns > kMaxDenseLPColumns)
      throw InputError(Message("the model is too large for this solver: its LP relaxation has ", lp.numColumns,
        " columns after presolve (at most ", kMaxDenseLPColumns, "; the dense basis inverse would take ",
        static_cast<long>(8.0 * lp.numColumns * lp.numColumns / (1 << 20)), " MB and each refactorization "
        "hours); use a coarser grid or a smaller polycube"));
    for (size_t t = 0; t < lp.terms.size(); ++t)
    {
      lp.terms[t].epigraph = red.n + static_cast<int>(t);
      lp.cost.push_back(1.0);
    }
    lp.rows = red.rows;

    DualSimplex engine(lp);
    const long lpIterationLimit = 200000 + 200L * lp.numColumns;
    double incumbentValue = kInfinity; // reduced objective (without the model constant's rounding)
    std::vector<double> incumbent;
    bool haveIncumbent = false;
    double closedBound = kInfinity; // min LP bound of the nodes pruned by bound
    bool touchedBox = false;
    long nodes = 0, nextId = 1;
    std::priority_queue<Node, std::vector<Node>, NodeOrder> open;
    std::string infeasibleWhy;

    auto reducedObjective = [&](const std::vector<double>& x) {
      long double value = red.constant;
      for (int k = 0; k < red.n; ++k)
        value += red.W[k] * x[k] * x[k] + red.b[k] * x[k];
      for (const auto& p : red.pairs)
      {
        const long double d = x[p.i] - x[p.j] + p.offset;
        value += p.weight * d * d;
      }
      return static_cast<double>(value);
    };
    auto feasible = [&](const std::vector<double>& x, const std::vector<double>& lo, const std::vector<double>& hi) {
      for (int k = 0; k < red.n; ++k)
        if (x[k] < lo[k] || x[k] > hi[k])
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
    };
    auto tolerance = [&]() {
      return haveIncumbent ? options.relativeGap * std::max(1.0, std::abs(incumbentValue)) : 0.0;
    };

    Node root{ lower, upper, {}, -kInfinity, 0, 0 };
    PseudoCosts pseudo(red.n);
    engine.SetBounds(lower, upper);
    root.basis = engine.InitialBasis();
    Node current = root;
    bool haveCurrent = true;
    bool warm = false; // the engine's basis is already the current node's
    Status stop = Status::Optimal;
    while (haveCurrent || !open.empty())
    {
      if (!haveCurrent)
      {
        current = open.top();
        open.pop();
        warm = false;
        if (current.bound >= incumbentValue - tolerance())
        {
          closedBound = std::min(closedBound, current.bound);
          haveCurrent = false;
          continue;
        }
      }
      haveCurrent = false;
      if (nodes >= options.maxNodes)
      {
        open.push(current);
        stop = Status::NodeLimit;
        break;
      }
      if (options.timeLimitSeconds > 0 && elapsed() > options.timeLimitSeconds)
      {
        open.push(current);
        stop = Status::TimeLimit;
        break;
      }
      ++nodes;
      engine.SetBounds(current.lower, current.upper);
      if (!warm)
        engine.SetBasis(current.basis);
      const LPStatus status = engine.Solve(lpIterationLimit, [&] {
        return options.timeLimitSeconds > 0 && elapsed() > options.timeLimitSeconds;
      });
      if (status == LPStatus::Stopped) // the time limit, inside a (large) LP: this node stays open
      {
        --nodes;
        open.push(current);
        stop = Status::TimeLimit;
        break;
      }
      if (status == LPStatus::IterationLimit)
      {
        throw std::runtime_error("the LP relaxation did not converge (iteration limit); please report this model");
      }
      if (status == LPStatus::Infeasible)
      {
        if (nodes == 1)
        {
          std::string rows;
          for (const auto& name : engine.Certificate())
            rows += (rows.empty() ? "" : ", ") + name;
          infeasibleWhy = "the rows " + (rows.empty() ? std::string("and bounds") : rows) +
            " cannot hold together (LP relaxation infeasible)";
          result.conflict = engine.Certificate();
        }
        continue;
      }
      const double value = engine.Objective() + red.constant;
      if (current.branchVariable >= 0)
        pseudo.Update(current.branchVariable, current.branchUp, current.branchDistance, value - current.bound);
      if (value >= incumbentValue - tolerance())
      {
        closedBound = std::min(closedBound, value);
        continue;
      }
      const Eigen::VectorXd& x = engine.X();
      std::vector<double> rounded(red.n);
      int branch = -1;
      double bestScore = -1.0;
      for (int k = 0; k < red.n; ++k)
      {
        rounded[k] = std::round(x[k]);
        const double fraction = x[k] - std::floor(x[k]);
        if (std::abs(x[k] - rounded[k]) <= 1e-7)
          continue;
        const double down = std::max(1e-6, pseudo.Estimate(k, false) * fraction);
        const double up = std::max(1e-6, pseudo.Estimate(k, true) * (1.0 - fraction));
        const double score = down * up;
        if (score > bestScore * (1.0 + 1e-12))
        {
          bestScore = score;
          branch = k;
        }
      }
      // Rounding heuristic (exact at integral LP points).
      if (feasible(rounded, current.lower, current.upper))
      {
        const double candidate = reducedObjective(rounded);
        if (candidate < incumbentValue || !haveIncumbent)
        {
          incumbentValue = candidate;
          incumbent = rounded;
          haveIncumbent = true;
        }
      }
      if (branch < 0)
      {
        closedBound = std::min(closedBound, value);
        continue;
      }
      // Branch on the most fractional variable; dive into the nearer side, keep the other.
      const double v = x[branch];
      Node down = current, up = current;
      down.upper[branch] = std::floor(v);
      up.lower[branch] = std::ceil(v);
      down.basis = up.basis = engine.Basis();
      down.bound = up.bound = value;
      down.depth = up.depth = current.depth + 1;
      down.id = nextId++;
      up.id = nextId++;
      down.branchVariable = up.branchVariable = branch;
      down.branchUp = false;
      up.branchUp = true;
      down.branchDistance = v - std::floor(v);
      up.branchDistance = std::ceil(v) - v;
      const bool diveUp = (v - std::floor(v)) >= 0.5;
      open.push(diveUp ? down : up);
      current = diveUp ? up : down;
      haveCurrent = true;
      warm = true; // the child's basis is the engine's basis
    }

    result.nodes += nodes;
    result.lpIterations += engine.Iterations();
    double openBound = kInfinity;
    if (stop != Status::Optimal)
    {
      while (!open.empty())
      {
        openBound = std::min(openBound, open.top().bound);
        open.pop();
      }
    }
    if (haveIncumbent)
    {
      for (int k = 0; k < red.n; ++k)
      {
        if ((artificialLower[k] && incumbent[k] <= lower[k]) || (artificialUpper[k] && incumbent[k] >= upper[k]))
          touchedBox = true;
      }
    }
    if (touchedBox && margin < 1e12)
    {
      margin *= 16.0;
      continue; // the artificial box limited the solution: widen it and solve again
    }
    if (touchedBox)
    {
      result.status = Status::Unbounded;
      result.message = "the objective keeps decreasing as variables grow without bound";
      result.seconds = elapsed();
      return result;
    }
    if (!haveIncumbent)
    {
      if (stop == Status::Optimal)
      {
        result.status = Status::Infeasible;
        result.message = infeasibleWhy.empty()
          ? "no integer point satisfies the rows (the LP relaxation is feasible, every branch is not)"
          : infeasibleWhy;
      }
      else
      {
        result.status = stop;
        result.bound = openBound;
        result.message = Message("stopped by the ", StatusName(stop), " before any solution was found");
      }
      result.seconds = elapsed();
      return result;
    }
    // Back to the original variables; checked against the original model.
    result.hasSolution = true;
    result.x.resize(model.variables.size());
    for (size_t i = 0; i < model.variables.size(); ++i)
    {
      const double value = incumbent[red.classOf[i]] + red.centre[red.classOf[i]] + red.offsetOf[i];
      if (!(std::abs(value) <= kMaxIntegerBound)) // rows can push unbounded variables anywhere
        throw InputError(Message("the solution's ", model.variables[i].name, " = ", value,
          " is beyond the solver's integer range (|x| <= 2^52): bound the variables"));
      result.x[i] = static_cast<long long>(value);
    }
    const std::string violated = model.FirstViolation(result.x);
    if (!violated.empty())
      throw std::runtime_error("internal error: the solution violates " + violated + "; please report this model");
    result.objective = model.Objective(result.x);
    const double bound = std::min({ closedBound, openBound, result.objective });
    result.bound = bound;
    result.gap = (result.objective - bound) / std::max(1.0, std::abs(result.objective));
    if (stop == Status::Optimal)
    {
      result.status = Status::Optimal;
      if (result.gap <= options.relativeGap)
        result.gap = std::max(0.0, result.gap);
    }
    else
    {
      result.status = stop;
      result.message = Message("stopped by the ", StatusName(stop), ": best solution found, not proven optimal");
    }
    result.seconds = elapsed();
    return result;
  }
}

} // namespace qp
} // namespace polycube
