"""Image regression: the bunny polycube's surface coloured by face, rendered offscreen (under Xvfb) and
compared with Testing/Data/Baseline/bunny_faces.png. POLYCUBE_UPDATE_BASELINES=1 rewrites the baseline
(review the new picture before committing it)."""
import os
import sys
import unittest

from polycube_testing import OUTPUT_DIR, assert_matches_baseline, data
from polycubelayout import vtkPolycubeExtract
from polycubelayout.rendering import render_regions
from vtkmodules.vtkIOGeometry import vtkOBJReader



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
        assert_matches_baseline(self, produced, "bunny_faces.png")


if __name__ == "__main__":
    unittest.main(verbosity=2)
