#!/usr/bin/python3
"""LP engine benchmark: nodes, LP iterations and time of the solver on the largest alignment models, beside
another build of polycube-solve (a baseline), in one run.

Models: the steps the pipeline writes (`./polycube-layout --method thesis --save-models`) for the pipeline
benchmark's generated skyline polycubes (k x k columns, planes jittered; --sizes, default 64 and 104, about
4,000 and 9,500 corners), made once into --cache (minutes: the whole pipeline runs). Each step is solved with
its start, as the pipeline solves it, by this build's `polycube-solve` and, with --baseline, by the other
binary (e.g. one built from an earlier commit). For each: nodes, LP iterations, seconds, iterations per
second, objective and gap; the ratio is the baseline's time over ours when both prove optimality, else
(a limit stopped one) their iterations per second. Not a test: it prints figures (BENCHMARKS.md has a run).

    /usr/bin/python3 benchmarks/engine_benchmark.py [--sizes 64 104] [--baseline OTHER/polycube-solve]
        [--time-limit 60] [--cache DIR] [--steps step1,final]
"""
import argparse
import glob
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BUILD = os.environ.get("BUILD_DIR", os.path.join(ROOT, "build"))
SOLVE = os.path.join(BUILD, "bin", "polycube-solve")
sys.path.insert(0, HERE)


def make_models(k, cache, time_limit):
    """The saved step models of skyline k (made once): its folder."""
    folder = os.path.join(cache, "skyline%d" % k)
    models = os.path.join(folder, "models")
    if glob.glob(os.path.join(models, "final.lp")):
        return models
    os.makedirs(folder, exist_ok=True)
    import pipeline_benchmark  # the generator of the pipeline benchmark's skylines (needs ParaView's VTK)
    [(_, path)] = pipeline_benchmark.generated_models([k], folder)
    print("making the models of skyline k=%d (the whole pipeline runs once) ..." % k, flush=True)
    subprocess.run([os.path.join(ROOT, "polycube-layout"), path, "--method", "thesis", "--grid-resolution", str(k),
                    "--time-limit", str(time_limit), "--no-hex", "--no-pictures", "--save-models", models,
                    "-o", os.path.join(folder, "out")], check=True, stdout=subprocess.DEVNULL)
    return models


def solve(binary, lp, time_limit):
    command = [binary, lp, "--time-limit", str(time_limit), "--quiet"]
    start = lp[:-3] + ".start"
    if os.path.exists(start):
        command += ["--start", start]
    out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    f = dict(re.findall(r"^(\w[\w ]*): (.*)$", out, re.M))
    seconds = float(f["time"].split()[0])
    iterations = int(f["lp iterations"])
    return {"status": f["status"], "proven": f["status"].startswith("optimal"), "nodes": int(f["nodes"]),
            "iterations": iterations, "seconds": seconds, "rate": iterations / max(seconds, 1e-9),
            "objective": float(f.get("objective", "nan")), "gap": float(f.get("gap", "nan")),
            "columns": int(f.get("lp columns", "0"))}


def describe(r):
    return "%d | %d | %.2f%s | %.0f | %.2f | %.1e" % (r["nodes"], r["iterations"], r["seconds"],
                                                    "" if r["proven"] else " (limit)", r["rate"], r["objective"],
                                                    r["gap"])


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[64, 104])
    p.add_argument("--baseline", help="another polycube-solve to run beside this build's")
    p.add_argument("--time-limit", type=float, default=60.0, help="seconds per solve (default 60)")
    p.add_argument("--cache", default=os.path.join(BUILD, "engine-benchmark"), help="where the models are kept")
    p.add_argument("--steps", help="only these steps, comma separated (e.g. step1,final)")
    args = p.parse_args()
    if not os.path.exists(SOLVE):
        sys.exit("no %s: build first (scripts/build.sh)" % SOLVE)
    header = "| model | LP columns | nodes | LP iterations | seconds | iterations/s | objective | gap |"
    if args.baseline:
        header += " baseline nodes | baseline LP iterations | baseline seconds | baseline iterations/s |" \
                  " baseline objective | baseline gap | speed-up |"
    print(header)
    print("|" + "---|" * (header.count("|") - 1))
    for k in args.sizes:
        models = make_models(k, args.cache, args.time_limit)
        steps = sorted(glob.glob(os.path.join(models, "*.lp")),
                       key=lambda path: (not os.path.basename(path).startswith("step"), path))
        for lp in steps:
            name = os.path.basename(lp)[:-3]
            if args.steps and name not in args.steps.split(","):
                continue
            mine = solve(SOLVE, lp, args.time_limit)
            row = "| skyline k=%d %s | %d | %s |" % (k, name, mine["columns"], describe(mine))
            if args.baseline:
                base = solve(args.baseline, lp, args.time_limit)
                both = mine["proven"] and base["proven"]
                ratio = base["seconds"] / max(mine["seconds"], 1e-9) if both else mine["rate"] / base["rate"]
                row += " %s | %.1f%s |" % (describe(base), ratio, "" if both else " (iterations/s)")
            print(row, flush=True)


if __name__ == "__main__":
    main()
