"""Count regression over every Data polycube, through the whole chain (pipeline.run), for both methods,
compared exactly with Testing/Data/counts.json: the thesis's ("thesis": corners, edges, faces, genus, pairs
(attracting per axis), dummies, alignments per step, patches of the input layout, of the quantization-only
result and of the optimised one, and the final objective) and plane merging, the default ("planes": the
input's and the output's patches, planes merged, the distance moved and the one allowed, in % of the
diagonal); for both, the hex mesh's cells and the hex blocks of the input, (thesis) the quantized polycube
and the output (vtkHexGrid).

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


def thesis_row(path):
    thesis = pipeline.Parameters(method=pipeline.METHODS["thesis"])
    r = pipeline.run(path, thesis, log=lambda *a: None).report
    final = [s for s in r["steps"] if s["step"] == "f"]
    return {
        "corners": r["corners"], "edges": r["edges"], "faces": r["faces"], "genus": r["genus"],
        "pairs": r["pairs"], "attracting_pairs": [int(v) for v in r["attracting_pairs"]], "dummies": r["dummies"],
        "alignments_per_step": [s["alignments"] for s in r["steps"] if s["step"] not in ("f", "q")],
        "input_patches": r["input_patches"], "quantized_patches": r["quantized_patches"],
        "output_patches": r["output_patches"], "total_alignments": r["total_alignments"],
        "final_objective": float("%.9g" % final[0]["objective"]) if final else None,
        "valid": r["valid"], **hex_columns(r),
    }


def hex_columns(report):
    return {key: report[key] for key in ("hex_cells", "input_hex_blocks", "quantized_hex_blocks", "output_hex_blocks")
            if report.get(key) is not None}


def planes_row(path):
    r = pipeline.run(path, pipeline.Parameters(), log=lambda *a: None).report
    return {
        "corners": r["corners"], "genus": r["genus"], "input_patches": r["input_patches"],
        "output_patches": r["output_patches"], "planes_merged": r["total_alignments"],
        "hausdorff_percent": float("%.6g" % r["hausdorff_percent"]),
        "max_distance_percent": float("%.6g" % r["parameters"]["max_distance_percent"]), "valid": r["valid"],
        **hex_columns(r),
    }


class CountRegression(unittest.TestCase):
    def test_counts_match_the_table(self):
        files = sorted(glob.glob(os.path.join(DATA_DIR, "*.obj")))
        table = {"thesis": {os.path.basename(p): thesis_row(p) for p in files},
                 "planes": {os.path.basename(p): planes_row(p) for p in files}}
        if os.environ.get("POLYCUBE_UPDATE_BASELINES") == "1":
            with open(TABLE, "w") as out:
                json.dump(table, out, indent=1, sort_keys=True)
                out.write("\n")
            print("count table updated:", TABLE)
        with open(TABLE) as f:
            expected = json.load(f)
        for method in ("thesis", "planes"):
            self.assertEqual(sorted(table[method]), sorted(expected[method]), "Data files and table rows differ")
            for name, row in sorted(table[method].items()):
                self.assertEqual(row, expected[method][name], (method, name))
                self.assertTrue(row["valid"], name)
                self.assertLessEqual(row["output_patches"], row["input_patches"], name)
        for name, row in table["planes"].items():
            self.assertLessEqual(row["hausdorff_percent"], row["max_distance_percent"], name)


if __name__ == "__main__":
    unittest.main(verbosity=2)
