"""The wrapped filters from Python: run with /usr/bin/python3 and with pvpython (ctest runs both)."""
import os
import unittest

from polycube_testing import HANDMADE, MESH_DIR, ErrorCatcher, data
from polycubelayout import vtkPolycubeExtract, vtkPolycubeSurfaceReader, vtkVoxelPolycube
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOGeometry import vtkOBJReader


STRUCTURE_POINT_ARRAYS = ["CornerId", "CornerType", "GridCoordinates", "InputGridCoordinates", "SurfacePointId"]
STRUCTURE_CELL_ARRAYS = ["ElementType", "EdgeAxis", "EdgeFaces", "EdgeConvex", "FaceId", "FaceLabel", "LoopRole"]
STRUCTURE_FIELD_ARRAYS = ["GridOrigin", "GridSpacing", "Genus", "FaceCoordinates", "FaceLabels", "MaxSnapDistance",
                          "Warnings"]


def extract(path, **properties):
    reader = vtkOBJReader()
    reader.SetFileName(path)
    f = vtkPolycubeExtract()
    for key, value in properties.items():
        getattr(f, "Set" + key)(value)
    f.SetInputConnection(reader.GetOutputPort())
    return f


def polydata(points, polys):
    pd = vtkPolyData()
    pts = vtkPoints()
    for p in points:
        pts.InsertNextPoint(p)
    cells = vtkCellArray()
    for poly in polys:
        cells.InsertNextCell(len(poly))
        for i in poly:
            cells.InsertCellPoint(i)
    pd.SetPoints(pts)
    pd.SetPolys(cells)
    return pd


def run_on(pd, **properties):
    f = vtkPolycubeExtract()
    for key, value in properties.items():
        getattr(f, "Set" + key)(value)
    f.SetInputData(pd)
    errors = ErrorCatcher(f)
    f.Update()
    return f, errors.messages


CUBE_POINTS = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE_QUADS = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (1, 2, 6, 5), (0, 4, 7, 3)]


class PolycubeExtractTest(unittest.TestCase):
    def test_handmade_counts(self):
        for name, (corners, edges, faces, loops, genus) in HANDMADE.items():
            f = extract(data(name))
            f.Update()
            s = f.GetOutput(0)
            self.assertEqual(s.GetNumberOfPoints(), corners, name)
            self.assertEqual(s.GetNumberOfLines(), edges, name)
            self.assertEqual(s.GetNumberOfPolys(), loops, name)
            self.assertEqual(s.GetFieldData().GetArray("FaceLabels").GetNumberOfTuples(), faces, name)
            self.assertEqual(s.GetFieldData().GetArray("Genus").GetValue(0), genus, name)

    def test_arrays_are_the_documented_ones(self):
        f = extract(data("two_block_tower.obj"))
        f.Update()
        s = f.GetOutput(0)
        for name in STRUCTURE_POINT_ARRAYS:
            self.assertIsNotNone(s.GetPointData().GetArray(name), name)
        for name in STRUCTURE_CELL_ARRAYS:
            self.assertIsNotNone(s.GetCellData().GetArray(name), name)
        for name in STRUCTURE_FIELD_ARRAYS:
            self.assertIsNotNone(s.GetFieldData().GetAbstractArray(name), name)
        surface = f.GetOutput(1)
        face_id = surface.GetCellData().GetArray("FaceId")
        self.assertEqual(face_id.GetNumberOfTuples(), surface.GetNumberOfCells())
        self.assertEqual(int(face_id.GetRange()[1]) + 1, 11)
        # hole loops: exactly one (the large block's top)
        roles = s.GetCellData().GetArray("LoopRole")
        self.assertEqual(sum(1 for i in range(roles.GetNumberOfTuples()) if roles.GetValue(i) == 1), 1)

    def test_grid_mapping(self):
        f = extract(data("l_prism.obj"), GridResolution=10)
        f.Update()
        s = f.GetOutput(0)
        spacing = s.GetFieldData().GetArray("GridSpacing").GetValue(0)
        self.assertAlmostEqual(spacing, 5.0 / 10)  # L-prism is 5 world units long (scale 2.5)
        origin = s.GetFieldData().GetArray("GridOrigin").GetTuple3(0)
        grid = s.GetPointData().GetArray("GridCoordinates")
        for i in range(s.GetNumberOfPoints()):
            world = s.GetPoint(i)
            g = grid.GetTuple3(i)
            for a in range(3):
                self.assertAlmostEqual(origin[a] + spacing * g[a], world[a], places=9)
        f.SetGridSpacing(0.25)
        f.Update()
        self.assertEqual(f.GetOutput(0).GetFieldData().GetArray("GridSpacing").GetValue(0), 0.25)

    def test_hold_planes_apart_raises_the_resolution_only_when_needed(self):
        # tower_misaligned's side steps are 0.2 apart on a 6-unit column: 1.07 cells at 32, 0.27 at 8.
        f = extract(data("tower_misaligned.obj"), GridResolution=8)
        f.Update()
        fd = f.GetOutput(0).GetFieldData()
        self.assertAlmostEqual(fd.GetArray("SmallestPlaneGap").GetValue(0), 8 * 0.2 / 6, places=9)
        self.assertEqual(fd.GetArray("GridResolutionUsed").GetValue(0), 8)  # off: the grid asked for
        f.HoldPlanesApartOn()
        f.Update()
        fd = f.GetOutput(0).GetFieldData()
        used = fd.GetArray("GridResolutionUsed").GetValue(0)
        self.assertIn(used, (30, 31))  # 6 / 0.2 cells along the column; 1.2 - 1.0 is a hair under 0.2 in doubles
        self.assertGreaterEqual(fd.GetArray("SmallestPlaneGap").GetValue(0), 1.0)
        self.assertLess(fd.GetArray("SmallestPlaneGap").GetValue(0) * (used - 1) / used, 1.0)  # the smallest such
        self.assertIn("raised to %d" % used, fd.GetAbstractArray("Warnings").GetValue(0))
        f.SetGridResolution(64)  # already fine enough: kept, no warning
        f.Update()
        fd = f.GetOutput(0).GetFieldData()
        self.assertEqual(fd.GetArray("GridResolutionUsed").GetValue(0), 64)
        self.assertEqual(fd.GetAbstractArray("Warnings").GetNumberOfValues(), 0)

    def test_crafted_structure_values_are_errors_naming_array_and_index(self):
        # A structure read from a file can hold any value: each reader checks what it indexes with.
        from polycubelayout import vtkDummyEdges, vtkHexGrid
        from vtkmodules.vtkCommonDataModel import vtkPolyData as PolyData
        source = extract(data("l_prism.obj"))
        dummies = vtkDummyEdges()
        dummies.SetInputConnection(source.GetOutputPort(0))
        dummies.Update()
        good = dummies.GetOutput()
        elements = good.GetCellData().GetArray("ElementType")
        dummy_cell = next(c for c in range(good.GetNumberOfCells()) if elements.GetValue(c) == 4)
        edge_cell = next(c for c in range(good.GetNumberOfCells()) if elements.GetValue(c) == 1)
        cases = [("DummyAxis", dummy_cell, 7, "'DummyAxis' at index %d holds 7, outside 0..2" % dummy_cell),
                 ("DummyFace", dummy_cell, 10 ** 6, "'DummyFace' at index %d" % dummy_cell),
                 ("EdgeAxis", edge_cell, -1, "'EdgeAxis' at index %d holds -1, outside 0..2" % edge_cell),
                 ("EdgeFaces", edge_cell, 99, "'EdgeFaces' at index %d holds 99" % edge_cell),
                 ("GuardFaces", next(c for c in range(good.GetNumberOfCells()) if elements.GetValue(c) == 5), -3,
                  "'GuardFaces' at index")]
        for array, index, value, message in cases:
            crafted = PolyData()
            crafted.DeepCopy(good)
            crafted.GetCellData().GetArray(array).SetComponent(index, 0, value)
            grid = vtkHexGrid()
            grid.SetInputData(crafted)
            errors = ErrorCatcher(grid)
            grid.Update()
            self.assertTrue(any(message in m for m in errors.messages), (array, errors.messages))
        crafted = PolyData()
        crafted.DeepCopy(good)
        crafted.GetPointData().GetArray("GridCoordinates").SetNumberOfTuples(3)  # shorter than the points
        grid = vtkHexGrid()
        grid.SetInputData(crafted)
        errors = ErrorCatcher(grid)
        grid.Update()
        self.assertTrue(any("'GridCoordinates' has 3 tuples" in m for m in errors.messages), errors.messages)

    def test_deterministic(self):
        a = extract(data("bunny_polycube.obj"))
        a.Update()
        b = extract(data("bunny_polycube.obj"))
        b.Update()
        sa, sb = a.GetOutput(0), b.GetOutput(0)
        self.assertEqual(sa.GetNumberOfPoints(), sb.GetNumberOfPoints())
        for i in range(sa.GetNumberOfPoints()):
            self.assertEqual(sa.GetPoint(i), sb.GetPoint(i))

    def test_inverted_input_is_reoriented_with_a_warning(self):
        inverted = [tuple(reversed(q)) for q in CUBE_QUADS]
        f, errors = run_on(polydata(CUBE_POINTS, inverted))
        self.assertEqual(errors, [])
        warnings = f.GetOutput(0).GetFieldData().GetAbstractArray("Warnings")
        self.assertIn("reoriented", warnings.GetValue(0))
        self.assertEqual(f.GetOutput(0).GetNumberOfPoints(), 8)


class BadInputTest(unittest.TestCase):
    def assertFailsWith(self, pd, text, **properties):
        f, errors = run_on(pd, **properties)
        self.assertTrue(any(text in m for m in errors), "expected '%s' in %s" % (text, errors))
        self.assertEqual(f.GetOutput(0).GetNumberOfPoints(), 0, "no output that looks valid")
        self.assertEqual(f.GetOutput(1).GetNumberOfPoints(), 0, "no output that looks valid")

    def test_empty(self):
        self.assertFailsWith(vtkPolyData(), "no polygons")

    def test_nan(self):
        pts = list(CUBE_POINTS)
        pts[2] = (float("nan"), 1, 0)
        self.assertFailsWith(polydata(pts, CUBE_QUADS), "point 2 has a non-finite coordinate")

    def test_open(self):
        self.assertFailsWith(polydata(CUBE_POINTS, CUBE_QUADS[:-1]), "the surface is open")

    def test_non_manifold_edge(self):
        pts = CUBE_POINTS + [(-1, -1, 0.5)]
        self.assertFailsWith(polydata(pts, CUBE_QUADS + [(0, 4, 8), (4, 0, 8)]), "is shared by 4 cells")

    def test_off_axis(self):
        pts = [(x + 0.2 * z, y, z) for (x, y, z) in CUBE_POINTS]  # sheared by 11.3 degrees
        self.assertFailsWith(polydata(pts, CUBE_QUADS), "degrees from the nearest axis")

    def test_absurd_parameters(self):
        cube = polydata(CUBE_POINTS, CUBE_QUADS)
        self.assertFailsWith(cube, "AngleTolerance", AngleTolerance=-3)
        self.assertFailsWith(cube, "GridSpacing must be positive", GridSpacing=-1.0)
        self.assertFailsWith(cube, "GridResolution must be in", GridResolution=10 ** 9)
        self.assertFailsWith(cube, "GridResolution must be in", GridResolution=0)


class VoxelAndReaderTest(unittest.TestCase):
    @unittest.skipUnless(os.path.isdir(MESH_DIR), "shared meshes not found")
    def test_off_reader_and_voxel_polycube(self):
        reader = vtkPolycubeSurfaceReader()
        reader.SetFileName(os.path.join(MESH_DIR, "eight.off"))
        reader.Update()
        self.assertEqual(reader.GetOutput().GetNumberOfPoints(), 315)
        self.assertEqual(reader.GetOutput().GetNumberOfPolys(), 634)
        voxel = vtkVoxelPolycube()
        voxel.SetInputConnection(reader.GetOutputPort())
        voxel.SetResolution(16)
        voxel.SetPlaneJitter(0.2)
        extract_filter = vtkPolycubeExtract()
        extract_filter.SetInputConnection(voxel.GetOutputPort())
        extract_filter.Update()
        self.assertEqual(extract_filter.GetOutput(0).GetFieldData().GetArray("Genus").GetValue(0), 2)
        self.assertGreater(voxel.GetOutput().GetFieldData().GetArray("JitterPlanes").GetValue(0), 0)

    def test_off_reader_errors(self):
        reader = vtkPolycubeSurfaceReader()
        reader.SetFileName(data("README.md"))
        errors = ErrorCatcher(reader)
        reader.Update()
        self.assertTrue(errors.messages)
        self.assertEqual(reader.GetOutput().GetNumberOfPoints(), 0)
        reader.SetFileName(os.path.join(data(""), "no-such-file.off"))
        reader.Update()
        self.assertTrue(any("cannot open" in m for m in errors.messages))

    def test_voxel_bad_parameters(self):
        voxel = vtkVoxelPolycube()
        voxel.SetInputData(polydata(CUBE_POINTS, CUBE_QUADS))
        voxel.SetPlaneJitter(0.7)
        errors = ErrorCatcher(voxel)
        voxel.Update()
        self.assertTrue(any("PlaneJitter" in m for m in errors.messages), errors.messages)
        self.assertEqual(voxel.GetOutput().GetNumberOfPoints(), 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
