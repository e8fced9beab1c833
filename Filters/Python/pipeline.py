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
from .PolycubeLayoutFilters import vtkPolycubeExtract, vtkQuadGrid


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
    # "ERROR: In file, line N\nvtkClass (0x...): text" -> "text"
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


def run(input_path, params, log=print, models_dir=None):
    """Runs the chain on `input_path`; returns a dict of outputs (VTK data) and the report."""
    if not os.path.isfile(input_path):
        raise PipelineError("cannot read '%s': no such file" % input_path)
    log("input: %s" % input_path)
    timings = {}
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
    log("extract: %d corners, %d edges, %d faces, genus %d (%.3f s)" % (
        structure.GetNumberOfPoints(), structure.GetNumberOfLines(),
        structure.GetFieldData().GetArray("FaceLabels").GetNumberOfTuples(), _field(structure, "Genus"),
        timings["extract"]))

    input_layout = vtkQuadGrid()
    input_layout.SetGridModeToCornerPlanes()  # the input's own layout, not quantized
    input_layout.SetInputConnection(extract.GetOutputPort(0))
    timings["input_layout"] = _update(input_layout, "QuadGrid (input)", log)
    input_patches = _field(input_layout.GetOutput(0), "NumberOfPatches")
    log("input layout: %d patches" % input_patches)

    report = {
        "input": os.path.abspath(input_path),
        "parameters": asdict(params),
        "corners": structure.GetNumberOfPoints(),
        "edges": structure.GetNumberOfLines(),
        "faces": structure.GetFieldData().GetArray("FaceLabels").GetNumberOfTuples(),
        "genus": _field(structure, "Genus"),
        "grid_spacing": _field(structure, "GridSpacing"),
        "grid_origin": list(structure.GetFieldData().GetArray("GridOrigin").GetTuple3(0)),
        "input_patches": input_patches,
        "timings_s": timings,
    }
    return {
        "report": report,
        "structure": structure,
        "surface": extract.GetOutput(1),
        "input_quadmesh": input_layout.GetOutput(0),
        "input_separatrices": input_layout.GetOutput(1),
        "_keep": (reader, extract, input_layout),
    }


def write_outputs(result, folder, pictures=True, log=print):
    os.makedirs(folder, exist_ok=True)
    io.write_vtp(result["structure"], os.path.join(folder, "input_structure.vtp"))
    io.write_vtp(result["surface"], os.path.join(folder, "input_surface.vtp"))
    io.write_vtp(result["input_quadmesh"], os.path.join(folder, "input_quadmesh.vtp"))
    io.write_vtp(result["input_separatrices"], os.path.join(folder, "input_separatrices.vtp"))
    io.write_obj(result["input_quadmesh"], os.path.join(folder, "input_quadmesh.obj"))
    if pictures:
        from .rendering import render_vtp_in_subprocess
        try:
            render_vtp_in_subprocess(os.path.join(folder, "input_quadmesh.vtp"), "PatchColor",
                                     os.path.join(folder, "before.png"),
                                     lines_vtp=os.path.join(folder, "input_separatrices.vtp"))
        except (RuntimeError, OSError) as e:
            raise PipelineError("%s (use --no-pictures to skip the pictures)" % e)
    with open(os.path.join(folder, "report.json"), "w") as out:
        json.dump(result["report"], out, indent=1)
        out.write("\n")
