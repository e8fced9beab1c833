"""Image regression of the main job's pictures: the bunny's input layout and its optimised layout, coloured
by patch from the same camera, and the output's hex blocks apart (Testing/Data/Baseline/bunny_before.png,
bunny_after.png, bunny_after_hex.png), as ./polycube-layout writes them. POLYCUBE_UPDATE_BASELINES=1 rewrites the baselines."""
import os
import unittest

from polycube_testing import OUTPUT_DIR, assert_matches_baseline, data
from polycubelayout import outputs, pipeline



class BunnyBeforeAfter(unittest.TestCase):
    def test_pictures_match_baselines(self):
        result = pipeline.run(data("bunny_polycube.obj"), pipeline.Parameters(), log=lambda *a: None)
        folder = os.path.join(OUTPUT_DIR, "bunny_run")
        outputs.write_outputs(result, folder, pictures=True, log=lambda *a: None)
        for name in ("before", "after", "after_hex"):
            produced = os.path.join(folder, name + ".png")
            assert_matches_baseline(self, produced, "bunny_%s.png" % name)


if __name__ == "__main__":
    unittest.main(verbosity=2)
