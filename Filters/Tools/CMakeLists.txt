# Command-line entry points built on the VTK-free library (the main command line, polycube-layout, is the
# Python package's cli.py behind the top-level script).
add_executable(polycube-solve SolveCommand.cpp)
target_link_libraries(polycube-solve PRIVATE PolycubeBase)
