#!/usr/bin/env python3
"""Writes the fuzz harnesses' seed corpus (committed; rerun after changing the input formats).

corpus/SurfaceExtraction/: the small Data polycubes and the bad-input corpus (Testing/Data/Bad), each as
the harness reads it (first byte 0: OFF text, 1: OBJ text), and a few binary-encoded lattice surfaces.
corpus/LPReader/: the LP files the alignment filter writes for the small Data polycubes (needs a build:
./polycube-layout --save-models), and hand-written models for the reader's corners (bounds, generals,
squares, a constant, strict and equality rows).

    python3 Testing/Fuzz/make_seeds.py
"""
import glob
import os
import shutil
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SMALL = ["cube.obj", "l_prism.obj", "t_prism.obj", "ring.obj", "two_block_tower.obj", "tower_misaligned.obj"]


def obj_to_off(path):
    points, faces = [], []
    for line in open(path):
        parts = line.split()
        if parts and parts[0] == "v":
            points.append(parts[1:4])
        elif parts and parts[0] == "f":
            faces.append([int(p.split("/")[0]) - 1 for p in parts[1:]])
    lines = ["OFF", "%d %d 0" % (len(points), len(faces))] + [" ".join(p) for p in points]
    lines += ["%d %s" % (len(f), " ".join(map(str, f))) for f in faces]
    return "\n".join(lines) + "\n"


def lattice_cube(lo, hi):
    """The binary encoding (FuzzSurfaceExtraction.cxx) of an axis-aligned box with corners lo..hi (-8..7)."""
    nib = lambda v: v + 8
    corners = [(x, y, z) for z in (lo, hi) for y in (lo, hi) for x in (lo, hi)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    data = [len(corners) - 1]
    for c in corners:
        data += [nib(v) for v in c]
    for q in quads:
        data += [1] + list(q)  # 3 + 1 = 4 points
    return bytes([2] + data)


def write(folder, name, data):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def main():
    surface = os.path.join(HERE, "corpus", "SurfaceExtraction")
    lp = os.path.join(HERE, "corpus", "LPReader")
    for folder in (surface, lp):
        shutil.rmtree(folder, ignore_errors=True)
    for name in SMALL:
        path = os.path.join(ROOT, "Data", name)
        write(surface, "obj_" + name, b"\x01" + open(path, "rb").read())
        write(surface, "off_" + name[:-4] + ".off", b"\x00" + obj_to_off(path).encode())
    for path in sorted(glob.glob(os.path.join(ROOT, "Testing", "Data", "Bad", "*.o*"))):
        prefix = b"\x00" if path.endswith(".off") else b"\x01"
        write(surface, "bad_" + os.path.basename(path), prefix + open(path, "rb").read())
    write(surface, "lattice_cube", lattice_cube(-2, 3))
    write(surface, "lattice_flat", lattice_cube(-2, -2))

    with tempfile.TemporaryDirectory() as work:
        for name in ("cube.obj", "l_prism.obj", "tower_misaligned.obj"):
            models = os.path.join(work, name[:-4])
            subprocess.run([os.path.join(ROOT, "polycube-layout"), os.path.join(ROOT, "Data", name), "-o",
                            os.path.join(work, "out"), "--save-models", models, "--no-pictures", "-q"], check=True)
            for model in sorted(glob.glob(os.path.join(models, "*.lp"))):
                write(lp, "%s_%s" % (name[:-4], os.path.basename(model)), open(model, "rb").read())
    write(lp, "hand_small.lp", b"""\\ hand-written
Minimize
 obj: 2 x + [ 2 x ^2 - 4 x * y + 2 y ^2 + 2 z ^2 ] / 2 + 3 __constant
Subject To
 c1: x - y >= 1
 c2: x + y + z <= 10
 c3: z - x = -2
Bounds
 -5 <= x <= 5
 -5 <= y <= 5
 -5 <= z <= 5
 __constant = 1
Generals
 x y z __constant
End
""")
    write(lp, "hand_infeasible.lp", b"""Minimize
 obj: [ 2 a ^2 ] / 2
Subject To
 r1: a >= 3
 r2: a <= 2
Bounds
 -10 <= a <= 10
Generals
 a
End
""")


if __name__ == "__main__":
    main()
