#!/usr/bin/env python3
"""Writes the bad-input corpus of Testing/Data/Bad (plain Python 3). Each file is something a user really
feeds the tool; test_bad_inputs.py checks the error each one gets. Run: python3 Testing/Data/Bad/make_bad_inputs.py"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
CUBE_V = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE_F = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]


def obj(name, verts, faces, raw=None):
    with open(os.path.join(HERE, name), "w") as f:
        if raw is not None:
            f.write(raw)
            return
        for v in verts:
            f.write("v %s %s %s\n" % tuple(v))
        for face in faces:
            f.write("f " + " ".join(str(i + 1) for i in face) + "\n")


def main():
    obj("open.obj", CUBE_V, CUBE_F[:-1])
    obj("nonmanifold_edge.obj", CUBE_V + [(-1, -1, 0.5)], CUBE_F + [(0, 4, 8), (4, 0, 8)])
    second = [(x + 1, y + 1, z + 1) for (x, y, z) in CUBE_V]
    obj("nonmanifold_vertex.obj", CUBE_V + second, CUBE_F + [tuple(i + 8 for i in f) for f in CUBE_F])
    obj("mixed_orientation.obj", CUBE_V, CUBE_F[:3] + [tuple(reversed(CUBE_F[3]))] + CUBE_F[4:])
    t = math.radians(10)
    rotated = [(x * math.cos(t) - z * math.sin(t), y, x * math.sin(t) + z * math.cos(t)) for (x, y, z) in CUBE_V]
    obj("off_axis_10_degrees.obj", rotated, CUBE_F)
    # a thin fin whose two sides (+x and -x, 0.6 degrees off x) meet at its top edge
    prof = [(0, 0), (2, 0), (2, 1), (1.01, 1), (1.0, 2), (0.99, 1), (0, 1)]
    n = len(prof)
    verts = [(x, 0, z) for x, z in prof] + [(x, 1, z) for x, z in prof]
    faces = [tuple(range(n)), tuple(2 * n - 1 - i for i in range(n))] + [(i, n + i, n + (i + 1) % n, (i + 1) % n) for i in range(n)]
    obj("folded_chart.obj", verts, faces)
    # OFF: VTK's OBJ reader does not turn "nan" into NaN, the project's OFF reader does (strtod)
    def off(name, verts):
        with open(os.path.join(HERE, name), "w") as f:
            f.write("OFF\n%d %d 0\n" % (len(verts), len(CUBE_F)))
            for v in verts:
                f.write("%s %s %s\n" % tuple(v))
            for face in CUBE_F:
                f.write("4 " + " ".join(map(str, face)) + "\n")
    nan = list(CUBE_V)
    nan[5] = ("nan", 0, 1)
    off("nan_coordinate.off", nan)
    inf = list(CUBE_V)
    inf[2] = (1, "inf", 0)
    off("inf_coordinate.off", inf)
    shifted = [(x + 3, y, z) for (x, y, z) in CUBE_V]
    obj("two_components.obj", CUBE_V + shifted, CUBE_F + [tuple(i + 8 for i in f) for f in CUBE_F])
    obj("single_triangle.obj", [(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)])
    obj("empty.obj", [], [], raw="")
    obj("only_degenerate.obj", [(0, 0, 0), (1, 0, 0), (2, 0, 0)], [(0, 1, 2)])
    with open(os.path.join(HERE, "truncated.off"), "w") as f:
        f.write("OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n")
    with open(os.path.join(HERE, "garbage.off"), "wb") as f:
        f.write(bytes((i * 37 + 11) % 256 for i in range(512)))
    with open(os.path.join(HERE, "garbage.obj"), "wb") as f:
        f.write(bytes((i * 53 + 7) % 256 for i in range(512)))
    # "nan" in an OBJ file: a non-finite coordinate, named with its vertex (VTK's OBJ reader reads a number)
    nan_obj = [list(v) for v in CUBE_V]
    nan_obj[5][0] = "nan"
    obj("nan_coordinate.obj", nan_obj, CUBE_F)
    # A closed, manifold, axis-aligned surface that passes through itself: a strip one unit wide bent four
    # times in the xz-plane (right, up, left, down), its last leg ending half inside its first, extruded
    # along y. Every check that looks at one neighbourhood passes; the walls of the two legs cross.
    loop = [(0, 0), (3, 0), (4, 0), (4, 1), (4, 3), (4, 4), (3, 4), (1.5, 4), (0.5, 4), (0.5, 3), (0.5, 0.5),
            (1.5, 0.5), (1.5, 3), (3, 3), (3, 1), (0, 1)]  # its boundary, counter-clockwise in (x, z)
    rects = [(0, 3, 0, 1), (3, 4, 0, 1), (3, 4, 1, 3), (3, 4, 3, 4), (1.5, 3, 3, 4), (0.5, 1.5, 3, 4), (0.5, 1.5, 0.5, 3)]
    index = {}
    verts = []
    def vid(x, y, z):
        if (x, y, z) not in index:
            index[(x, y, z)] = len(verts)
            verts.append((x, y, z))
        return index[(x, y, z)]
    faces = []
    for (a, b, c, d) in rects:  # caps: -y at y = 0 (counter-clockwise in (x, z)), +y at y = 1
        ring = [(a, c), (b, c), (b, d), (a, d)]
        faces.append(tuple(vid(x, 0, z) for x, z in ring))
        faces.append(tuple(vid(x, 1, z) for x, z in reversed(ring)))
    for i in range(len(loop)):  # walls: each boundary edge, traversed against its cap's direction
        (px, pz), (qx, qz) = loop[i], loop[(i + 1) % len(loop)]
        faces.append((vid(qx, 0, qz), vid(px, 0, pz), vid(px, 1, pz), vid(qx, 1, qz)))
    obj("self_intersecting.obj", verts, faces)
    print("wrote the bad-input corpus in", HERE)


if __name__ == "__main__":
    main()
