"""vtkLayoutTransfer (the layout carried to the model through the polycube map) on the Data/maps pairs (a
polycube and the same mesh moved by a smooth, invertible, orientation-preserving warp): every mapped point on
the model, no quad flipped against the model's normals, patch and singular-vertex counts kept, singular
vertices on the model's own vertices, separatrices along mesh edges; and its errors."""
import os
import unittest

from polycube_testing import ErrorCatcher, data
from polycubelayout import PolycubeLayoutFilters, pipeline
from polycubelayout import arraynames as names
from polycubelayout.io import surface_reader

PAIRS = ("fandisk", "eight")
METHODS = ("planes", "thesis")  # the thesis's outputs move corners farther (quantized on the grid)


def pair(name):
    return data(os.path.join("maps", name + "_polycube.obj")), data(os.path.join("maps", name + "_model.obj"))


def read(path):
    reader = surface_reader(path)
    reader.Update()
    return reader.GetOutput()


def field(data_object, name):
    return data_object.GetFieldData().GetArray(name).GetValue(0)


def normal(points):
    """Newell normal of a polygon given as a list of 3-tuples."""
    n = [0.0, 0.0, 0.0]
    for i, p in enumerate(points):
        q = points[(i + 1) % len(points)]
        n[0] += (p[1] - q[1]) * (p[2] + q[2])
        n[1] += (p[2] - q[2]) * (p[0] + q[0])
        n[2] += (p[0] - q[0]) * (p[1] + q[1])
    return n


class LayoutTransferTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        def parameters(method):
            value = pipeline.METHODS[method]
            return pipeline.Parameters(method=value, hex=False)  # the surface layout only (HexTransfer: its test)
        cls.results = {(name, method): pipeline.run(pair(name)[0], parameters(method), log=lambda *a: None,
                                                    original=pair(name)[1]) for name in PAIRS for method in METHODS}

    def test_mapped_quads_lie_on_the_model_unflipped(self):
        from vtkmodules.vtkCommonCore import mutable
        from vtkmodules.vtkCommonDataModel import vtkCellLocator, vtkGenericCell
        for name, method in self.results:
            with self.subTest(name=name, method=method):
                mapped = self.results[name, method].quadmesh_on_original
                model = read(pair(name)[1])
                locator = vtkCellLocator()
                locator.SetDataSet(model)
                locator.BuildLocator()
                b = model.GetBounds()
                diagonal = sum((b[2 * a + 1] - b[2 * a]) ** 2 for a in range(3)) ** 0.5
                closest, cell, sub, d2 = [0.0, 0.0, 0.0], mutable(0), mutable(0), mutable(0.0)
                generic = vtkGenericCell()
                for p in range(mapped.GetNumberOfPoints()):
                    locator.FindClosestPoint(mapped.GetPoint(p), closest, generic, cell, sub, d2)
                    self.assertLess(d2.get() ** 0.5, 1e-9 * diagonal, "point %d" % p)
                flipped = 0
                for q in range(mapped.GetNumberOfCells()):
                    ids = mapped.GetCell(q).GetPointIds()
                    corners = [mapped.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
                    centre = [sum(c[a] for c in corners) / len(corners) for a in range(3)]
                    locator.FindClosestPoint(centre, closest, generic, cell, sub, d2)
                    model_ids = model.GetCell(cell.get()).GetPointIds()
                    reference = normal([model.GetPoint(model_ids.GetId(k)) for k in range(model_ids.GetNumberOfIds())])
                    n = normal(corners)
                    flipped += sum(n[a] * reference[a] for a in range(3)) <= 0
                self.assertEqual(flipped, 0)

    def test_counts_kept_and_singular_vertices_on_model_vertices(self):
        for name, method in self.results:
            with self.subTest(name=name, method=method):
                result = self.results[name, method]
                mapped, quads, report = result.quadmesh_on_original, result.quadmesh, result.report
                for key in (names.NumberOfPatches, names.NumberOfSingularVertices):
                    self.assertEqual(field(mapped, key), field(quads, key))
                self.assertEqual(report["original_patches"], report["output_patches"])
                self.assertEqual(field(mapped, names.ModelUnlocatedPoints), 0)
                self.assertEqual(field(quads, names.InputMapUnlocated), 0)
                self.assertEqual(mapped.GetNumberOfCells(), quads.GetNumberOfCells())
                model = read(pair(name)[1])
                vertices = {tuple(model.GetPoint(i)) for i in range(model.GetNumberOfPoints())}
                singular = mapped.GetPointData().GetArray(names.Singular)
                for p in range(mapped.GetNumberOfPoints()):
                    if singular.GetValue(p):  # an output polycube corner: the model vertex of its input corner
                        point = mapped.GetPoint(p)
                        nearest = min(vertices, key=lambda v: sum((v[a] - point[a]) ** 2 for a in range(3)))
                        self.assertLess(max(abs(nearest[a] - point[a]) for a in range(3)), 1e-12)

    def test_separatrices_follow_mesh_edges(self):
        for name, method in self.results:
            with self.subTest(name=name, method=method):
                mapped = self.results[name, method].quadmesh_on_original
                lines = self.results[name, method].separatrices_on_original
                edges = set()
                for q in range(mapped.GetNumberOfCells()):
                    ids = mapped.GetCell(q).GetPointIds()
                    for k in range(4):
                        a, b = ids.GetId(k), ids.GetId((k + 1) % 4)
                        edges.add((min(a, b), max(a, b)))
                self.assertGreater(lines.GetNumberOfCells(), 0)
                self.assertEqual(lines.GetNumberOfPoints(), mapped.GetNumberOfPoints())  # the same points
                for c in range(lines.GetNumberOfCells()):
                    ids = lines.GetCell(c).GetPointIds()
                    for k in range(ids.GetNumberOfIds() - 1):
                        a, b = ids.GetId(k), ids.GetId(k + 1)
                        self.assertIn((min(a, b), max(a, b)), edges, "separatrix %d breaks at %d" % (c, k))

    def transfer(self, model_path=None, model_data=None, surface_port=None):
        polycube = surface_reader(pair("fandisk")[0])
        extract = PolycubeLayoutFilters.vtkPolycubeExtract()
        extract.SetInputConnection(polycube.GetOutputPort())
        quads = PolycubeLayoutFilters.vtkQuadGrid()
        quads.SetInputConnection(extract.GetOutputPort(0))
        transfer = PolycubeLayoutFilters.vtkLayoutTransfer()
        transfer.SetInputConnection(quads.GetOutputPort(0))
        model = None
        if model_data is not None:
            transfer.SetInputDataObject(1, model_data)
        else:
            model = surface_reader(model_path)
            transfer.SetModelConnection(model.GetOutputPort())
        transfer.SetPolycubeSurfaceConnection(surface_port or extract.GetOutputPort(1))
        errors = ErrorCatcher(transfer)
        transfer.Update()
        transfer._keep = (polycube, extract, quads, model)
        return transfer, errors.messages

    def test_errors_name_what_differs(self):
        transfer, errors = self.transfer(model_path=data("cube.obj"))
        self.assertTrue(any("the model has 8 points and 12 cells, the polycube 1114 and 2224" in m for m in errors), errors)
        self.assertEqual(transfer.GetOutput(0).GetNumberOfPoints(), 0)
        # Same counts, one cell with other points.
        model = read(pair("fandisk")[1])
        cells = model.GetPolys()
        from vtkmodules.vtkCommonCore import vtkIdList
        from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
        changed, ids = vtkCellArray(), vtkIdList()
        cells.InitTraversal()
        c = 0
        while cells.GetNextCell(ids):
            if c == 7:
                ids.SetId(2, (ids.GetId(2) + 1) % model.GetNumberOfPoints())
            changed.InsertNextCell(ids)
            c += 1
        other = vtkPolyData()
        other.SetPoints(model.GetPoints())
        other.SetPolys(changed)
        transfer, errors = self.transfer(model_data=other)
        self.assertTrue(any("cell 7 differs" in m for m in errors), errors)
        # The polycube surface must come from PolycubeExtract.
        plain = surface_reader(pair("fandisk")[0])
        transfer, errors = self.transfer(model_path=pair("fandisk")[1], surface_port=plain.GetOutputPort())
        self.assertTrue(any("has no InputPointId" in m for m in errors), errors)


if __name__ == "__main__":
    unittest.main(verbosity=2)
