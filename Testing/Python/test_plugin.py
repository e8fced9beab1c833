"""The ParaView plugin through paraview.simple (run by pvpython and pvbatch): the proxies exist under their
XML names, chain, report errors without crashing, and give the same counts as the wrapped filters."""
import os
import tempfile
import unittest

from polycube_testing import HANDMADE, MESH_DIR, PLUGIN_FILE, data, delete_proxies, paraview_chain

PLUGIN_FILE_SOURCE = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                  "Plugin", "paraview.plugin")
from paraview import servermanager
from paraview import simple

# The plugin adds its proxies (PolycubeExtract, VoxelPolycube, PolycubeOFFReader) to this namespace.
simple.LoadPlugin(PLUGIN_FILE, remote=False, ns=globals())


class PluginTest(unittest.TestCase):
    def test_extract_through_paraview_simple(self):
        for name, (corners, edges, faces, loops, genus) in HANDMADE.items():
            reader = simple.OpenDataFile(data(name))
            extract = PolycubeExtract(Input=reader)
            extract.GridResolution = 16
            extract.UpdatePipeline()
            structure = servermanager.Fetch(extract, idx=0)
            self.assertEqual(structure.GetNumberOfPoints(), corners, name)
            self.assertEqual(structure.GetNumberOfLines(), edges, name)
            self.assertEqual(structure.GetNumberOfPolys(), loops, name)
            self.assertEqual(structure.GetFieldData().GetArray("Genus").GetValue(0), genus, name)
            surface = servermanager.Fetch(extract, idx=1)
            self.assertIsNotNone(surface.GetCellData().GetArray("FaceId"))
            simple.Delete(extract)
            simple.Delete(reader)

    def test_properties_have_the_documented_defaults(self):
        reader = simple.OpenDataFile(data("cube.obj"))
        extract = PolycubeExtract(Input=reader)
        self.assertEqual(extract.AngleTolerance, 5.0)
        self.assertEqual(extract.GridSpacing, 0.0)
        self.assertEqual(extract.GridResolution, 32)
        voxel = VoxelPolycube(Input=reader)
        self.assertEqual(voxel.Resolution, 12)
        self.assertEqual(voxel.PlaneJitter, 0.0)

    @unittest.skipUnless(os.path.isdir(MESH_DIR), "shared meshes not found")
    def test_off_reader_voxel_and_extract_chain(self):
        reader = PolycubeOFFReader(FileName=os.path.join(MESH_DIR, "eight.off"))
        voxel = VoxelPolycube(Input=reader, Resolution=16, PlaneJitter=0.25, RandomSeed=3)
        extract = PolycubeExtract(Input=voxel)
        extract.UpdatePipeline()
        structure = servermanager.Fetch(extract, idx=0)
        self.assertEqual(structure.GetFieldData().GetArray("Genus").GetValue(0), 2)
        self.assertGreater(structure.GetNumberOfPoints(), 8)

    def test_default_chain_merges_planes_within_the_distance(self):
        reader = simple.OpenDataFile(data("tower_misaligned.obj"))
        extract = PolycubeExtract(Input=reader)
        solve = AlignmentSolve(Input=DummyEdges(Input=VoronoiAdjacency(Input=extract)))
        layout = QuadGrid(Input=solve)
        layout.UpdatePipeline()
        self.assertEqual(servermanager.Fetch(layout, idx=0).GetFieldData().GetArray("NumberOfPatches").GetValue(0), 18)
        fd = servermanager.Fetch(solve, idx=0).GetFieldData()
        self.assertEqual(fd.GetArray("Method").GetValue(0), 1)
        self.assertLessEqual(fd.GetArray("HausdorffDistance").GetValue(0), fd.GetArray("MaxDistance").GetValue(0))
        self.assertGreater(fd.GetArray("HausdorffDistance").GetValue(0), 0)
        solve.MaxDistance = 0
        layout.UpdatePipeline()
        self.assertEqual(servermanager.Fetch(layout, idx=0).GetFieldData().GetArray("NumberOfPatches").GetValue(0), 24)

    def test_hex_grid_and_medit_writer_through_paraview_simple(self):
        reader = simple.OpenDataFile(data("two_block_tower.obj"))
        solve = AlignmentSolve(Input=DummyEdges(Input=VoronoiAdjacency(Input=PolycubeExtract(Input=reader))))
        hexes = HexGrid(Input=solve)
        self.assertEqual(hexes.GridMode, "Graded")
        hexes.UpdatePipeline()
        mesh = servermanager.Fetch(hexes, idx=0)
        self.assertEqual(mesh.GetClassName(), "vtkUnstructuredGrid")
        self.assertEqual(mesh.GetFieldData().GetArray("NumberOfBlocks").GetValue(0), 10)
        self.assertEqual(servermanager.Fetch(hexes, idx=2).GetNumberOfCells(), 10)
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "tower.mesh")
            simple.SaveData(path, proxy=servermanager.OutputPort(hexes, 0))
            with open(path) as f:
                tokens = f.read().split()
        self.assertEqual(int(tokens[tokens.index("Hexahedra") + 1]), mesh.GetNumberOfCells())

    def test_whole_chain_through_paraview_simple(self):
        # The thesis's method: Voronoi candidates, integer QP steps on a 0.2 grid.
        reader = simple.OpenDataFile(data("tower_misaligned.obj"))
        extract = PolycubeExtract(Input=reader, GridSpacing=0.2)
        voronoi = VoronoiAdjacency(Input=extract, CandidateMode="Voronoi")
        dummies = DummyEdges(Input=voronoi)
        solve = AlignmentSolve(Input=dummies, Method="Thesis")
        self.assertEqual(solve.Alpha, 0.1)
        self.assertEqual(solve.Beta, 1.0)
        layout = QuadGrid(Input=solve)
        layout.UpdatePipeline()
        mesh = servermanager.Fetch(layout, idx=0)
        self.assertEqual(mesh.GetFieldData().GetArray("NumberOfPatches").GetValue(0), 18)
        optimized = servermanager.Fetch(solve, idx=0)
        self.assertEqual(optimized.GetFieldData().GetArray("TotalAlignments").GetValue(0), 2)
        self.assertEqual(optimized.GetFieldData().GetArray("InputPatches").GetValue(0), 24)
        # The results table on its own port, one row per step (steps, final, quantization reference).
        table = servermanager.Fetch(solve, idx=3)
        self.assertEqual(table.GetClassName(), "vtkTable")
        steps = optimized.GetFieldData().GetAbstractArray("StepName")
        self.assertEqual(table.GetNumberOfRows(), steps.GetNumberOfValues())
        self.assertEqual([table.GetValueByName(r, "StepName").ToString() for r in range(table.GetNumberOfRows())],
                         [steps.GetValue(r) for r in range(steps.GetNumberOfValues())])
        self.assertIsNotNone(table.GetColumnByName("StepObjective"))

    def test_layout_transfer_and_the_macro_with_a_model(self):
        polycube = simple.OpenDataFile(data(os.path.join("maps", "fandisk_polycube.obj")))
        model = simple.OpenDataFile(data(os.path.join("maps", "fandisk_model.obj")))
        extract = PolycubeExtract(Input=polycube)
        layout = QuadGrid(Input=AlignmentSolve(Input=DummyEdges(Input=VoronoiAdjacency(Input=extract))))
        transfer = LayoutTransfer(Input=layout, Model=model, PolycubeSurface=servermanager.OutputPort(extract, 1))
        transfer.UpdatePipeline()
        mapped = servermanager.Fetch(transfer, idx=0)
        expected = servermanager.Fetch(layout, idx=0).GetFieldData().GetArray("NumberOfPatches").GetValue(0)
        self.assertEqual(mapped.GetFieldData().GetArray("NumberOfPatches").GetValue(0), expected)
        self.assertNotEqual(mapped.GetBounds(), servermanager.Fetch(layout, idx=0).GetBounds())  # on the model
        macro = os.path.join(os.path.dirname(PLUGIN_FILE_SOURCE), "Macros", "PolycubeLayoutPipeline.py")
        namespace = {"__name__": "macro"}
        with open(macro) as f:
            exec(compile(f.read(), macro, "exec"), namespace)
        namespace["build_polycube_layout_pipeline"](source=polycube, original=model, show=False)
        on_model = simple.FindSource("LayoutOnModel")
        self.assertIsNotNone(on_model)
        on_model.UpdatePipeline()
        self.assertEqual(servermanager.Fetch(on_model, idx=0).GetFieldData().GetArray("NumberOfPatches").GetValue(0),
                         expected)
        # The hex mesh of the model, as the GUI makes it: HexTransfer on HexGrid (coarse: 12 along the longest
        # side), and the macro's HexOnModel.
        hexes = HexTransfer(Input=HexGrid(Input=layout.Input, Resolution=12), Model=model,
                            PolycubeSurface=servermanager.OutputPort(extract, 1))
        hexes.UpdatePipeline()
        on_model_hexes = servermanager.Fetch(hexes, idx=0)
        self.assertGreater(on_model_hexes.GetNumberOfCells(), 100)
        self.assertEqual(on_model_hexes.GetFieldData().GetArray("InvertedHexahedra").GetValue(0), 0)
        self.assertIsNotNone(on_model_hexes.GetCellData().GetArray("ScaledJacobian"))
        self.assertEqual(simple.FindSource("HexOnModel").GetXMLName(), "HexTransfer")

    def test_macro_builds_the_pipeline_on_the_active_source(self):
        macro = os.path.join(os.path.dirname(PLUGIN_FILE_SOURCE), "Macros", "PolycubeLayoutPipeline.py")
        reader = simple.OpenDataFile(data("two_block_tower.obj"))
        simple.SetActiveSource(reader)
        namespace = {"__name__": "__main__", "POLYCUBE_MACRO_SHOW": False}  # no render view in batch tests
        with open(macro) as f:
            exec(compile(f.read(), macro, "exec"), namespace)
        layout = simple.GetActiveSource()
        layout.UpdatePipeline()
        mesh = servermanager.Fetch(layout, idx=0)
        self.assertGreater(mesh.GetFieldData().GetArray("NumberOfPatches").GetValue(0), 0)
        self.assertIsNotNone(simple.FindSource("AlignmentSolve"))
        self.assertIsNotNone(simple.FindSource("HexGrid"))
        # The macro's own parameters: no distance keeps the input's layout; the thesis's method on demand.
        simple.SetActiveSource(reader)
        layout = namespace["build_polycube_layout_pipeline"](max_distance=0, show=False)
        layout.UpdatePipeline()
        self.assertEqual(servermanager.Fetch(layout, idx=0).GetFieldData().GetArray("NumberOfPatches").GetValue(0), 34)
        simple.SetActiveSource(reader)
        layout = namespace["build_polycube_layout_pipeline"](method="Thesis", show=False)
        layout.UpdatePipeline()
        solve = layout.Input  # QuadGrid's input: this macro call's AlignmentSolve
        self.assertEqual(servermanager.Fetch(solve, idx=0).GetFieldData().GetArray("Method").GetValue(0), 0)

    def test_the_macro_maps_an_ordinary_mesh_and_shows_the_layout_on_it(self):
        # A mesh (CGAL's handle) as the active source: PolycubeMap in front, the chain on its polycube, and
        # LayoutTransfer onto the map's model, with the polycube's patch count.
        macro = os.path.join(os.path.dirname(PLUGIN_FILE_SOURCE), "Macros", "PolycubeLayoutPipeline.py")
        reader = PolycubeOFFReader(FileName=os.path.join(MESH_DIR, "handle.off"))
        namespace = {"__name__": "macro"}
        with open(macro) as f:
            exec(compile(f.read(), macro, "exec"), namespace)
        simple.SetActiveSource(reader)
        layout = namespace["build_polycube_layout_pipeline"](show=False)
        layout.UpdatePipeline()
        mapping = layout.Input.Input.Input.Input.Input  # QuadGrid < ... < PolycubeExtract < PolycubeMap
        self.assertEqual(mapping.GetXMLName(), "PolycubeMap")
        self.assertEqual(servermanager.Fetch(mapping).GetFieldData().GetArray("InputWasPolycube").GetValue(0), 0)
        on_model = [p for (name, _), p in simple.GetSources().items() if name == "LayoutOnModel" and p.Input == layout]
        self.assertEqual(len(on_model), 1)
        on_model = on_model[0]
        on_model.UpdatePipeline()
        patches = servermanager.Fetch(layout, idx=0).GetFieldData().GetArray("NumberOfPatches").GetValue(0)
        mapped = servermanager.Fetch(on_model, idx=0)
        self.assertEqual(mapped.GetFieldData().GetArray("NumberOfPatches").GetValue(0), patches)
        self.assertEqual(mapped.GetFieldData().GetArray("ModelUnlocatedPoints").GetValue(0), 0)

    def test_bad_input_gives_empty_output_not_a_crash(self):
        # A sphere is closed and manifold but its cells are not axis-aligned.
        sphere = simple.Sphere(ThetaResolution=16, PhiResolution=16)
        extract = PolycubeExtract(Input=sphere)
        extract.UpdatePipeline()
        self.assertEqual(servermanager.Fetch(extract, idx=0).GetNumberOfPoints(), 0)
        self.assertEqual(servermanager.Fetch(extract, idx=1).GetNumberOfPoints(), 0)

    def test_the_chain_takes_the_candidates_of_the_method(self):
        # The chain asks AlignmentSolve (its MethodCandidateMode information property, the library's rule)
        # which candidates VoronoiAdjacency makes: the macro and the GUI's chain agree with the command line.
        import polycube_chain
        reader = simple.OpenDataFile(data("l_prism.obj"))
        for method, mode in (("Thesis", "Voronoi"), ("PlaneMerge", "PlaneOrder")):
            chain = polycube_chain.connect_proxies(reader, simple, {"method": method})
            self.assertEqual(chain[1].CandidateMode, mode, method)
            chain[-1].UpdatePipeline()
            pairs = servermanager.Fetch(chain[1], idx=0)
            self.assertEqual(pairs.GetFieldData().GetArray("CandidateMode").GetValue(0), 0 if mode == "Voronoi" else 1)
            delete_proxies(chain)
        simple.Delete(reader)

    def test_bad_input_corpus_never_crashes_and_gives_nothing(self):
        # Every file of Testing/Data/Bad through the whole chain of proxies: each stage after the failing one
        # gets empty input and produces empty output; the process (and a GUI's server) lives on.
        bad = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "Data", "Bad")
        files = sorted(f for f in os.listdir(bad) if f.endswith((".obj", ".off")))
        self.assertGreaterEqual(len(files), 15)
        for name in files:
            path = os.path.join(bad, name)
            reader = PolycubeOFFReader(FileName=path) if name.endswith(".off") else simple.OpenDataFile(path)
            self.assertIsNotNone(reader, name)
            chain = paraview_chain(reader)
            extract, solve, layout = chain[0], chain[3], chain[4]
            for proxy, port in ((extract, 0), (extract, 1), (solve, 0), (layout, 0), (layout, 1)):
                self.assertEqual(servermanager.Fetch(proxy, idx=port).GetNumberOfPoints(), 0, (name, port))
            delete_proxies([reader] + chain)


if __name__ == "__main__":
    unittest.main(verbosity=2)
