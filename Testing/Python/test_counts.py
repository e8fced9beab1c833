"""Count regression over every Data polycube, through the whole chain (pipeline.run): corners, edges, faces,
genus, pairs (attracting per axis), dummies, alignments per step, patches of the input layout, of the
quantization-only result and of the optimised one, and the final objective. Compared exactly with
Testing/Data/counts.json.

Regenerate (then review `git diff Testing/Data/counts.json` before committing):
    POLYCUBE_UPDATE_BASELINES=1 scripts/test.sh -R counts
"""
import glob
import json
import os
import unittest

from polycube_testing import BASELINE_DIR, DATA_DIR
from polycubelayout import pipeline

TABLE = os.path.join(os.path.dirname(BASELINE_DIR), "counts.json")


def row_of(path):
    r = pipeline.run(path, pipeline.Parameters(), log=lambda *a: None)["report"]
    final = [s for s in r["steps"] if s["step"] == "f"]
    return {
        "corners": r["corners"], "edges": r["edges"], "faces": r["faces"], "genus": r["genus"],
        "pairs": r["pairs"], "attracting_pairs": [int(v) for v in r["attracting_pairs"]], "dummies": r["dummies"],
        "alignments_per_step": [s["alignments"] for s in r["steps"] if s["step"] not in ("f", "q")],
        "input_patches": r["input_patches"], "quantized_patches": r["quantized_patches"],
        "output_patches": r["output_patches"], "total_alignments": r["total_alignments"],
        "final_objective": float("%.9g" % final[0]["objective"]) if final else None,
        "valid": r["valid"],
    }


class CountRegression(unittest.TestCase):
    def test_counts_match_the_table(self):
        table = {os.path.basename(p): row_of(p) for p in sorted(glob.glob(os.path.join(DATA_DIR, "*.obj")))}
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
            self.assertTrue(table[name]["valid"], name)
            self.assertLessEqual(table[name]["output_patches"], table[name]["input_patches"], name)


if __name__ == "__main__":
    unittest.main(verbosity=2)
