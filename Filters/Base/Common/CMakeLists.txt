polycube_add_base_library(Common
  SOURCES Vec3.cpp GraphColoring.cpp ParameterRange.cpp
  DEPENDS Threads::Threads) # ParallelFor.h
