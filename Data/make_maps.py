#!/usr/bin/env python3
"""Polycube/model pairs with a real polycube map (vertex i of the polycube is vertex i of the model), for
vtkLayoutTransfer: a Data polycube, each triangle split in four, and the same mesh moved by a smooth,
invertible, orientation-preserving warp, the "model".

    python3 Data/make_maps.py        # writes Data/maps/<name>_polycube.obj and Data/maps/<name>_model.obj

The warp, with c the bounding-box centre, L its diagonal and a = 0.04:
    W(p) = p + a L (sin(2 pi (y - cy) / L), sin(2 pi (z - cz) / L), sin(2 pi (x - cx) / L))
Its Jacobian is I + M with M a cyclic permutation scaled by at most 2 pi a = 0.25, so det = 1 + m1 m2 m3 > 0
and |M| < 1: W is one-to-one and keeps orientation. Plain Python, deterministic.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
PAIRS = (("fandisk", "fandisk_polycube.obj"), ("eight", "eight_polycube.obj"))
LEVELS = 1
AMPLITUDE = 0.04


def read_obj(path):
    points, triangles = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                points.append(tuple(float(v) for v in parts[1:4]))
            elif parts[0] == "f":
                ids = [int(p.split("/")[0]) - 1 for p in parts[1:]]
                triangles += [(ids[0], ids[k], ids[k + 1]) for k in range(1, len(ids) - 1)]
    return points, triangles


def subdivide(points, triangles):
    """Each triangle in four through its edge midpoints (shared by both triangles of an edge)."""
    points = list(points)
    midpoint = {}

    def middle(a, b):
        key = (min(a, b), max(a, b))
        if key not in midpoint:
            midpoint[key] = len(points)
            points.append(tuple((points[a][k] + points[b][k]) / 2 for k in range(3)))
        return midpoint[key]

    out = []
    for a, b, c in triangles:
        ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return points, out


def warp(points):
    low = [min(p[k] for p in points) for k in range(3)]
    high = [max(p[k] for p in points) for k in range(3)]
    c = [(low[k] + high[k]) / 2 for k in range(3)]
    length = math.dist(low, high)
    s = AMPLITUDE * length
    return [(x + s * math.sin(2 * math.pi * (y - c[1]) / length),
             y + s * math.sin(2 * math.pi * (z - c[2]) / length),
             z + s * math.sin(2 * math.pi * (x - c[0]) / length)) for x, y, z in points]


def write_obj(path, comment, points, triangles):
    with open(path, "w") as f:
        f.write("# %s\n# written by Data/make_maps.py\n" % comment)
        for p in points:
            f.write("v %.9g %.9g %.9g\n" % p)
        for t in triangles:
            f.write("f %d %d %d\n" % tuple(i + 1 for i in t))


def main():
    os.makedirs(os.path.join(HERE, "maps"), exist_ok=True)
    for name, source in PAIRS:
        points, triangles = read_obj(os.path.join(HERE, source))
        for _ in range(LEVELS):
            points, triangles = subdivide(points, triangles)
        write_obj(os.path.join(HERE, "maps", name + "_polycube.obj"),
                  "%s, each triangle split in four %d times (still a polycube)" % (source, LEVELS), points, triangles)
        write_obj(os.path.join(HERE, "maps", name + "_model.obj"),
                  "maps/%s_polycube.obj moved by the warp of Data/make_maps.py (same vertices and cells)" % name,
                  warp(points), triangles)


if __name__ == "__main__":
    main()
