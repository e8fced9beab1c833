"""The bad-input corpus (Testing/Data/Bad): every file gets a clear error from the first filter that can see
the problem, naming it, and no output that looks valid — from Python and through the command line's exit
status (nothing written)."""
import json
import os
import subprocess
import tempfile
import unittest

from polycube_testing import ErrorCatcher
from polycubelayout import vtkPolycubeExtract
from polycubelayout.io import surface_reader

BAD = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "Data", "Bad")
CLI = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "polycube-layout")

EXPECTED = {
    "open.obj": "the surface is open",
    "nonmanifold_edge.obj": "is shared by 4 cells",
    "nonmanifold_vertex.obj": "non-manifold at point",
    "mixed_orientation.obj": "mixed orientation",
    "off_axis_10_degrees.obj": "degrees from the nearest axis",
    "folded_chart.obj": "adjacent with opposite normals",
    "nan_coordinate.off": "non-finite coordinate",
    "inf_coordinate.off": "non-finite coordinate",
    "two_components.obj": "more than one connected component",
    "single_triangle.obj": "the surface is open",
    "empty.obj": "no cells",
    "only_degenerate.obj": "degenerate",
    "truncated.off": "unexpected end of file",
    "garbage.off": "expected",
    "garbage.obj": "garbage.obj:1: binary or unreadable data",
    "nan_coordinate.obj": "vertex 6 has a non-finite coordinate (nan)",
    "self_intersecting.obj": "the surface intersects itself",
}


# The command line maps a mesh whose cells are not all axis-aligned (vtkPolycubeMap) instead of extracting it:
# the box of quads 10 degrees off its axes is no bad input there (test_off_axis_box_is_mapped).
COMMAND_LINE = {name: text for name, text in EXPECTED.items() if name != "off_axis_10_degrees.obj"}


class BadInputs(unittest.TestCase):
    def test_every_file_is_listed(self):
        files = sorted(f for f in os.listdir(BAD) if not f.endswith(".py") and not f.endswith(".md"))
        self.assertEqual(files, sorted(EXPECTED))

    def test_python_filter_errors_and_empty_output(self):
        for name, text in EXPECTED.items():
            if name in ("empty.obj", "truncated.off", "garbage.off", "garbage.obj", "nan_coordinate.obj"):
                continue  # the reader's problem: see the command-line test
            reader = surface_reader(os.path.join(BAD, name))
            extract = vtkPolycubeExtract()
            extract.SetInputConnection(reader.GetOutputPort())
            errors = ErrorCatcher(extract)
            extract.Update()
            self.assertTrue(any(text in m for m in errors.messages), (name, errors.messages))
            self.assertEqual(extract.GetOutput(0).GetNumberOfPoints(), 0, name)
            self.assertEqual(extract.GetOutput(1).GetNumberOfPoints(), 0, name)

    def test_command_line_exit_status_and_nothing_written(self):
        for name, text in COMMAND_LINE.items():
            with tempfile.TemporaryDirectory() as tmp:
                out = os.path.join(tmp, "out")
                r = subprocess.run([CLI, os.path.join(BAD, name), "-o", out, "--no-pictures"],
                                   capture_output=True, text=True, timeout=300)
                self.assertEqual(r.returncode, 1, (name, r.stdout, r.stderr))
                self.assertIn(text, r.stderr, name)
                self.assertEqual(os.listdir(tmp), [], name)

    def test_off_axis_box_is_mapped(self):
        # Its six quads are split into triangles (a repair the report names) and become its six charts.
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            r = subprocess.run([CLI, os.path.join(BAD, "off_axis_10_degrees.obj"), "-o", out, "--no-pictures",
                                "--no-hex"], capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 0, (r.stdout, r.stderr))
            with open(os.path.join(out, "report.json")) as f:
                facts = json.load(f)["polycube_map"]
            self.assertEqual((facts["charts"], facts["corners"], facts["flipped"]), (6, 8, 0))
            self.assertEqual((facts["triangles_in"], facts["triangles_out"]), (6, 12))
            self.assertIn("input: 6 polygons of up to 4 points split into 12 triangles", facts["repairs"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
