"""vtkHexTransfer (the polycube's hex mesh carried into the model) on the Data/maps pairs (a polycube and the same
mesh moved by a smooth, invertible warp): no inverted hexahedron, our scaled Jacobian equal to VTK's
(vtkMeshQuality's HexScaledJacobian), the blocks kept, every boundary point on the model, the volume the
model's within the discretisation, a padding layer of one hexahedron per boundary quad; the same mesh without
padding, with a fixed boundary, at another resolution; and its errors."""
import os
import unittest

from polycube_testing import ErrorCatcher, data
from polycubelayout import PolycubeLayoutFilters as F, chain
from polycubelayout import arraynames as names
from polycubelayout.io import surface_reader


def pair(name):
    return data(os.path.join("maps", name + "_polycube.obj")), data(os.path.join("maps", name + "_model.obj"))


def field(data_object, name):
    return data_object.GetFieldData().GetArray(name).GetValue(0)


class Chain:
    """PolycubeExtract -> ... -> HexGrid on a map's polycube, and HexTransfer into its model."""

    def __init__(self, name, resolution=0):
        polycube, model = pair(name)
        self.polycube_reader, self.model_reader = surface_reader(polycube), surface_reader(model)
        self.stages = chain.connect_algorithms(self.polycube_reader.GetOutputPort(), F,
                                               {"hex_resolution": resolution})
        self.hexes = self.stages["HexGrid"]

    def connected(self, **properties):
        """A HexTransfer on this chain's three inputs with `properties` set, not updated."""
        transfer = F.vtkHexTransfer()
        transfer.SetInputConnection(self.hexes.GetOutputPort(0))
        transfer.SetModelConnection(self.model_reader.GetOutputPort())
        transfer.SetPolycubeSurfaceConnection(self.stages["PolycubeExtract"].GetOutputPort(1))
        for prop, value in properties.items():
            getattr(transfer, "Set" + prop)(value)
        return transfer

    def transfer(self, **properties):
        transfer = self.connected(**properties)
        transfer.Update()
        return transfer


class HexTransferTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.chain = Chain("eight")
        cls.transfer = cls.chain.transfer()
        cls.out = cls.transfer.GetOutputDataObject(0)
        cls.model = cls.chain.model_reader.GetOutput()

    def test_no_inverted_hexahedron_and_vtk_agrees_on_the_scaled_jacobian(self):
        from vtkmodules.vtkFiltersVerdict import vtkMeshQuality
        self.assertGreater(self.out.GetNumberOfCells(), 1000)
        self.assertEqual(field(self.out, names.InvertedHexahedra), 0)
        quality = vtkMeshQuality()
        quality.SetInputData(self.out)
        quality.SetHexQualityMeasureToScaledJacobian()
        quality.Update()
        theirs = quality.GetOutput().GetCellData().GetArray("Quality")
        ours = self.out.GetCellData().GetArray(names.ScaledJacobian)
        worst, total = 2.0, 0.0
        for c in range(self.out.GetNumberOfCells()):
            self.assertAlmostEqual(ours.GetValue(c), theirs.GetValue(c), delta=1e-12, msg="cell %d" % c)
            worst, total = min(worst, theirs.GetValue(c)), total + theirs.GetValue(c)
        self.assertGreater(worst, 0.0)
        self.assertAlmostEqual(field(self.out, names.MinScaledJacobian), worst, delta=1e-12)
        self.assertAlmostEqual(field(self.out, names.MeanScaledJacobian), total / self.out.GetNumberOfCells(), delta=1e-9)

    def test_blocks_kept_and_padding_one_per_boundary_quad(self):
        hexes = self.chain.hexes.GetOutputDataObject(0)
        blocks = {self.out.GetCellData().GetArray(names.BlockId).GetValue(c) for c in range(self.out.GetNumberOfCells())}
        self.assertEqual(blocks, set(range(field(hexes, names.NumberOfBlocks))))
        padding = self.out.GetCellData().GetArray(names.PaddingLayer)
        padded = sum(padding.GetValue(c) for c in range(self.out.GetNumberOfCells()))
        self.assertEqual(padded, field(self.out, names.PaddingHexahedra))
        self.assertEqual(self.out.GetNumberOfCells(), hexes.GetNumberOfCells() + padded)
        # The hexahedra of the polycube's mesh come first, in order, each with its own block.
        for c in range(hexes.GetNumberOfCells()):
            self.assertEqual(self.out.GetCellData().GetArray(names.BlockId).GetValue(c),
                             hexes.GetCellData().GetArray(names.BlockId).GetValue(c))
        # One padding hexahedron per boundary quad: the boundary faces of the polycube's hex mesh.
        from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
        surface = vtkGeometryFilter()
        surface.SetInputData(hexes)
        surface.Update()
        self.assertEqual(padded, surface.GetOutput().GetNumberOfCells())

    def test_boundary_on_the_model_and_volume_kept(self):
        from vtkmodules.vtkCommonCore import mutable
        from vtkmodules.vtkCommonDataModel import vtkCellLocator, vtkGenericCell
        from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
        surface = vtkGeometryFilter()
        surface.SetInputData(self.out)
        surface.Update()
        boundary = surface.GetOutput()
        locator = vtkCellLocator()
        locator.SetDataSet(self.model)
        locator.BuildLocator()
        b = self.model.GetBounds()
        diagonal = sum((b[2 * a + 1] - b[2 * a]) ** 2 for a in range(3)) ** 0.5
        closest, cell, sub, d2 = [0.0] * 3, mutable(0), mutable(0), mutable(0.0)
        generic = vtkGenericCell()
        for p in range(boundary.GetNumberOfPoints()):
            locator.FindClosestPoint(boundary.GetPoint(p), closest, generic, cell, sub, d2)
            self.assertLess(d2.get() ** 0.5, 1e-9 * diagonal, "boundary point %d" % p)
        # The hex mesh's volume is the model's, within the chords of its boundary quads (stated: 2%).
        model_volume, hex_volume = field(self.out, names.ModelVolume), field(self.out, names.HexMeshVolume)
        self.assertAlmostEqual(hex_volume / model_volume, 1.0, delta=0.02)
        from vtkmodules.vtkFiltersCore import vtkMassProperties, vtkTriangleFilter
        triangles = vtkTriangleFilter()
        triangles.SetInputData(self.model)
        mass = vtkMassProperties()
        mass.SetInputConnection(triangles.GetOutputPort())
        mass.Update()
        self.assertAlmostEqual(model_volume, mass.GetVolume(), delta=1e-9 * model_volume)

    def test_untangling_improves_the_harmonic_start(self):
        self.assertGreater(field(self.out, names.HarmonicInvertedHexahedra), 0)  # the map is not harmonic-easy
        self.assertGreater(field(self.out, names.MinScaledJacobian), field(self.out, names.HarmonicMinScaledJacobian))
        self.assertGreater(field(self.out, names.MeanScaledJacobian), field(self.out, names.HarmonicMeanScaledJacobian))
        self.assertGreater(field(self.out, names.SlidingPoints), 0)

    def test_the_boundary_is_evened_out_first(self):
        # The boundary quads' worst corner (det J against its polycube shape) before and after evening them out:
        # none folded either side (the energy evens out the sum: the worst may give a little, 0.64 -> 0.48 here).
        self.assertGreater(field(self.out, names.RelaxRounds), 0)
        self.assertGreater(field(self.out, names.RelaxLeastCornerBefore), 0)
        self.assertGreater(field(self.out, names.RelaxLeastCornerAfter), 0)
        skipped = self.chain.transfer(RelaxRounds=0).GetOutputDataObject(0)
        self.assertEqual(field(skipped, names.RelaxRounds), 0)
        self.assertEqual(field(skipped, names.InvertedHexahedra), 0)
        self.assertEqual(field(skipped, names.RelaxLeastCornerBefore), field(skipped, names.RelaxLeastCornerAfter))

    def test_the_worst_are_reshaped_then_improved(self):
        # The field data's stages in order: untangled, reshaped around the worst, improved; the worst never falls.
        untangled = field(self.out, names.UntangledMinScaledJacobian)
        reshaped = field(self.out, names.ReshapedMinScaledJacobian)
        self.assertGreaterEqual(reshaped, untangled)
        self.assertGreaterEqual(field(self.out, names.MinScaledJacobian), reshaped)
        self.assertEqual(self.transfer.GetReshapePasses(), 5)
        self.assertEqual((F.vtkHexTransfer.GetReshapePassesMinValue(), F.vtkHexTransfer.GetReshapePassesMaxValue()),
                         (0, 1000))
        if untangled < 0.5:  # something poor: a pass is kept only when it raised the worst
            self.assertEqual(field(self.out, names.ReshapePasses) > 0, reshaped > untangled)
        skipped = self.chain.transfer(ReshapePasses=0).GetOutputDataObject(0)
        self.assertEqual(field(skipped, names.ReshapePasses), 0)
        self.assertEqual(field(skipped, names.ReshapedMinScaledJacobian),
                         field(skipped, names.UntangledMinScaledJacobian))
        self.assertEqual(field(skipped, names.InvertedHexahedra), 0)

    def test_the_mean_is_raised_last_the_worst_kept(self):
        # After the worst are improved (Improved...), the sweeps raising the mean: it rises, the worst does not fall
        # below the smaller of itself and 0.5.
        improved_min = field(self.out, names.ImprovedMinScaledJacobian)
        improved_mean = field(self.out, names.ImprovedMeanScaledJacobian)
        self.assertGreaterEqual(improved_min, field(self.out, names.ReshapedMinScaledJacobian))
        self.assertGreaterEqual(field(self.out, names.MinScaledJacobian), min(improved_min, 0.5))
        self.assertGreater(field(self.out, names.MeanScaledJacobian), improved_mean)
        self.assertGreater(field(self.out, names.SmoothSweeps), 0)
        self.assertGreater(field(self.out, names.SmoothMoves), 0)
        self.assertEqual(self.transfer.GetSmoothSweeps(), 20)
        self.assertEqual((F.vtkHexTransfer.GetSmoothSweepsMinValue(), F.vtkHexTransfer.GetSmoothSweepsMaxValue()),
                         (0, 10000))
        skipped = self.chain.transfer(SmoothSweeps=0).GetOutputDataObject(0)
        self.assertEqual(field(skipped, names.SmoothSweeps), 0)
        self.assertEqual(field(skipped, names.MeanScaledJacobian), field(skipped, names.ImprovedMeanScaledJacobian))
        self.assertEqual(field(skipped, names.ImprovedMeanScaledJacobian), improved_mean)  # the stages before alike
        self.assertEqual(field(skipped, names.InvertedHexahedra), 0)

    def test_fixed_boundary_keeps_the_surface_layout_points(self):
        fixed = self.chain.transfer(SlideBoundary=False, Padding=False).GetOutputDataObject(0)
        self.assertEqual(field(fixed, names.SlidingPoints), 0)
        self.assertEqual(field(fixed, names.PaddingHexahedra), 0)
        self.assertEqual(field(fixed, names.InvertedHexahedra), 0)
        hexes = self.chain.hexes.GetOutputDataObject(0)
        self.assertEqual(fixed.GetNumberOfCells(), hexes.GetNumberOfCells())
        # Without padding or sliding the boundary's volume is the placed boundary's: the same as with padding
        # and no sliding (the padding's outer points are copies of it).
        fixed_padded = self.chain.transfer(SlideBoundary=False).GetOutputDataObject(0)
        self.assertAlmostEqual(field(fixed, names.HexMeshVolume), field(fixed_padded, names.HexMeshVolume),
                               delta=1e-12 * field(fixed, names.HexMeshVolume))

    def test_deterministic(self):
        again = Chain("eight").transfer().GetOutputDataObject(0)
        self.assertEqual(again.GetNumberOfPoints(), self.out.GetNumberOfPoints())
        for p in range(0, self.out.GetNumberOfPoints(), 7):
            self.assertEqual(again.GetPoint(p), self.out.GetPoint(p))

    def test_resolution_sets_the_hexahedra_along_the_longest_side(self):
        coarse = Chain("eight", resolution=8)
        coarse.hexes.Update()
        hexes = coarse.hexes.GetOutputDataObject(0)
        b = hexes.GetBounds()
        longest = max(b[2 * a + 1] - b[2 * a] for a in range(3))
        # Graded: every interval cut in cells of at most longest / 8, so at least 8 along the longest side.
        self.assertGreaterEqual(hexes.GetNumberOfCells(), 8)
        self.assertLess(hexes.GetNumberOfCells(), self.chain.hexes.GetOutputDataObject(0).GetNumberOfCells())
        self.assertEqual(field(hexes, names.NumberOfBlocks), field(self.chain.hexes.GetOutputDataObject(0),
                                                                   names.NumberOfBlocks))
        self.assertGreater(longest, 0)

    def test_errors_name_what_is_wrong(self):
        cases = []
        no_inputs = F.vtkHexTransfer()
        cases.append((no_inputs, "has 0 connections"))  # the pipeline names each missing input
        cases.append((self.chain.connected(UntangleRounds=-1), "UntangleRounds"))
        cases.append((self.chain.connected(RelaxRounds=10001), "RelaxRounds"))
        cases.append((self.chain.connected(ReshapePasses=-1), "ReshapePasses"))
        cases.append((self.chain.connected(SmoothSweeps=10001), "SmoothSweeps"))
        other = F.vtkHexTransfer()  # the model of another polycube
        other.SetInputConnection(self.chain.hexes.GetOutputPort(0))
        fandisk = surface_reader(pair("fandisk")[1])
        other.SetModelConnection(fandisk.GetOutputPort())
        other.SetPolycubeSurfaceConnection(self.chain.stages["PolycubeExtract"].GetOutputPort(1))
        cases.append((other, "is this the model the polycube was made from"))
        for algorithm, expected in cases:
            with self.subTest(expected=expected):
                errors = ErrorCatcher(algorithm)
                algorithm.Update()
                self.assertTrue(any(expected in e for e in errors.messages), errors.messages)
                self.assertEqual(algorithm.GetOutputDataObject(0).GetNumberOfCells(), 0)
        resolution = F.vtkHexGrid()
        resolution.SetInputConnection(self.chain.stages["AlignmentSolve"].GetOutputPort(0))
        resolution.SetGridModeToCornerPlanes()
        resolution.SetResolution(10)
        errors = ErrorCatcher(resolution)
        resolution.Update()
        self.assertTrue(any("needs GridMode Graded" in e for e in errors.messages), errors.messages)


if __name__ == "__main__":
    unittest.main()
