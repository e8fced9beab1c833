// Reading and writing integer QP models in the CPLEX LP format with a quadratic objective
// ("Minimize obj: ... + [ 2 x ^ 2 - 4 x * y + ... ] / 2"), so any model can be re-solved by another solver
// (SCIP, Gurobi, CPLEX, HiGHS) and attached to a bug report.
//
// Writing: every variable appears in the objective in model order (so readers number columns as we do),
// gets explicit bounds (the format's default lower bound is 0) and is listed under
// Generals; the objective constant is written as the coefficient of a variable "__constant" fixed to 1,
// since not every reader accepts a constant in the objective.
// Reading: the objective must be minimized and its quadratic part a sum of squared differences and
// non-negative squares (the solver's class); continuous variables are rejected.
#pragma once

#include "Solver/Model/QPModel.h"

#include <string>
#include <vector>

namespace polycube
{
namespace qp
{

// The name under which the objective constant is written (a variable fixed to 1).
constexpr const char* kConstantName = "__constant";

std::string WriteLP(const Model& model, const std::string& title = "");
void WriteLPFile(const Model& model, const std::string& fileName, const std::string& title = "");

// Throws InputError with the source name and line on malformed or unsupported input.
Model ParseLP(const std::string& text, const std::string& sourceName);
Model ReadLPFile(const std::string& fileName);

// The variables' names as WriteLP writes them (made safe for the format, unique).
std::vector<std::string> LPNames(const Model& model);

// Solution files: one "name = value" line per variable, the names as in the LP file (LPNames), so a
// solution written for a model can be read back for the model read from its LP file.
void WriteSolutionFile(const Model& model, const std::vector<long long>& x, const std::string& fileName);
struct SolutionValues
{
  std::vector<long long> x; // per model variable, rounded to the nearest integer (0 when missing)
  int missing = 0;          // variables without a (finite, in-range) value
  int fractional = 0;       // values more than 1e-6 from an integer
};
// Reads "name = value" or "name value" lines; other lines and unknown names are ignored.
SolutionValues ReadSolutionFile(const Model& model, const std::string& fileName);

} // namespace qp
} // namespace polycube
