// Exact presolve of an integer QP model: equality rows x_i - x_j = k merged into classes (each variable is
// its class's representative plus an integer offset), rows rewritten on the classes, single-variable rows
// turned into bounds, integer rows rounded, and each class centred on its rounded minimiser so the LP sees
// small numbers. Contradictions found on the way (an equality cycle with a non-zero total, a positive cycle of
// difference rows and bounds, empty bounds) are reported with the model rows that cause them.
#pragma once

#include "Solver/Engine/LPEngine.h"
#include "Solver/Model/QPModel.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace polycube
{
namespace qp
{

// The reduced problem the LP engine works on, and how to map its solution back.
struct ReducedProblem
{
  int n = 0;                      // reduced integer variables (classes)
  std::vector<int> classOf;       // original variable -> reduced index
  std::vector<double> offsetOf;   // original variable -> offset
  std::vector<double> lower, upper;
  std::vector<bool> artificialLower, artificialUpper;
  std::vector<int> lowerRow, upperRow; // the model row a bound comes from (-1: the variable's own bound, or none)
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

// The model has no integer solution; `rows` are the model rows of the contradiction (ascending, may be
// empty when bounds alone contradict).
class PresolveInfeasible : public std::runtime_error
{
public:
  explicit PresolveInfeasible(const std::string& why, std::vector<int> rows = {});
  std::vector<int> rows;
};

ReducedProblem Presolve(const Model& model);

// Rounding rows on integer variables, as presolve does and the problems derived from its result must:
// a x >= value holds for an integer x iff x >= ceil(value / a) (a > 0) or x <= floor(value / a) (a < 0) —
// the bound returned; an integer combination of integers is >= value iff it is >= ceil(value). The 1e-9
// keeps a value that is an integer up to floating-point rounding from moving by one.
double IntegerBound(double a, double value);
double IntegerRightHandSide(double value);

} // namespace qp
} // namespace polycube
