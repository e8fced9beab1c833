"""vtkQuadGrid from Python: patch counts, arrays, both grid modes, the OBJ export with patch groups, errors."""
import os
import tempfile
import unittest

from polycube_testing import ErrorCatcher, data
from polycubelayout import vtkPolycubeExtract, vtkQuadGrid
from polycubelayout.io import surface_reader, write_obj


def layout(name, mode, **extract_properties):
    extract = vtkPolycubeExtract()
    for key, value in extract_properties.items():
        getattr(extract, "Set" + key)(value)
    reader = surface_reader(data(name))  # keep the reader alive
    extract.SetInputConnection(reader.GetOutputPort())
    quads = vtkQuadGrid()
    quads.SetGridMode(mode)
    quads.SetInputConnection(extract.GetOutputPort(0))
    errors = ErrorCatcher(quads)
    quads.Update()
    return quads, errors.messages


def field(polydata, name):
    return polydata.GetFieldData().GetArray(name).GetValue(0)


class QuadGridTest(unittest.TestCase):
    def test_cube_unit_grid(self):
        quads, errors = layout("cube.obj", vtkQuadGrid.UnitGrid, GridSpacing=0.25)
        self.assertEqual(errors, [])
        mesh = quads.GetOutput(0)
        self.assertEqual(mesh.GetNumberOfCells(), 96)  # 4 x 4 per face
        self.assertEqual(field(mesh, "NumberOfPatches"), 6)
        self.assertEqual(field(mesh, "NumberOfSingularVertices"), 8)
        self.assertEqual(quads.GetOutput(1).GetNumberOfLines(), 12)
        valence = mesh.GetPointData().GetArray("Valence")
        self.assertEqual(sorted(valence.GetValue(i) for i in range(valence.GetNumberOfTuples())).count(3), 8)
        # world coordinates: the cube spans [0, 1]
        self.assertEqual(mesh.GetBounds(), (0.0, 1.0, 0.0, 1.0, 0.0, 1.0))

    def test_modes_agree_on_an_integer_polycube(self):
        a, _ = layout("ring.obj", vtkQuadGrid.UnitGrid, GridSpacing=0.5)
        b, _ = layout("ring.obj", vtkQuadGrid.CornerPlanes, GridSpacing=0.5)
        self.assertEqual(field(a.GetOutput(0), "NumberOfPatches"), 32)
        self.assertEqual(field(b.GetOutput(0), "NumberOfPatches"), 32)

    def test_unit_grid_on_a_float_polycube_is_an_error(self):
        quads, errors = layout("tower_misaligned.obj", vtkQuadGrid.UnitGrid, GridSpacing=1.0)
        self.assertTrue(any("non-integer grid coordinate" in m for m in errors), errors)
        self.assertEqual(quads.GetOutput(0).GetNumberOfPoints(), 0)

    def test_not_a_structure_is_an_error(self):
        quads = vtkQuadGrid()
        reader = surface_reader(data("cube.obj"))  # keep the reader alive
        quads.SetInputConnection(reader.GetOutputPort())
        errors = ErrorCatcher(quads)
        quads.Update()
        self.assertTrue(any("is not a polycube structure" in m for m in errors.messages), errors.messages)

    def test_obj_export_keeps_patches(self):
        quads, _ = layout("two_block_tower.obj", vtkQuadGrid.CornerPlanes)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "layout.obj")
            write_obj(quads.GetOutput(0), path)
            with open(path) as f:
                lines = f.read().splitlines()
        groups = [l for l in lines if l.startswith("g ")]
        self.assertEqual(len(groups), 34)
        self.assertEqual(groups[0], "g patch_0")
        self.assertEqual(sum(1 for l in lines if l.startswith("f ")), 34)


if __name__ == "__main__":
    unittest.main(verbosity=2)
