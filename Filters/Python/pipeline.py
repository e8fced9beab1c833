"""The PolycubeLayout chain as one Python call, for the command line and for scripts.

    from polycubelayout import pipeline
    result = pipeline.run("Data/bunny_polycube.obj", pipeline.Parameters())
    pipeline.write_outputs(result, "out")

Each stage is a VTK filter of the plugin; a stage that fails raises PipelineError with the filter's own
message (what is wrong and where).
"""
import json
import os
import time
from dataclasses import asdict, dataclass

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

from . import io
from .PolycubeLayoutFilters import (vtkAlignmentSolve, vtkDummyEdges, vtkPolycubeExtract, vtkQuadGrid,
                                    vtkVoronoiAdjacency)


class PipelineError(Exception):
    pass


@dataclass
class Parameters:
    alpha: float = 0.1
    beta: float = 1.0
    grid_spacing: float = 0.0
    grid_resolution: int = 32
    max_iterations: int = 10
    angle_tolerance: float = 5.0
    time_limit: float = 0.0      # seconds per solve, 0: none (reached: best solution, reported not proven)
    node_limit: int = 1000000    # branch-and-bound nodes per solve (likewise)
    keep_fewer_patches: bool = True  # output the quantized polycube when its layout has fewer patches


class _Messages:
    """Collects a VTK algorithm's errors and warnings instead of letting VTK print them."""

    def __init__(self, algorithm, log):
        self.errors = []
        self.log = log

        @calldata_type(VTK_STRING)
        def on_error(caller, event, message):
            self.errors.append(_clean(message))

        @calldata_type(VTK_STRING)
        def on_warning(caller, event, message):
            self.log("  warning: " + _clean(message))

        self._callbacks = (on_error, on_warning)
        for target in (algorithm, algorithm.GetExecutive()):
            target.AddObserver("ErrorEvent", on_error)
            target.AddObserver("WarningEvent", on_warning)


def _clean(message):
    # "ERROR: In file, line N\nvtkClass (0x...): text" -> "text"; VTK passes None for undecodable text
    if not message:
        return "(an error whose message could not be decoded)"
    text = message.strip().splitlines()[-1] if message.strip() else message
    return text.split("): ", 1)[1] if "): " in text else text


def _update(algorithm, name, log):
    messages = _Messages(algorithm, log)
    start = time.perf_counter()
    algorithm.Update()
    elapsed = time.perf_counter() - start
    own = [m for m in messages.errors if "returned failure for request" not in m]
    if own or messages.errors:
        raise PipelineError("%s: %s" % (name, (own or messages.errors)[0]))
    return elapsed


def _field(polydata, name):
    array = polydata.GetFieldData().GetArray(name)
    return None if array is None else array.GetValue(0)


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


def _column(fd, name):
    a = fd.GetAbstractArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfValues())] if a is not None else []


def run(input_path, params, log=print, models_dir=None):
    """Runs the whole chain on `input_path`; returns the outputs (VTK data) and the report (a dict).
    A PipelineError carries `timings` (seconds of the stages that ran) and `facts` (counts known so far)."""
    timings, facts = {}, {}
    try:
        return _run(input_path, params, log, models_dir, timings, facts)
    except PipelineError as e:
        e.timings, e.facts = timings, facts
        raise


def _run(input_path, params, log, models_dir, timings, facts):
    if not os.path.isfile(input_path):
        raise PipelineError("cannot read '%s': no such file" % input_path)
    log("input: %s" % input_path)
    try:
        reader = io.surface_reader(input_path)
    except io.InputFileError as e:
        raise PipelineError(str(e))
    timings["read"] = _update(reader, "read", log)
    if reader.GetOutput().GetNumberOfCells() == 0:
        raise PipelineError("read: '%s' has no cells (empty or not a surface file)" % input_path)

    extract = vtkPolycubeExtract()
    extract.SetInputConnection(reader.GetOutputPort())
    extract.SetAngleTolerance(params.angle_tolerance)
    extract.SetGridSpacing(params.grid_spacing)
    extract.SetGridResolution(params.grid_resolution)
    timings["extract"] = _update(extract, "PolycubeExtract", log)
    structure = extract.GetOutput(0)
    facts["corners"] = structure.GetNumberOfPoints()
    log("extract: %d corners, %d edges, %d faces, genus %d, grid spacing %g (%.3f s)" % (
        structure.GetNumberOfPoints(), structure.GetNumberOfLines(),
        structure.GetFieldData().GetArray("FaceLabels").GetNumberOfTuples(), _field(structure, "Genus"),
        _field(structure, "GridSpacing"), timings["extract"]))

    input_layout = vtkQuadGrid()
    input_layout.SetGridModeToCornerPlanes()  # the input's own layout, not quantized
    input_layout.SetInputConnection(extract.GetOutputPort(0))
    timings["input_layout"] = _update(input_layout, "QuadGrid (input)", log)
    input_patches = _field(input_layout.GetOutput(0), "NumberOfPatches")
    log("input layout: %d patches" % input_patches)

    voronoi = vtkVoronoiAdjacency()
    voronoi.SetInputConnection(extract.GetOutputPort(0))
    timings["adjacency"] = _update(voronoi, "VoronoiAdjacency", log)
    attract = voronoi.GetOutput(0).GetFieldData().GetArray("AttractPairs").GetTuple3(0)
    log("adjacency: %d pairs, attracting x %d, y %d, z %d (%.3f s)" % (
        _field(voronoi.GetOutput(0), "NumberOfPairs"), attract[0], attract[1], attract[2], timings["adjacency"]))
    dummies = vtkDummyEdges()
    dummies.SetInputConnection(voronoi.GetOutputPort(0))
    timings["dummies"] = _update(dummies, "DummyEdges", log)
    log("dummies: %d (%.3f s)" % (_field(dummies.GetOutput(), "NumberOfDummies"), timings["dummies"]))

    solve = vtkAlignmentSolve()
    solve.SetInputConnection(dummies.GetOutputPort(0))
    solve.SetAlpha(params.alpha)
    solve.SetBeta(params.beta)
    solve.SetMaxIterations(params.max_iterations)
    solve.SetSolverTimeLimit(params.time_limit)
    solve.SetSolverNodeLimit(params.node_limit)
    solve.SetKeepFewerPatches(params.keep_fewer_patches)
    if models_dir:
        os.makedirs(models_dir, exist_ok=True)
        solve.SetModelFileName(os.path.join(os.path.abspath(models_dir), ""))
    watcher = _watch_progress(solve, log)
    timings["alignment"] = _update(solve, "AlignmentSolve", log)
    fd = solve.GetOutput(0).GetFieldData()

    output_layout = vtkQuadGrid()
    output_layout.SetInputConnection(solve.GetOutputPort(0))  # unit grid of the integer polycube
    timings["output_layout"] = _update(output_layout, "QuadGrid (output)", log)
    output_patches = _field(output_layout.GetOutput(0), "NumberOfPatches")
    quantized_patches = int(fd.GetArray("QuantizedPatches").GetValue(0)) if fd.GetArray("QuantizedPatches") else None

    steps = []
    names = _column(fd, "StepName")
    for i, name in enumerate(names):
        steps.append({
            "step": name if name in ("f", "q") else int(name),
            "alpha": _column(fd, "StepAlpha")[i], "beta": _column(fd, "StepBeta")[i],
            "alignments": _column(fd, "StepAlignments")[i], "attempts": _column(fd, "StepAttempts")[i],
            "dropped_attempts": _column(fd, "StepDroppedAttempts")[i],
            "objective": _column(fd, "StepObjective")[i], "bound": _column(fd, "StepBound")[i],
            "status": _column(fd, "StepStatus")[i], "gap": _column(fd, "StepGap")[i],
            "nodes": _column(fd, "StepNodes")[i], "time_s": _column(fd, "StepSeconds")[i],
            "distance": _column(fd, "StepDistance")[i], "accepted": bool(_column(fd, "StepAccepted")[i]),
        })
    total_time = sum(timings.values())
    report = {
        "input": os.path.abspath(input_path),
        "parameters": {"alpha": params.alpha, "beta": params.beta, "grid_spacing": _field(structure, "GridSpacing"),
                       "grid_resolution": params.grid_resolution if not params.grid_spacing else None,
                       "max_iterations": params.max_iterations, "angle_tolerance": params.angle_tolerance,
                       "time_limit": params.time_limit, "node_limit": params.node_limit,
                       "keep_fewer_patches": params.keep_fewer_patches},
        "grid_origin": list(structure.GetFieldData().GetArray("GridOrigin").GetTuple3(0)),
        "corners": structure.GetNumberOfPoints(),
        "edges": structure.GetNumberOfLines(),
        "faces": structure.GetFieldData().GetArray("FaceLabels").GetNumberOfTuples(),
        "genus": _field(structure, "Genus"),
        "pairs": _field(voronoi.GetOutput(0), "NumberOfPairs"),
        "attracting_pairs": list(attract),
        "dummies": _field(dummies.GetOutput(), "NumberOfDummies"),
        "steps": steps,
        "input_patches": input_patches,
        "quantized_patches": quantized_patches,
        "output_patches": output_patches,
        "optimized_patches": int(_field(solve.GetOutput(0), "OptimizedPatches") or output_patches),
        "output_source": "quantized" if _field(solve.GetOutput(0), "OutputIsQuantized") else "optimized",
        "reduction_percent": round(100.0 * (input_patches - output_patches) / input_patches, 2) if input_patches else 0.0,
        "total_alignments": int(fd.GetArray("TotalAlignments").GetValue(0)),
        "total_time_s": total_time,
        "timings_s": timings,
        "valid": bool(fd.GetArray("Valid").GetValue(0)),
    }
    if report["output_source"] == "quantized":
        log("layout: %d patches in the input, %s by quantization alone, %d by the alignment steps (%d alignments): "
            "the output is the quantized polycube (%.2f%% fewer; --keep-optimized keeps the steps' result)" % (
                input_patches, quantized_patches, report["optimized_patches"], report["total_alignments"],
                report["reduction_percent"]))
    else:
        log("layout: %d patches in the input, %s by quantization alone, %d optimised (%.2f%% fewer), %d alignments" % (
            input_patches, quantized_patches, output_patches, report["reduction_percent"], report["total_alignments"]))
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
        "quadmesh": output_layout.GetOutput(0),
        "separatrices": output_layout.GetOutput(1),
        "_keep": (reader, extract, input_layout, voronoi, dummies, solve, output_layout, watcher),
    }


def report_markdown(report):
    """The thesis's results table (chapter 6) as Markdown."""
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
              "", "\"# quantized quad\" is the quantization-only reference (alpha = 1, beta = 0 from the start, same "
              "grid and constraints): how much of the reduction rounding alone gives."]
    if report.get("output_source") == "quantized":
        lines += ["", "The alignment steps ended with %d patches, more than quantization alone: the output (and "
                  "\"# opt. quad\") is the quantized polycube (`--keep-optimized` writes the steps' result)."
                  % report["optimized_patches"]]
    return "\n".join(lines) + "\n"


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
    io.write_vtp(result["input_quadmesh"], out("input_quadmesh.vtp"))
    io.write_vtp(result["input_separatrices"], out("input_separatrices.vtp"))
    if pictures:
        from .rendering import render_vtp_in_subprocess
        bounds = list(result["surface"].GetBounds())  # the same camera for both pictures
        try:
            render_vtp_in_subprocess(out("input_quadmesh.vtp"), "PatchColor", out("before.png"), bounds=bounds,
                                     lines_vtp=out("input_separatrices.vtp"))
            render_vtp_in_subprocess(out("quadmesh.vtp"), "PatchColor", out("after.png"), bounds=bounds,
                                     lines_vtp=out("separatrices.vtp"))
        except (RuntimeError, OSError) as e:
            raise PipelineError("%s (use --no-pictures to skip the pictures)" % e)
    with open(out("report.json"), "w") as f:
        json.dump(result["report"], f, indent=1)
        f.write("\n")
    with open(out("report.md"), "w") as f:
        f.write(report_markdown(result["report"]))
