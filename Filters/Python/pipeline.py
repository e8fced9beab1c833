"""The PolycubeLayout chain as one Python call, for the command line and for scripts.

    from polycubelayout import pipeline
    result = pipeline.run("Data/bunny_polycube.obj", pipeline.Parameters())
    pipeline.write_outputs(result, "out")

Each stage is a VTK filter of the plugin (wired in polycubelayout.chain); a stage that fails raises
PipelineError with the filter's own message (what is wrong and where).
"""
import json
import os
import time
from dataclasses import dataclass, field

from . import PolycubeLayoutFilters, chain, io
from . import arraynames as names
from .messages import VTKMessages


class PipelineError(Exception):
    pass


def _default(class_name, prop):
    """A filter's own default for a property (the library's option structs): never retyped here."""
    value = getattr(getattr(PolycubeLayoutFilters, class_name)(), "Get" + prop)()
    return field(default=value)


# AlignmentSolve's methods and the candidates each takes from VoronoiAdjacency.
METHODS = {"planes": PolycubeLayoutFilters.vtkAlignmentSolve.PlaneMerge,
           "thesis": PolycubeLayoutFilters.vtkAlignmentSolve.Thesis}
CANDIDATES = {PolycubeLayoutFilters.vtkAlignmentSolve.PlaneMerge: PolycubeLayoutFilters.vtkVoronoiAdjacency.PlaneOrder,
              PolycubeLayoutFilters.vtkAlignmentSolve.Thesis: PolycubeLayoutFilters.vtkVoronoiAdjacency.Voronoi}
WORLD = PolycubeLayoutFilters.vtkAlignmentSolve.World
PERCENT = PolycubeLayoutFilters.vtkAlignmentSolve.PercentOfDiagonal


@dataclass
class Parameters:
    method: int = _default("vtkAlignmentSolve", "Method")  # METHODS
    candidate_mode: int = _default("vtkVoronoiAdjacency", "CandidateMode")  # CANDIDATES[method]
    # PlaneMerge: how far the surface may move, in max_distance_unit (WORLD or PERCENT of the diagonal)
    max_distance: float = _default("vtkAlignmentSolve", "MaxDistance")
    max_distance_unit: int = _default("vtkAlignmentSolve", "MaxDistanceUnit")
    alpha: float = _default("vtkAlignmentSolve", "Alpha")
    beta: float = _default("vtkAlignmentSolve", "Beta")
    grid_spacing: float = _default("vtkPolycubeExtract", "GridSpacing")
    grid_resolution: int = _default("vtkPolycubeExtract", "GridResolution")
    max_iterations: int = _default("vtkAlignmentSolve", "MaxIterations")
    angle_tolerance: float = _default("vtkPolycubeExtract", "AngleTolerance")
    # seconds per solve, 0: none (reached: best solution, reported not proven)
    time_limit: float = _default("vtkAlignmentSolve", "SolverTimeLimit")
    node_limit: int = _default("vtkAlignmentSolve", "SolverNodeLimit")  # branch-and-bound nodes per solve
    # output the quantized polycube when its layout has fewer patches
    keep_fewer_patches: bool = _default("vtkAlignmentSolve", "KeepFewerPatches")
    # > 0: make a polycube of any closed mesh first (vtkVoxelPolycube: voxels along the longest side)
    voxelize: int = 0
    plane_jitter: float = _default("vtkVoxelPolycube", "PlaneJitter")  # with voxelize: voxels
    seed: int = _default("vtkVoxelPolycube", "RandomSeed")  # with voxelize: of the plane offsets
    hex: bool = True  # the output's hex mesh and the hex blocks before and after (vtkHexGrid)


def _update(algorithm, name, log):
    messages = VTKMessages(algorithm, on_warning=lambda text: log("  warning: " + text))
    start = time.perf_counter()
    algorithm.Update()
    elapsed = time.perf_counter() - start
    error = messages.first_error()
    if error is not None:
        raise PipelineError("%s: %s" % (name, error))
    return elapsed


def _field(polydata, name):
    array = polydata.GetFieldData().GetArray(name)
    return None if array is None else array.GetValue(0)


def _column(fd, name):
    a = fd.GetAbstractArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfValues())] if a is not None else []


def _watch_progress(algorithm, log):
    """Prints the filter's progress text each time it changes (one line per optimisation step)."""
    seen = {"text": None}

    def on_progress(caller, event):
        text = caller.GetProgressText()
        if text and text != seen["text"]:
            seen["text"] = text
            log("  " + text)

    algorithm.AddObserver("ProgressEvent", on_progress)
    return on_progress


def run(input_path, params, log=print, models_dir=None, original=None):
    """Runs the whole chain on `input_path`; returns the outputs (VTK data) and the report (a dict). With
    `original` (the model the polycube was made from, same connectivity), also the layout on it
    (vtkLayoutTransfer). A PipelineError carries `timings` (seconds of the stages that ran) and `facts`
    (counts known so far)."""
    run = _Run(params, log)
    try:
        return run.all(input_path, models_dir, original)
    except PipelineError as e:
        e.timings, e.facts = run.timings, run.facts
        raise


def count(input_path, params, log=print):
    """The input polycube's own layout only (patches, singular vertices, separatrices, corners), counted from
    its faces and planes without building quads and without optimising: returns the report and the data."""
    run = _Run(params, log)
    try:
        return run.count(input_path)
    except PipelineError as e:
        e.timings, e.facts = run.timings, run.facts
        raise


class _Run:
    """One run of the chain, stage by stage; `timings` and `facts` grow as stages finish."""

    def __init__(self, params, log):
        self.params, self.log = params, log
        self.timings, self.facts = {}, {}

    def all(self, input_path, models_dir, original=None):
        if original is not None and self.params.voxelize:
            raise PipelineError("--original needs the polycube map's own polycube (same vertices as the model); a "
                                "voxel polycube (--voxelize) has none")
        reader = self.polycube_source(input_path)
        stages = chain.connect_algorithms(reader.GetOutputPort(), PolycubeLayoutFilters, self.params)
        structure = self.extract(stages["PolycubeExtract"])
        model = self.read_original(original, stages["PolycubeExtract"]) if original is not None else None
        input_layout = self.input_layout(stages["PolycubeExtract"])
        pairs = self.candidates(stages["VoronoiAdjacency"], stages["DummyEdges"])
        watcher = self.align(stages["AlignmentSolve"], models_dir)
        self.output_layout(stages["QuadGrid"])
        report = self.report(input_path, structure, input_layout, pairs, stages)
        hexes = self.hex_layouts(stages, report) if self.params.hex else None
        transfer = self.on_original(original, model, stages, report) if model is not None else None
        extract, voronoi, dummies, solve, layout = (stages[s] for s in chain.STAGE_NAMES)
        return {
            "report": report,
            "structure": structure,
            "surface": extract.GetOutput(1),
            "input_quadmesh": input_layout.GetOutput(0),
            "input_separatrices": input_layout.GetOutput(1),
            "first_step": dummies.GetOutput(),
            "voronoi_edges": voronoi.GetOutput(1),
            "optimized_structure": solve.GetOutput(0),
            "optimized_surface": solve.GetOutput(1),
            "quadmesh": layout.GetOutput(0),
            "separatrices": layout.GetOutput(1),
            "hexmesh": hexes and hexes.GetOutputDataObject(0),
            "hex_singular_edges": hexes and hexes.GetOutputDataObject(1),
            "hex_blocks": hexes and hexes.GetOutputDataObject(2),
            "quadmesh_on_original": transfer and transfer.GetOutput(0),
            "separatrices_on_original": transfer and transfer.GetOutput(1),
            "_keep": (reader, input_layout, stages, watcher, transfer),
        }

    def count(self, input_path):
        source = self.polycube_source(input_path)
        extract = chain.connect_algorithms(source.GetOutputPort(), PolycubeLayoutFilters, self.params)["PolycubeExtract"]
        structure = self.extract(extract)
        layout = PolycubeLayoutFilters.vtkQuadGrid()
        layout.SetGridModeToCornerPlanes()
        layout.OutputQuadsOff()  # the count from the faces and planes: any size
        layout.SetInputConnection(extract.GetOutputPort(0))
        self.timings["input_layout"] = _update(layout, "QuadGrid (input)", self.log)
        fields = layout.GetOutput(0)
        report = {
            "input": os.path.abspath(input_path),
            "parameters": {"angle_tolerance": self.params.angle_tolerance, "voxelize": self.params.voxelize or None},
            "corners": structure.GetNumberOfPoints(),
            "edges": structure.GetNumberOfLines(),
            "faces": structure.GetFieldData().GetArray(names.FaceLabels).GetNumberOfTuples(),
            "genus": _field(structure, names.Genus),
            "patches": _field(fields, names.NumberOfPatches),
            "singular_vertices": _field(fields, names.NumberOfSingularVertices),
            "separatrices": _field(fields, names.NumberOfSeparatrices),
            "total_time_s": sum(self.timings.values()),
            "timings_s": self.timings,
        }
        self.log("input layout: %d patches, %d singular vertices, %d corners" % (
            report["patches"], report["singular_vertices"], report["corners"]))
        return {"report": report, "structure": structure, "separatrices": layout.GetOutput(1),
                "_keep": (source, extract, layout)}

    def polycube_source(self, input_path):
        """The input, or (voxelize > 0) the voxel polycube made of it."""
        reader = self.read(input_path)
        if not self.params.voxelize:
            return reader
        voxel = PolycubeLayoutFilters.vtkVoxelPolycube()
        voxel.SetInputConnection(reader.GetOutputPort())
        voxel.SetResolution(self.params.voxelize)
        voxel.SetPlaneJitter(self.params.plane_jitter)
        voxel.SetRandomSeed(self.params.seed)
        self.timings["voxelize"] = _update(voxel, "VoxelPolycube", self.log)
        self.log("voxelize: %d voxels along the longest side, plane jitter %g (seed %d): %d triangles (%.3f s)" % (
            self.params.voxelize, self.params.plane_jitter, self.params.seed, voxel.GetOutput().GetNumberOfCells(),
            self.timings["voxelize"]))
        return voxel

    def read(self, input_path):
        if not os.path.isfile(input_path):
            raise PipelineError("cannot read '%s': no such file" % input_path)
        self.log("input: %s" % input_path)
        try:
            reader = io.surface_reader(input_path)
        except io.InputFileError as e:
            raise PipelineError(str(e))
        self.timings["read"] = _update(reader, "read", self.log)
        if reader.GetOutput().GetNumberOfCells() == 0:
            raise PipelineError("read: '%s' has no cells (empty or not a surface file)" % input_path)
        return reader

    def extract(self, extract):
        try:
            self.timings["extract"] = _update(extract, "PolycubeExtract", self.log)
        except PipelineError as e:
            if self.params.voxelize:
                raise
            raise PipelineError("%s (if the input is an ordinary closed mesh rather than a polycube, --voxelize N "
                                "makes a polycube of it first: N voxels along its longest side)" % e)
        structure = extract.GetOutput(0)
        self.facts["corners"] = structure.GetNumberOfPoints()
        self.log("extract: %d corners, %d edges, %d faces, genus %d, grid spacing %g (%.3f s)" % (
            structure.GetNumberOfPoints(), structure.GetNumberOfLines(),
            structure.GetFieldData().GetArray(names.FaceLabels).GetNumberOfTuples(), _field(structure, names.Genus),
            _field(structure, names.GridSpacing), self.timings["extract"]))
        return structure

    def input_layout(self, extract):
        layout = PolycubeLayoutFilters.vtkQuadGrid()
        layout.SetGridModeToCornerPlanes()  # the input's own layout, not quantized
        layout.SetInputConnection(extract.GetOutputPort(0))
        # Counted first without quads (cheap at any size); the quads (input_quadmesh.vtp, before.png) only
        # when they fit: a jittered input's corner planes can make tens of millions.
        layout.OutputQuadsOff()
        self.timings["input_layout"] = _update(layout, "QuadGrid (input)", self.log)
        patches = _field(layout.GetOutput(0), names.NumberOfPatches)
        if patches <= INPUT_QUAD_MESH_PATCH_LIMIT:
            layout.OutputQuadsOn()
            self.timings["input_layout"] += _update(layout, "QuadGrid (input)", self.log)
            self.log("input layout: %d patches" % patches)
        else:
            self.log("input layout: %d patches (its quad mesh is not built above %d patches: no "
                     "input_quadmesh.vtp, no before.png)" % (patches, INPUT_QUAD_MESH_PATCH_LIMIT))
        return layout

    def candidates(self, voronoi, dummies):
        self.timings["adjacency"] = _update(voronoi, "VoronoiAdjacency", self.log)
        pairs = voronoi.GetOutput(0)
        attract = pairs.GetFieldData().GetArray(names.AttractPairs).GetTuple3(0)
        kind = "Voronoi pairs" if _field(pairs, names.CandidateMode) == PolycubeLayoutFilters.vtkVoronoiAdjacency.Voronoi \
            else "neighbouring-plane pairs"
        self.log("adjacency: %d %s, attracting x %d, y %d, z %d (%.3f s)" % (
            _field(pairs, names.NumberOfPairs), kind, attract[0], attract[1], attract[2], self.timings["adjacency"]))
        self.timings["dummies"] = _update(dummies, "DummyEdges", self.log)
        self.log("dummies: %d, plane guards: %d (%.3f s)" % (
            _field(dummies.GetOutput(), names.NumberOfDummies), _field(dummies.GetOutput(), names.NumberOfGuards),
            self.timings["dummies"]))
        return pairs

    def align(self, solve, models_dir):
        if models_dir:
            os.makedirs(models_dir, exist_ok=True)
            solve.SetModelFileName(os.path.join(os.path.abspath(models_dir), ""))
        watcher = _watch_progress(solve, self.log)
        self.timings["alignment"] = _update(solve, "AlignmentSolve", self.log)
        return watcher

    def output_layout(self, layout):
        # the unit grid of the integer polycube (QuadGrid's default mode)
        self.timings["output_layout"] = _update(layout, "QuadGrid (output)", self.log)

    def hex_layouts(self, stages, report):
        """The output's hex mesh (HexGrid) and the hex blocks of the input (and, thesis, of the quantized
        polycube), counted on their corner planes; adds them to the report."""
        hexes = stages["HexGrid"]
        self.timings["hex"] = _update(hexes, "HexGrid", self.log)
        fields = hexes.GetOutputDataObject(0)

        def blocks_of(structure_port, name):
            count = PolycubeLayoutFilters.vtkHexGrid()
            count.OutputHexahedraOff()
            count.SetInputConnection(structure_port)
            try:
                self.timings["hex"] += _update(count, name, self.log)
            except PipelineError as e:
                # A jittered input's corner planes can make a lattice too large to count: said, not fatal.
                if _LATTICE_TOO_LARGE not in str(e):
                    raise
                self.log("  warning: %s not counted: %s" % (name, e))
                return None
            return _field(count.GetOutputDataObject(0), names.NumberOfBlocks)

        report["hex_cells"] = _field(fields, names.NumberOfHexahedra)
        report["input_hex_blocks"] = blocks_of(stages["PolycubeExtract"].GetOutputPort(0), "HexGrid (input)")
        report["output_hex_blocks"] = _field(fields, names.NumberOfBlocks)
        quantized = stages["AlignmentSolve"].GetOutput(2)
        report["quantized_hex_blocks"] = blocks_of(stages["AlignmentSolve"].GetOutputPort(2), "HexGrid (quantized)") \
            if quantized.GetNumberOfPoints() > 0 else None
        self.log("hex: %d hexahedra; blocks: %s in the input, %d in the output (%.3f s)" % (
            report["hex_cells"], _or_dash(report["input_hex_blocks"]), report["output_hex_blocks"], self.timings["hex"]))
        return hexes

    def read_original(self, original, extract):
        """The model, read before the optimisation so that one of another connectivity fails at once."""
        if not os.path.isfile(original):
            raise PipelineError("cannot read the original model '%s': no such file" % original)
        try:
            model = io.surface_reader(original)
        except io.InputFileError as e:
            raise PipelineError(str(e))
        self.timings["original"] = _update(model, "read (original)", self.log)
        surface = extract.GetOutput(1)
        points, cells = _field(surface, names.InputNumberOfPoints), _field(surface, names.InputNumberOfCells)
        data = model.GetOutput()
        if (data.GetNumberOfPoints(), data.GetNumberOfPolys() + data.GetNumberOfStrips()) != (points, cells):
            raise PipelineError(
                "--original: the model has %d points and %d cells, the polycube %d and %d: a polycube map keeps the "
                "model's vertices and cells (vertex i of the polycube is vertex i of the model); is '%s' the model "
                "the polycube was made from?" % (data.GetNumberOfPoints(), data.GetNumberOfPolys() + data.GetNumberOfStrips(),
                                                points, cells, original))
        return model

    def on_original(self, original, model, stages, report):
        """The output layout carried to the model (vtkLayoutTransfer); adds its counts to the report."""
        transfer = PolycubeLayoutFilters.vtkLayoutTransfer()
        transfer.SetInputConnection(stages["QuadGrid"].GetOutputPort(0))
        transfer.SetModelConnection(model.GetOutputPort())
        transfer.SetPolycubeSurfaceConnection(stages["PolycubeExtract"].GetOutputPort(1))
        self.timings["original"] += _update(transfer, "LayoutTransfer", self.log)
        transfer._model = model  # keep the reader alive
        mapped = transfer.GetOutput(0)
        report["original"] = os.path.abspath(original)
        report["original_patches"] = _field(mapped, names.NumberOfPatches)
        report["original_singular_vertices"] = _field(mapped, names.NumberOfSingularVertices)
        report["original_unlocated_points"] = _field(mapped, names.ModelUnlocatedPoints)
        self.log("on the original: %d patches, %d singular vertices (%.3f s)" % (
            report["original_patches"], report["original_singular_vertices"], self.timings["original"]))
        return transfer

    def report(self, input_path, structure, input_layout, pairs, stages):
        params, solved = self.params, stages["AlignmentSolve"].GetOutput(0)
        fd = solved.GetFieldData()
        input_patches = _field(input_layout.GetOutput(0), names.NumberOfPatches)
        output_patches = _field(stages["QuadGrid"].GetOutput(0), names.NumberOfPatches)
        quantized = fd.GetArray(names.QuantizedPatches)
        quantized_patches = int(quantized.GetValue(0)) if quantized else None
        diagonal = _diagonal(structure)
        hausdorff = _field(solved, names.HausdorffDistance)
        allowed = _field(solved, names.MaxDistance)
        method = [name for name, value in METHODS.items() if value == params.method][0]
        report = {
            "input": os.path.abspath(input_path),
            "method": method,
            "parameters": {"method": method,
                           "max_distance": allowed if allowed is not None and allowed >= 0 else None,
                           "max_distance_percent": 100.0 * allowed / diagonal if allowed is not None and allowed >= 0 else None,
                           "alpha": params.alpha, "beta": params.beta,
                           "grid_spacing": _field(structure, names.GridSpacing),
                           "grid_resolution": params.grid_resolution if not params.grid_spacing else None,
                           "max_iterations": params.max_iterations, "angle_tolerance": params.angle_tolerance,
                           "time_limit": params.time_limit, "node_limit": params.node_limit,
                           "keep_fewer_patches": params.keep_fewer_patches},
            "grid_origin": list(structure.GetFieldData().GetArray(names.GridOrigin).GetTuple3(0)),
            "corners": structure.GetNumberOfPoints(),
            "edges": structure.GetNumberOfLines(),
            "faces": structure.GetFieldData().GetArray(names.FaceLabels).GetNumberOfTuples(),
            "genus": _field(structure, names.Genus),
            "pairs": _field(pairs, names.NumberOfPairs),
            "attracting_pairs": list(pairs.GetFieldData().GetArray(names.AttractPairs).GetTuple3(0)),
            "dummies": _field(stages["DummyEdges"].GetOutput(), names.NumberOfDummies),
            "steps": _steps(fd),
            "input_patches": input_patches,
            "quantized_patches": quantized_patches,
            "output_patches": output_patches,
            "optimized_patches": int(_field(solved, names.OptimizedPatches) or output_patches),
            "output_source": "quantized" if _field(solved, names.OutputIsQuantized) else "optimized",
            "reduction_percent": round(100.0 * (input_patches - output_patches) / input_patches, 2)
            if input_patches else 0.0,
            "total_alignments": int(fd.GetArray(names.TotalAlignments).GetValue(0)),
            "hausdorff": hausdorff,
            "hausdorff_percent": _field(solved, names.HausdorffDistancePercent),
            "diagonal": diagonal,
            "total_time_s": sum(self.timings.values()),
            "timings_s": self.timings,
            "valid": bool(fd.GetArray(names.Valid).GetValue(0)),
        }
        self.log(_summary(report))
        return report


# Above this many input patches the input's quad mesh (at least as many quads, ~250 bytes each in VTK) is
# not built: the count alone is reported.
INPUT_QUAD_MESH_PATCH_LIMIT = 1000000

# vtkHexGrid's error for a lattice beyond its size limit (polycube::kMaxHexLatticeCells).
_LATTICE_TOO_LARGE = "lattice cells"


def _or_dash(value):
    return "-" if value is None else str(value)


def _diagonal(structure):
    """The input polycube's bounding-box diagonal (world units)."""
    b = structure.GetBounds()
    return sum((b[2 * a + 1] - b[2 * a]) ** 2 for a in range(3)) ** 0.5


def _steps(fd):
    """The results table (field data of AlignmentSolve's output) as a list of dicts."""
    steps = []
    for i, name in enumerate(_column(fd, names.StepName)):
        steps.append({
            "step": int(name) if name.isdigit() else name,
            "alpha": _column(fd, names.StepAlpha)[i], "beta": _column(fd, names.StepBeta)[i],
            "alignments": _column(fd, names.StepAlignments)[i], "attempts": _column(fd, names.StepAttempts)[i],
            "dropped_attempts": _column(fd, names.StepDroppedAttempts)[i],
            "objective": _column(fd, names.StepObjective)[i], "bound": _column(fd, names.StepBound)[i],
            "status": _column(fd, names.StepStatus)[i], "gap": _column(fd, names.StepGap)[i],
            "nodes": _column(fd, names.StepNodes)[i], "time_s": _column(fd, names.StepSeconds)[i],
            "solves": _column(fd, names.StepSolves)[i],
            "distance": _column(fd, names.StepDistance)[i], "accepted": bool(_column(fd, names.StepAccepted)[i]),
            "patches": _column(fd, names.StepPatches)[i], "hausdorff": _column(fd, names.StepHausdorff)[i],
            "validation": _column(fd, names.StepValidation)[i],
        })
    return steps


def _distance(report):
    return "moved %.4g (%.2f%% of the diagonal)" % (report["hausdorff"], report["hausdorff_percent"])


def _summary(report):
    if report["method"] == "planes":
        limit = report["parameters"]
        return "layout: %d patches in the input, %d within %.4g (%.2f%% of the diagonal): %s, %d planes merged" % (
            report["input_patches"], report["output_patches"], limit["max_distance"], limit["max_distance_percent"],
            _distance(report), report["total_alignments"])
    if report["output_source"] == "quantized":
        return ("layout: %d patches in the input, %s by quantization alone, %d by the alignment steps (%d "
                "alignments): the output is the quantized polycube (%.2f%% fewer; --keep-optimized keeps the "
                "steps' result)" % (report["input_patches"], report["quantized_patches"],
                                    report["optimized_patches"], report["total_alignments"],
                                    report["reduction_percent"]))
    return "layout: %d patches in the input, %s by quantization alone, %d optimised (%.2f%% fewer), %d alignments; %s" % (
        report["input_patches"], report["quantized_patches"], report["output_patches"],
        report["reduction_percent"], report["total_alignments"], _distance(report))


def report_markdown(report):
    """The results table as Markdown: the thesis's (chapter 6), or the plane-merging search's."""
    if report["method"] == "planes":
        return _planes_markdown(report)
    lines = ["# PolycubeLayout report", "", "Input: `%s`" % report["input"], "",
             "| step | E_shape (alpha) | E_align (beta) | # align. | objective | status | nodes | time (s) |",
             "|---|---|---|---|---|---|---|---|"]
    for s in report["steps"]:
        if s["step"] == "q":
            continue
        lines.append("| %s | %g | %g | %s | %.6g | %s | %d | %.6f |" % (
            s["step"], s["alpha"], s["beta"], "/" if s["step"] == "f" else s["alignments"], s["objective"],
            s["status"], s["nodes"], s["time_s"]))
    lines += ["", "| # orig. quad | # quantized quad | # opt. quad | tot. align. | % red. | tot. time (s) |",
              "|---|---|---|---|---|---|",
              "| %d | %s | %d | %d | %.2f | %.6f |" % (
                  report["input_patches"], report["quantized_patches"], report["output_patches"],
                  report["total_alignments"], report["reduction_percent"], report["total_time_s"]),
              "", "Corners %d, edges %d, faces %d, genus %d; grid spacing %g (world units per cell); %d Voronoi "
              "pairs (attracting x/y/z: %d/%d/%d), %d dummy edges. Result valid: %s." % (
                  report["corners"], report["edges"], report["faces"], report["genus"],
                  report["parameters"]["grid_spacing"], report["pairs"], *report["attracting_pairs"],
                  report["dummies"], "yes" if report["valid"] else "no"),
              "", "Distance of the output from the input (symmetric Hausdorff): %.6g world units, %.3f%% of the "
              "bounding-box diagonal (the Thesis method has no distance bound)." % (report["hausdorff"],
                                                                                    report["hausdorff_percent"]),
              ] + _hex_markdown(report) + _original_markdown(report) + [
              "", "\"# quantized quad\" is the quantization-only reference (alpha = 1, beta = 0 from the start, same "
              "grid and constraints): how much of the reduction rounding alone gives."]
    if report.get("output_source") == "quantized":
        lines += ["", "The alignment steps ended with %d patches, more than quantization alone: the output (and "
                  "\"# opt. quad\") is the quantized polycube (`--keep-optimized` writes the steps' result)."
                  % report["optimized_patches"]]
    return "\n".join(lines) + "\n"


def _planes_markdown(report):
    limit = report["parameters"]
    lines = ["# PolycubeLayout report", "", "Input: `%s`" % report["input"], "",
             "Method: plane merging, the coarsest layout found within %.6g world units (%.3f%% of the bounding-box "
             "diagonal) of the input." % (limit["max_distance"], limit["max_distance_percent"]), "",
             "| trial | planes merged | patches | distance (world) | within | note |", "|---|---|---|---|---|---|"]
    for s in report["steps"]:
        lines.append("| %s | %d | %d | %s | %s | %s |" % (
            "output" if s["step"] == "f" else s["step"], s["alignments"], s["patches"],
            "%.6g" % s["hausdorff"] if s["hausdorff"] >= 0 else "-", "yes" if s["accepted"] else "no", s["validation"]))
    lines += ["", "| # orig. quad | # opt. quad | % red. | planes merged | distance | % of diagonal | tot. time (s) |",
              "|---|---|---|---|---|---|---|",
              "| %d | %d | %.2f | %d | %.6g | %.3f | %.6f |" % (
                  report["input_patches"], report["output_patches"], report["reduction_percent"],
                  report["total_alignments"], report["hausdorff"], report["hausdorff_percent"], report["total_time_s"]),
              "", "Corners %d, edges %d, faces %d, genus %d; %d candidate plane pairs, %d dummy edges and plane "
              "guards. Result valid: %s." % (report["corners"], report["edges"], report["faces"], report["genus"],
                                             report["pairs"], report["dummies"], "yes" if report["valid"] else "no")]
    lines += _hex_markdown(report) + _original_markdown(report)
    return "\n".join(lines) + "\n"


def _original_markdown(report):
    if report.get("original") is None:
        return []
    return ["", "On the original model `%s` (`quadmesh_on_original.obj`): %d patches, %d singular vertices, as on "
            "the polycube." % (report["original"], report["original_patches"], report["original_singular_vertices"])]


def _hex_markdown(report):
    if report.get("hex_cells") is None:
        return []
    quantized = "" if report.get("quantized_hex_blocks") is None else \
        ", %d in the quantized polycube" % report["quantized_hex_blocks"]
    return ["", "Hex mesh of the output (`hexmesh.vtu`, `hexmesh.mesh`): %d hexahedra; base-complex blocks: %s in "
            "the input%s, %d in the output." % (report["hex_cells"], _or_dash(report["input_hex_blocks"]), quantized,
                                                 report["output_hex_blocks"])]


# after_hex.png: each block shrunk to this fraction about its centre.
HEX_PICTURE_SHRINK = 0.8


def write_outputs(result, folder, pictures=True, log=print):
    os.makedirs(folder, exist_ok=True)
    out = lambda name: os.path.join(folder, name)  # noqa: E731
    io.write_vtp(result["optimized_structure"], out("optimized_structure.vtp"))
    io.write_vtp(result["optimized_surface"], out("optimized_polycube.vtp"))
    io.write_obj(result["optimized_surface"], out("optimized_polycube.obj"), group_array=None)
    io.write_vtp(result["quadmesh"], out("quadmesh.vtp"))
    io.write_vtp(result["separatrices"], out("separatrices.vtp"))
    io.write_obj(result["quadmesh"], out("quadmesh.obj"))
    io.write_vtp(result["first_step"], out("first_step_pairs_dummies.vtp"))
    io.write_vtp(result["voronoi_edges"], out("first_step_voronoi.vtp"))
    io.write_vtp(result["structure"], out("input_structure.vtp"))
    input_quads = result["input_quadmesh"].GetNumberOfCells() > 0  # not built for huge inputs
    if input_quads:
        io.write_vtp(result["input_quadmesh"], out("input_quadmesh.vtp"))
    io.write_vtp(result["input_separatrices"], out("input_separatrices.vtp"))
    if result.get("hexmesh") is not None:
        io.write_vtu(result["hexmesh"], out("hexmesh.vtu"))
        io.write_medit(result["hexmesh"], out("hexmesh.mesh"))
        io.write_vtu(result["hex_blocks"], out("hex_blocks.vtu"))
        io.write_vtp(result["hex_singular_edges"], out("hex_singular_edges.vtp"))
    if result.get("quadmesh_on_original") is not None:
        io.write_vtp(result["quadmesh_on_original"], out("quadmesh_on_original.vtp"))
        io.write_obj(result["quadmesh_on_original"], out("quadmesh_on_original.obj"))
        io.write_vtp(result["separatrices_on_original"], out("separatrices_on_original.vtp"))
    if pictures:
        from .rendering import render_vtp_in_subprocess
        bounds = list(result["surface"].GetBounds())  # the same camera for both pictures
        try:
            if input_quads:
                render_vtp_in_subprocess(out("input_quadmesh.vtp"), names.PatchColor, out("before.png"), bounds=bounds,
                                         lines_vtp=out("input_separatrices.vtp"))
            render_vtp_in_subprocess(out("quadmesh.vtp"), names.PatchColor, out("after.png"), bounds=bounds,
                                     lines_vtp=out("separatrices.vtp"))
            if result.get("hexmesh") is not None:  # the blocks apart (shrunk), so the inside shows
                render_vtp_in_subprocess(out("hex_blocks.vtu"), names.BlockColor, out("after_hex.png"), bounds=bounds,
                                         lines_vtp=out("hex_singular_edges.vtp"), shrink=HEX_PICTURE_SHRINK)
            if result.get("quadmesh_on_original") is not None:
                model = result["quadmesh_on_original"].GetBounds()
                # The same camera, unless the model lies elsewhere (a polycube map in its own unit box).
                centre = [(model[2 * a] + model[2 * a + 1]) / 2 for a in range(3)]
                inside = all(bounds[2 * a] <= centre[a] <= bounds[2 * a + 1] for a in range(3))
                render_vtp_in_subprocess(out("quadmesh_on_original.vtp"), names.PatchColor, out("after_original.png"),
                                         bounds=bounds if inside else list(model),
                                         lines_vtp=out("separatrices_on_original.vtp"))
        except (RuntimeError, OSError) as e:
            raise PipelineError("%s (use --no-pictures to skip the pictures)" % e)
    with open(out("report.json"), "w") as f:
        json.dump(result["report"], f, indent=1)
        f.write("\n")
    with open(out("report.md"), "w") as f:
        f.write(report_markdown(result["report"]))


def write_count_outputs(result, folder):
    """The files of a count-only run: report.json, report.md, input_structure.vtp, input_separatrices.vtp."""
    os.makedirs(folder, exist_ok=True)
    out = lambda name: os.path.join(folder, name)  # noqa: E731
    io.write_vtp(result["structure"], out("input_structure.vtp"))
    io.write_vtp(result["separatrices"], out("input_separatrices.vtp"))
    report = result["report"]
    with open(out("report.json"), "w") as f:
        json.dump(report, f, indent=1)
        f.write("\n")
    with open(out("report.md"), "w") as f:
        f.write("# PolycubeLayout input layout\n\nInput: `%s`\n\n| corners | edges | faces | genus | patches | "
                "singular vertices | separatrices |\n|---|---|---|---|---|---|---|\n| %d | %d | %d | %d | %d | %d | %d |\n"
                % (report["input"], report["corners"], report["edges"], report["faces"], report["genus"],
                   report["patches"], report["singular_vertices"], report["separatrices"]))
