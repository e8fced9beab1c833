#!/usr/bin/env -S /usr/bin/python3
"""Recovering the layout a polycube was meant to have: jittered polycubes with a known truth.

For every shared mesh (../shared/data/meshes) the truth is a polycube made of it by vtkVoxelPolycube — on a
uniform lattice at several resolutions, and on a lattice of planes at quantiles of the mesh's vertex
coordinates (planes on no uniform lattice) — and the input is the same polycube with every face plane moved
by a random offset (PlaneJitter: up to 0.3 voxel, or 0.3 of the smaller neighbouring interval), for several
seeds. Each input is run through `./polycube-layout` with --max-distance = the truth's own distance to the
input (vtkPolycubeDistance's upper bound), with plane merging (the default) and with --method thesis (which
has no distance bound; its distance is reported). Per model: corners, the input's, the truth's and each
output's patches, distances (% of the diagonal) and times; "ok" when the output has no more patches than the
truth at no more than its distance. Then the hits and the mean reduction from the input, per method.

    ./benchmarks/recovery_benchmark.py [--resolutions 8 12 16] [--quantiles 6 10] [--seeds 1 2]
                                       [--meshes bear fandisk ...] [--no-thesis]

Prints one Markdown table and the summary; BENCHMARKS.md has a run and the machine.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from pipeline_benchmark import BUILD, ROOT  # noqa: E402  (also puts the package on the path)

MESH_DIR = os.environ.get("POLYCUBE_MESH_DIR", os.path.join(ROOT, "..", "shared", "data", "meshes"))
MESHES = ["bear", "bunny00", "double-torus-example", "eight", "fandisk", "handle", "man"]


def voxel_polycube(mesh, lattice, resolution, jitter, seed, path):
    from polycubelayout import vtkPolycubeSurfaceReader, vtkVoxelPolycube
    from vtkmodules.vtkIOGeometry import vtkOBJWriter
    reader = vtkPolycubeSurfaceReader()
    reader.SetFileName(os.path.join(MESH_DIR, mesh + ".off"))
    voxel = vtkVoxelPolycube()
    voxel.SetInputConnection(reader.GetOutputPort())
    voxel.SetLattice(lattice)
    voxel.SetResolution(resolution)
    voxel.SetPlaneJitter(jitter)
    voxel.SetRandomSeed(seed)
    writer = vtkOBJWriter()
    writer.SetInputConnection(voxel.GetOutputPort())
    writer.SetFileName(path)
    if not writer.Write():
        raise RuntimeError("could not write " + path)


def distance(a, b):
    """(upper bound of the symmetric Hausdorff distance, % of a's diagonal) between two surface files."""
    from polycubelayout import arraynames as names
    from polycubelayout import io, vtkPolycubeDistance
    ra, rb = io.surface_reader(a), io.surface_reader(b)
    d = vtkPolycubeDistance()
    d.SetInputConnection(0, ra.GetOutputPort())
    d.SetInputConnection(1, rb.GetOutputPort())
    d.Update()
    bound = d.GetOutput().GetFieldData().GetArray(names.HausdorffDistanceBound).GetValue(0)
    b = d.GetOutput().GetBounds()
    diagonal = sum((b[2 * k + 1] - b[2 * k]) ** 2 for k in range(3)) ** 0.5
    return bound, 100.0 * bound / diagonal


def layout_run(path, folder, *args):
    start = time.perf_counter()
    run = subprocess.run([os.path.join(ROOT, "polycube-layout"), path, "-o", folder, "--no-pictures", "-q"] + list(args),
                         env=dict(os.environ, BUILD_DIR=BUILD), capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if run.returncode != 0:
        return None, seconds, run.stderr.strip().splitlines()[-1] if run.stderr.strip() else "failed"
    with open(os.path.join(folder, "report.json")) as f:
        return json.load(f), seconds, ""


def count(path, folder):
    report, _, why = layout_run(path, folder, "--count-only")
    if report is None:
        raise RuntimeError("%s: %s" % (path, why))
    return report


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--resolutions", type=int, nargs="*", default=[8, 12, 16])
    p.add_argument("--quantiles", type=int, nargs="*", default=[6, 10])
    p.add_argument("--seeds", type=int, nargs="*", default=[1, 2])
    p.add_argument("--meshes", nargs="*", default=MESHES)
    p.add_argument("--jitter", type=float, default=0.3)
    p.add_argument("--no-thesis", action="store_true", help="only the plane-merging method")
    args = p.parse_args()
    models = [(m, 0, r, s) for m in args.meshes for r in args.resolutions for s in args.seeds]
    models += [(m, 1, r, s) for m in args.meshes for r in args.quantiles for s in args.seeds]
    columns = ["model", "corners", "input", "truth", "truth D %", "planes", "planes D %", "planes s", "planes ok"]
    if not args.no_thesis:
        columns += ["thesis", "thesis D %", "thesis s", "thesis ok"]
    print("| " + " | ".join(columns) + " |")
    print("|" + "---|" * len(columns))
    totals = {"planes": [0, 0.0, 0], "thesis": [0, 0.0, 0]}  # hits, reduction sum, runs
    with tempfile.TemporaryDirectory() as folder:
        for mesh, lattice, resolution, seed in models:
            name = "%s %s%d s%d" % (mesh, "quantiles " if lattice else "", resolution, seed)
            truth = os.path.join(folder, "truth.obj")
            jittered = os.path.join(folder, "input.obj")
            voxel_polycube(mesh, lattice, resolution, 0.0, seed, truth)
            voxel_polycube(mesh, lattice, resolution, args.jitter, seed, jittered)
            bound, percent = distance(jittered, truth)
            truth_count = count(truth, os.path.join(folder, "t"))
            row = [name, truth_count["corners"]]
            input_count = None
            results = {}
            for method in ["planes"] + ([] if args.no_thesis else ["thesis"]):
                extra = ["--max-distance", repr(bound)] if method == "planes" else ["--method", "thesis"]
                report, seconds, why = layout_run(jittered, os.path.join(folder, method), *extra)
                results[method] = (report, seconds, why)
                if report is not None:
                    input_count = report["input_patches"]
            row += [input_count, truth_count["patches"], "%.3f" % percent]
            for method, (report, seconds, why) in results.items():
                if report is None:
                    row += ["failed: " + why[:60], "", "%.1f" % seconds, "no"]
                    totals[method][2] += 1
                    continue
                ok = report["output_patches"] <= truth_count["patches"] and report["hausdorff"] <= bound
                totals[method][0] += ok
                totals[method][1] += 100.0 * (report["input_patches"] - report["output_patches"]) / report["input_patches"]
                totals[method][2] += 1
                row += [report["output_patches"], "%.3f" % report["hausdorff_percent"], "%.1f" % seconds,
                        "yes" if ok else "no"]
            print("| " + " | ".join(str(v) for v in row) + " |", flush=True)
    print()
    for method, (hits, reduction, runs) in totals.items():
        if runs:
            print("%s: %d of %d models reach the truth's patches within its distance; mean reduction from the "
                  "input %.1f%%" % (method, hits, runs, reduction / runs))


if __name__ == "__main__":
    main()
