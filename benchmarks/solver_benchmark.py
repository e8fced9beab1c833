#!/usr/bin/env python3
"""Solver benchmark: our exact integer QP solver against SCIP and Gurobi on the same LP files, in one run.

Models: every LP file the alignment filter writes for the Data polycubes (./polycube-layout --method thesis
--save-models), and random polycube-like models with 180 to 720 variables (Testing/Python/polycube_models.py).
For each: variables, rows, our nodes and time (reliability branching, the default, then plain pseudo-cost
branching beside it: `polycube-solve --branching`), SCIP's and Gurobi's time (Gurobi only up to 200 variables,
its size-limited licence) with the ratio reference/ours, and whether each proved optimality within the time
limit.
Not a test: it prints figures (see BENCHMARKS.md for a run and the machine).

    build/venv/bin/python benchmarks/solver_benchmark.py [--time-limit 60] [--models-only | --random-only]
"""
import argparse
import glob
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "Testing", "Python"))
from polycube_models import polycube_like_lp  # noqa: E402
from reference_solvers import gurobi, scip  # noqa: E402

SOLVE = os.path.join(ROOT, "build", "bin", "polycube-solve")


def ours(path, branching="reliability"):
    start = time.perf_counter()
    out = subprocess.run([SOLVE, "--quiet", "--branching", branching, path], capture_output=True, text=True,
                         check=True).stdout
    wall = time.perf_counter() - start
    f = dict(re.findall(r"^(\w[\w ]*): (.*)$", out, re.M))
    return {"status": f["status"], "objective": float(f.get("objective", "nan")), "nodes": int(f["nodes"]),
            "time": float(f["time"].split()[0]), "wall": wall, "variables": int(f["variables"]),
            "rows": int(f["rows"])}


def cell(ref, mine):
    if ref is None:
        return "—", "—"
    mark = "" if ref["proven"] else " (limit)"
    ref = dict(ref, time=ref["seconds"])
    agree = ""
    if ref["objective"] is not None and mine["objective"] == mine["objective"]:
        agree = "" if abs(ref["objective"] - mine["objective"]) <= 1e-6 * max(1, abs(mine["objective"])) else " ≠"
    ratio = ref["time"] / max(mine["time"], 1e-6)
    return "%.3f%s%s" % (ref["time"], mark, agree), "%s%.1f" % (">" if not ref["proven"] else "", ratio)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--time-limit", type=float, default=60.0, help="seconds per reference solve")
    p.add_argument("--models-only", action="store_true")
    p.add_argument("--random-only", action="store_true")
    args = p.parse_args()
    work = tempfile.mkdtemp(prefix="polycube-bench-")
    files = []
    if not args.random_only:
        for data in sorted(glob.glob(os.path.join(ROOT, "Data", "*_polycube.obj"))):
            name = os.path.basename(data)[:-4]
            folder = os.path.join(work, name)
            # The thesis's method writes the models (plane merging, the default, has no integer QP).
            subprocess.run([os.path.join(ROOT, "polycube-layout"), data, "-o", folder, "--method", "thesis",
                            "--save-models", folder, "--no-pictures", "--no-hex", "-q"], check=True)
            files += [(name + "/" + os.path.basename(f)[:-3], f) for f in sorted(glob.glob(os.path.join(folder, "*.lp")))]
    if not args.models_only:
        for seed, planes in ((1, 60), (2, 120), (3, 240)):
            path = os.path.join(work, "random_%d.lp" % planes)
            with open(path, "w") as f:
                f.write(polycube_like_lp(seed, planes_per_axis=planes, pairs=planes // 2, coupling=planes // 4))
            files.append(("polycube-like %d vars" % (3 * planes), path))
    print("| model | vars | rows | nodes | ours (s) | pseudo-cost nodes | pseudo-cost (s) | SCIP (s) | SCIP/ours "
          "| Gurobi (s) | Gurobi/ours |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for label, path in files:
        mine = ours(path)
        plain = ours(path, "pseudocost")
        s_time, s_ratio = cell(scip(path, args.time_limit), mine)
        g_time, g_ratio = cell(gurobi(path, args.time_limit), mine)
        print("| %s | %d | %d | %d | %.3f | %d | %.3f | %s | %s | %s | %s |" % (
            label, mine["variables"], mine["rows"], mine["nodes"], mine["time"], plain["nodes"], plain["time"],
            s_time, s_ratio, g_time, g_ratio), flush=True)
    print("\n(limit): the reference did not prove optimality within %g s (ratio shown as '>'); ≠: objectives differ."
          % args.time_limit)


if __name__ == "__main__":
    main()
