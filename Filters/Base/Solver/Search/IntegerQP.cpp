// The solver's entry point (IntegerQP.h): validation, presolve, the start reduced to the presolved
// variables and improved by block descent, the search, and the answer in the model's own variables,
// checked against the model.
#include "Solver/Search/IntegerQP.h"

#include "Common/Error.h"
#include "Solver/Search/BlockDescent.h"
#include "Solver/Search/Presolve.h"
#include "Solver/Search/ReducedSearch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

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

namespace
{

// A solution of the model in the reduced, centred variables; false when it is not one (a row or bound
// violated, or two variables of one class that differ by other than their offsets).
bool ReduceSolution(const Model& model, const ReducedProblem& red, const std::vector<long long>& x,
  std::vector<double>& reduced)
{
  if (x.size() != model.variables.size() || !model.FirstViolation(x).empty())
    return false;
  reduced.assign(red.n, kInfinity);
  for (size_t i = 0; i < x.size(); ++i)
  {
    const int k = red.classOf[i];
    const double value = static_cast<double>(x[i]) - red.offsetOf[i] - red.centre[k];
    if (reduced[k] == kInfinity)
      reduced[k] = value;
    else if (reduced[k] != value)
      return false;
  }
  return std::all_of(reduced.begin(), reduced.end(), [](double v) { return std::isfinite(v); });
}

// The solution in the original variables, checked against the original model.
void SetSolution(const Model& model, const ReducedProblem& red, const std::vector<double>& incumbent, Result& result)
{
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
}

} // namespace

Result Solve(const Model& model, const Options& options, const std::vector<long long>* startingPoint)
{
  const Clock::time_point start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  Result result;
  model.Validate();
  ReducedProblem red;
  try
  {
    red = Presolve(model);
  }
  catch (const PresolveInfeasible& e)
  {
    result.status = Status::Infeasible;
    result.message = e.what();
    result.conflictRows = e.rows;
    result.seconds = elapsed();
    return result;
  }
  std::vector<double> seed;
  const bool haveSeed = startingPoint && ReduceSolution(model, red, *startingPoint, seed);
  SearchCounts all; // the block descent's and the tree's
  if (haveSeed)
  {
    all = ImproveByBlocks(red, options, start, seed);
    result.blockSolves = all.solves;
  }
  const SearchOutcome out = SolveReduced(red, options, start, haveSeed ? &seed : nullptr);
  all.Add(out.counts);
  result.startUsed = out.seeded;
  result.rootBound = out.rootBound;
  result.uncutRootBound = out.uncutRootBound;
  result.cuts = out.cuts;
  result.nodes = all.nodes;
  result.strongBranchings = all.strongBranchings;
  result.lpIterations = all.lpIterations;
  result.neighbourhoodSolves = out.counts.solves;
  result.lpColumns = out.lpColumns;
  result.seconds = elapsed();
  if (out.touchedBox)
  {
    result.status = Status::Unbounded;
    result.message = "the objective keeps decreasing as variables grow without bound";
    return result;
  }
  if (!out.haveIncumbent)
  {
    if (out.stop == Status::Optimal)
    {
      result.status = Status::Infeasible;
      result.message = out.infeasibleWhy.empty()
        ? "no integer point satisfies the rows (the LP relaxation is feasible, every branch is not)"
        : out.infeasibleWhy;
      result.conflictRows = out.conflictRows;
      if (out.treeRowsTraced)
        result.treeConflictRows = out.treeConflictRows;
    }
    else
    {
      result.status = out.stop;
      result.bound = out.openBound;
      result.message = Message("stopped by the ", StatusName(out.stop), " before any solution was found");
    }
    return result;
  }
  SetSolution(model, red, out.incumbent, result);
  result.bound = std::min({ out.closedBound, out.openBound, result.objective });
  result.gap = (result.objective - result.bound) / std::max(1.0, std::abs(result.objective));
  if (out.stop == Status::Optimal)
  {
    result.status = Status::Optimal;
    if (result.gap <= options.relativeGap)
      result.gap = std::max(0.0, result.gap);
  }
  else
  {
    result.status = out.stop;
    result.message = Message("stopped by the ", StatusName(out.stop), ": best solution found, not proven optimal");
  }
  result.seconds = elapsed();
  return result;
}

} // namespace qp
} // namespace polycube
