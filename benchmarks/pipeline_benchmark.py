#!/usr/bin/python3
"""Pipeline benchmark: the time of every stage, peak memory and SCIP on the same step models, in one run.

The thesis's method (its integer QP steps; plane merging has none). Models: every Data polycube,
generated "skyline" polycubes of growing size (Data/make_skyline.py, each face plane then moved by up to
0.25 cells with vtkVoxelPolycube, as the Data polycubes from meshes were), up to about 10,000 corners, and
the voxel family: jittered voxel polycubes of real shapes (`--voxel-meshes`, from ../shared/data, at
`--voxel-sizes` voxels along the longest side, each face plane moved by up to `--voxel-jitter` voxels, one
model per `--voxel-seeds` seed; the grid at as many cells as voxels), what `--voxelize N --plane-jitter J`
makes: more interlocked alignments and dummies per corner than the skylines. Each model runs in a child process (so that its peak memory is its own):
read, extract, adjacency, dummies, each alignment step's solve, the final step's solve, the rest of the
alignment filter (model building, validation with TetGen), quad grid and layout (timed apart by the
filter's progress events), peak resident memory. Then SCIP (pyscipopt, build/venv) solves each step's
LP file (with its own time limit, default 20 s); the ratio is SCIP's time over ours (">": SCIP stopped at
its limit); when both prove an optimum and they differ, both objectives follow it. Last, how the total
grows with the
number of corners (a power law fitted to the generated models). Not a test: it prints figures
(BENCHMARKS.md has a run and the machine).

    ./benchmarks/pipeline_benchmark.py [--time-limit 60] [--scip-time-limit 20] [--sizes 16,24,32,48,64,104]
        [--voxel-meshes meshes/bunny00.off,...] [--voxel-sizes 32,40,48,64] [--voxel-seeds 1,2]
        [--voxel-jitter 0.3] [--model-timeout SECONDS] [--no-scip] [--data-only | --generated-only | --voxel-only]

Needs a build (scripts/build.sh); runs in Debian's /usr/bin/python3 (ParaView's VTK), with the build's
`polycubelayout` package (BUILD_DIR, default build/).
"""
import argparse
import glob
import json
import math
import os
import resource
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BUILD = os.environ.get("BUILD_DIR", os.path.join(ROOT, "build"))
VENV_PYTHON = os.path.join(BUILD, "venv", "bin", "python")
sys.path[:0] = glob.glob(os.path.join(BUILD, "lib", "python3*", "site-packages"))


def run_one(path, models_dir, time_limit, grid_resolution):
    """In the child: the whole chain on `path`; prints one JSON line of figures."""
    rss_before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    from polycubelayout import pipeline
    from polycubelayout.PolycubeLayoutFilters import vtkQuadGrid
    rss_imported = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    # The thesis's method: this benchmark measures its integer QP steps (plane merging has none); no hex mesh.
    thesis = pipeline.METHODS["thesis"]
    params = pipeline.Parameters(method=thesis, time_limit=time_limit,
                                 grid_resolution=grid_resolution, hex=False)
    try:
        result = pipeline.run(path, params, log=lambda *a: None, models_dir=models_dir)
    except pipeline.PipelineError as e:  # the stages that ran, and why the rest did not
        print("FIGURES " + json.dumps({"failed": str(e), "timings": e.timings, "corners": e.facts.get("corners"),
                                       "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}),
              flush=True)
        return
    report = result.report
    # The output QuadGrid again, timing its two halves by its progress events (0.5: quad mesh built,
    # 0.9: layout computed).
    marks = {}
    grid = vtkQuadGrid()
    grid.SetInputData(result.optimized_structure)
    grid.AddObserver("ProgressEvent", lambda caller, event: marks.setdefault(round(caller.GetProgress(), 2),
                                                                          time.perf_counter()))
    start = time.perf_counter()
    grid.Update()
    end = time.perf_counter()
    steps = report["steps"]
    solve_time = sum(s["wall_s"] for s in steps)  # wall-clock: a step's checks may run two at a time
    t = report["timings_s"]
    figures = {
        "corners": report["corners"], "faces": report["faces"], "pairs": report["pairs"],
        "dummies": report["dummies"], "read": t["read"], "extract": t["extract"], "adjacency": t["adjacency"],
        "dummies_s": t["dummies"], "input_layout": t["input_layout"],
        "steps": [{k: s[k] for k in ("step", "time_s", "wall_s", "nodes", "solves", "status", "gap", "alignments",
                                     "objective")} for s in steps],
        "alignment_other": t["alignment"] - solve_time, "solve": solve_time,
        "quad_mesh": marks.get(0.5, end) - start, "layout": marks.get(0.9, end) - marks.get(0.5, start),
        "total": report["total_time_s"],
        "input_patches": report["input_patches"], "quantized_patches": report["quantized_patches"],
        "output_patches": report["output_patches"], "valid": report["valid"],
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "imports_rss_mb": rss_imported / 1024.0, "start_rss_mb": rss_before / 1024.0,
    }
    print("FIGURES " + json.dumps(figures), flush=True)


def scip_one(path, seconds):
    """In the reference venv: SCIP on one LP file; prints one JSON line."""
    sys.path.insert(0, os.path.join(ROOT, "Testing", "Python"))
    from reference_solvers import scip
    r = scip(path, seconds)
    print("SCIP " + json.dumps({"seconds": r["seconds"], "proven": r["proven"], "objective": r["objective"]}),
          flush=True)


def generated_models(sizes, folder):
    """Skyline polycubes of k x k columns, face planes jittered by vtkVoxelPolycube; returns (name, path)."""
    from vtkmodules.vtkIOGeometry import vtkOBJReader
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    from polycubelayout.PolycubeLayoutFilters import vtkVoxelPolycube
    models = []
    for k in sizes:
        obj = os.path.join(folder, "skyline%d.obj" % k)
        subprocess.run([sys.executable, os.path.join(ROOT, "Data", "make_skyline.py"), str(k), obj], check=True)
        reader = vtkOBJReader()
        reader.SetFileName(obj)
        voxel = vtkVoxelPolycube()
        voxel.SetInputConnection(reader.GetOutputPort())
        voxel.SetResolution(k)
        voxel.SetPlaneJitter(0.25)
        voxel.SetRandomSeed(k)
        writer = vtkXMLPolyDataWriter()
        writer.SetInputConnection(voxel.GetOutputPort())
        path = os.path.join(folder, "skyline%d.vtp" % k)
        writer.SetFileName(path)
        if not writer.Write():
            raise RuntimeError("could not make the skyline polycube k=%d" % k)
        models.append(("skyline k=%d" % k, path))
    return models


SHARED_DATA = os.path.join(os.path.dirname(ROOT), "shared", "data")
VOXEL_MESHES = ("meshes/bunny00.off,meshes/bear.off,meshes/man.off,polycube-eval/cad-genus0/B0.stl,"
                "polycube-eval/cad-genus0/B17.stl")


def voxel_models(meshes, sizes, seeds, jitter, folder):
    """The voxel family: vtkVoxelPolycube of each mesh at each size and seed, planes jittered; returns
    (name, path, voxels)."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    from polycubelayout.io import surface_reader
    from polycubelayout.PolycubeLayoutFilters import vtkVoxelPolycube
    models = []
    for mesh in meshes:
        stem = os.path.splitext(os.path.basename(mesh))[0]
        for n in sizes:
            for seed in seeds:
                reader = surface_reader(os.path.join(SHARED_DATA, mesh))  # kept: a port does not hold its reader
                voxel = vtkVoxelPolycube()
                voxel.SetInputConnection(reader.GetOutputPort())
                voxel.SetResolution(n)
                voxel.SetPlaneJitter(jitter)
                voxel.SetRandomSeed(seed)
                writer = vtkXMLPolyDataWriter()
                writer.SetInputConnection(voxel.GetOutputPort())
                path = os.path.join(folder, "%s_%d_%d.vtp" % (stem, n, seed))
                writer.SetFileName(path)
                if not writer.Write():
                    raise RuntimeError("could not make the voxel polycube of %s at %d" % (mesh, n))
                models.append(("%s N=%d s=%d" % (stem, n, seed), path, n))
    return models


def growth(rows, title):
    """How the stages grow with the number of corners: a least-squares power law t = c * n^p."""
    if len(rows) < 2:
        return
    print("\n# growth with the number of corners (%s; least-squares power law t = c * n^p)" % title)
    for key in ("extract", "input_layout", "adjacency", "dummies_s", "solve", "quad_mesh", "layout", "total"):
        have = [r for r in rows if r.get(key) is not None and r.get("corners")]  # failed runs: the stages that ran
        if len(have) < 2:
            continue
        xs = [math.log(r["corners"]) for r in have]
        ys = [math.log(max(r[key], 1e-6)) for r in have]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        p = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / max(sum((x - mx) ** 2 for x in xs), 1e-12)
        print("- %s: p = %.2f (%d models)" % (key.replace("_s", ""), p, len(have)))
    mem = [(r["corners"], r["peak_rss_mb"]) for r in rows if r.get("corners")]
    print("- peak memory (MB) by corners: " + ", ".join("%d: %.0f" % m for m in mem))


def child(args_list, timeout):
    out = subprocess.run(args_list, capture_output=True, text=True, timeout=timeout)
    for line in out.stdout.splitlines():
        if line.startswith(("FIGURES ", "SCIP ")):
            return json.loads(line.split(" ", 1)[1])
    raise RuntimeError("child failed (%d): %s" % (out.returncode, (out.stderr or out.stdout)[-2000:]))


def fmt(seconds):
    return "%.3f" % seconds if seconds < 100 else "%.0f" % seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-limit", type=float, default=60.0, help="seconds per solve of ours")
    parser.add_argument("--scip-time-limit", type=float, default=20.0, help="seconds per solve of SCIP's")
    parser.add_argument("--sizes", default="16,24,32,48,64,104", help="skyline sizes k (columns per side; 104: "
                        "about 10,000 corners)")
    parser.add_argument("--no-scip", action="store_true")
    parser.add_argument("--data-only", action="store_true")
    parser.add_argument("--generated-only", action="store_true", help="only the generated skylines")
    parser.add_argument("--voxel-only", action="store_true", help="only the voxel family")
    parser.add_argument("--voxel-meshes", default=VOXEL_MESHES,
                        help="the voxel family's meshes, relative to ../shared/data (default %(default)s)")
    parser.add_argument("--voxel-sizes", default="32,40,48,64", help="voxels along the longest side")
    parser.add_argument("--voxel-seeds", default="1,2", help="one model per seed of the plane offsets")
    parser.add_argument("--voxel-jitter", type=float, default=0.3, help="plane offsets, at most this many voxels")
    parser.add_argument("--model-timeout", type=float, default=36000.0,
                        help="seconds for one model's whole run (a child process; default %(default)g)")
    parser.add_argument("--run-one", nargs=4, metavar=("PATH", "MODELS_DIR", "TIME_LIMIT", "GRID"), help=argparse.SUPPRESS)
    parser.add_argument("--scip-one", nargs=2, metavar=("LP", "SECONDS"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.run_one:
        return run_one(args.run_one[0], args.run_one[1], float(args.run_one[2]), int(args.run_one[3]))
    if args.scip_one:
        return scip_one(args.scip_one[0], float(args.scip_one[1]))

    work = tempfile.mkdtemp(prefix="polycube-benchmark-")
    # (name, path, grid cells along the longest side): the Data models at the default 32; a k x k skyline at
    # max(32, k), so that its columns stay at least one cell wide.
    only = args.data_only or args.generated_only or args.voxel_only
    models = [] if only and not args.data_only else [
        (os.path.basename(p)[:-4], p, 32) for p in sorted(glob.glob(os.path.join(ROOT, "Data", "*.obj")))]
    if args.generated_only or not only:
        sizes = [int(k) for k in args.sizes.split(",") if k]
        models += [(name, path, max(32, k)) for (name, path), k in zip(generated_models(sizes, work), sizes)]
    if args.voxel_only or not only:
        models += voxel_models([m for m in args.voxel_meshes.split(",") if m],
                               [int(n) for n in args.voxel_sizes.split(",") if n],
                               [int(s) for s in args.voxel_seeds.split(",") if s], args.voxel_jitter, work)
    use_scip = not args.no_scip and os.path.exists(VENV_PYTHON)
    print("# pipeline benchmark: %d models, solve time limit %g s (SCIP: %g s), SCIP %s" % (
        len(models), args.time_limit, args.scip_time_limit, "on" if use_scip else "off (no build/venv or --no-scip)"))
    print("# times in seconds; 'steps' lists each alignment step's wall-clock time (W/S: wall W, solver time S "
          "added up over its conflict checks run two at a time; [n, m nodes]: over n solver runs, the re-solves "
          "after guarding collapsed corners and the checks, m branch-and-bound nodes in all; * not proven: a "
          "limit reached, with the gap; no mark: proven), 'align. rest' "
          "is model building and validation (TetGen)")
    print("| model | corners | read | extract | input layout | adjacency | dummies | steps | final | align. rest "
          "| quad grid | layout | total | peak MB | patches in → quant. → out | SCIP/ours per step |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for name, path, grid in models:
        models_dir = os.path.join(work, "models", name.replace(" ", "_").replace("=", ""))
        os.makedirs(models_dir, exist_ok=True)
        try:
            f = child([sys.executable, os.path.abspath(__file__), "--run-one", path, models_dir,
                       str(args.time_limit), str(grid)], timeout=args.model_timeout)
        except subprocess.TimeoutExpired:
            print("| %s | did not finish in %g s (--model-timeout) |" % (name, args.model_timeout), flush=True)
            continue
        except RuntimeError as e:
            print("| %s | failed: %s |" % (name, str(e).splitlines()[-1][:200]), flush=True)
            continue
        if "failed" in f:
            t = f["timings"]
            print("| %s | %s | %s | %s | %s | %s | %s | failed: %s | | | | | | %.0f | | |" % (
                name, f["corners"], *(fmt(t[k]) if k in t else "—"
                                      for k in ("read", "extract", "input_layout", "adjacency", "dummies")),
                f["failed"][:300].replace("|", "/"), f["peak_rss_mb"]), flush=True)
            f.update(name=name, extract=t.get("extract"), input_layout=t.get("input_layout"),
                     adjacency=t.get("adjacency"), dummies_s=t.get("dummies"))
            rows.append(f)
            continue
        numbered = [s for s in f["steps"] if isinstance(s["step"], int)]
        final = [s for s in f["steps"] if s["step"] == "f"]
        def mark(s):
            proven = s["status"] in ("optimal", "infeasible")
            both = s["time_s"] > 1.1 * s["wall_s"]  # checks side by side: the solver time too
            return fmt(s["wall_s"]) + ("/" + fmt(s["time_s"]) if both else "") + (
                "[%d, %d nodes]" % (s["solves"], s["nodes"]) if s["solves"] > 1 else "[%d nodes]" % s["nodes"]) + (
                "" if proven else "* (gap %.1e)" % s["gap"] if s["gap"] < float("inf") else "* (no solution)")
        ratios = []
        if use_scip:
            for s in numbered + final:
                lp = os.path.join(models_dir, ("step%d" % s["step"] if s["step"] != "f" else "final") + ".lp")
                if not os.path.exists(lp):
                    continue
                try:
                    r = child([VENV_PYTHON, os.path.abspath(__file__), "--scip-one", lp, str(args.scip_time_limit)],
                              timeout=args.scip_time_limit * 5 + 120)
                except (RuntimeError, subprocess.TimeoutExpired):
                    ratios.append("err")
                    continue
                ratio = r["seconds"] / max(s["time_s"], 1e-6)
                # Both proven: the same optimum, or the row says which step differs.
                differs = r["proven"] and s["status"] == "optimal" and r["objective"] is not None and abs(
                    r["objective"] - s["objective"]) > 1e-6 * max(1.0, abs(s["objective"]))
                ratios.append(("%s%.1f" % (">" if not r["proven"] else "", ratio)) + (
                    " (SCIP %.9g, ours %.9g)" % (r["objective"], s["objective"]) if differs else ""))
        f["name"] = name
        rows.append(f)
        print("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.0f | %d → %s → %d | %s |" % (
            name, f["corners"], fmt(f["read"]), fmt(f["extract"]), fmt(f["input_layout"]), fmt(f["adjacency"]),
            fmt(f["dummies_s"]),
            " ".join(mark(s) for s in numbered), " ".join(mark(s) for s in final), fmt(f["alignment_other"]),
            fmt(f["quad_mesh"]), fmt(f["layout"]), fmt(f["total"]), f["peak_rss_mb"], f["input_patches"],
            f["quantized_patches"], f["output_patches"], " ".join(ratios) if ratios else "—"), flush=True)

    growth([r for r in rows if r["name"].startswith("skyline k=")], "the skylines")
    growth([r for r in rows if " N=" in r["name"]], "the voxel family")


if __name__ == "__main__":
    main()
