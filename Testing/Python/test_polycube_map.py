"""vtkPolycubeMap from Python: an ordinary closed mesh becomes a polycube with its own points and triangles,
the chain runs on it and LayoutTransfer carries the layout back onto the mesh; bad meshes are errors."""
import os
import unittest

from polycube_testing import MESH_DIR, ErrorCatcher, data
from polycubelayout import PolycubeLayoutFilters, chain, vtkLayoutTransfer, vtkPolycubeMap
from polycubelayout import arraynames as names
from polycubelayout.io import surface_reader
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkTriangleFilter


def mapped(source_port, **properties):
    f = vtkPolycubeMap()
    for key, value in properties.items():
        getattr(f, "Set" + key)(value)
    f.SetInputConnection(source_port)
    errors = ErrorCatcher(f)
    f.Update()
    return f, errors.errors


def field(data, name):
    return data.GetFieldData().GetAbstractArray(name).GetValue(0)


class PolycubeMapTest(unittest.TestCase):
    def check_map(self, f):
        polycube, model = f.GetOutput(0), f.GetOutput(1)
        self.assertEqual(polycube.GetNumberOfPoints(), model.GetNumberOfPoints())
        self.assertEqual(polycube.GetNumberOfCells(), model.GetNumberOfCells())
        labels = polycube.GetCellData().GetArray(names.ChartLabel)
        for c in range(polycube.GetNumberOfCells()):
            ids = polycube.GetCell(c).GetPointIds()
            self.assertEqual([model.GetCell(c).GetPointId(k) for k in range(3)], [ids.GetId(k) for k in range(3)])
            axis = labels.GetValue(c) // 2
            values = {polycube.GetPoint(ids.GetId(k))[axis] for k in range(3)}
            self.assertEqual(len(values), 1, c)  # one plane, bit for bit
        for out in (polycube, model):
            self.assertEqual(field(out, names.FlippedTriangles), 0)
            self.assertGreaterEqual(field(out, names.AreaDistortionMean), 1.0)
            self.assertGreaterEqual(field(out, names.AngleDistortionMax), field(out, names.AngleDistortionMean))

    def test_a_genus_two_mesh_maps_through_the_label_flow(self):
        # CGAL's eight: the embedding from the mesh folds at its holes; from the label flow's guide it does not.
        reader = surface_reader(os.path.join(MESH_DIR, "eight.off"))  # alive while the map reads it
        f, errors = mapped(reader.GetOutputPort())
        self.assertEqual(errors, [])
        self.check_map(f)
        polycube = f.GetOutput(0)
        self.assertEqual(field(polycube, names.MapGuided), 1)
        self.assertGreater(field(polycube, names.LabelFlowIterations), 0)
        extract = PolycubeLayoutFilters.vtkPolycubeExtract()
        extract.SetInputConnection(f.GetOutputPort(0))
        extract.Update()
        self.assertEqual(field(extract.GetOutput(0), names.Genus), 2)

    def test_a_sphere_maps_to_six_charts(self):
        sphere = vtkSphereSource()
        sphere.SetThetaResolution(32)
        sphere.SetPhiResolution(32)
        f, errors = mapped(sphere.GetOutputPort())
        self.assertEqual(errors, [])
        self.check_map(f)
        polycube = f.GetOutput(0)
        self.assertEqual((field(polycube, names.NumberOfCharts), field(polycube, names.NumberOfCorners)), (6, 8))
        labels = polycube.GetCellData().GetArray(names.ChartLabel)
        self.assertEqual({labels.GetValue(c) for c in range(polycube.GetNumberOfCells())}, set(range(6)))
        extract = PolycubeLayoutFilters.vtkPolycubeExtract()
        extract.SetInputConnection(f.GetOutputPort(0))
        extract_errors = ErrorCatcher(extract)
        extract.Update()
        self.assertEqual(extract_errors.errors, [])
        self.assertEqual(extract.GetOutput(0).GetFieldData().GetArray(names.FaceLabels).GetNumberOfTuples(), 6)

    def test_a_polycube_passes_through_unless_asked_to_be_mapped(self):
        reader = surface_reader(data("l_prism.obj"))
        f, errors = mapped(reader.GetOutputPort())
        self.assertEqual(errors, [])
        self.assertEqual(field(f.GetOutput(0), names.InputWasPolycube), 1)
        self.assertEqual(f.GetOutput(0).GetNumberOfPoints(), reader.GetOutput().GetNumberOfPoints())
        self.assertEqual(f.GetOutput(1).GetNumberOfCells(), reader.GetOutput().GetNumberOfCells())
        f, errors = mapped(reader.GetOutputPort(), PassPolycubes=False)  # mapped like any mesh: its own faces
        self.assertEqual(errors, [])
        self.assertEqual(field(f.GetOutput(0), names.InputWasPolycube), 0)
        self.check_map(f)
        self.assertEqual(field(f.GetOutput(0), names.NumberOfCharts), 8)

    def test_the_chain_from_a_mesh_puts_the_layout_on_it(self):
        # The handle mesh: map, then the default chain on the polycube, then the layout carried to the model.
        reader = surface_reader(os.path.join(MESH_DIR, "handle.off"))
        f, errors = mapped(reader.GetOutputPort())
        self.assertEqual(errors, [])
        self.check_map(f)
        stages = chain.connect_algorithms(f.GetOutputPort(0), PolycubeLayoutFilters)
        transfer = vtkLayoutTransfer()
        transfer.SetInputConnection(stages["QuadGrid"].GetOutputPort(0))
        transfer.SetModelConnection(f.GetOutputPort(1))
        transfer.SetPolycubeSurfaceConnection(stages["PolycubeExtract"].GetOutputPort(1))
        transfer_errors = ErrorCatcher(transfer)
        transfer.Update()
        self.assertEqual(transfer_errors.errors, [])
        on_model = transfer.GetOutput(0)
        self.assertEqual(field(on_model, names.NumberOfPatches),
                         field(stages["QuadGrid"].GetOutput(0), names.NumberOfPatches))
        self.assertEqual(field(on_model, names.ModelUnlocatedPoints), 0)

    def test_meshes_it_cannot_map_are_errors_naming_why(self):
        open_mesh = vtkSphereSource()
        open_mesh.SetStartTheta(10)  # a wedge cut away: open
        cube = vtkCubeSource()  # quads
        two = vtkAppendPolyData()
        first, second = vtkSphereSource(), vtkSphereSource()
        second.SetCenter(3, 0, 0)
        two.AddInputConnection(first.GetOutputPort())
        two.AddInputConnection(second.GetOutputPort())
        plain = vtkSphereSource()  # kept alive: a port does not hold its algorithm
        triangulated_cube = vtkTriangleFilter()
        triangulated_cube.SetInputConnection(cube.GetOutputPort())
        cases = [(open_mesh.GetOutputPort(), {}, "open"),
                 (two.GetOutputPort(), {}, "more than one connected component"),
                 (plain.GetOutputPort(), {"Fidelity": 0.0}, "Fidelity must be in"),
                 (plain.GetOutputPort(), {"RepairRounds": -1}, "RepairRounds must be in")]
        for port, properties, message in cases:
            f, errors = mapped(port, **properties)
            self.assertTrue(any(message in e for e in errors), (message, errors))
            self.assertEqual(f.GetOutput(0).GetNumberOfPoints(), 0, message)  # nothing half-valid
            self.assertEqual(f.GetOutput(1).GetNumberOfPoints(), 0, message)
        # vtkCubeSource's faces do not share their points: the exact duplicates are merged, and said so.
        f, errors = mapped(triangulated_cube.GetOutputPort(), PassPolycubes=False)
        self.assertEqual(errors, [])
        self.check_map(f)
        repairs = f.GetOutput(0).GetFieldData().GetAbstractArray(names.MapRepairs)
        self.assertIn("16 duplicate points merged", repairs.GetValue(0))
        self.assertEqual(f.GetOutput(0).GetNumberOfPoints(), 8)
        # Its quads as they are: split into triangles first, and said so.
        f, errors = mapped(cube.GetOutputPort(), PassPolycubes=False)
        self.assertEqual(errors, [])
        self.check_map(f)
        repairs = f.GetOutput(0).GetFieldData().GetAbstractArray(names.MapRepairs)
        self.assertEqual(repairs.GetValue(1), "input: 6 polygons of up to 4 points split into 12 triangles")
        self.assertEqual(field(f.GetOutput(0), names.NumberOfCharts), 6)

    def test_a_compactness_that_gives_no_map_is_searched_from(self):
        # CGAL's eight (634 triangles) at Compactness 8: its labeling stays invalid (opposite charts meet).
        # Searched, the ladder's 4 and 32 give no map either and 2 does, which the repairs and MapCompactness
        # say; not searched, the coarse mesh is split (each triangle in four) and maps at 8.
        eight = surface_reader(os.path.join(MESH_DIR, "eight.off"))
        f, errors = mapped(eight.GetOutputPort(), Compactness=8.0, SearchCompactness=False)
        self.assertEqual(errors, [])
        self.check_map(f)
        self.assertEqual(field(f.GetOutput(0), names.MapCompactness), 8.0)
        first = f.GetOutput(0).GetFieldData().GetAbstractArray(names.MapRepairs).GetValue(0)
        self.assertEqual(first, "input: no map of its 634 triangles: each split in four (the surface unmoved), "
                                "2536 triangles")
        f, errors = mapped(eight.GetOutputPort(), Compactness=8.0)
        self.assertEqual(errors, [])
        self.check_map(f)
        self.assertEqual(field(f.GetOutput(0), names.MapCompactness), 2.0)
        first = f.GetOutput(0).GetFieldData().GetAbstractArray(names.MapRepairs).GetValue(0)
        self.assertTrue(first.startswith("labeling: no polycube map at Compactness 8 ("), first)
        self.assertTrue(first.endswith("); Compactness 2 gives one"), first)
        repairs = f.GetOutput(0).GetFieldData().GetAbstractArray(names.MapRepairs)
        self.assertFalse(any("split in four" in repairs.GetValue(i) for i in range(repairs.GetNumberOfValues())))
        # The progress goes forwards through the search and names each Compactness tried.
        f = vtkPolycubeMap()
        f.SetCompactness(8.0)
        f.SetInputConnection(eight.GetOutputPort())
        events = []
        f.AddObserver("ProgressEvent", lambda o, e: events.append((o.GetProgress(), o.GetProgressText() or "")))
        f.Update()
        fractions = [p for p, _ in events]
        self.assertEqual(fractions, sorted(fractions))
        texts = [t for _, t in events]
        for c in ("4", "32", "2"):
            self.assertIn("polycube map: no map yet; labelling the charts at Compactness " + c, texts)
        # The default maps at its own Compactness.
        f, errors = mapped(eight.GetOutputPort())
        self.assertEqual(field(f.GetOutput(0), names.MapCompactness), 2.0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
