"""The command line: outputs with their fixed names, exit status, and nothing half-written on failure."""
import json
import os
import subprocess
import tempfile
import unittest

from polycube_testing import data

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI = os.path.join(ROOT, "polycube-layout")


def run(*args):
    return subprocess.run([CLI] + list(args), capture_output=True, text=True, timeout=600)


class CommandLineTest(unittest.TestCase):
    def test_help(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        self.assertIn("--grid-resolution", r.stdout)

    def test_runs_and_writes_report(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "result")
            r = run(data("two_block_tower.obj"), "-o", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(out, "report.json")) as f:
                report = json.load(f)
            self.assertEqual(report["corners"], 16)
            self.assertEqual(report["input_patches"], 34)
            self.assertTrue(os.path.getsize(os.path.join(out, "before.png")) > 1000)
            self.assertEqual([n for n in os.listdir(tmp) if n.startswith(".polycube-layout-")], [])

    def test_bad_input_fails_cleanly(self):
        with tempfile.TemporaryDirectory() as tmp:
            bad = os.path.join(tmp, "open.obj")
            with open(bad, "w") as f:
                f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
            out = os.path.join(tmp, "result")
            r = run(bad, "-o", out)
            self.assertEqual(r.returncode, 1)
            self.assertIn("the surface is open", r.stderr)
            self.assertFalse(os.path.exists(out), "nothing written for a failed run")
            self.assertEqual(sorted(os.listdir(tmp)), ["open.obj"])
            r = run(os.path.join(tmp, "missing.off"), "-o", out)
            self.assertEqual(r.returncode, 1)
            self.assertIn("no such file", r.stderr)
            r = run(data("cube.obj"), "--grid-resolution", "0", "-o", out)
            self.assertEqual(r.returncode, 1)
            self.assertIn("GridResolution must be in", r.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
