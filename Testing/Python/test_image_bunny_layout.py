"""Image regression: the bunny polycube's input quad layout (CornerPlanes), coloured by patch with the
separatrices in black, compared with Testing/Data/Baseline/bunny_layout.png (POLYCUBE_UPDATE_BASELINES=1
rewrites it)."""
import os
import unittest

from polycube_testing import OUTPUT_DIR, assert_matches_baseline, data
from polycubelayout import vtkPolycubeExtract, vtkQuadGrid
from polycubelayout.io import surface_reader
from polycubelayout.rendering import render_regions



class BunnyLayoutImage(unittest.TestCase):
    def test_matches_baseline(self):
        extract = vtkPolycubeExtract()
        reader = surface_reader(data("bunny_polycube.obj"))  # keep the reader alive
        extract.SetInputConnection(reader.GetOutputPort())
        quads = vtkQuadGrid()
        quads.SetGridModeToCornerPlanes()
        quads.SetInputConnection(extract.GetOutputPort(0))
        quads.Update()
        produced = os.path.join(OUTPUT_DIR, "bunny_layout.png")
        render_regions(quads.GetOutput(0), "PatchColor", produced,
                       lines=[(quads.GetOutput(1), (0.05, 0.05, 0.05), 2.0)])
        assert_matches_baseline(self, produced, "bunny_layout.png")


if __name__ == "__main__":
    unittest.main(verbosity=2)
