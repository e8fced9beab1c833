"""polycube-layout batch: models run as single runs would, a broken one recorded without stopping the others,
limits, resume after an interruption, names, usage errors, and the Dask path on a real LocalCluster."""
import csv
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import unittest

from polycube_testing import MESH_DIR, data

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI = os.path.join(ROOT, "polycube-layout")
BUILD = os.environ.get("BUILD_DIR", os.path.join(ROOT, "build"))
VENV_PYTHON = os.path.join(BUILD, "venv", "bin", "python")
OPTIONS = ["--no-pictures", "--max-distance-percent", "3"]
# Generated per run (times), or naming the output folder: everything else of a result is the same bit for bit.
TIMING_KEYS = ("total_time_s", "timings_s", "time_s")
TIMING_ARRAY = re.compile(rb'<DataArray[^>]*Name="[A-Za-z]*Seconds".*?</DataArray>', re.S)  # field data's times


def batch(*args, timeout=600):
    return subprocess.run([CLI, "batch"] + list(args), capture_output=True, text=True, timeout=timeout)


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMING_KEYS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def read(path, mode="r"):
    with open(path, mode) as f:
        return f.read()


def result_bytes(path):
    """A result file's bytes, the run's times (field data arrays *Seconds of a VTK XML file) left out."""
    return TIMING_ARRAY.sub(b"", read(path, "rb"))


def summary_rows(folder):
    with open(os.path.join(folder, "summary.csv"), newline="") as f:
        return {row["name"]: row for row in csv.DictReader(f)}


def write_broken_obj(path):
    with open(path, "w") as f:
        f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")  # a face naming a vertex that is not there


class BatchTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.broken = os.path.join(self.tmp.name, "broken.obj")
        write_broken_obj(self.broken)
        self.models = [data("l_prism.obj"), data("stairs.obj"), os.path.join(MESH_DIR, "handle.off"), self.broken]

    def test_each_model_as_its_single_run_and_the_broken_one_recorded(self):
        out = os.path.join(self.tmp.name, "batch")
        r = batch(*self.models, "-o", out, "--workers", "2", *OPTIONS)
        self.assertEqual(r.returncode, 1, r.stderr)  # one model failed: the batch says so in its status
        rows = summary_rows(out)
        self.assertEqual(sorted(rows), ["broken", "handle", "l_prism", "stairs"])
        self.assertEqual(rows["broken"]["status"], "failed")
        self.assertIn("broken.obj", rows["broken"]["error"])
        self.assertIn("vertex", rows["broken"]["error"])
        # its record and log, nothing half-written
        self.assertEqual(sorted(os.listdir(os.path.join(out, "broken"))), ["batch.json", "batch.log"])
        self.assertEqual(rows["handle"]["charts"], "11")  # mapped: its charts and the layout on the mesh
        self.assertTrue(rows["handle"]["triangles"] and rows["handle"]["patches_on_mesh"])
        for name in ("l_prism", "stairs", "handle"):
            self.assertEqual(rows[name]["status"], "ok", rows[name]["error"])
            self.assertTrue(float(rows[name]["peak_memory_mb"]) > 0 and float(rows[name]["time_s"]) > 0)
        for name in ("summary.md", "summary.png"):
            self.assertTrue(os.path.getsize(os.path.join(out, name)) > 0)
        self.assertIn("| broken | failed |", read(os.path.join(out, "summary.md")))
        self.assertTrue(read(os.path.join(out, "summary.png"), "rb").startswith(b"\x89PNG"))

        for path, name in zip(self.models[:3], ("l_prism", "stairs", "handle")):
            single = os.path.join(self.tmp.name, "single-" + name)
            done = subprocess.run([CLI, path, "-o", single, "-q"] + OPTIONS, capture_output=True, text=True,
                                  timeout=600)
            self.assertEqual(done.returncode, 0, done.stderr)
            mine, theirs = (json.loads(read(os.path.join(folder, "report.json"))) for folder in (out + "/" + name,
                                                                                                 single))
            self.assertEqual(without_timings(mine), without_timings(theirs), name)
            results = sorted(f for f in os.listdir(single) if f.endswith((".obj", ".vtp", ".vtu", ".mesh")))
            self.assertIn("quadmesh.obj", results)
            for result in results:
                self.assertEqual(result_bytes(os.path.join(out, name, result)),
                                 result_bytes(os.path.join(single, result)), "%s/%s" % (name, result))

    def test_limits_stop_one_model_and_not_the_others(self):
        out = os.path.join(self.tmp.name, "limits")
        # The cube runs in a fraction of a second (a few under a loaded CI); CGAL's bunny takes about 20 s to map.
        r = batch(data("cube.obj"), os.path.join(MESH_DIR, "bunny00.off"), "-o", out, "--model-time-limit", "4",
                  "--no-pictures")
        self.assertEqual(r.returncode, 1, r.stderr)
        rows = summary_rows(out)
        self.assertEqual(rows["cube"]["status"], "ok", rows["cube"]["error"])
        self.assertEqual(rows["bunny00"]["status"], "timeout")
        self.assertLess(float(rows["bunny00"]["time_s"]), 10.0)  # stopped, not waited for
        self.assertEqual(no_process_under(out), [])

        out = os.path.join(self.tmp.name, "memory")
        r = batch(data("cube.obj"), "-o", out, "--model-memory-limit", "40", "--no-pictures")
        self.assertEqual(r.returncode, 1)
        row = summary_rows(out)["cube"]
        self.assertEqual(row["status"], "memory", row["error"])
        self.assertIn("memory cap of 40 MB", row["error"])

    def test_an_interrupted_batch_is_continued_by_the_same_command(self):
        out = os.path.join(self.tmp.name, "resume")
        command = [sys.executable, "-m", "polycubelayout.cli", "batch", data("cube.obj"), data("bunny_polycube.obj"),
                   data("l_prism.obj"), "-o", out, "--workers", "1", "--no-pictures"]
        env = dict(os.environ, DISPLAY=os.environ.get("DISPLAY", ":0"))
        first = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                 start_new_session=True, env=env)
        cube_record = os.path.join(out, "cube", "batch.json")
        deadline = time.monotonic() + 120
        while not os.path.exists(cube_record) and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)  # bunny_polycube (3-4 s) is running now
        os.killpg(first.pid, signal.SIGINT)
        _, stderr = first.communicate(timeout=60)
        self.assertEqual(first.returncode, 130, stderr)
        self.assertIn("interrupted", stderr)
        self.assertTrue(os.path.exists(cube_record))
        self.assertFalse(os.path.exists(os.path.join(out, "bunny_polycube")))  # no half result in place
        self.assertEqual(no_process_under(out), [])  # the running model stopped with the batch
        cube_written = os.stat(cube_record).st_mtime_ns

        again = subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn("1 with a complete result already (skipped), 2 to run", again.stdout)
        self.assertEqual(os.stat(cube_record).st_mtime_ns, cube_written)
        self.assertEqual({row["status"] for row in summary_rows(out).values()}, {"ok"})
        self.assertFalse(os.path.exists(os.path.join(out, ".running")))

        third = subprocess.run(command, capture_output=True, text=True, timeout=600, env=env)
        self.assertIn("3 with a complete result already (skipped), 0 to run", third.stdout)
        changed = subprocess.run(command + ["--max-distance-percent", "4"], capture_output=True, text=True,
                                 timeout=600, env=env)
        self.assertIn("0 with a complete result already (skipped), 3 to run", changed.stdout)  # other options

    def test_names_lists_and_usage_errors(self):
        twin_folder = os.path.join(self.tmp.name, "other")
        os.makedirs(twin_folder)
        twin = os.path.join(twin_folder, "cube.obj")
        with open(twin, "w") as f:
            f.write(read(data("cube.obj")))
        listing = os.path.join(self.tmp.name, "models.txt")
        with open(listing, "w") as f:
            f.write("# two cubes and a folder's model\nother/cube.obj\n%s\n" % data("cube.obj"))
        out = os.path.join(self.tmp.name, "names")
        r = batch(listing, twin_folder, "-o", out, "--no-pictures", "--no-hex")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sorted(summary_rows(out)), ["cube", "cube-2"])  # the folder's cube is the listed one

        for args, message in (
                ([data("cube.obj")], "required: -o"),
                (["-o", out], "required: INPUT"),
                ([os.path.join(self.tmp.name, "nowhere"), "-o", out], "no such file or folder"),
                ([data("cube.obj"), "-o", listing], "is a file"),
                ([data("cube.obj"), "-o", out, "--alpha", "2"], "the thesis method's"),
                ([data("cube.obj"), "-o", out, "--original", data("cube.obj")], "unrecognized arguments"),
                ([data("cube.obj"), "-o", out, "--workers", "0"], "must be at least 1"),
                ([data("cube.obj"), "-o", out, "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"],
                 "not allowed with"),
                ([self.tmp.name + "/empty", "-o", out], "holds no surface file")):
            if "empty" in args[0]:
                os.makedirs(args[0], exist_ok=True)
            r = batch(*args)
            self.assertIn(r.returncode, (1, 2), args)
            self.assertIn(message, r.stderr, args)

        foreign = os.path.join(self.tmp.name, "foreign")
        os.makedirs(os.path.join(foreign, "cube"))
        with open(os.path.join(foreign, "cube", "notes.txt"), "w") as f:
            f.write("mine")
        r = batch(data("cube.obj"), "-o", foreign)
        self.assertEqual(r.returncode, 1)
        self.assertIn("holds no batch result", r.stderr)
        self.assertEqual(os.listdir(os.path.join(foreign, "cube")), ["notes.txt"])

    def test_the_dask_path_on_a_local_cluster(self):
        cluster = subprocess.Popen([VENV_PYTHON, os.path.join(os.path.dirname(__file__), "dask_local_cluster.py")],
                                   stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
        self.addCleanup(cluster.wait, 60)
        self.addCleanup(cluster.stdin.close)
        address = cluster.stdout.readline().strip()
        self.assertTrue(address.startswith("tcp://127.0.0.1:"), address)
        out = os.path.join(self.tmp.name, "dask")
        r = batch(data("l_prism.obj"), self.broken, "-o", out, "--scheduler", address, *OPTIONS)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("on the Dask cluster at " + address, r.stdout)
        rows = summary_rows(out)
        self.assertEqual((rows["l_prism"]["status"], rows["broken"]["status"]), ("ok", "failed"))
        local = os.path.join(self.tmp.name, "local")
        self.assertEqual(batch(data("l_prism.obj"), "-o", local, *OPTIONS).returncode, 0)
        for result in ("quadmesh.obj", "optimized_polycube.obj"):
            self.assertEqual(read(os.path.join(out, "l_prism", result), "rb"),
                             read(os.path.join(local, "l_prism", result), "rb"))

        r = batch(data("l_prism.obj"), "-o", os.path.join(self.tmp.name, "nowhere"), "--scheduler",
                  "tcp://127.0.0.1:9", timeout=120)
        self.assertEqual(r.returncode, 1)
        self.assertIn("cannot reach the Dask scheduler at tcp://127.0.0.1:9", r.stderr)


def no_process_under(folder):
    """Processes whose command line names `folder` (a model still running after its batch stopped)."""
    found = subprocess.run(["pgrep", "-af", folder], capture_output=True, text=True).stdout.splitlines()
    return [line for line in found if "pgrep" not in line]


if __name__ == "__main__":
    unittest.main()
