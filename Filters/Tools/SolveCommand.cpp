// polycube-solve: solves an integer QP model in CPLEX LP format with the project's exact solver.
//
//   polycube-solve MODEL.lp [--node-limit N] [--time-limit SECONDS] [--solution FILE] [--quiet]
//   polycube-solve MODEL.lp --evaluate SOLUTION   (objective and first violated row of a solution, e.g. another
//                                                   solver's; SOLUTION has "name = value" or "name value" lines)
//
// Prints status, objective, bound, gap, nodes, LP iterations and time; the solution (name = value per line)
// goes to FILE, or to standard output unless --quiet. Exit status 0 when the model was solved (whatever
// its status), 1 when it could not be read or is outside the solver's class, 2 on a usage error.
#include "Common/Error.h"
#include "Solver/IntegerQP.h"
#include "Solver/LPFormat.h"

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
  std::cerr << "usage: polycube-solve MODEL.lp [--node-limit N] [--time-limit SECONDS] [--solution FILE] [--quiet]\n";
  return 2;
}
}

int main(int argc, char** argv)
{
  using namespace polycube;
  std::string model, solutionFile, evaluateFile;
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
    if ((arg == "--node-limit" || arg == "--time-limit" || arg == "--solution" || arg == "--evaluate") && i + 1 >= argc)
      return Usage();
    if (arg == "--node-limit")
      options.maxNodes = std::atol(argv[++i]);
    else if (arg == "--time-limit")
      options.timeLimitSeconds = std::atof(argv[++i]);
    else if (arg == "--solution")
      solutionFile = argv[++i];
    else if (arg == "--evaluate")
      evaluateFile = argv[++i];
    else if (arg == "--quiet")
      quiet = true;
    else if (!arg.empty() && arg[0] == '-')
      return Usage();
    else
      model = arg;
  }
  if (model.empty() || options.maxNodes < 1 || options.timeLimitSeconds < 0)
    return Usage();
  try
  {
    const qp::Model m = qp::ReadLPFile(model);
    if (!evaluateFile.empty())
    {
      std::ifstream in(evaluateFile);
      if (!in)
        throw InputError("cannot open '" + evaluateFile + "'");
      std::map<std::string, double> values;
      std::string line;
      while (std::getline(in, line))
      {
        for (char& c : line)
          if (c == '=')
            c = ' ';
        std::istringstream words(line);
        std::string name;
        double value;
        if (words >> name >> value)
          values[name] = value;
      }
      std::vector<long long> x(m.variables.size(), 0);
      int missing = 0, fractional = 0;
      for (size_t i = 0; i < m.variables.size(); ++i)
      {
        const auto it = values.find(m.variables[i].name);
        if (it == values.end())
        {
          ++missing;
          continue;
        }
        x[i] = std::llround(it->second);
        fractional += std::abs(it->second - static_cast<double>(x[i])) > 1e-6 ? 1 : 0;
      }
      const std::string violated = m.FirstViolation(x);
      std::cout.precision(17);
      std::cout << "objective: " << m.Objective(x) << "\nmissing variables: " << missing
                << "\nfractional values: " << fractional << "\nfeasible: " << (violated.empty() ? "yes" : "no, violates " + violated)
                << "\n";
      return 0;
    }
    const qp::Result r = qp::Solve(m, options);
    std::cout.precision(17);
    std::cout << "status: " << qp::StatusName(r.status) << (r.Proven() ? " (proven)" : " (not proven)") << "\n";
    if (!r.message.empty())
      std::cout << "message: " << r.message << "\n";
    if (r.hasSolution)
      std::cout << "objective: " << r.objective << "\n";
    std::cout << "bound: " << r.bound << "\n";
    if (r.hasSolution)
      std::cout << "gap: " << r.gap << "\n";
    std::cout << "variables: " << m.variables.size() << "\nrows: " << m.rows.size() << "\n";
    std::cout << "nodes: " << r.nodes << "\nlp iterations: " << r.lpIterations << "\nlp columns: " << r.lpColumns << "\n";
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
