"""Image regression of the layout on the original model: ./polycube-layout's after_original.png for the
Data/maps fandisk pair (the polycube, and the model its polycube map came from), coloured by patch with the
separatrices (Testing/Data/Baseline/fandisk_on_model.png). POLYCUBE_UPDATE_BASELINES=1 rewrites it."""
import os
import unittest

from polycube_testing import OUTPUT_DIR, assert_matches_baseline, data
from polycubelayout import outputs, pipeline



class ModelLayoutPicture(unittest.TestCase):
    def test_picture_matches_the_baseline(self):
        result = pipeline.run(data(os.path.join("maps", "fandisk_polycube.obj")), pipeline.Parameters(),
                              log=lambda *a: None, original=data(os.path.join("maps", "fandisk_model.obj")))
        folder = os.path.join(OUTPUT_DIR, "fandisk_on_model")
        outputs.write_outputs(result, folder, pictures=True, log=lambda *a: None)
        produced = os.path.join(folder, "after_original.png")
        assert_matches_baseline(self, produced, "fandisk_on_model.png")


if __name__ == "__main__":
    unittest.main(verbosity=2)
