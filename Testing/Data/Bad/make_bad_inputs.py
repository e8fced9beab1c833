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
    print("wrote the bad-input corpus in", HERE)


if __name__ == "__main__":
    main()
