#!/usr/bin/python3
"""Polycube-map benchmark: every mesh of ../shared/data/polycube-eval/ (its manifest's groups) and of
../shared/data/meshes/, each through the whole command-line run from the mesh (vtkPolycubeMap, the default
chain, the layout carried onto the mesh) in a child process of its own: triangles, charts, corners, repairs,
valid or the error, flipped triangles, distortion, layout patches on the mesh, time, peak memory. Then the
share of valid maps per group. With --hex, the hex mesh of each mapped mesh too (vtkHexTransfer, as the
command line makes it): hexahedra, blocks, scaled Jacobian worst and mean after the untangling and at the
end (the worst improved), inverted, its time, or its error; and per group the share of meshes with a hex
mesh. Not a test: it prints figures (BENCHMARKS.md has a run and the machine).

    ./benchmarks/map_benchmark.py [--timeout 300] [--only NAME[,NAME...]] [--json FILE]
        [--fidelity F] [--compactness C] [--hex [--hex-resolution N]]

Needs a build (scripts/build.sh); runs in Debian's /usr/bin/python3 with the build's `polycubelayout`.
"""
import argparse
import glob
import json
import os
import resource
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BUILD = os.environ.get("BUILD_DIR", os.path.join(ROOT, "build"))
SHARED = os.environ.get("POLYCUBE_SHARED_DIR", os.path.join(ROOT, "..", "shared", "data"))
sys.path[:0] = glob.glob(os.path.join(BUILD, "lib", "python3*", "site-packages"))


def meshes():
    """(group, name, path, genus) of every benchmark mesh."""
    found = []
    manifest = os.path.join(SHARED, "polycube-eval", "manifest.json")
    if os.path.isfile(manifest):
        with open(manifest) as f:
            for entry in json.load(f)["files"]:
                found.append((entry["category"], os.path.basename(entry["file"]),
                              os.path.join(SHARED, "polycube-eval", entry["file"]), entry["genus"]))
    for path in sorted(glob.glob(os.path.join(SHARED, "meshes", "*.off"))):
        found.append(("cgal-meshes", os.path.basename(path), path, None))
    return found


def run_one(path, fidelity, compactness, hex_resolution):
    """In the child: the whole run from the mesh; prints one JSON line of figures. `hex_resolution` None: no hex
    meshes."""
    from polycubelayout import pipeline
    start = time.perf_counter()
    figures = {}
    d = pipeline.Parameters()
    params = pipeline.Parameters(hex=hex_resolution is not None,
                                 hex_resolution=hex_resolution or d.hex_resolution,
                                 fidelity=d.fidelity if fidelity is None else fidelity,
                                 compactness=d.compactness if compactness is None else compactness)
    try:
        result = pipeline.run(path, params, log=lambda *a: None)
        report = result.report
        mapped = report.get("polycube_map")
        figures.update({"valid": mapped is not None and mapped["flipped"] == 0,
                        "mapped": mapped is not None, "input_patches": report["input_patches"],
                        "output_patches": report["output_patches"],
                        "patches_on_mesh": report.get("original_patches"),
                        "unlocated": report.get("original_unlocated_points")})
        if mapped is not None:
            figures.update({k: mapped[k] for k in ("charts", "corners", "flipped", "triangles_in", "triangles_out")})
            figures["repairs"] = len(mapped["repairs"])
            figures["area"] = mapped["area_distortion"]
            figures["angle"] = mapped["angle_distortion"]
            figures["map_s"] = mapped["time_s"]
        hexes = report.get("original_hex")
        if hexes is not None:
            figures["hex"] = {"cells": report["original_hex_cells"], "blocks": report["original_hex_blocks"],
                              "min": report["original_hex_min_scaled_jacobian"],
                              "mean": report["original_hex_mean_scaled_jacobian"],
                              "inverted": report["original_hex_inverted"], "error": hexes["error"],
                              "time_s": hexes["time_s"]}
            if hexes["error"] is None:  # before the worst were reshaped and improved
                figures["hex"]["untangled"] = [hexes["reshape_worst"]["min_scaled_jacobian_before"],
                                               hexes["reshape_worst"]["mean_scaled_jacobian_before"]]
    except pipeline.PipelineError as e:
        figures.update({"valid": False, "error": str(e)})
    figures["total_s"] = time.perf_counter() - start
    figures["peak_rss_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print("FIGURES " + json.dumps(figures), flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--timeout", type=float, default=300.0, help="seconds per mesh (default %(default)g)")
    p.add_argument("--only", help="comma-separated mesh file names, with or without the extension (ghost.stl or ghost)")
    p.add_argument("--json", help="also write every row to this file")
    p.add_argument("--fidelity", type=float, help="vtkPolycubeMap's Fidelity (default: the filter's)")
    p.add_argument("--compactness", type=float, help="vtkPolycubeMap's Compactness (default: the filter's)")
    p.add_argument("--hex", action="store_true", help="also the hex mesh of each mapped mesh (vtkHexTransfer)")
    p.add_argument("--hex-resolution", type=int, default=0,
                   help="with --hex: hexahedra along the output's longest side (default: one per grid cell)")
    p.add_argument("--child", help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.child:
        run_one(args.child, args.fidelity, args.compactness, args.hex_resolution if args.hex else None)
        return 0
    weights = [a for name in ("fidelity", "compactness", "hex_resolution") if getattr(args, name) is not None
               for a in ("--" + name.replace("_", "-"), str(getattr(args, name)))] + (["--hex"] if args.hex else [])
    rows = []
    only = set(args.only.split(",")) if args.only else None
    if only:  # a file name, with or without its extension (airplane1.stl or airplane1)
        known = {n for _, name, _, _ in meshes() for n in (name, os.path.splitext(name)[0])}
        unknown = sorted(only - known)
        if unknown:
            p.error("--only: no benchmark mesh is called %s (the names are polycube-eval's and CGAL's file names, "
                    "e.g. airplane1.stl or airplane1)" % ", ".join(unknown))
    hex_header = " hexahedra | blocks | untangled SJ min / mean | SJ min / mean | inverted | hex (s) |" \
        if args.hex else ""
    print("| group | mesh | triangles | charts | corners | repairs | flipped | area mean/max | angle mean/max | "
          "patches on mesh |%s time (s) | peak MB | result |" % hex_header)
    print("|---|---|---|---|---|---|---|---|---|---|%s---|---|---|" % ("---|" * 6 if args.hex else ""))
    for group, name, path, genus in meshes():
        if only and name not in only and os.path.splitext(name)[0] not in only:
            continue
        try:
            child = subprocess.run([sys.executable, __file__, "--child", path] + weights, capture_output=True, text=True,
                                   timeout=args.timeout, env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
            line = [l for l in child.stdout.splitlines() if l.startswith("FIGURES ")]
            f = json.loads(line[-1][8:]) if line else {"valid": False, "error": "crashed: " +
                                                       (child.stderr.strip().splitlines() or ["?"])[-1]}
        except subprocess.TimeoutExpired:
            f = {"valid": False, "error": "no result in %g s" % args.timeout}
        f.update({"group": group, "mesh": name, "genus": genus})
        rows.append(f)
        dist = lambda d: "%.2f / %.1f" % (d["mean"], d["max"]) if d else "-"  # noqa: E731
        result = "valid" if f["valid"] else (f.get("error", "invalid")[:90].replace("|", "/"))
        hex_cells = ""
        if args.hex:
            h = f.get("hex") or {}
            if h.get("error"):
                result += "; hex: " + h["error"].split("model: ")[-1][:90].replace("|", "/")
            hex_cells = " %s | %s | %s | %s | %s | %s |" % (
                h.get("cells") or "-", h.get("blocks") or "-",
                "%.3f / %.3f" % tuple(h["untangled"]) if h.get("untangled") else "-",
                "%.3f / %.3f" % (h["min"], h["mean"]) if h.get("min") is not None else "-",
                "-" if h.get("inverted") is None else h["inverted"],
                "%.1f" % h["time_s"] if "time_s" in h else "-")
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |%s %.1f | %.0f | %s |" % (
            group, name, f.get("triangles_in", "-"), f.get("charts", "-"), f.get("corners", "-"),
            f.get("repairs", "-"), f.get("flipped", "-"), dist(f.get("area")), dist(f.get("angle")),
            f.get("patches_on_mesh", "-"), hex_cells, f.get("total_s", float("nan")),
            f.get("peak_rss_mb", float("nan")), result), flush=True)
    print()
    print("| group | meshes | valid maps | share |%s" % (" hex meshes | share | SJ mean of means | worst |"
                                                       if args.hex else ""))
    print("|---|---|---|---|%s" % ("---|" * 4 if args.hex else ""))
    for group in sorted({r["group"] for r in rows}):
        of = [r for r in rows if r["group"] == group]
        valid = sum(1 for r in of if r["valid"])
        line = "| %s | %d | %d | %.0f%% |" % (group, len(of), valid, 100.0 * valid / len(of))
        if args.hex:
            made = [r["hex"] for r in of if r.get("hex") and r["hex"].get("min") is not None]
            line += " %d | %.0f%% | %s | %s |" % (
                len(made), 100.0 * len(made) / len(of),
                "%.3f" % (sum(h["mean"] for h in made) / len(made)) if made else "-",
                "%.3f" % min(h["min"] for h in made) if made else "-")
        print(line)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
