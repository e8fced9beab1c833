#!/usr/bin/env bash
# README's test command: installs what is missing, builds, and runs the whole ctest suite under Xvfb
# (C++ core tests, Python tests in python3/pvpython/pvbatch, plugin tests, image regression).
# Extra arguments go to ctest (e.g. scripts/test.sh -L cxx, or -R bunny); without any, the sanitizer
# configuration (scripts/test-sanitizers.sh) runs after the suite.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$here/build}"
# build.sh first runs scripts/install-deps.sh, which apt-get installs the Debian packages that are missing
# (ParaView's SDK, CGAL, TetGen, Eigen, GoogleTest, Xvfb, ...), so this works on a fresh machine.
bash "$here/scripts/build.sh"
cd "$build_dir"
# Tests run two at a time (the machine's cores): none shares an output folder with another.
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure --timeout 3600 --parallel "$(nproc)" "$@"
# The whole suite (no ctest arguments) also runs the VTK-free core and its C++ tests again, under
# AddressSanitizer + UndefinedBehaviorSanitizer (including the replay of the fuzz corpus and of every saved
# fuzz crash). Fuzzing itself explores, so it is a separate command (scripts/fuzz.sh), not part of the
# suite: a new finding becomes a regression file and a fix, not a red run at random.
if [ $# -eq 0 ]; then
  bash "$here/scripts/test-sanitizers.sh"
fi
