#!/usr/bin/env -S /usr/bin/python3
"""Counting an input polycube's layout: from its faces and planes (`./polycube-layout --count-only`, the
base complex without quads) beside building the corner-plane quad mesh and labelling its patches (what the
count cost before), on jittered skyline polycubes up to about 10,000 corners (the pipeline benchmark's
generated models). Each measurement runs in a child process of its own: its wall time and peak resident
memory (including the ~95 MB of Python, VTK and ParaView libraries) are the figures.

    ./benchmarks/count_benchmark.py [--sizes 16 32 64 104] [--quads-up-to 10000]

--quads-up-to skips the quad-building count above that many corners (at 9,472 corners it takes minutes and
gigabytes). Prints one table, ratios side by side; BENCHMARKS.md has a run and the machine.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from pipeline_benchmark import BUILD, ROOT, generated_models  # noqa: E402  (also puts the package on the path)


def child(kind, path):
    """In a child process: one count, then a line "FIGURES {...}"."""
    from polycubelayout import PolycubeLayoutFilters, io
    from polycubelayout import arraynames as names
    start = time.perf_counter()
    reader = io.surface_reader(path)
    extract = PolycubeLayoutFilters.vtkPolycubeExtract()
    extract.SetInputConnection(reader.GetOutputPort())
    layout = PolycubeLayoutFilters.vtkQuadGrid()
    layout.SetGridModeToCornerPlanes()
    layout.SetOutputQuads(kind == "quads")
    layout.SetInputConnection(extract.GetOutputPort(0))
    layout.Update()
    fields = layout.GetOutput(0).GetFieldData()
    figures = {
        "seconds": time.perf_counter() - start,
        "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "corners": extract.GetOutput(0).GetNumberOfPoints(),
        "patches": fields.GetArray(names.NumberOfPatches).GetValue(0),
        "quads": fields.GetArray(names.NumberOfQuads).GetValue(0),
    }
    print("FIGURES " + json.dumps(figures))


def measure(kind, path):
    out = subprocess.run([sys.executable, __file__, "--child", kind, path], capture_output=True, text=True)
    for line in out.stdout.splitlines():
        if line.startswith("FIGURES "):
            return json.loads(line.split(" ", 1)[1])
    raise RuntimeError("%s count of %s failed: %s" % (kind, path, out.stderr[-1000:]))


def command_line(path, folder):
    """The whole `polycube-layout --count-only` command, as a user runs it (wall time, peak memory)."""
    start = time.perf_counter()
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    run = subprocess.run([os.path.join(ROOT, "polycube-layout"), path, "--count-only", "-q", "-o", folder],
                         env=dict(os.environ, BUILD_DIR=BUILD), capture_output=True, text=True)
    if run.returncode != 0:
        raise RuntimeError(run.stderr)
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return time.perf_counter() - start, (peak if peak > before else float("nan")) / 1024.0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--sizes", type=int, nargs="*", default=[16, 32, 64, 104])
    p.add_argument("--quads-up-to", type=int, default=10000, help="corners at most for the quad-building count")
    p.add_argument("--child", nargs=2, metavar=("KIND", "PATH"), help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.child:
        return child(*args.child)
    with tempfile.TemporaryDirectory() as folder:
        print("| model | corners | patches | count (s) | count peak MB | CLI --count-only (s) | quads | quad count (s) "
              "| quad peak MB | time ratio | memory ratio |")
        print("|---|---|---|---|---|---|---|---|---|---|---|")
        for name, path in generated_models(args.sizes, folder):
            count = measure("count", path)
            cli_seconds, _ = command_line(path, os.path.join(folder, "out"))
            row = [name, count["corners"], count["patches"], "%.3f" % count["seconds"], "%.0f" % count["peak_mb"],
                   "%.2f" % cli_seconds]
            if count["corners"] <= args.quads_up_to:
                quads = measure("quads", path)
                if quads["patches"] != count["patches"]:
                    raise RuntimeError("%s: %d patches counted, %d in the quad mesh" % (
                        name, count["patches"], quads["patches"]))
                row += [quads["quads"], "%.2f" % quads["seconds"], "%.0f" % quads["peak_mb"],
                        "%.0f" % (quads["seconds"] / count["seconds"]), "%.1f" % (quads["peak_mb"] / count["peak_mb"])]
            else:
                row += ["(skipped)"] * 5
            print("| " + " | ".join(str(v) for v in row) + " |", flush=True)


if __name__ == "__main__":
    main()
