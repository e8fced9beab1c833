// polycube-solve: solves an integer QP model in CPLEX LP format with the project's exact solver.
//
//   polycube-solve MODEL.lp [--node-limit N] [--time-limit SECONDS] [--start SOLUTION] [--cut-rounds N]
//                  [--solution FILE] [--quiet]
//   polycube-solve MODEL.lp --evaluate SOLUTION   (objective and first violated row of a solution, e.g. another
//                                                   solver's; SOLUTION has "name = value" or "name value" lines)
// --start: a known solution (the alignment filter saves each step's next to its model, STEP.start), the
// first incumbent when it satisfies the model, as in the filter's own solve. --cut-rounds: rounds of Gomory
// cuts at the root (default 20; 0: none).
//
// Prints status, objective, bound, gap, nodes, LP iterations and time; the solution (name = value per line)
// goes to FILE, or to standard output unless --quiet. Exit status 0 when the model was solved (whatever
// its status), 1 when it could not be read or is outside the solver's class, 2 on a usage error.
#include "Common/Error.h"
#include "Solver/Search/IntegerQP.h"
#include "Solver/Format/LPFormat.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>
#include <string>

namespace
{
int Usage()
{
  std::cerr << "usage: polycube-solve MODEL.lp [--node-limit N] [--time-limit SECONDS] [--start SOLUTION] "
               "[--branching reliability|pseudocost] [--cut-rounds N] [--solution FILE] [--quiet]\n"
               "       polycube-solve MODEL.lp --evaluate SOLUTION\n";
  return 2;
}

// A number argument of `option`: the whole text a number within [low, high] (an integer when `integer`),
// else a usage error saying so, never a silent 0.
bool ParseNumber(const char* option, const char* text, double low, double high, bool integer, double& value)
{
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text, &end);
  const bool number = end != text && *end == '\0' && errno == 0 && std::isfinite(value);
  if (!number || value < low || value > high || (integer && value != std::floor(value)))
  {
    std::cerr << "polycube-solve: " << option << " takes " << (integer ? "an integer" : "a number") << " in ["
              << low << ", " << high << "]; got '" << text << "'\n";
    return false;
  }
  return true;
}
} // namespace

int main(int argc, char** argv)
{
  using namespace polycube;
  std::string model, solutionFile, evaluateFile, startFile;
  qp::Options options;
  bool quiet = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help")
    {
      Usage();
      return 0;
    }
    if ((arg == "--node-limit" || arg == "--time-limit" || arg == "--solution" || arg == "--evaluate" ||
          arg == "--start" || arg == "--branching" || arg == "--cut-rounds") && i + 1 >= argc)
      return Usage();
    double number = 0.0;
    if (arg == "--node-limit")
    {
      if (!ParseNumber("--node-limit", argv[++i], 1, 1e15, true, number))
        return 2;
      options.maxNodes = static_cast<long>(number);
    }
    else if (arg == "--time-limit")
    {
      if (!ParseNumber("--time-limit", argv[++i], 0, 1e9, false, number))
        return 2;
      options.timeLimitSeconds = number;
    }
    else if (arg == "--cut-rounds")
    {
      if (!ParseNumber("--cut-rounds", argv[++i], 0, 1000, true, number))
        return 2;
      options.cutRounds = static_cast<int>(number);
    }
    else if (arg == "--branching")
    {
      const std::string how = argv[++i];
      if (how != "reliability" && how != "pseudocost")
        return Usage();
      options.branching = how == "reliability" ? qp::Branching::Reliability : qp::Branching::PseudoCost;
    }
    else if (arg == "--solution")
      solutionFile = argv[++i];
    else if (arg == "--evaluate")
      evaluateFile = argv[++i];
    else if (arg == "--start")
      startFile = argv[++i];
    else if (arg == "--quiet")
      quiet = true;
    else if (!arg.empty() && arg[0] == '-')
      return Usage();
    else
      model = arg;
  }
  if (model.empty() || options.maxNodes < 1 || options.timeLimitSeconds < 0 || options.cutRounds < 0)
    return Usage();
  try
  {
    const qp::Model m = qp::ReadLPFile(model);
    if (!evaluateFile.empty())
    {
      const qp::SolutionValues s = qp::ReadSolutionFile(m, evaluateFile);
      const std::string violated = m.FirstViolation(s.x);
      std::cout.precision(17);
      std::cout << "objective: " << m.Objective(s.x) << "\nmissing variables: " << s.missing
                << "\nfractional values: " << s.fractional << "\nfeasible: " << (violated.empty() ? "yes" : "no, violates " + violated)
                << "\n";
      return 0;
    }
    qp::SolutionValues start;
    if (!startFile.empty())
      start = qp::ReadSolutionFile(m, startFile);
    const qp::Result r = qp::Solve(m, options, startFile.empty() ? nullptr : &start.x);
    std::cout.precision(17);
    std::cout << "status: " << qp::StatusName(r.status) << (r.Proven() ? " (proven)" : " (not proven)") << "\n";
    if (!startFile.empty())
    {
      const std::string violated = start.missing > 0 ? std::to_string(start.missing) + " variables missing"
                                                     : m.FirstViolation(start.x);
      std::cout << "start: "
                << (r.startUsed ? std::string("used")
                                : "not used: " + (violated.empty() ? "outside the search box" : "violates " + violated))
                << "\n";
    }
    if (!r.message.empty())
      std::cout << "message: " << r.message << "\n";
    if (r.hasSolution)
      std::cout << "objective: " << r.objective << "\n";
    std::cout << "bound: " << r.bound << "\nroot bound: " << r.rootBound << "\nroot bound before cuts: "
              << r.uncutRootBound << "\ncuts: " << r.cuts << "\n";
    if (r.hasSolution)
      std::cout << "gap: " << r.gap << "\n";
    std::cout << "variables: " << m.variables.size() << "\nrows: " << m.rows.size() << "\n";
    std::cout << "nodes: " << r.nodes << "\nblock solves: " << r.blockSolves << "\nneighbourhood solves: " << r.neighbourhoodSolves << "\nstrong branchings: " << r.strongBranchings << "\nlp iterations: " << r.lpIterations << "\nlp columns: " << r.lpColumns << "\n";
    std::cout << "time: " << r.seconds << " s\n";
    if (r.hasSolution)
    {
      std::ofstream file;
      if (!solutionFile.empty())
      {
        file.open(solutionFile);
        if (!file)
          throw InputError("cannot write '" + solutionFile + "'");
      }
      std::ostream& out = solutionFile.empty() ? std::cout : file;
      if (!solutionFile.empty() || !quiet)
        for (size_t i = 0; i < m.variables.size(); ++i)
          out << m.variables[i].name << " = " << r.x[i] << "\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "polycube-solve: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
