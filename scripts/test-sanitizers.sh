#!/usr/bin/env bash
# The sanitizer configuration: the VTK-free core, polycube-solve and the C++ tests built with
# AddressSanitizer + UndefinedBehaviorSanitizer in build-sanitize/ (no ParaView needed), then the C++ tests.
# Any sanitizer report fails the run. Called by scripts/test.sh.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${SANITIZE_BUILD_DIR:-$here/build-sanitize}"
bash "$here/scripts/install-deps.sh"
. "$here/scripts/compiler-cache.sh"
if [ ! -f "$build_dir/build.ninja" ]; then
  # -O1 -g1: what ASan asks (-O1 or more) with line tables for its stack traces; full debug information and
  # -O2 made the CGAL-heavy sources twice as slow to compile (Mesh/HausdorffDistance.cpp: 80 s against 39 s).
  cmake -G Ninja -S "$here" -B "$build_dir" "${polycube_cache_args[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DPOLYCUBE_CORE_ONLY=ON -DPOLYCUBE_SANITIZE=ON
fi
cmake --build "$build_dir" --parallel "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build_dir"
ctest --output-on-failure --timeout 900 --parallel "$(nproc)" "$@"
