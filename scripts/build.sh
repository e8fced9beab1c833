#!/usr/bin/env bash
# Installs what is missing (Debian packages), then configures and builds PolycubeLayout in build/.
# Idempotent and quick when everything is already there. BUILD_DIR overrides the build folder.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$here/build}"
bash "$here/scripts/install-deps.sh"
. "$here/scripts/compiler-cache.sh"
# The reference solvers (SCIP, Gurobi) for the cross-check tests and the benchmark.
VENV_DIR="$build_dir/venv" bash "$here/scripts/setup-venv.sh"
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -G Ninja -S "$here" -B "$build_dir" "${polycube_cache_args[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DPOLYCUBE_REFERENCE_PYTHON="$build_dir/venv/bin/python" ${POLYCUBE_CMAKE_ARGS:-}
fi
cmake --build "$build_dir" --parallel "$(nproc)"
