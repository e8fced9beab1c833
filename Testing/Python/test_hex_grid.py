"""vtkHexGrid from Python: hand-counted blocks, output types and arrays, the three grid modes, the hex mesh
filling the polycube (volume, boundary = QuadGrid's quads), the MEDIT file parsed independently, errors."""
import os
import tempfile
import unittest

from polycube_testing import ErrorCatcher, data
from polycubelayout import vtkHexGrid, vtkPolycubeExtract, vtkQuadGrid
from polycubelayout.io import surface_reader, write_medit

# Worked out by hand (as in the C++ tests): each concave edge sends a sheet into the solid on both sides.
HAND_COUNTED = {"cube.obj": 1, "l_prism.obj": 3, "t_prism.obj": 4, "u_prism.obj": 5, "stairs.obj": 6,
                "ring.obj": 8, "two_block_tower.obj": 10}


def hex_grid(name, mode=vtkHexGrid.Graded, output_hexahedra=True, **extract_properties):
    reader = surface_reader(data(name))
    extract = vtkPolycubeExtract()
    for key, value in extract_properties.items():
        getattr(extract, "Set" + key)(value)
    extract.SetInputConnection(reader.GetOutputPort())
    hexes = vtkHexGrid()
    hexes.SetGridMode(mode)
    hexes.SetOutputHexahedra(output_hexahedra)
    hexes.SetInputConnection(extract.GetOutputPort(0))
    errors = ErrorCatcher(hexes)
    hexes.Update()
    hexes._keep = (reader, extract)
    return hexes, errors.messages


def field(data_object, name):
    return data_object.GetFieldData().GetArray(name).GetValue(0)


def volume(grid):
    from vtkmodules.vtkFiltersVerdict import vtkCellSizeFilter
    sizes = vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.ComputeSumOn()
    sizes.Update()
    return sizes.GetOutput().GetFieldData().GetArray("Volume").GetValue(0)


def read_medit(path):
    """An independent MEDIT reader: (points, hexahedra (0-based), references)."""
    with open(path) as f:
        tokens = f.read().split()
    points, hexahedra, references = [], [], []
    i = 0
    while i < len(tokens):
        if tokens[i] == "Vertices":
            n = int(tokens[i + 1])
            i += 2
            for _ in range(n):
                points.append(tuple(float(t) for t in tokens[i:i + 3]))
                i += 4
        elif tokens[i] == "Hexahedra":
            n = int(tokens[i + 1])
            i += 2
            for _ in range(n):
                hexahedra.append(tuple(int(t) - 1 for t in tokens[i:i + 8]))
                references.append(int(tokens[i + 8]))
                i += 9
        else:
            i += 1
    return points, hexahedra, references


class HexGridTest(unittest.TestCase):
    def test_a_lattice_too_large_is_an_error_or_skipped_when_asked(self):
        # The cube on a 1000-cell grid: 1e9 lattice cells, past the filter's limit.
        hexes, errors = hex_grid("cube.obj", GridResolution=1000)
        self.assertTrue(any("lattice cells" in m for m in errors), errors)
        hexes.SkipLargeLatticesOn()
        warnings = ErrorCatcher(hexes)
        hexes.Modified()
        hexes.Update()
        self.assertEqual(warnings.errors, [])
        self.assertTrue(any("skipped (SkipLargeLattices)" in w for w in warnings.warnings), warnings.warnings)
        out = hexes.GetOutputDataObject(0)
        self.assertEqual((field(out, "HexLatticeSkipped"), field(out, "HexLatticeCells")), (1, 1e9))
        self.assertEqual(out.GetNumberOfCells(), 0)
        self.assertIsNone(out.GetFieldData().GetArray("NumberOfBlocks"))
        hexes, errors = hex_grid("cube.obj", GridResolution=4)  # within the limit: counted as always
        self.assertEqual((errors, field(hexes.GetOutputDataObject(0), "HexLatticeSkipped")), ([], 0))

    def test_hand_counted_blocks_in_every_mode(self):
        for name, blocks in HAND_COUNTED.items():
            for mode in (vtkHexGrid.Graded, vtkHexGrid.CornerPlanes):
                with self.subTest(name=name, mode=mode):
                    hexes, errors = hex_grid(name, mode)
                    self.assertEqual(errors, [])
                    self.assertEqual(field(hexes.GetOutputDataObject(0), "NumberOfBlocks"), blocks)
                    self.assertEqual(hexes.GetOutputDataObject(2).GetNumberOfCells(), blocks)
            counted, _ = hex_grid(name, output_hexahedra=False)
            self.assertEqual(field(counted.GetOutputDataObject(0), "NumberOfBlocks"), blocks)
            self.assertEqual(counted.GetOutputDataObject(0).GetNumberOfCells(), 0)

    def test_outputs_arrays_and_world_coordinates(self):
        hexes, errors = hex_grid("l_prism.obj", vtkHexGrid.UnitGrid, GridSpacing=1.25)
        self.assertEqual(errors, [])
        mesh, singular, blocks = (hexes.GetOutputDataObject(p) for p in range(3))
        self.assertEqual(mesh.GetClassName(), "vtkUnstructuredGrid")
        self.assertEqual(singular.GetClassName(), "vtkPolyData")
        self.assertEqual(blocks.GetClassName(), "vtkUnstructuredGrid")
        self.assertEqual(mesh.GetNumberOfCells(), 3 * 8)  # the L of three 2.5-cubes, each 2 x 2 x 2 cells
        self.assertTrue(all(mesh.GetCellType(c) == 12 for c in range(mesh.GetNumberOfCells())))  # VTK_HEXAHEDRON
        self.assertEqual(field(mesh, "NumberOfHexahedra"), 24)
        self.assertEqual(mesh.GetCellData().GetScalars().GetName(), "BlockColor")
        block_id = mesh.GetCellData().GetArray("BlockId")
        self.assertEqual(sorted(set(block_id.GetValue(i) for i in range(24))), [0, 1, 2])
        self.assertEqual(sum(blocks.GetCellData().GetArray("BlockCells").GetValue(b) for b in range(3)), 24)
        valence = singular.GetCellData().GetArray("Valence")
        values = [valence.GetValue(i) for i in range(valence.GetNumberOfTuples())]
        self.assertEqual(values.count(3), 1)  # the one concave edge
        self.assertEqual(values.count(1), 17)  # the 17 convex edges
        # hex-mesh edges along the polycube edges: each L profile 2 x (4 + 2 + 2 + 2 + 2 + 4) cells, and six
        # extrusion edges of 2 cells
        self.assertEqual(field(mesh, "NumberOfSingularEdges"), 2 * 16 + 6 * 2)
        # world coordinates: the L spans its own bounds (Data/l_prism.obj is scaled and shifted)
        self.assertEqual(mesh.GetBounds(), hexes._keep[1].GetOutput(1).GetBounds())
        self.assertAlmostEqual(volume(mesh), 3 * 2.5 ** 3, places=9)
        self.assertAlmostEqual(volume(blocks), 3 * 2.5 ** 3, places=9)

    def test_hex_mesh_fills_the_polycube(self):
        from vtkmodules.vtkFiltersCore import vtkMassProperties
        from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
        for name in ("bunny_polycube.obj", "boxes_genus3_polycube.obj"):
            with self.subTest(name=name):
                hexes, errors = hex_grid(name)
                self.assertEqual(errors, [])
                mesh = hexes.GetOutputDataObject(0)
                mass = vtkMassProperties()
                mass.SetInputData(hexes._keep[1].GetOutput(1))
                mass.Update()
                self.assertAlmostEqual(volume(mesh) / mass.GetVolume(), 1.0, places=9)
                boundary = vtkGeometryFilter()
                boundary.SetInputData(mesh)
                boundary.Update()
                quads = vtkQuadGrid()
                quads.SetInputConnection(hexes._keep[1].GetOutputPort(0))
                quads.Update()
                self.assertEqual(boundary.GetOutput().GetNumberOfCells(), quads.GetOutput(0).GetNumberOfCells())
                graded = field(mesh, "NumberOfBlocks")
                corner_planes, _ = hex_grid(name, vtkHexGrid.CornerPlanes)
                self.assertEqual(field(corner_planes.GetOutputDataObject(0), "NumberOfBlocks"), graded)

    def test_medit_file_reads_back(self):
        hexes, _ = hex_grid("two_block_tower.obj", GridResolution=8)
        mesh = hexes.GetOutputDataObject(0)
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "tower.mesh")
            write_medit(mesh, path)
            points, hexahedra, references = read_medit(path)
        self.assertEqual(len(points), mesh.GetNumberOfPoints())
        self.assertEqual(len(hexahedra), mesh.GetNumberOfCells())
        for p in range(mesh.GetNumberOfPoints()):
            self.assertEqual(points[p], mesh.GetPoint(p))  # 17 digits: bit for bit
        block_id = mesh.GetCellData().GetArray("BlockId")
        for c in range(mesh.GetNumberOfCells()):
            ids = mesh.GetCell(c).GetPointIds()
            self.assertEqual(hexahedra[c], tuple(ids.GetId(k) for k in range(8)))
            self.assertEqual(references[c], block_id.GetValue(c) + 1)
        self.assertEqual(len(set(references)), 10)

    def test_errors(self):
        hexes, errors = hex_grid("tower_misaligned.obj", vtkHexGrid.UnitGrid, GridSpacing=1.0)
        self.assertTrue(any("non-integer grid coordinate" in m for m in errors), errors)
        self.assertEqual(hexes.GetOutputDataObject(0).GetNumberOfCells(), 0)
        not_a_structure = vtkHexGrid()
        reader = surface_reader(data("cube.obj"))
        not_a_structure.SetInputConnection(reader.GetOutputPort())
        caught = ErrorCatcher(not_a_structure)
        not_a_structure.Update()
        self.assertTrue(any("is not a polycube structure" in m for m in caught.messages), caught.messages)


if __name__ == "__main__":
    unittest.main(verbosity=2)
