#!/usr/bin/env python3
"""Writes the hand-made polycubes of Data/ (plain Python 3, no dependencies).

Each shape is a set of solid cells of a rectilinear grid (grid lines per axis, possibly uneven, which is
how the misaligned steps are made); its boundary is written as an OBJ surface, outward oriented, with
every boundary grid square split in two triangles (as real polycube-map outputs are triangle meshes) or
kept as a quad. Run from anywhere:  python3 Data/make_handmade.py
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def prism(lines_x, lines_z, profile, depth_lines):
    """Cells (i, j, k) of an x-z profile (set of (i, k)) extruded along y over all depth cells."""
    cells = set()
    for (i, k) in profile:
        for j in range(len(depth_lines) - 1):
            cells.add((i, j, k))
    return (lines_x, depth_lines, lines_z), cells


def box_cells(ranges):
    (i0, i1), (j0, j1), (k0, k1) = ranges
    return {(i, j, k) for i in range(i0, i1) for j in range(j0, j1) for k in range(k0, k1)}


def boundary(lines, cells, triangulate):
    points, index, polys = [], {}, []

    def point(q):
        if q not in index:
            index[q] = len(points)
            points.append(tuple(lines[a][q[a]] for a in range(3)))
        return index[q]

    for cell in sorted(cells):
        for axis in range(3):
            for positive in (True, False):
                nb = list(cell)
                nb[axis] += 1 if positive else -1
                if tuple(nb) in cells:
                    continue
                u, w = (axis + 1) % 3, (axis + 2) % 3
                base = list(cell)
                if positive:
                    base[axis] += 1
                quad = []
                for du, dw in ((0, 0), (1, 0), (1, 1), (0, 1)):  # CCW seen from +axis
                    q = list(base)
                    q[u] += du
                    q[w] += dw
                    quad.append(point(tuple(q)))
                if not positive:
                    quad.reverse()
                if triangulate:
                    polys += [(quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])]
                else:
                    polys.append(tuple(quad))
    return points, polys


def write_obj(name, comment, points, polys, scale=1.0, shift=(0.0, 0.0, 0.0)):
    with open(os.path.join(HERE, name), "w") as out:
        out.write("# %s\n# written by Data/make_handmade.py\n" % comment)
        for p in points:
            out.write("v %.9g %.9g %.9g\n" % tuple(scale * p[a] + shift[a] for a in range(3)))
        for f in polys:
            out.write("f " + " ".join(str(i + 1) for i in f) + "\n")


def main():
    shapes = []
    # cube: 8 corners, 12 edges, 6 faces
    shapes.append(("cube.obj", "unit cube", ([0, 1], [0, 1], [0, 1]), {(0, 0, 0)}, True, 1.0, (0, 0, 0)))
    # L-prism: L profile (3 cells) extruded
    lx, lz = [0, 1, 2], [0, 1, 2]
    lines, cells = prism(lx, lz, {(0, 0), (1, 0), (0, 1)}, [0, 1])
    shapes.append(("l_prism.obj", "L-shaped prism", lines, cells, True, 2.5, (10.0, -4.0, 3.0)))
    # T-prism
    lines, cells = prism([0, 1, 2, 3], [0, 1, 2], {(0, 1), (1, 1), (2, 1), (1, 0)}, [0, 1])
    shapes.append(("t_prism.obj", "T-shaped prism", lines, cells, False, 1.0, (0, 0, 0)))
    # U-prism
    lines, cells = prism([0, 1, 2, 3], [0, 1, 2], {(0, 0), (1, 0), (2, 0), (0, 1), (2, 1)}, [0, 1])
    shapes.append(("u_prism.obj", "U-shaped prism", lines, cells, True, 1.0, (0, 0, 0)))
    # stairs: three steps
    lines, cells = prism([0, 1, 2, 3], [0, 1, 2, 3],
                         {(0, 0), (1, 0), (2, 0), (0, 1), (1, 1), (0, 2)}, [0, 1.5])
    shapes.append(("stairs.obj", "three-step stairs prism", lines, cells, True, 0.8, (-1.0, 2.0, 0.5)))
    # tower with misaligned steps: left step at z = 1, right step at z = 1.2, central column to z = 3
    lines = ([0, 2, 4, 6], [0, 3], [0, 1, 1.2, 3])
    cells = {(0, 0, 0), (1, 0, 0), (1, 0, 1), (1, 0, 2), (2, 0, 0), (2, 0, 1)}
    shapes.append(("tower_misaligned.obj", "column with two side steps at nearly equal heights (z = 1 and 1.2)",
                   lines, cells, True, 1.0, (0, 0, 0)))
    # two-block tower: a smaller block on a larger one (the large top face has a hole)
    lines = ([0, 1, 3, 4], [0, 1, 3, 4], [0, 2, 4])
    cells = box_cells(((0, 3), (0, 3), (0, 1))) | box_cells(((1, 2), (1, 2), (1, 2)))
    shapes.append(("two_block_tower.obj", "a block on a larger block", lines, cells, True, 1.0, (0, 0, 0)))
    # genus-1 ring: a square frame
    lines = ([0, 1, 2, 3], [0, 1, 2, 3], [0, 1])
    cells = box_cells(((0, 3), (0, 3), (0, 1))) - {(1, 1, 0)}
    shapes.append(("ring.obj", "square ring (genus 1)", lines, cells, True, 1.0, (0, 0, 0)))
    for name, comment, lines, cells, tri, scale, shift in shapes:
        points, polys = boundary(lines, cells, tri)
        write_obj(name, comment, points, polys, scale, shift)
        print("wrote Data/%s (%d points, %d cells)" % (name, len(points), len(polys)))


if __name__ == "__main__":
    main()
