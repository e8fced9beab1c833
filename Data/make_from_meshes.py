#!/usr/bin/env python3
"""Writes the Data/ polycubes made from the real meshes in shared/data/meshes (CGAL demo data).

Each mesh goes through the project's own vtkVoxelPolycube filter: voxelized at a coarse resolution,
repaired (largest piece, cavities filled, no non-manifold edge or vertex), boundary extracted, and every
face plane moved by an independent random offset (PlaneJitter voxels at most, fixed seed) — the small
misalignments real polycube maps have. The result is then scaled and moved to arbitrary float
coordinates (the transform below) and written as an OBJ of float-precision triangles.

Run after building:  PYTHONPATH=$(echo build/lib/python3*/site-packages) /usr/bin/python3 Data/make_from_meshes.py
"""
import os
import sys

from polycubelayout import vtkPolycubeSurfaceReader, vtkVoxelPolycube

HERE = os.path.dirname(os.path.abspath(__file__))
MESHES = os.environ.get("POLYCUBE_MESH_DIR", os.path.join(HERE, "..", "..", "shared", "data", "meshes"))

# name, source mesh, voxel resolution, plane jitter (voxels), seed, scale, shift; the bunny is y-up in its
# file and is turned z-up ((x, y, z) -> (x, -z, y), a proper rotation) so pictures show it standing.
Z_UP = {"bunny"}
MODELS = [
    ("bunny", "bunny00.off", 15, 0.25, 11, 41.3, (12.5, -3.25, 7.0)),
    ("fandisk", "fandisk.off", 10, 0.25, 12, 3.7, (-1.5, 0.0, 2.25)),
    ("eight", "eight.off", 16, 0.25, 13, 1.0, (0.0, 0.0, 0.0)),
    ("handle", "handle.off", 12, 0.2, 14, 17.0, (100.0, 200.0, -50.0)),
    ("bear", "bear.off", 14, 0.25, 15, 0.75, (0.0, 5.0, 0.0)),
    ("man", "man.off", 24, 0.25, 16, 2.0, (0.0, 0.0, 0.0)),
    ("double_torus", "double-torus-example.off", 14, 0.25, 17, 5.0, (1.0, 1.0, 1.0)),
]


def write_obj(path, polydata, comment, scale, shift, z_up=False, script="Data/make_from_meshes.py"):
    """The polygons of `polydata` as OBJ, scaled and shifted, with float precision (also Data/make_boxes.py)."""
    points = polydata.GetPoints()
    polys = polydata.GetPolys()
    with open(path, "w") as out:
        out.write("# %s\n# written by %s\n" % (comment, script))
        for i in range(points.GetNumberOfPoints()):
            p = points.GetPoint(i)
            if z_up:
                p = (p[0], -p[2], p[1])
            # "%.7g": float precision, as polycube-map tools write
            out.write("v %.7g %.7g %.7g\n" % tuple(scale * p[a] + shift[a] for a in range(3)))
        ids = polys.GetData()
        k = 0
        while k < ids.GetNumberOfTuples():
            n = int(ids.GetValue(k))
            out.write("f " + " ".join(str(int(ids.GetValue(k + 1 + j)) + 1) for j in range(n)) + "\n")
            k += n + 1


def main():
    for name, source, resolution, jitter, seed, scale, shift in MODELS:
        reader = vtkPolycubeSurfaceReader()
        reader.SetFileName(os.path.join(MESHES, source))
        voxel = vtkVoxelPolycube()
        voxel.SetInputConnection(reader.GetOutputPort())
        voxel.SetResolution(resolution)
        voxel.SetPlaneJitter(jitter)
        voxel.SetRandomSeed(seed)
        voxel.Update()
        out = voxel.GetOutput()
        if out.GetNumberOfCells() == 0:
            sys.exit("failed on %s" % source)
        path = os.path.join(HERE, name + "_polycube.obj")
        comment = "%s voxelized at %d, plane jitter %g voxels (seed %d), %sscaled %g, shifted %s" % (
            source, resolution, jitter, seed, "turned z-up, " if name in Z_UP else "", scale, shift)
        write_obj(path, out, comment, scale, shift, name in Z_UP)
        print("wrote %s: %d triangles, %d KB" % (os.path.relpath(path), out.GetNumberOfCells(),
                                                os.path.getsize(path) // 1024))


if __name__ == "__main__":
    main()
