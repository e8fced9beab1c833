# The ctest suite: C++ unit tests of the VTK-free core, Python tests of the wrapped filters (from
# /usr/bin/python3 and pvpython), the plugin through paraview.simple, and image regression under Xvfb.
add_subdirectory(Cxx)
add_subdirectory(Fuzz)
add_subdirectory(Python)
