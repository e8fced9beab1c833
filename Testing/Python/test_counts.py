"""Count regression over every Data polycube: corners, edges, faces, genus, and the input's quad layout
(CornerPlanes: patches, singular vertices). Compared exactly with Testing/Data/counts.json.

Regenerate (then review `git diff Testing/Data/counts.json` before committing):
    POLYCUBE_UPDATE_BASELINES=1 scripts/test.sh -R counts
"""
import glob
import json
import os
import unittest

from polycube_testing import BASELINE_DIR, DATA_DIR
from polycubelayout import vtkPolycubeExtract, vtkQuadGrid
from polycubelayout.io import surface_reader

TABLE = os.path.join(os.path.dirname(BASELINE_DIR), "counts.json")


def counts_of(path):
    extract = vtkPolycubeExtract()
    reader = surface_reader(path)  # keep the reader alive
    extract.SetInputConnection(reader.GetOutputPort())
    quads = vtkQuadGrid()
    quads.SetGridModeToCornerPlanes()
    quads.SetInputConnection(extract.GetOutputPort(0))
    quads.Update()
    s = extract.GetOutput(0)
    q = quads.GetOutput(0).GetFieldData()
    return {
        "corners": s.GetNumberOfPoints(),
        "edges": s.GetNumberOfLines(),
        "faces": s.GetFieldData().GetArray("FaceLabels").GetNumberOfTuples(),
        "genus": s.GetFieldData().GetArray("Genus").GetValue(0),
        "input_patches": q.GetArray("NumberOfPatches").GetValue(0),
        "input_singular": q.GetArray("NumberOfSingularVertices").GetValue(0),
        "input_non_rectangular": q.GetArray("NonRectangularPatches").GetValue(0),
    }


def compute_table():
    return {os.path.basename(p): counts_of(p) for p in sorted(glob.glob(os.path.join(DATA_DIR, "*.obj")))}


class CountRegression(unittest.TestCase):
    def test_counts_match_the_table(self):
        table = compute_table()
        if os.environ.get("POLYCUBE_UPDATE_BASELINES") == "1":
            with open(TABLE, "w") as out:
                json.dump(table, out, indent=1, sort_keys=True)
                out.write("\n")
            print("count table updated:", TABLE)
        with open(TABLE) as f:
            expected = json.load(f)
        self.assertEqual(sorted(table), sorted(expected), "Data files and table rows differ")
        for name in sorted(table):
            self.assertEqual(table[name], expected[name], name)
        for name, row in table.items():
            self.assertEqual(row["input_non_rectangular"], 0, name)


if __name__ == "__main__":
    unittest.main(verbosity=2)
