# Models and solutions as CPLEX LP files (read and written), for other solvers and bug reports.
polycube_add_base_library(SolverFormat
  SOURCES LPReader.cpp LPWriter.cpp
  DEPENDS PolycubeBase::SolverModel)
