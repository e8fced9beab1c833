"""Image regression: the bunny polycube's input quad layout (CornerPlanes), coloured by patch with the
separatrices in black, compared with Testing/Data/Baseline/bunny_layout.png (POLYCUBE_UPDATE_BASELINES=1
rewrites it)."""
import os
import shutil
import unittest

from polycube_testing import BASELINE_DIR, OUTPUT_DIR, data
from polycubelayout import vtkPolycubeExtract, vtkQuadGrid
from polycubelayout.io import surface_reader
from polycubelayout.rendering import image_difference, render_regions

MAX_DIFFERENT_PIXELS = 0.005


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
        baseline = os.path.join(BASELINE_DIR, "bunny_layout.png")
        if os.environ.get("POLYCUBE_UPDATE_BASELINES") == "1":
            shutil.copyfile(produced, baseline)
        self.assertTrue(os.path.exists(baseline), "no baseline %s; produced %s" % (baseline, produced))
        diff = image_difference(produced, baseline)
        self.assertLessEqual(diff, MAX_DIFFERENT_PIXELS, "%.2f%% of pixels differ (see %s)" % (100 * diff, produced))


if __name__ == "__main__":
    unittest.main(verbosity=2)
