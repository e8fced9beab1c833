"""Cross-check of the integer QP solver against SCIP (pyscipopt) and, on models of at most 200 variables,
Gurobi (gurobipy's size-limited licence). Run with the reference virtual environment's python
(scripts/setup-venv.sh).

- Small polycube-like models (tens of variables): both references prove optimality; the objectives must be
  equal (argmins may differ on ties).
- Polycube-like models with hundreds of variables: SCIP and Gurobi do not prove these within minutes (the
  continuous relaxation they branch on is weak on chains of difference rows; ours proves them in about a
  second), so within a time limit their best solution must be no better than our proven optimum and their
  bound no higher.
- Every model in POLYCUBE_MODEL_DIR (the alignment filter's LP files), when set: as for small models when
  the references prove them, else as for large ones."""
import glob
import os
import re
import subprocess
import tempfile
import unittest

from polycube_models import polycube_like_lp
from reference_solvers import gurobi, scip, scip_objective_of

SOLVE = os.environ["POLYCUBE_SOLVE"]
TOLERANCE = 1e-6  # relative; both sides are proven optimal


def ours(path):
    with tempfile.NamedTemporaryFile("r", suffix=".sol") as solution:
        out = subprocess.run([SOLVE, "--quiet", path, "--solution", solution.name], capture_output=True, text=True,
                             timeout=600)
        if out.returncode != 0:
            raise RuntimeError(out.stderr)
        fields = dict(re.findall(r"^(\w[\w ]*): (.*)$", out.stdout, re.M))
        fields["solution"] = dict((n.strip(), float(v)) for n, v in (l.split(" = ") for l in solution if " = " in l))
    return fields


def our_objective_of(path, names_values):
    """Our reading of the model: objective and feasibility of another solver's solution."""
    with tempfile.NamedTemporaryFile("w", suffix=".sol", delete=False) as f:
        f.write("".join("%s = %.17g\n" % nv for nv in names_values.items()))
    out = subprocess.run([SOLVE, path, "--evaluate", f.name], capture_output=True, text=True, timeout=600).stdout
    os.unlink(f.name)
    fields = dict(re.findall(r"^(\w[\w ]*): (.*)$", out, re.M))
    return fields.get("feasible") == "yes", float(fields["objective"])


class SolverVersusReference(unittest.TestCase):
    def compare(self, path, seconds=60, require_proof=False):
        mine = ours(path)
        for name, reference in (("SCIP", scip), ("Gurobi", gurobi)):
            answer = reference(path, seconds)
            if answer is None:
                continue  # over Gurobi's size limit
            proven, status, value = answer["proven"], answer["status"], answer["objective"]
            bound, solution = answer["bound"], answer["solution"]
            if require_proof:
                self.assertTrue(proven, "%s did not prove %s in %d s" % (name, path, seconds))
            if status == "infeasible":
                self.assertTrue(mine["status"].startswith("infeasible"), (name, path, mine))
                continue
            self.assertTrue(mine["status"].startswith("optimal (proven)"), (path, mine))
            objective = float(mine["objective"])
            tolerance = TOLERANCE * max(1.0, abs(objective))
            if value is not None and value < objective - tolerance:
                # The reference found better than our "optimum": is its solution feasible in our reading?
                feasible, ours_of_theirs = our_objective_of(path, solution)
                self.assertFalse(feasible and ours_of_theirs < objective - tolerance,
                                 "%s found a better feasible solution (%.9g < %.9g) on %s" % (name, value, objective, path))
            elif proven and value is not None and value > objective + tolerance:
                # The reference claims a worse optimum: our solution must be feasible in its own reading (by
                # SCIP, pinned) with our objective — then the reference's claim is wrong, not ours.
                feasible, pinned = scip_objective_of(path, mine["solution"])
                self.assertTrue(feasible and abs(pinned - objective) <= tolerance,
                                "%s claims %.9g optimal on %s; ours %.9g is %s there" % (
                                    name, value, path, objective, "feasible" if feasible else "infeasible"))
                print("note: %s claimed %.9g optimal on %s, but our feasible solution has %.9g" % (
                    name, value, path, objective))
            elif not proven and bound is not None:
                self.assertLessEqual(bound, objective + tolerance, "%s bound above ours on %s" % (name, path))

    def write(self, folder, seed, planes, coupling):
        path = os.path.join(folder, "model_%d_%d.lp" % (seed, planes))
        with open(path, "w") as f:
            f.write(polycube_like_lp(seed, planes_per_axis=planes, pairs=planes // 2, coupling=coupling))
        return path

    def test_small_models_are_proven_equal(self):
        with tempfile.TemporaryDirectory() as tmp:
            for seed in range(8):
                planes = (8, 12, 16, 20)[seed % 4]
                self.compare(self.write(tmp, seed, planes, planes // 2), seconds=120, require_proof=True)

    def test_large_models_have_nothing_better(self):
        with tempfile.TemporaryDirectory() as tmp:
            for seed, planes in ((101, 60), (102, 120)):
                self.compare(self.write(tmp, seed, planes, planes // 4), seconds=15)

    def test_models_written_by_the_alignment_filter(self):
        import json
        folder = os.environ.get("POLYCUBE_MODEL_DIR", "")
        files = sorted(glob.glob(os.path.join(folder, "*", "*.lp"))) if folder else []
        if not files:
            self.skipTest("no alignment models given (POLYCUBE_MODEL_DIR)")
        for path in files:
            self.compare(path, seconds=10)
            name = os.path.basename(path)[:-3]
            if ".solve" in name:
                continue  # a step's earlier solve (STEP.solve1.lp): the report has the last one's objective
            # The model the filter wrote has the objective the filter reported.
            with open(os.path.join(os.path.dirname(path), "report.json")) as f:
                steps = {str(s["step"]): s for s in json.load(f)["steps"]}
            key = {"final": "f", "quantized": "q"}.get(name, name.replace("step", ""))
            reported = steps[key]["objective"]
            self.assertAlmostEqual(float(ours(path)["objective"]), reported,
                                   delta=1e-9 * max(1.0, abs(reported)), msg=path)


if __name__ == "__main__":
    unittest.main(verbosity=2)
