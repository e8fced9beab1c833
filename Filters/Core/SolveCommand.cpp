// polycube-solve: solves an integer QP model in CPLEX LP format with the project's exact solver.
//
//   polycube-solve MODEL.lp [--node-limit N] [--time-limit SECONDS] [--solution FILE] [--quiet]
//
// Prints status, objective, bound, gap, nodes, LP iterations and time; the solution (name = value per line)
// goes to FILE, or to standard output unless --quiet. Exit status 0 when the model was solved (whatever
// its status), 1 when it could not be read or is outside the solver's class, 2 on a usage error.
#include "Error.h"
#include "IntegerQP.h"
#include "LPFormat.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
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
  std::string model, solutionFile;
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
    if ((arg == "--node-limit" || arg == "--time-limit" || arg == "--solution") && i + 1 >= argc)
      return Usage();
    if (arg == "--node-limit")
      options.maxNodes = std::atol(argv[++i]);
    else if (arg == "--time-limit")
      options.timeLimitSeconds = std::atof(argv[++i]);
    else if (arg == "--solution")
      solutionFile = argv[++i];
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
    std::cout << "nodes: " << r.nodes << "\nlp iterations: " << r.lpIterations << "\n";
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
