"""Image regression: the bunny polycube's surface coloured by face, rendered offscreen (under Xvfb) and
compared with Testing/Data/Baseline/bunny_faces.png. POLYCUBE_UPDATE_BASELINES=1 rewrites the baseline
(review the new picture before committing it)."""
import os
import shutil
import sys
import unittest

from polycube_testing import BASELINE_DIR, OUTPUT_DIR, data
from polycubelayout import vtkPolycubeExtract
from polycubelayout.rendering import image_difference, render_regions
from vtkmodules.vtkIOGeometry import vtkOBJReader

MAX_DIFFERENT_PIXELS = 0.005  # fraction: allows anti-aliasing noise, not a moved or recoloured face


class BunnyFacesImage(unittest.TestCase):
    def test_matches_baseline(self):
        reader = vtkOBJReader()
        reader.SetFileName(data("bunny_polycube.obj"))
        extract = vtkPolycubeExtract()
        extract.SetInputConnection(reader.GetOutputPort())
        extract.Update()
        surface = extract.GetOutput(1)
        self.assertGreater(surface.GetNumberOfCells(), 0)
        produced = os.path.join(OUTPUT_DIR, "bunny_faces.png")
        render_regions(surface, "FaceColor", produced, edges=True)
        baseline = os.path.join(BASELINE_DIR, "bunny_faces.png")
        if os.environ.get("POLYCUBE_UPDATE_BASELINES") == "1":
            shutil.copyfile(produced, baseline)
            print("baseline updated:", baseline)
        self.assertTrue(os.path.exists(baseline), "no baseline %s; produced %s" % (baseline, produced))
        diff = image_difference(produced, baseline)
        self.assertLessEqual(diff, MAX_DIFFERENT_PIXELS,
                             "%.2f%% of pixels differ from %s (see %s)" % (100 * diff, baseline, produced))


if __name__ == "__main__":
    unittest.main(verbosity=2)
