"""`cmake --install` into a fresh prefix gives a working product without the build tree: the command line,
the Python package in python3, and the plugin loaded from the prefix by pvpython running the whole chain."""
import json
import os
import shutil
import subprocess
import sys
import unittest

from polycube_testing import OUTPUT_DIR, data

BUILD_DIR = os.environ["BUILD_DIR"]
PREFIX = os.path.join(OUTPUT_DIR, "install-prefix")
PYTHON_VERSION = "python%d.%d" % sys.version_info[:2]


def clean_environment():
    """The environment without the build tree's package on PYTHONPATH."""
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    env.pop("PV_PLUGIN_PATH", None)
    return env


class InstalledProduct(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(PREFIX, ignore_errors=True)
        subprocess.run(["cmake", "--install", BUILD_DIR, "--prefix", PREFIX], check=True, stdout=subprocess.DEVNULL)

    def test_command_line(self):
        out = os.path.join(OUTPUT_DIR, "install-cli")
        shutil.rmtree(out, ignore_errors=True)
        run = subprocess.run([os.path.join(PREFIX, "bin", "polycube-layout"), data("l_prism.obj"), "-o", out,
                              "--no-pictures", "-q"], env=clean_environment(), capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        with open(os.path.join(out, "report.json")) as f:
            self.assertEqual(json.load(f)["output_patches"], 14)

    def test_plugin_loads_from_the_prefix(self):
        plugin = os.path.join(PREFIX, "lib", "paraview-plugins", "PolycubeLayout", "PolycubeLayout.so")
        script = (
            "from paraview.simple import *\n"
            "LoadPlugin(%r, remote=False, ns=globals())\n"
            "import polycube_chain\n"
            "reader = OpenDataFile(%r)\n"
            "layout = polycube_chain.connect_proxies(reader)[-1]\n"
            "layout.UpdatePipeline()\n"
            "print('patches', layout.GetDataInformation().DataInformation.GetFieldDataInformation()"
            ".GetArrayInformation('NumberOfPatches').GetComponentRange(0)[0])\n" % (plugin, data("l_prism.obj")))
        run = subprocess.run(["pvpython", "-c", script], env=clean_environment(), capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("patches 14", run.stdout, run.stdout + run.stderr)

    def test_python_package_and_solver(self):
        site = os.path.join(PREFIX, "lib", PYTHON_VERSION, "site-packages")
        env = dict(clean_environment(), PYTHONPATH=site)
        run = subprocess.run(["/usr/bin/python3", "-c", "import polycubelayout.pipeline as p; print(p.Parameters())"],
                             env=env, capture_output=True, text=True)
        self.assertEqual(run.returncode, 0, run.stderr)
        model = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Fuzz", "corpus", "LPReader",
                             "l_prism_step1.lp")
        solve = subprocess.run([os.path.join(PREFIX, "bin", "polycube-solve"), model], capture_output=True, text=True)
        self.assertEqual(solve.returncode, 0, solve.stderr)
        self.assertIn("optimal", solve.stdout)

if __name__ == "__main__":
    unittest.main()
