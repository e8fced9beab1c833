// The integer QP model the solver takes: integer variables with bounds, a convex objective made of
//   W_i x_i^2 + b_i x_i            (per variable, W_i >= 0; w (x - t)^2 is added as a target)
//   w_ij (x_i - x_j)^2             (pair terms, w_ij >= 0)
// plus a constant, and linear rows (<=, >=, =). Strict rows become exact integer rows (AddStrictRow).
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace polycube
{
namespace qp
{

constexpr double kInfinity = std::numeric_limits<double>::infinity();

enum class Sense : int
{
  LessEqual,
  GreaterEqual,
  Equal
};

struct Variable
{
  std::string name;
  double lower = -kInfinity;
  double upper = kInfinity;
  double quadratic = 0.0; // W: coefficient of x^2 (>= 0)
  double linear = 0.0;    // b: coefficient of x
};

struct TargetTerm
{
  int i = -1;
  double weight = 0.0; // weight * (x_i - value)^2, kept in this form: exact for huge coordinates
  double value = 0.0;
};

struct PairTerm
{
  int i = -1, j = -1;
  double weight = 0.0; // weight * (x_i - x_j)^2
};

struct Row
{
  std::string name;
  std::vector<std::pair<int, double>> terms; // (variable, coefficient)
  Sense sense = Sense::GreaterEqual;
  double rhs = 0.0;
};

struct Model
{
  std::vector<Variable> variables;
  std::vector<TargetTerm> targets;
  std::vector<PairTerm> pairs;
  std::vector<Row> rows;
  double constant = 0.0;

  int AddVariable(const std::string& name, double lower = -kInfinity, double upper = kInfinity);
  // weight * (x_i - target)^2
  void AddTarget(int i, double weight, double target);
  void AddPair(int i, int j, double weight);
  void AddRow(const std::string& name, std::vector<std::pair<int, double>> terms, Sense sense, double rhs);
  // sum(terms) < rhs (strictLess) or > rhs: coefficients are scaled by the smallest power of two that makes
  // them integers (throws InputError past 2^30), then the row is the exact integer row
  // sum <= ceil(rhs) - 1 (or sum >= floor(rhs) + 1).
  void AddStrictRow(const std::string& name, std::vector<std::pair<int, double>> terms, bool strictLess, double rhs);

  double Objective(const std::vector<long long>& x) const;
  // "" when x satisfies every bound and row, else the first violated one's name.
  std::string FirstViolation(const std::vector<long long>& x) const;
  // Throws InputError when the model is outside the solver's class (negative weights, bad ids, NaN).
  void Validate() const;
};

// Finite variable bounds must lie within +-2^52, where doubles hold every integer exactly.
constexpr double kMaxIntegerBound = 4503599627370496.0;

} // namespace qp
} // namespace polycube
