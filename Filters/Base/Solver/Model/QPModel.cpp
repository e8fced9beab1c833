#include "Solver/Model/QPModel.h"

#include "Common/Error.h"

#include <cmath>

namespace polycube
{
namespace qp
{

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

} // namespace qp
} // namespace polycube
