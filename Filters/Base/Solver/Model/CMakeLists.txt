# The integer QP model (variables, convex terms, rows) that the search solves and LP files hold.
polycube_add_base_library(SolverModel
  SOURCES QPModel.cpp
  DEPENDS PolycubeBase::Common)
