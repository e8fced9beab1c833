"""Smoke test of the real ParaView GUI (run under Xvfb by ctest): `paraview` starts with the plugin auto-loaded
from PV_PLUGIN_PATH (as an installed plugin is), runs gui_smoke_script.py, which applies the pipeline macro
to a Data polycube; the test then checks the layout's patch count against Testing/Data/counts.json and the
GUI's screenshot against Testing/Data/Baseline/gui_fandisk_layout.png (POLYCUBE_UPDATE_BASELINES=1 rewrites it)."""
import json
import os
import shutil
import subprocess
import unittest

from polycube_testing import OUTPUT_DIR, PLUGIN_FILE, assert_matches_baseline, data

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
MODEL = "fandisk_polycube.obj"
GUI_TIMEOUT_S = 300


class ParaViewGuiSmoke(unittest.TestCase):
    def test_macro_pipeline_in_the_gui(self):
        folder = os.path.join(OUTPUT_DIR, "gui_smoke")
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        result_file = os.path.join(folder, "result.json")
        screenshot = os.path.join(folder, "gui_fandisk_layout.png")
        env = dict(os.environ,
                   PV_PLUGIN_PATH=os.path.dirname(PLUGIN_FILE),
                   POLYCUBE_GUI_INPUT=data(MODEL),
                   POLYCUBE_GUI_MACRO=os.path.join(SOURCE_DIR, "Plugin", "Macros", "PolycubeLayoutPipeline.py"),
                   POLYCUBE_GUI_RESULT=result_file,
                   POLYCUBE_GUI_SCREENSHOT=screenshot)
        # --dr: the user's ParaView settings must not change what the test sees.
        run = subprocess.run([os.environ.get("POLYCUBE_PARAVIEW", "paraview"), "--dr",
                              "--script=" + os.path.join(HERE, "gui_smoke_script.py")],
                             env=env, capture_output=True, text=True, timeout=GUI_TIMEOUT_S)
        self.assertTrue(os.path.exists(result_file), "the GUI wrote no result:\n" + run.stdout + run.stderr)
        with open(result_file) as f:
            report = json.load(f)
        self.assertNotIn("error", report, report.get("error"))
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertTrue(report["plugin_loaded"], "PV_PLUGIN_PATH did not load the plugin")
        self.assertTrue(report["active_source"], "the macro did not leave its QuadGrid active")

        with open(os.path.join(SOURCE_DIR, "Testing", "Data", "counts.json")) as f:
            expected = json.load(f)["planes"][MODEL]  # the macro runs the default method
        self.assertEqual(report["patches"], expected["output_patches"])
        self.assertEqual(report["non_rectangular"], 0)

        assert_matches_baseline(self, screenshot, "gui_fandisk_layout.png")


if __name__ == "__main__":
    unittest.main(verbosity=2)
