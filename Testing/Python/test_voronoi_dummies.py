"""vtkVoronoiAdjacency and vtkDummyEdges from Python: the chain, the arrays, counts on hand-made cases,
errors, and image regression of each filter's output on the bunny polycube (Testing/Data/Baseline/
bunny_pairs.png, bunny_dummies.png; POLYCUBE_UPDATE_BASELINES=1 rewrites them)."""
import os
import subprocess
import sys
import unittest

from polycube_testing import ErrorCatcher, OUTPUT_DIR, assert_matches_baseline, data
from polycubelayout import vtkDummyEdges, vtkPolycubeExtract, vtkVoronoiAdjacency
from polycubelayout.io import surface_reader
from polycubelayout.rendering import render_regions, select_cells



def chain(name, spacing=0.0):
    reader = surface_reader(data(name))
    extract = vtkPolycubeExtract()
    extract.SetInputConnection(reader.GetOutputPort())
    if spacing:
        extract.SetGridSpacing(spacing)
    voronoi = vtkVoronoiAdjacency()
    voronoi.SetCandidateModeToVoronoi()  # the thesis's Voronoi adjacency (PlaneOrder is tested apart)
    voronoi.SetInputConnection(extract.GetOutputPort(0))
    dummies = vtkDummyEdges()
    dummies.SetInputConnection(voronoi.GetOutputPort(0))
    dummies.Update()
    return reader, extract, voronoi, dummies


def count(polydata, array, value):
    a = polydata.GetCellData().GetArray(array)
    return sum(1 for i in range(a.GetNumberOfTuples()) if a.GetValue(i) == value)


class VoronoiAndDummiesTest(unittest.TestCase):
    def test_two_block_tower(self):
        _, extract, voronoi, dummies = chain("two_block_tower.obj", 1.0)
        out = dummies.GetOutput()
        self.assertEqual(count(out, "ElementType", 1), 24)  # edges
        self.assertEqual(count(out, "ElementType", 4), 12)  # dummy edges, counted by hand
        self.assertEqual(count(out, "ElementType", 2), 12)  # loops
        kinds = out.GetPointData().GetArray("PointKind")
        self.assertEqual(sum(1 for i in range(kinds.GetNumberOfTuples()) if kinds.GetValue(i) == 1), 12)  # dummy vertices
        self.assertEqual(count(out, "DummyOnEdge", -1) - (out.GetNumberOfCells() - 12), 4)  # 8 of 12 on an edge
        pairs = voronoi.GetOutput(0)
        self.assertEqual(count(pairs, "ElementType", 3), pairs.GetFieldData().GetArray("NumberOfPairs").GetValue(0))
        # the pairs survive DummyEdges
        self.assertEqual(count(out, "ElementType", 3), count(pairs, "ElementType", 3))
        self.assertGreater(voronoi.GetOutput(1).GetNumberOfLines(), 0)

    def test_tower_steps_attract_on_z(self):
        _, _, voronoi, _ = chain("tower_misaligned.obj", 0.2)
        attract = voronoi.GetOutput(0).GetFieldData().GetArray("AttractPairs")
        self.assertGreaterEqual(attract.GetTuple3(0)[2], 2)  # the two caps' step pairs

    def test_not_a_structure(self):
        reader = surface_reader(data("cube.obj"))
        for cls in (vtkVoronoiAdjacency, vtkDummyEdges):
            f = cls()
            f.SetInputConnection(reader.GetOutputPort())
            errors = ErrorCatcher(f)
            f.Update()
            self.assertTrue(any("not a polycube structure" in m for m in errors.messages), errors.messages)
            self.assertEqual(f.GetOutput().GetNumberOfPoints(), 0)

    def check_image(self, name, render):
        produced = os.path.join(OUTPUT_DIR, name)
        render(produced)
        assert_matches_baseline(self, produced, name)

    def test_voronoi_edges_do_not_follow_the_memory_layout(self):
        # CGAL hands out each Delaunay facet from the cell of the lower address; the edges once followed it, so
        # a larger environment (another layout of the heap) gave other bytes. Same input, same bytes.
        script = ("import hashlib, sys; sys.path[:0] = %r; from test_voronoi_dummies import chain; "
                  "from vtkmodules.util.numpy_support import vtk_to_numpy; "
                  "edges = chain('handle_polycube.obj')[2].GetOutput(1); "
                  "print(hashlib.sha1(vtk_to_numpy(edges.GetPoints().GetData()).tobytes()).hexdigest(), "
                  "edges.GetNumberOfCells())" % [os.path.dirname(os.path.abspath(__file__))])
        digests = {subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True,
                                  env=dict(os.environ, POLYCUBE_PADDING="x" * size)).stdout
                   for size in (0, 100, 1000, 3000, 5000)}
        self.assertEqual(len(digests), 1, digests)
        self.assertGreater(int(digests.pop().split()[1]), 0)

    def test_images(self):
        _, extract, voronoi, dummies = chain("bunny_polycube.obj")
        surface = extract.GetOutput(1)
        pairs = select_cells(voronoi.GetOutput(0), "PairState", [0, 1, 2])  # selected: attract, aligned, not chosen
        edges = select_cells(voronoi.GetOutput(0), "ElementType", [1])
        dummy_edges = select_cells(dummies.GetOutput(), "ElementType", [4])
        self.check_image("bunny_pairs.png", lambda png: render_regions(
            surface, None, png, opacity=0.25, lines=[(edges, (0.5, 0.5, 0.5), 1.0), (pairs, "ThesisColor", 2.5)]))
        self.check_image("bunny_dummies.png", lambda png: render_regions(
            surface, None, png, opacity=0.15, lines=[(edges, (0.5, 0.5, 0.5), 1.0), (dummy_edges, (0, 0, 0), 2.5)]))


if __name__ == "__main__":
    unittest.main(verbosity=2)
