"""The command line: outputs with their fixed names, exit status, and nothing half-written on failure."""
import json
import os
import subprocess
import tempfile
import unittest

from polycube_testing import MESH_DIR, data

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI = os.path.join(ROOT, "polycube-layout")


SOLVE = os.path.join(os.environ.get("BUILD_DIR", os.path.join(ROOT, "build")), "bin", "polycube-solve")


def run(*args):
    return subprocess.run([CLI] + list(args), capture_output=True, text=True, timeout=600)


def solve_saved(model):
    """polycube-solve on a model saved by --save-models (MODEL.lp) with its start (MODEL.start)."""
    return subprocess.run([SOLVE, model + ".lp", "--start", model + ".start", "--quiet"], capture_output=True,
                          text=True, timeout=60)


def write_torus(path, major=1.5, minor=1.0, n=24, m=12):
    """A closed torus of triangles (genus 1) as OBJ; its hole (radius major - minor) is narrow."""
    import math
    with open(path, "w") as f:
        for i in range(n):
            for j in range(m):
                u, v = 2 * math.pi * i / n, 2 * math.pi * j / m
                f.write("v %.9g %.9g %.9g\n" % ((major + minor * math.cos(v)) * math.cos(u),
                                                 (major + minor * math.cos(v)) * math.sin(u), minor * math.sin(v)))
        for i in range(n):
            for j in range(m):
                a, b = i * m + j + 1, ((i + 1) % n) * m + j + 1
                c, d = ((i + 1) % n) * m + (j + 1) % m + 1, i * m + (j + 1) % m + 1
                f.write("f %d %d %d\nf %d %d %d\n" % (a, b, c, a, c, d))


class CommandLineTest(unittest.TestCase):
    def test_help(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        self.assertIn("--grid-resolution", r.stdout)
        self.assertIn("plane merging", r.stdout.split("positional")[0])  # the default method comes first
        self.assertIn("(thesis) weight of E_shape", " ".join(r.stdout.split()))
        for name in ("hexmesh.mesh", "hexmesh.vtu", "after_hex.png", "report.md"):
            self.assertIn(name, r.stdout)

    def test_a_step_solved_twice_keeps_both_models(self):
        # handle_polycube's step 1 is solved again after guarding corners its first solution collapsed.
        with tempfile.TemporaryDirectory() as tmp:
            out, models = os.path.join(tmp, "result"), os.path.join(tmp, "models")
            os.makedirs(models)
            stale = os.path.join(models, "step2.solve1.lp")  # an earlier run's, into the same folder
            with open(stale, "w") as f:
                f.write("Minimize\n obj: x\nEnd\n")
            r = run(data("handle_polycube.obj"), "-o", out, "--method", "thesis", "--save-models", models,
                    "--no-pictures", "--no-hex", "-q")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(out, "report.json")) as f:
                solves = {s["step"]: s["solves"] for s in json.load(f)["steps"]}
            self.assertEqual(solves[1], 2)
            self.assertEqual(solves[2], 1)
            self.assertFalse(os.path.exists(stale))
            names = sorted(os.listdir(models))
            self.assertIn("step1.solve1.lp", names)
            self.assertIn("step1.solve1.start", names)
            self.assertNotIn("step1.solve2.lp", names)
            self.assertFalse(any(n.startswith("final_start") or (".solve" in n and not n.startswith("step1."))
                                 for n in names), names)
            with open(os.path.join(models, "step1.solve1.lp")) as f:
                first = f.read()
            with open(os.path.join(models, "step1.lp")) as f:
                last = f.read()
            self.assertNotIn("guard_", first)  # the first solve, before any guard
            self.assertIn("guard_", last)
            r = solve_saved(os.path.join(models, "step1.solve1"))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("status: optimal (proven)", r.stdout)
            self.assertIn("start: used", r.stdout)

    def test_runs_and_writes_report(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "result")
            models = os.path.join(tmp, "models")
            r = run(data("tower_misaligned.obj"), "-o", out, "--method", "thesis", "--grid-spacing", "0.2",
                    "--save-models", models)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("step 1: 2 alignments", r.stdout)  # one line per step, as it runs
            for name in ("optimized_polycube.obj", "quadmesh.obj", "report.json", "report.md", "before.png",
                         "after.png", "optimized_polycube.vtp", "quadmesh.vtp", "first_step_pairs_dummies.vtp",
                         "first_step_voronoi.vtp", "hexmesh.vtu", "hexmesh.mesh", "hex_blocks.vtu",
                         "hex_singular_edges.vtp", "after_hex.png"):
                self.assertTrue(os.path.getsize(os.path.join(out, name)) > 0, name)
            with open(os.path.join(out, "report.json")) as f:
                report = json.load(f)
            for key in ("input", "parameters", "steps", "corners", "input_patches", "quantized_patches",
                        "output_patches", "reduction_percent", "total_alignments", "total_time_s", "valid",
                        "optimized_patches", "output_source"):
                self.assertIn(key, report)
            self.assertEqual(report["output_source"], "optimized")  # the steps beat quantization (24 -> 18)
            self.assertEqual(report["optimized_patches"], 18)
            for key in ("alpha", "beta", "grid_spacing", "max_iterations"):
                self.assertIn(key, report["parameters"])
            for step in report["steps"]:
                for key in ("step", "alpha", "beta", "alignments", "objective", "status", "gap", "nodes", "time_s",
                            "wall_s", "solves"):
                    self.assertIn(key, step)
                # Wall-clock: a thesis step takes some time and no more than the whole run.
                self.assertGreater(step["wall_s"], 0.0)
                self.assertLessEqual(step["wall_s"], report["total_time_s"])
            self.assertEqual(report["corners"], 16)
            # Each saved model with its start: polycube-solve repeats the filter's solve.
            step1 = os.path.join(models, "step1")
            r = solve_saved(step1)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("start: used", r.stdout)
            objective = float(r.stdout.split("objective: ")[1].split()[0])
            self.assertAlmostEqual(objective, report["steps"][0]["objective"], places=9)
            # Either branching rule proves the same optimum; a rule that does not exist is a usage error.
            r = subprocess.run([SOLVE, step1 + ".lp", "--branching", "pseudocost", "--quiet"], capture_output=True,
                               text=True, timeout=60)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("status: optimal (proven)", r.stdout)
            self.assertIn("strong branchings: 0\n", r.stdout)
            self.assertAlmostEqual(float(r.stdout.split("objective: ")[1].split()[0]), objective, places=9)
            r = subprocess.run([SOLVE, step1 + ".lp", "--branching", "best"], capture_output=True, text=True, timeout=60)
            self.assertEqual(r.returncode, 2)
            self.assertIn("--branching reliability|pseudocost", r.stderr)
            # A number that is not one, or out of range, is a usage error, never a silent 0.
            for option, value, message in (("--node-limit", "abc", "an integer in [1,"), ("--node-limit", "0", "got '0'"),
                                           ("--time-limit", "-1", "a number in [0,"), ("--time-limit", "1s", "got '1s'"),
                                           ("--cut-rounds", "2.5", "an integer in [0, 1000]")):
                r = subprocess.run([SOLVE, step1 + ".lp", option, value], capture_output=True, text=True, timeout=60)
                self.assertEqual(r.returncode, 2, (option, value))
                self.assertIn("polycube-solve: %s takes %s" % (option, message) if "in [" in message else message,
                              r.stderr, (option, value))
            self.assertEqual(report["input_patches"], 24)
            self.assertEqual(report["output_patches"], 18)
            self.assertEqual(report["total_alignments"], 2)
            self.assertAlmostEqual(report["reduction_percent"], 25.0)
            # The volume: the column and its two steps are 6 blocks; aligned, the steps are one slab (4).
            self.assertEqual((report["input_hex_blocks"], report["quantized_hex_blocks"], report["output_hex_blocks"]),
                             (6, 6, 4))
            self.assertGreater(report["hex_cells"], 0)
            with open(os.path.join(out, "hexmesh.mesh")) as f:
                text = f.read().split()
            self.assertEqual(int(text[text.index("Hexahedra") + 1]), report["hex_cells"])
            with open(os.path.join(out, "report.md")) as f:
                self.assertIn("6 in the input, 6 in the quantized polycube, 4 in the output", f.read())
            self.assertTrue(report["valid"])
            self.assertEqual(sorted(os.listdir(models)), ["final.lp", "final.start", "quantized.lp", "quantized.start",
                                                          "step1.lp", "step1.start", "step2.lp", "step2.start"])
            with open(os.path.join(out, "quadmesh.obj")) as f:
                groups = [l for l in f if l.startswith("g ")]
            self.assertEqual(len(groups), 18)  # one group per patch
            self.assertEqual([n for n in os.listdir(tmp) if n.startswith(".polycube-layout-")], [])

    def test_default_method_reports_its_distance(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "result")
            r = run(data("tower_misaligned.obj"), "-o", out, "--no-pictures")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("window", r.stdout)  # one line per search stage, as it runs
            with open(os.path.join(out, "report.json")) as f:
                report = json.load(f)
            self.assertEqual(report["method"], "planes")
            self.assertEqual((report["input_patches"], report["output_patches"]), (24, 18))  # the steps align
            self.assertAlmostEqual(report["parameters"]["max_distance_percent"], 2.0)
            self.assertGreater(report["hausdorff"], 0)
            self.assertLessEqual(report["hausdorff"], report["parameters"]["max_distance"])
            self.assertAlmostEqual(report["hausdorff_percent"], 100 * report["hausdorff"] / report["diagonal"], 6)
            with open(os.path.join(out, "report.md")) as f:
                self.assertIn("plane merging", f.read())
            self.assertEqual((report["input_hex_blocks"], report["output_hex_blocks"]), (6, 4))
            self.assertIsNone(report["quantized_hex_blocks"])  # no quantization with plane merging
            r = run(data("tower_misaligned.obj"), "-o", os.path.join(tmp, "no_hex"), "--no-pictures", "--no-hex")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertFalse(any(n.startswith("hex") for n in os.listdir(os.path.join(tmp, "no_hex"))))
            with open(os.path.join(tmp, "no_hex", "report.json")) as f:
                self.assertNotIn("hex_cells", json.load(f))
            # A distance in world units; 0 keeps the input's own layout.
            r = run(data("tower_misaligned.obj"), "-o", out, "--no-pictures", "--max-distance", "0")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(out, "report.json")) as f:
                report = json.load(f)
            self.assertEqual((report["output_patches"], report["hausdorff"]), (24, 0.0))

    def test_distance_usage_errors(self):
        for args in (["--max-distance", "-1"], ["--max-distance", "nan"], ["--max-distance-percent", "inf"],
                     ["--max-distance", "abc"], ["--max-distance", "1", "--max-distance-percent", "1"],
                     ["--method", "thesis", "--max-distance", "1"]):
            r = run(data("cube.obj"), "-o", "unused", *args)
            self.assertEqual(r.returncode, 2, (args, r.stderr))
            self.assertIn("max-distance", r.stderr, args)

    def test_layout_on_the_original_model(self):
        polycube, model = data(os.path.join("maps", "fandisk_polycube.obj")), data(os.path.join("maps", "fandisk_model.obj"))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "result")
            r = run(polycube, "-o", out, "--original", model, "--no-pictures")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("on the original:", r.stdout)
            for name in ("quadmesh_on_original.obj", "quadmesh_on_original.vtp", "separatrices_on_original.vtp"):
                self.assertTrue(os.path.getsize(os.path.join(out, name)) > 0, name)
            with open(os.path.join(out, "report.json")) as f:
                report = json.load(f)
            self.assertEqual(report["original"], os.path.abspath(model))
            self.assertEqual(report["original_patches"], report["output_patches"])
            self.assertEqual(report["original_unlocated_points"], 0)
            with open(os.path.join(out, "quadmesh_on_original.obj")) as f:
                self.assertEqual(len([l for l in f if l.startswith("g ")]), report["output_patches"])
            # A model of another connectivity: a clear error before any optimisation, nothing written.
            wrong = os.path.join(tmp, "wrong")
            r = run(polycube, "-o", wrong, "--original", data("cube.obj"), "--no-pictures")
            self.assertEqual(r.returncode, 1)
            self.assertIn("the model has 8 points and 12 cells, the polycube 1114 and 2224", r.stderr)
            self.assertFalse(os.path.exists(wrong))
        r = run(polycube, "-o", "unused", "--original", model, "--count-only")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--original", r.stderr)

    def test_a_huge_input_layout_is_counted_not_meshed(self):
        # Above INPUT_QUAD_MESH_PATCH_LIMIT input patches the input's quad mesh is not built (a jittered
        # 10,000-corner input has 22 M quads); here the limit is lowered to see it on a small model.
        from polycubelayout import outputs, pipeline
        limit = pipeline.INPUT_QUAD_MESH_PATCH_LIMIT
        pipeline.INPUT_QUAD_MESH_PATCH_LIMIT = 10
        try:
            logged = []
            result = pipeline.run(data("tower_misaligned.obj"), pipeline.Parameters(hex=False), log=logged.append)
        finally:
            pipeline.INPUT_QUAD_MESH_PATCH_LIMIT = limit
        self.assertEqual(result.report["input_patches"], 24)  # still counted
        self.assertEqual(result.input_quadmesh.GetNumberOfCells(), 0)
        self.assertTrue(any("its quad mesh is not built above 10 patches" in line for line in logged), logged)
        with tempfile.TemporaryDirectory() as tmp:
            outputs.write_outputs(result, tmp, pictures=False)
            self.assertNotIn("input_quadmesh.vtp", os.listdir(tmp))
            self.assertIn("input_separatrices.vtp", os.listdir(tmp))

    def test_an_ordinary_mesh_is_mapped_and_gets_the_layout_on_itself(self):
        # CGAL's handle mesh: the polycube map, the chain on its polycube, the layout carried onto the mesh.
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            r = run(os.path.join(MESH_DIR, "handle.off"), "-o", out, "--no-pictures", "--no-hex")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("polycube map: 2326 cells, not a polycube: mapping it", r.stdout)
            self.assertIn("0 flipped, deformed from the mesh; distortion area", r.stdout)
            with open(os.path.join(out, "report.json")) as f:
                report = json.load(f)
            mapped = report["polycube_map"]
            for key in ("charts", "corners", "repairs", "flipped", "area_distortion", "angle_distortion",
                        "triangles_in", "triangles_out", "time_s"):
                self.assertIn(key, mapped)
            self.assertEqual((mapped["flipped"], mapped["triangles_in"]), (0, 2326))
            self.assertGreaterEqual(mapped["area_distortion"]["max"], mapped["area_distortion"]["mean"])
            self.assertEqual(report["original_patches"], report["output_patches"])
            self.assertEqual(report["original_unlocated_points"], 0)
            self.assertEqual(report["faces"], mapped["charts"])
            for name in ("polycube.obj", "original.obj", "quadmesh_on_original.obj", "quadmesh_on_original.vtp",
                         "separatrices_on_original.vtp"):
                self.assertGreater(os.path.getsize(os.path.join(out, name)), 0, name)
            with open(os.path.join(out, "polycube.obj")) as f:
                polycube_vertices = sum(1 for line in f if line.startswith("v "))
            with open(os.path.join(out, "original.obj")) as f:
                self.assertEqual(sum(1 for line in f if line.startswith("v ")), polycube_vertices)
            with open(os.path.join(out, "report.md")) as f:
                self.assertIn("mapped to a polycube", f.read())
            # --original names the model of a polycube: with a mesh as INPUT it is a mistake, said so.
            r = run(os.path.join(MESH_DIR, "handle.off"), "-o", os.path.join(tmp, "o"), "--original",
                    os.path.join(MESH_DIR, "handle.off"), "--no-pictures")
            self.assertEqual(r.returncode, 1)
            self.assertIn("is not a polycube", r.stderr)

    def test_the_hex_mesh_of_the_model(self):
        # A polycube map made elsewhere (Data/maps: a smooth warp of the polycube as the model): the output's
        # hex mesh carried into the model, with its files, picture, report keys and log line; --no-hex none.
        polycube, model = (data(os.path.join("maps", "eight_%s.obj" % kind)) for kind in ("polycube", "model"))
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            r = run(polycube, "--original", model, "-o", out, "--hex-resolution", "24")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("hex on the original: carrying", r.stdout)
            with open(os.path.join(out, "report.json")) as f:
                report = json.load(f)
            self.assertEqual(report["original_hex_inverted"], 0)
            self.assertGreater(report["original_hex_min_scaled_jacobian"], 0.0)
            self.assertGreaterEqual(report["original_hex_mean_scaled_jacobian"],
                                    report["original_hex_min_scaled_jacobian"])
            self.assertEqual(report["original_hex_blocks"], report["output_hex_blocks"])
            hexes = report["original_hex"]
            self.assertIsNone(hexes["error"])
            self.assertEqual(report["original_hex_cells"], report["hex_cells"] + hexes["padding_hexahedra"])
            self.assertGreater(report["original_hex_min_scaled_jacobian"], hexes["harmonic"]["min_scaled_jacobian"])
            self.assertAlmostEqual(hexes["hex_volume"] / hexes["model_volume"], 1.0, delta=0.02)
            for name in ("hexmesh_on_original.vtu", "hexmesh_on_original.mesh", "after_hex_original.png"):
                self.assertGreater(os.path.getsize(os.path.join(out, name)), 0, name)
            with open(os.path.join(out, "hexmesh_on_original.mesh")) as f:
                text = f.read().split()
            self.assertEqual(int(text[text.index("Hexahedra") + 1]), report["original_hex_cells"])
            with open(os.path.join(out, "report.md")) as f:
                self.assertIn("Hex mesh of the model (`hexmesh_on_original.vtu`", f.read())
            # A coarser mesh at --hex-resolution 12, and none with --no-hex.
            r = run(polycube, "--original", model, "-o", os.path.join(tmp, "coarse"), "--hex-resolution", "12",
                    "--no-pictures", "--no-padding")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(tmp, "coarse", "report.json")) as f:
                coarse = json.load(f)
            self.assertLess(coarse["hex_cells"], report["hex_cells"])
            self.assertEqual(coarse["original_hex"]["padding_hexahedra"], 0)
            self.assertEqual(coarse["original_hex_cells"], coarse["hex_cells"])
            r = run(polycube, "--original", model, "-o", os.path.join(tmp, "none"), "--no-pictures", "--no-hex")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertFalse(any(n.startswith("hexmesh") for n in os.listdir(os.path.join(tmp, "none"))))
            r = run(polycube, "-o", os.path.join(tmp, "bad"), "--hex-resolution", "-3")
            self.assertEqual(r.returncode, 2)
            self.assertIn("--hex-resolution must be >= 0", r.stderr)

    def test_count_only(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            r = run(data("two_block_tower.obj"), "--count-only", "-o", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("input layout: 34 patches, 16 singular vertices, 16 corners", r.stdout)
            with open(os.path.join(out, "report.json")) as f:
                report = json.load(f)
            self.assertEqual((report["patches"], report["singular_vertices"], report["corners"]), (34, 16, 16))
            self.assertEqual(sorted(os.listdir(out)),
                             ["input_separatrices.vtp", "input_structure.vtp", "report.json", "report.md"])

    def test_voxelize_an_ordinary_mesh(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            mesh = os.path.join(MESH_DIR, "fandisk.off")
            # A mesh the polycube map cannot do (a tetrahedron: no labeling of four triangles is a
            # polycube's): the map's reason, and the other way in.
            tetrahedron = os.path.join(tmp, "tetrahedron.obj")
            with open(tetrahedron, "w") as f:
                f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
            r = run(tetrahedron, "-o", out, "--no-pictures")
            self.assertEqual(r.returncode, 1)
            self.assertIn("PolycubeMap: no polycube map: the charts cannot be made a polycube's", r.stderr)
            self.assertIn("--voxelize N makes a polycube of any closed mesh instead", r.stderr)
            self.assertFalse(os.path.exists(out))
            r = run(mesh, "--voxelize", "8", "--plane-jitter", "0.2", "--seed", "3", "--count-only", "-o", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("voxelize: 8 voxels along the longest side, plane jitter 0.2 (seed 3)", r.stdout)
            with open(os.path.join(out, "report.json")) as f:
                self.assertGreater(json.load(f)["patches"], 6)
            # The report is about the user's mesh: voxelized, with N, and the distances from the mesh.
            r = run(mesh, "--voxelize", "8", "-o", out, "--no-pictures", "--no-hex")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("voxelized: the voxel polycube is", r.stdout)
            with open(os.path.join(out, "report.json")) as f:
                report = json.load(f)
            voxel = report["voxelized"]
            self.assertEqual((voxel["resolution"], voxel["mesh_genus"], voxel["polycube_genus"]), (8, 0, 0))
            self.assertGreater(voxel["distance_percent"], 1.0)  # a staircase of 8 voxels is far from the fandisk
            self.assertGreaterEqual(report["distance_from_mesh_percent"], 0.5 * voxel["distance_percent"])
            with open(os.path.join(out, "report.md")) as f:
                text = f.read()
            self.assertIn("voxelized (`--voxelize 8`", text)
            self.assertIn("The output is", text)
            # A lattice too coarse for the shape's hole: the genus changes, and the run says so.
            torus = os.path.join(tmp, "torus.obj")
            write_torus(torus)
            r = run(torus, "--voxelize", "4", "--count-only", "-o", os.path.join(tmp, "torus"))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("the voxel polycube has genus 0, the mesh genus 1", r.stdout)
            with open(os.path.join(tmp, "torus", "report.json")) as f:
                voxel = json.load(f)["voxelized"]
            self.assertEqual((voxel["mesh_genus"], voxel["polycube_genus"]), (1, 0))
            r = run(mesh, "--voxelize", "8", "--plane-jitter", "0.6", "-o", os.path.join(tmp, "bad"))
            self.assertEqual(r.returncode, 1)
            self.assertIn("PlaneJitter (voxels) must be in [0, 0.5)", r.stderr)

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
            r = run(data("cube.obj"), "--method", "thesis", "--alpha", "-1", "-o", out)
            self.assertEqual(r.returncode, 1)
            self.assertIn("Alpha must be in", r.stderr)
            self.assertFalse(os.path.exists(out))
            r = run(tmp, "-o", out)  # a folder as the input
            self.assertEqual(r.returncode, 1)
            self.assertIn("is a folder, not a surface file", r.stderr)
            self.assertFalse(os.path.exists(out))

    def test_usage_mistakes_are_found_before_any_work(self):
        # Each mistake of the command: its message and exit status 2, nothing written, no traceback, and no
        # stage run (the input is the bunny: a run would print "input:" and take seconds).
        with tempfile.TemporaryDirectory() as tmp:
            a_file = os.path.join(tmp, "a_file")
            with open(a_file, "w") as f:
                f.write("not a folder\n")
            cases = [
                (["-o", a_file], "is a file; the output is a folder"),
                (["-o", "/proc/polycube-layout-out"], "cannot write there"),
                (["-o", os.path.join(a_file, "below")], "cannot write there"),
                (["--alpha", "5"], "--alpha is the thesis method's (--method thesis)"),
                (["--beta", "2", "--max-iterations", "3"], "--beta, --max-iterations are the thesis method's"),
                (["--keep-optimized"], "--keep-optimized is the thesis method's"),
                (["--save-models", os.path.join(tmp, "models")], "--save-models is the thesis method's"),
                (["--method", "thesis", "--save-models", a_file], "--save-models %s: is a file" % a_file),
            ]
            for args, message in cases:
                r = run(data("bunny_polycube.obj"), *(args if "-o" in args else args + ["-o", os.path.join(tmp, "o")]))
                self.assertEqual(r.returncode, 2, (args, r.stderr))
                self.assertIn(message, r.stderr, args)
                self.assertNotIn("Traceback", r.stderr, args)
                self.assertNotIn("input:", r.stdout, args)
            self.assertEqual(sorted(os.listdir(tmp)), ["a_file"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
