"""Image regression of the main job's pictures: the bunny's input layout and its optimised layout, coloured
by patch from the same camera, and the output's hex blocks apart (Testing/Data/Baseline/bunny_before.png,
bunny_after.png, bunny_after_hex.png), as ./polycube-layout writes them. POLYCUBE_UPDATE_BASELINES=1 rewrites the baselines."""
import os
import shutil
import unittest

from polycube_testing import BASELINE_DIR, OUTPUT_DIR, data
from polycubelayout import pipeline
from polycubelayout.rendering import image_difference

MAX_DIFFERENT_PIXELS = 0.005


class BunnyBeforeAfter(unittest.TestCase):
    def test_pictures_match_baselines(self):
        result = pipeline.run(data("bunny_polycube.obj"), pipeline.Parameters(), log=lambda *a: None)
        folder = os.path.join(OUTPUT_DIR, "bunny_run")
        pipeline.write_outputs(result, folder, pictures=True, log=lambda *a: None)
        for name in ("before", "after", "after_hex"):
            produced = os.path.join(folder, name + ".png")
            baseline = os.path.join(BASELINE_DIR, "bunny_%s.png" % name)
            if os.environ.get("POLYCUBE_UPDATE_BASELINES") == "1":
                shutil.copyfile(produced, baseline)
            self.assertTrue(os.path.exists(baseline), "no baseline %s; produced %s" % (baseline, produced))
            diff = image_difference(produced, baseline)
            self.assertLessEqual(diff, MAX_DIFFERENT_PIXELS, "%s: %.2f%% of pixels differ" % (name, 100 * diff))


if __name__ == "__main__":
    unittest.main(verbosity=2)
