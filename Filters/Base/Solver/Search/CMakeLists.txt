# The integer QP solver: presolve, branch and bound on the piecewise-linear relaxation, root cuts, block
# descent and the neighbourhood search.
polycube_add_base_library(SolverSearch
  SOURCES IntegerQP.cpp Presolve.cpp Relaxation.cpp GomoryCuts.cpp BranchAndBound.cpp BlockDescent.cpp
  DEPENDS PolycubeBase::SolverModel PolycubeBase::SolverEngine PolycubeBase::Common)
