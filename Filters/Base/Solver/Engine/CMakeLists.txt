# The LP engine behind the search: dual simplex on a sparse LU basis (or the dense inverse), pricing.
polycube_add_base_library(SolverEngine
  SOURCES SparseLU.cpp BasisFactor.cpp ViolatedRows.cpp DualSimplex.cpp
  DEPENDS Eigen3::Eigen)
