#!/usr/bin/env python3
"""Box-union polycubes (Data/boxes_genus*.obj): random unions of boxes and rings on an uneven lattice, made
with the project's own vtkBoxUnionSource (see its documentation): genus 0 to 3, faces with holes, thin
slabs down to 1% of a cell, a vertex at every lattice point of the boundary (extra vertices along edges
and inside faces), and every face plane moved by a random offset. Then scaled and moved to arbitrary float
coordinates and written with float precision, like the other Data polycubes. Regenerate after building:

    PYTHONPATH=$(echo build/lib/python3*/site-packages) /usr/bin/python3 Data/make_boxes.py
"""
import os
import sys

from polycubelayout import vtkBoxUnionSource

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from make_from_meshes import write_obj  # noqa: E402

# name, lattice cells, boxes, genus, first seed, scale, shift
MODELS = [
    ("boxes_genus0", 8, 10, 0, 7, 3.0, (-4.25, 1.5, 0.375)),
    ("boxes_genus1", 7, 8, 1, 253, 0.7, (10.0, -3.0, 2.0)),
    ("boxes_genus2", 8, 8, 2, 157, 12.5, (0.0, 0.0, -60.0)),
    ("boxes_genus3", 8, 10, 3, 214, 1.0, (0.5, 0.25, 0.125)),
]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for name, cells, boxes, genus, seed, scale, shift in MODELS:
        source = vtkBoxUnionSource()
        source.SetCells(cells)
        source.SetBoxes(boxes)
        source.SetGenus(genus)
        source.SetRandomSeed(seed)
        source.Update()
        out = source.GetOutput()
        used = out.GetFieldData().GetArray("RandomSeed").GetValue(0)
        comment = "box union: %d cells, %d boxes, genus %d (seed %d), thin slabs %g, plane jitter %g; scaled %g, shifted %s" % (
            cells, boxes, genus, used, source.GetThinSlabs(), source.GetPlaneJitter(), scale, shift)
        path = os.path.join(here, name + "_polycube.obj")
        write_obj(path, out, comment, scale, shift, script="Data/make_boxes.py")
        print("wrote %s (%d points, %d triangles, seed %d)" % (path, out.GetNumberOfPoints(), out.GetNumberOfCells(), used))


if __name__ == "__main__":
    main()
