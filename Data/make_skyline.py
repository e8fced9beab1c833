#!/usr/bin/env python3
"""Generated polycubes of any size (Data/skyline_polycube.obj, the benchmark's large inputs): a "skyline",
a k x k field of unit columns on a base, with heights from smoothed seeded noise (1 .. levels). Such a
solid is a closed, manifold, genus-0 polycube once no two diagonal columns rise above the other two around
a grid point (make_manifold); its corners grow about as k^2 (k = 8 gives 135, k = 60 several thousand).

Written as an OBJ of unit squares (conforming: every square edge is shared by exactly two squares), which
PolycubeExtract merges into faces.

    python3 Data/make_skyline.py K OUT.obj [--levels 6] [--seed 1]

Data/skyline_polycube.obj is `python3 Data/make_skyline.py 8 Data/skyline_polycube.obj`.
"""
import argparse
import random


def heights(k, levels, seed):
    """Seeded noise, box-smoothed twice so that neighbouring columns often share a height (like a real
    polycube, with flat regions and steps), then quantized to 1..levels."""
    rng = random.Random(seed)
    field = [[rng.random() for _ in range(k)] for _ in range(k)]
    for _ in range(2):
        field = [[sum(field[min(max(i + di, 0), k - 1)][min(max(j + dj, 0), k - 1)]
                      for di in (-1, 0, 1) for dj in (-1, 0, 1)) / 9.0 for j in range(k)] for i in range(k)]
    low = min(min(row) for row in field)
    high = max(max(row) for row in field)
    span = (high - low) or 1.0
    h = [[1 + min(levels - 1, int((v - low) / span * levels)) for v in row] for row in field]
    make_manifold(h)
    return h


def make_manifold(h):
    """Raises columns until no grid line is shared by four walls. Around an interior grid point, two diagonal
    columns both taller than the other two would meet along an edge only (a non-manifold edge); raising the
    taller of the two low columns to the shorter of the high ones removes it. Heights only grow, so this ends.
    (Columns always stand on the base, so no two cells can meet at a vertex only once no edge is shared.)"""
    k = len(h)
    changed = True
    while changed:
        changed = False
        for i in range(k - 1):
            for j in range(k - 1):
                for high, low in ((((i, j), (i + 1, j + 1)), ((i + 1, j), (i, j + 1))),
                                  (((i + 1, j), (i, j + 1)), ((i, j), (i + 1, j + 1)))):
                    top = min(h[a][b] for a, b in high)
                    a, b = max(low, key=lambda c: (h[c[0]][c[1]], c))
                    if top > h[a][b]:
                        h[a][b] = top
                        changed = True


def skyline_quads(h):
    """Unit squares (as corner tuples, outward counter-clockwise) of the solid under the height field h."""
    k = len(h)
    quads = []
    for i in range(k):
        for j in range(k):
            top = h[i][j]
            quads.append(((i, j, top), (i + 1, j, top), (i + 1, j + 1, top), (i, j + 1, top)))
            quads.append(((i, j, 0), (i, j + 1, 0), (i + 1, j + 1, 0), (i + 1, j, 0)))
            # walls towards each neighbour lower than this column (or the outside, height 0)
            for (di, dj) in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                ni, nj = i + di, j + dj
                other = h[ni][nj] if 0 <= ni < k and 0 <= nj < k else 0
                for z in range(other, top):
                    quads.append(_wall(i, j, di, dj, z))
    return quads


def _wall(i, j, di, dj, z):
    if di == 1:
        return ((i + 1, j, z), (i + 1, j + 1, z), (i + 1, j + 1, z + 1), (i + 1, j, z + 1))
    if di == -1:
        return ((i, j, z), (i, j, z + 1), (i, j + 1, z + 1), (i, j + 1, z))
    if dj == 1:
        return ((i, j + 1, z), (i, j + 1, z + 1), (i + 1, j + 1, z + 1), (i + 1, j + 1, z))
    return ((i, j, z), (i + 1, j, z), (i + 1, j, z + 1), (i, j, z + 1))


def write_obj(quads, path, comment):
    index = {}
    lines = []
    faces = []
    for quad in quads:
        ids = []
        for p in quad:
            if p not in index:
                index[p] = len(index) + 1
                lines.append("v %d %d %d" % p)
            ids.append(index[p])
        faces.append("f %d %d %d %d" % tuple(ids))
    with open(path, "w") as f:
        f.write("# %s\n" % comment)
        f.write("\n".join(lines + faces) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("k", type=int, help="columns per side")
    parser.add_argument("out", help="OBJ file to write")
    parser.add_argument("--levels", type=int, default=6, help="number of column heights (default 6)")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    if args.k < 1 or args.levels < 1:
        parser.error("k and --levels must be at least 1")
    quads = skyline_quads(heights(args.k, args.levels, args.seed))
    write_obj(quads, args.out, "skyline polycube k=%d levels=%d seed=%d (Data/make_skyline.py)"
              % (args.k, args.levels, args.seed))


if __name__ == "__main__":
    main()
