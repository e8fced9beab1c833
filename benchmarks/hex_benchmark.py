#!/usr/bin/env -S /usr/bin/python3
"""The hex mesh and its blocks (vtkHexGrid) as the grid is refined: a polycube's hex mesh at 32, 64, 128 and
256 cells along its longest side, with the hexahedra (Graded) and counting the blocks only (OutputHexahedra
off, on the corner planes). Each measurement runs in a child process of its own: its wall time (extraction
excluded) and peak resident memory (including the ~50 MB of Python and VTK libraries) are the figures; the
block count must be the same at every resolution (the script checks it).

    ./benchmarks/hex_benchmark.py [POLYCUBE] [--resolutions 32 64 128 256]

POLYCUBE defaults to the plane-merged bunny (./polycube-layout's default run, made first in a temporary
folder). Prints one table; BENCHMARKS.md has a run and the machine.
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
from pipeline_benchmark import BUILD, ROOT  # noqa: E402  (also puts the package on the path)


def child(path, resolution, hexahedra):
    from polycubelayout import PolycubeLayoutFilters, io
    from polycubelayout import arraynames as names
    reader = io.surface_reader(path)
    extract = PolycubeLayoutFilters.vtkPolycubeExtract()
    extract.SetGridResolution(resolution)
    extract.SetInputConnection(reader.GetOutputPort())
    extract.Update()
    hexes = PolycubeLayoutFilters.vtkHexGrid()
    hexes.SetOutputHexahedra(hexahedra)
    hexes.SetInputConnection(extract.GetOutputPort(0))
    start = time.perf_counter()
    hexes.Update()
    fields = hexes.GetOutputDataObject(0).GetFieldData()
    print("FIGURES " + json.dumps({
        "seconds": time.perf_counter() - start,
        "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "hexahedra": fields.GetArray(names.NumberOfHexahedra).GetValue(0),
        "blocks": fields.GetArray(names.NumberOfBlocks).GetValue(0)}))


def measure(path, resolution, hexahedra):
    out = subprocess.run([sys.executable, __file__, "--child", path, str(resolution), str(int(hexahedra))],
                         capture_output=True, text=True)
    for line in out.stdout.splitlines():
        if line.startswith("FIGURES "):
            return json.loads(line.split(" ", 1)[1])
    raise RuntimeError("hex grid of %s at %d failed: %s" % (path, resolution, out.stderr[-1000:]))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("polycube", nargs="?")
    p.add_argument("--resolutions", type=int, nargs="*", default=[32, 64, 128, 256])
    p.add_argument("--child", nargs=3, metavar=("PATH", "RESOLUTION", "HEXAHEDRA"), help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.child:
        return child(args.child[0], int(args.child[1]), args.child[2] == "1")
    with tempfile.TemporaryDirectory() as folder:
        path = args.polycube
        if path is None:
            subprocess.run([os.path.join(ROOT, "polycube-layout"), "-o", folder, "--no-pictures", "--no-hex", "-q"],
                           env=dict(os.environ, BUILD_DIR=BUILD), check=True)
            path = os.path.join(folder, "optimized_polycube.obj")
        print("| resolution | hexahedra | blocks | hex mesh (s) | hex mesh peak MB | blocks only (s) | blocks only peak MB |")
        print("|---|---|---|---|---|---|---|")
        blocks = set()
        for resolution in args.resolutions:
            full, count = measure(path, resolution, True), measure(path, resolution, False)
            blocks.update((full["blocks"], count["blocks"]))
            print("| %d | %d | %d | %.2f | %.0f | %.3f | %.0f |" % (
                resolution, full["hexahedra"], full["blocks"], full["seconds"], full["peak_mb"], count["seconds"],
                count["peak_mb"]), flush=True)
        if len(blocks) != 1:
            raise SystemExit("the block count changed with the resolution: %s" % sorted(blocks))


if __name__ == "__main__":
    main()
