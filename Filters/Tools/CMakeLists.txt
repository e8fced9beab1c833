# Command-line entry points built on the VTK-free library (the main command line, polycube-layout, is the
# Python package's cli.py behind the top-level script). polycube-solve is the solver alone: its search and
# its LP files, nothing of the polycube code.
add_executable(polycube-solve SolveCommand.cpp)
target_link_libraries(polycube-solve PRIVATE PolycubeBase::SolverSearch PolycubeBase::SolverFormat)
