#!/usr/bin/env bash
# A Python virtual environment with the reference solvers the tests and benchmarks compare against:
# pyscipopt (bundles SCIP) and gurobipy (size-limited licence: quadratic models of at most 200 variables),
# and Dask (dask[distributed]) for `polycube-layout batch --scheduler` and its test.
# Built on Debian's /usr/bin/python3 (python3-venv). Idempotent. VENV_DIR overrides the location.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${VENV_DIR:-$here/build/venv}"
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c "import pyscipopt, gurobipy, distributed" 2>/dev/null; then
  exit 0
fi
echo "setup-venv: creating $venv with pyscipopt, gurobipy and dask[distributed]"
/usr/bin/python3 -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check "pyscipopt>=5,<7" "gurobipy>=11,<15" \
  "dask[distributed]>=2024.1"
