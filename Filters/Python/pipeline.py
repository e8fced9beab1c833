"""The PolycubeLayout chain as one Python call, for the command line and for scripts.

    from polycubelayout import pipeline, outputs
    result = pipeline.run("Data/bunny_polycube.obj", pipeline.Parameters())
    print(result.report["output_patches"])
    outputs.write_outputs(result, "out")

Each stage is a VTK filter of the plugin (wired in polycubelayout.chain); a stage that fails raises
PipelineError with the filter's own message (what is wrong and where). The report (polycubelayout.report)
and the files (polycubelayout.outputs) are built from the RunResult this returns.
"""
import os
import time
from dataclasses import dataclass, field
from typing import Any, Optional

from . import PolycubeLayoutFilters, chain, io
from . import arraynames as names
from . import report as reporting
from .messages import VTKMessages

F = PolycubeLayoutFilters


class PipelineError(Exception):
    pass


def _default(class_name, prop):
    """A filter's own default for a property (the library's option structs): never retyped here."""
    value = getattr(getattr(F, class_name)(), "Get" + prop)()
    return field(default=value)


# AlignmentSolve's methods, by their command-line names.
METHODS = {"planes": F.vtkAlignmentSolve.PlaneMerge, "thesis": F.vtkAlignmentSolve.Thesis}
WORLD = F.vtkAlignmentSolve.World
PERCENT = F.vtkAlignmentSolve.PercentOfDiagonal


@dataclass
class Parameters:
    method: int = _default("vtkAlignmentSolve", "Method")  # METHODS
    # None: the method's own (vtkAlignmentSolve.CandidateModeForMethod, applied by the chain)
    candidate_mode: Optional[int] = None
    # PlaneMerge: how far the surface may move, in max_distance_unit (WORLD or PERCENT of the diagonal)
    max_distance: float = _default("vtkAlignmentSolve", "MaxDistance")
    max_distance_unit: int = _default("vtkAlignmentSolve", "MaxDistanceUnit")
    alpha: float = _default("vtkAlignmentSolve", "Alpha")
    beta: float = _default("vtkAlignmentSolve", "Beta")
    grid_spacing: float = _default("vtkPolycubeExtract", "GridSpacing")
    grid_resolution: int = _default("vtkPolycubeExtract", "GridResolution")
    # raise grid_resolution until every two planes are a cell apart (the command line's default for thesis)
    hold_planes_apart: bool = _default("vtkPolycubeExtract", "HoldPlanesApart")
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
    hex_resolution: int = _default("vtkHexGrid", "Resolution")  # hexahedra along the longest side, 0: the grid's
    # the hex mesh carried into the model (vtkHexTransfer), whenever there is a model (a map or --original)
    padding: bool = _default("vtkHexTransfer", "Padding")
    slide_boundary: bool = _default("vtkHexTransfer", "SlideBoundary")
    # An input that is not a polycube (a cell normal off every axis) is mapped first (vtkPolycubeMap) and the
    # layout carried back onto it; False: never (the input must be a polycube)
    map: bool = True
    fidelity: float = _default("vtkPolycubeMap", "Fidelity")
    compactness: float = _default("vtkPolycubeMap", "Compactness")
    # when `compactness` gives no map, try other values (vtkPolycubeMap's SearchCompactness)
    search_compactness: bool = _default("vtkPolycubeMap", "SearchCompactness")

    @property
    def method_name(self):
        return [name for name, value in METHODS.items() if value == self.method][0]


@dataclass
class RunResult:
    """What one run of the chain made: the report (a dict, as report.json has it) and the VTK data of every
    output file. Optional parts are None when the run did not make them."""
    report: dict
    structure: Any            # the input polycube's structure (PolycubeExtract)
    surface: Any              # the input polycube's surface
    input_quadmesh: Any       # its layout's quads (no cells above INPUT_QUAD_MESH_PATCH_LIMIT patches)
    input_separatrices: Any
    first_step: Any           # the structure with pairs, dummies and guards (DummyEdges)
    voronoi_edges: Any
    optimized_structure: Any
    optimized_surface: Any
    quadmesh: Any             # the output layout
    separatrices: Any
    hexmesh: Any = None       # the output's hex mesh (HexGrid), its singular edges and blocks
    hex_singular_edges: Any = None
    hex_blocks: Any = None
    quadmesh_on_original: Any = None  # the layout carried to --original or the mapped mesh (LayoutTransfer)
    hexmesh_on_original: Any = None   # the hex mesh carried into it (HexTransfer); None when it failed or --no-hex
    separatrices_on_original: Any = None
    map_polycube: Any = None  # with a polycube map: its polycube (vtkPolycubeMap port 0) and model (port 1)
    map_model: Any = None
    keep: tuple = ()          # the algorithms the data belong to, kept alive


@dataclass
class CountResult:
    """A count-only run: the report, the input's structure and its separatrices."""
    report: dict
    structure: Any
    separatrices: Any
    keep: tuple = ()


# Above this many input patches the input's quad mesh (at least as many quads, ~250 bytes each in VTK) is
# not built: the count alone is reported.
INPUT_QUAD_MESH_PATCH_LIMIT = 1000000


def run(input_path, params, log=print, models_dir=None, original=None):
    """Runs the whole chain on `input_path`; returns a RunResult. With `original` (the model the polycube
    was made from, same connectivity), also the layout on it (vtkLayoutTransfer). A PipelineError carries
    `timings` (seconds of the stages that ran) and `facts` (counts known so far)."""
    stages = _Run(params, log)
    try:
        return stages.all(input_path, models_dir, original)
    except PipelineError as e:
        e.timings, e.facts = stages.timings, stages.facts
        raise


def count(input_path, params, log=print):
    """The input polycube's own layout only (patches, singular vertices, separatrices, corners), counted from
    its faces and planes without building quads and without optimising: a CountResult."""
    stages = _Run(params, log)
    try:
        return stages.count(input_path)
    except PipelineError as e:
        e.timings, e.facts = stages.timings, stages.facts
        raise


def update(algorithm, name, log):
    """Updates a filter; its warnings are logged, its first error raised as PipelineError. Returns seconds."""
    messages = VTKMessages(algorithm, on_warning=lambda text: log("  warning: " + text))
    start = time.perf_counter()
    algorithm.Update()
    elapsed = time.perf_counter() - start
    error = messages.first_error()
    if error is not None:
        raise PipelineError("%s: %s" % (name, error))
    return elapsed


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


class _Run:
    """One run of the chain, stage by stage; `timings` and `facts` grow as stages finish."""

    def __init__(self, params, log):
        self.params, self.log = params, log
        self.timings, self.facts = {}, {}
        self.mesh = None  # the user's mesh when it was voxelized (its reader)
        self.map = None   # the polycube map of the user's mesh (vtkPolycubeMap), when it was mapped
        self.map_facts = None  # and report.json's `polycube_map` of it

    def all(self, input_path, models_dir, original=None):
        if original is not None and self.params.voxelize:
            raise PipelineError("--original needs the polycube map's own polycube (same vertices as the model); a "
                                "voxel polycube (--voxelize) has none")
        source = self.polycube_source(input_path)
        if original is not None and self.map is not None:
            raise PipelineError("--original gives the model of a polycube, but '%s' is not a polycube (a cell "
                                "normal is off every axis): give the polycube as INPUT, or the mesh alone to "
                                "have it mapped" % input_path)
        stages = chain.connect_algorithms(source.GetOutputPort(), F, self.params)
        structure = self.extract(stages["PolycubeExtract"])
        model = self.read_original(original, stages["PolycubeExtract"]) if original is not None else None
        input_layout = self.input_layout(stages["PolycubeExtract"])
        pairs = self.candidates(stages["VoronoiAdjacency"], stages["DummyEdges"])
        watcher = self.align(stages["AlignmentSolve"], models_dir)
        self.timings["output_layout"] = update(stages["QuadGrid"], "QuadGrid (output)", self.log)
        report = reporting.run_report(input_path, self.params, structure, input_layout, pairs, stages,
                                      self.timings)
        if self.mesh is not None:
            report.update(self.from_mesh(input_path, source, stages["AlignmentSolve"]))
        self.log(reporting.summary(report))
        if self.map is not None:
            report["polycube_map"] = self.map_facts
        hexes = self.hex_layouts(stages, report) if self.params.hex else None
        if self.map is not None:  # the layout on the user's own mesh: the map's model
            transfer = self.on_original(input_path, self.map, stages, report, model_port=1)
            model_port = (self.map, 1)
        else:
            transfer = self.on_original(original, model, stages, report) if model is not None else None
            model_port = (model, 0) if model is not None else None
        hex_transfer = self.hex_on_original(model_port, hexes, stages, report) \
            if hexes is not None and model_port is not None else None
        report["total_time_s"] = sum(self.timings.values())
        extract, voronoi, dummies, solve, layout = (stages[s] for s in chain.STAGE_NAMES)
        return RunResult(
            report=report, structure=structure, surface=extract.GetOutput(1),
            input_quadmesh=input_layout.GetOutput(0), input_separatrices=input_layout.GetOutput(1),
            first_step=dummies.GetOutput(), voronoi_edges=voronoi.GetOutput(1),
            optimized_structure=solve.GetOutput(0), optimized_surface=solve.GetOutput(1),
            quadmesh=layout.GetOutput(0), separatrices=layout.GetOutput(1),
            hexmesh=hexes and hexes.GetOutputDataObject(0), hex_singular_edges=hexes and hexes.GetOutputDataObject(1),
            hex_blocks=hexes and hexes.GetOutputDataObject(2),
            quadmesh_on_original=transfer and transfer.GetOutput(0),
            separatrices_on_original=transfer and transfer.GetOutput(1),
            hexmesh_on_original=hex_transfer and hex_transfer.GetOutputDataObject(0),
            map_polycube=self.map and self.map.GetOutput(0), map_model=self.map and self.map.GetOutput(1),
            keep=(source, self.mesh, input_layout, stages, watcher, transfer, hex_transfer))

    def count(self, input_path):
        source = self.polycube_source(input_path)
        extract = chain.connect_algorithms(source.GetOutputPort(), F, self.params)["PolycubeExtract"]
        structure = self.extract(extract)
        layout = F.vtkQuadGrid()
        layout.SetGridModeToCornerPlanes()
        layout.OutputQuadsOff()  # the count from the faces and planes: any size
        layout.SetInputConnection(extract.GetOutputPort(0))
        self.timings["input_layout"] = update(layout, "QuadGrid (input)", self.log)
        report = reporting.count_report(input_path, self.params, structure, layout.GetOutput(0), self.timings)
        if self.map is not None:
            report["polycube_map"] = self.map_facts
        if self.mesh is not None:
            report.update(self.from_mesh(input_path, source, None))
        self.log("input layout: %d patches, %d singular vertices, %d corners" % (
            report["patches"], report["singular_vertices"], report["corners"]))
        return CountResult(report=report, structure=structure, separatrices=layout.GetOutput(1),
                           keep=(source, self.mesh, extract, layout))

    def polycube_source(self, input_path):
        """The input; (voxelize > 0) the voxel polycube made of it; or, for an ordinary mesh (a cell normal off
        every axis), its polycube map."""
        reader = self.read(input_path)
        if not self.params.voxelize:
            if self.params.map and not F.vtkPolycubeExtract.IsAxisAligned(reader.GetOutput(),
                                                                        self.params.angle_tolerance):
                return self.polycube_map(reader)
            return reader
        self.mesh = reader
        voxel = F.vtkVoxelPolycube()
        voxel.SetInputConnection(reader.GetOutputPort())
        voxel.SetResolution(self.params.voxelize)
        voxel.SetPlaneJitter(self.params.plane_jitter)
        voxel.SetRandomSeed(self.params.seed)
        self.timings["voxelize"] = update(voxel, "VoxelPolycube", self.log)
        self.log("voxelize: %d voxels along the longest side, plane jitter %g (seed %d): %d triangles (%.3f s)" % (
            self.params.voxelize, self.params.plane_jitter, self.params.seed, voxel.GetOutput().GetNumberOfCells(),
            self.timings["voxelize"]))
        return voxel

    def polycube_map(self, reader):
        """vtkPolycubeMap of the user's mesh: its port 0 is the chain's input, its port 1 the model the layout
        is carried to."""
        self.log("polycube map: %d cells, not a polycube: mapping it (Fidelity %g, Compactness %g)..." % (
            reader.GetOutput().GetNumberOfCells(), self.params.fidelity, self.params.compactness))
        mapping = F.vtkPolycubeMap()
        mapping.PassPolycubesOff()  # decided already (IsAxisAligned): not checked a second time
        mapping.SetInputConnection(reader.GetOutputPort())
        mapping.SetFidelity(self.params.fidelity)
        mapping.SetCompactness(self.params.compactness)
        mapping.SetSearchCompactness(self.params.search_compactness)
        _watch_progress(mapping, self.log)
        try:
            self.timings["map"] = update(mapping, "PolycubeMap", self.log)
        except PipelineError as e:
            raise PipelineError("%s (--voxelize N makes a polycube of any closed mesh instead)" % e)
        mapping._reader = reader  # keep the reader alive
        self.map = mapping
        self.map_facts = facts = reporting.map_report(mapping, self.timings["map"])
        self.log("polycube map (Compactness %g): %d charts, %d corners, %d repairs, %d flipped, deformed from the %s; "
                 "distortion area %.3f mean, %.3f max, angle %.3f mean, %.3f max (%.3f s)" % (
                     facts["compactness"], facts["charts"], facts["corners"], len(facts["repairs"]), facts["flipped"],
                     "label flow's guide (%d iterations)" % facts["label_flow_iterations"]
                     if facts["deformed_from"] == "label flow" else "mesh",
                     facts["area_distortion"]["mean"], facts["area_distortion"]["max"],
                     facts["angle_distortion"]["mean"], facts["angle_distortion"]["max"], facts["time_s"]))
        for repair in facts["repairs"]:
            self.log("  repair: " + repair)
        return mapping

    def read(self, input_path):
        if os.path.isdir(input_path):
            raise PipelineError("cannot read '%s': it is a folder, not a surface file" % input_path)
        if not os.path.isfile(input_path):
            raise PipelineError("cannot read '%s': no such file" % input_path)
        self.log("input: %s" % input_path)
        try:
            reader = io.surface_reader(input_path)
        except io.InputFileError as e:
            raise PipelineError(str(e))
        self.timings["read"] = update(reader, "read", self.log)
        if reader.GetOutput().GetNumberOfCells() == 0:
            raise PipelineError("read: '%s' has no cells (empty or not a surface file)" % input_path)
        return reader

    def from_mesh(self, input_path, voxel, solve):
        """With --voxelize: what the user's mesh became, and the distances from it (the voxel polycube's,
        and the output's) in % of the mesh's bounding-box diagonal: the method bounds the distance from the
        voxel polycube, the user reads the distance from the mesh."""
        fd = voxel.GetOutput().GetFieldData()
        voxel_distance = self.distance_from_mesh(voxel.GetOutputPort(), "the voxel polycube")
        facts = {"resolution": self.params.voxelize, "plane_jitter": self.params.plane_jitter, "seed": self.params.seed,
                 "mesh_genus": int(fd.GetArray(names.MeshGenus).GetValue(0)),
                 "polycube_genus": int(fd.GetArray(names.VoxelPolycubeGenus).GetValue(0)),
                 "distance": voxel_distance[0], "distance_percent": voxel_distance[1]}
        result = {"voxelized": facts}
        self.log("voxelized: the voxel polycube is %.4g (%.2f%% of the mesh's diagonal) from the mesh" % voxel_distance)
        if solve is not None:
            output = self.distance_from_mesh(solve.GetOutputPort(1), "the output")
            result["distance_from_mesh"], result["distance_from_mesh_percent"] = output
            self.log("from the mesh: the output is %.4g (%.2f%% of the mesh's diagonal) from %s" % (
                output[0], output[1], os.path.basename(input_path)))
        return result

    def distance_from_mesh(self, port, what):
        distance = F.vtkPolycubeDistance()
        distance.SetInputConnection(self.mesh.GetOutputPort())
        distance.SetSourceConnection(port)
        distance.SetRelativeErrorBound(MESH_DISTANCE_ERROR_BOUND)
        self.timings["mesh_distance"] = self.timings.get("mesh_distance", 0.0) + update(
            distance, "PolycubeDistance (%s from the mesh)" % what, self.log)
        fd = distance.GetOutput().GetFieldData()
        return (fd.GetArray(names.HausdorffDistance).GetValue(0),
                fd.GetArray(names.HausdorffDistancePercent).GetValue(0))

    def extract(self, extract):
        try:
            self.timings["extract"] = update(extract, "PolycubeExtract", self.log)
        except PipelineError as e:
            if self.params.voxelize:
                raise
            raise PipelineError("%s (its cells are all axis-aligned, so it was read as a polycube; --voxelize N makes "
                                "a polycube of any closed mesh: N voxels along its longest side)" % e)
        structure = extract.GetOutput(0)
        self.facts["corners"] = structure.GetNumberOfPoints()
        self.log("extract: %d corners, %d edges, %d faces, genus %d, grid spacing %g (%.3f s)" % (
            structure.GetNumberOfPoints(), structure.GetNumberOfLines(),
            structure.GetFieldData().GetArray(names.FaceLabels).GetNumberOfTuples(),
            reporting.field(structure, names.Genus), reporting.field(structure, names.GridSpacing),
            self.timings["extract"]))
        return structure

    def input_layout(self, extract):
        layout = F.vtkQuadGrid()
        layout.SetGridModeToCornerPlanes()  # the input's own layout, not quantized
        layout.SetInputConnection(extract.GetOutputPort(0))
        # Counted first without quads (cheap at any size); the quads (input_quadmesh.vtp, before.png) only
        # when they fit: a jittered input's corner planes can make tens of millions.
        layout.OutputQuadsOff()
        self.timings["input_layout"] = update(layout, "QuadGrid (input)", self.log)
        patches = reporting.field(layout.GetOutput(0), names.NumberOfPatches)
        if patches <= INPUT_QUAD_MESH_PATCH_LIMIT:
            layout.OutputQuadsOn()
            self.timings["input_layout"] += update(layout, "QuadGrid (input)", self.log)
            self.log("input layout: %d patches" % patches)
        else:
            self.log("input layout: %d patches (its quad mesh is not built above %d patches: no "
                     "input_quadmesh.vtp, no before.png)" % (patches, INPUT_QUAD_MESH_PATCH_LIMIT))
        return layout

    def candidates(self, voronoi, dummies):
        self.timings["adjacency"] = update(voronoi, "VoronoiAdjacency", self.log)
        pairs = voronoi.GetOutput(0)
        attract = pairs.GetFieldData().GetArray(names.AttractPairs).GetTuple3(0)
        kind = "Voronoi pairs" if reporting.field(pairs, names.CandidateMode) == F.vtkVoronoiAdjacency.Voronoi \
            else "neighbouring-plane pairs"
        self.log("adjacency: %d %s, attracting x %d, y %d, z %d (%.3f s)" % (
            reporting.field(pairs, names.NumberOfPairs), kind, attract[0], attract[1], attract[2],
            self.timings["adjacency"]))
        self.timings["dummies"] = update(dummies, "DummyEdges", self.log)
        self.log("dummies: %d, plane guards: %d (%.3f s)" % (
            reporting.field(dummies.GetOutput(), names.NumberOfDummies),
            reporting.field(dummies.GetOutput(), names.NumberOfGuards), self.timings["dummies"]))
        return pairs

    def align(self, solve, models_dir):
        if models_dir:
            os.makedirs(models_dir, exist_ok=True)
            solve.SetModelFileName(os.path.join(os.path.abspath(models_dir), ""))
        watcher = _watch_progress(solve, self.log)
        self.timings["alignment"] = update(solve, "AlignmentSolve", self.log)
        return watcher

    def hex_layouts(self, stages, report):
        """The output's hex mesh (HexGrid) and the hex blocks of the input (and, thesis, of the quantized
        polycube), counted on their corner planes; adds them to the report."""
        hexes = stages["HexGrid"]
        self.log("hex: meshing the output's volume...")
        self.timings["hex"] = update(hexes, "HexGrid", self.log)
        fields = hexes.GetOutputDataObject(0)

        def blocks_of(structure_port, what):
            self.log("hex: counting the blocks of the %s on its corner planes..." % what)
            counter = F.vtkHexGrid()
            counter.OutputHexahedraOff()
            counter.SkipLargeLatticesOn()  # a jittered input's corner planes can make too large a lattice
            counter.SetInputConnection(structure_port)
            seconds = update(counter, "HexGrid (%s)" % what, self.log)
            self.timings["hex"] += seconds
            counted = counter.GetOutputDataObject(0)
            if reporting.field(counted, names.HexLatticeSkipped):
                return None
            blocks = reporting.field(counted, names.NumberOfBlocks)
            self.log("hex: %d blocks in the %s (%.3g lattice cells, %.3f s)" % (
                blocks, what, reporting.field(counted, names.HexLatticeCells), seconds))
            return blocks

        report["hex_cells"] = reporting.field(fields, names.NumberOfHexahedra)
        report["input_hex_blocks"] = blocks_of(stages["PolycubeExtract"].GetOutputPort(0), "input")
        report["output_hex_blocks"] = reporting.field(fields, names.NumberOfBlocks)
        quantized = stages["AlignmentSolve"].GetOutput(2)
        report["quantized_hex_blocks"] = blocks_of(stages["AlignmentSolve"].GetOutputPort(2), "quantized polycube") \
            if quantized.GetNumberOfPoints() > 0 else None
        self.log("hex: %d hexahedra; blocks: %s in the input, %d in the output (%.3f s)" % (
            report["hex_cells"], reporting.or_dash(report["input_hex_blocks"]), report["output_hex_blocks"],
            self.timings["hex"]))
        return hexes

    def hex_on_original(self, model_port, hexes, stages, report):
        """The output's hex mesh carried into the model (vtkHexTransfer); adds report.json's `original_hex_*`.
        A model it cannot do (a hexahedron stays inverted) is reported, not fatal: the other outputs stand."""
        transfer = F.vtkHexTransfer()
        transfer.SetInputConnection(hexes.GetOutputPort(0))
        transfer.SetModelConnection(model_port[0].GetOutputPort(model_port[1]))
        transfer.SetPolycubeSurfaceConnection(stages["PolycubeExtract"].GetOutputPort(1))
        transfer.SetPadding(self.params.padding)
        transfer.SetSlideBoundary(self.params.slide_boundary)
        transfer._model = model_port[0]  # keep the model's source alive
        transfer._watcher = _watch_progress(transfer, self.log)  # a line per untangling round
        self.log("hex on the original: carrying %d hexahedra into the model%s..." % (
            report["hex_cells"], " with a padding layer" if self.params.padding else ""))
        start = time.perf_counter()
        try:
            self.timings["original_hex"] = update(transfer, "HexTransfer", self.log)
        except PipelineError as e:
            self.timings["original_hex"] = time.perf_counter() - start  # the time it took to fail
            report.update(reporting.original_hex_report(None, self.timings["original_hex"], str(e)))
            self.log("hex on the original: none (%s)" % e)
            return None
        report.update(reporting.original_hex_report(transfer.GetOutputDataObject(0), self.timings["original_hex"]))
        self.log(reporting.original_hex_summary(report))
        return transfer

    def read_original(self, original, extract):
        """The model, read before the optimisation so that one of another connectivity fails at once."""
        if not os.path.isfile(original):
            raise PipelineError("cannot read the original model '%s': no such file" % original)
        try:
            model = io.surface_reader(original)
        except io.InputFileError as e:
            raise PipelineError(str(e))
        self.timings["original"] = update(model, "read (original)", self.log)
        surface = extract.GetOutput(1)
        points = reporting.field(surface, names.InputNumberOfPoints)
        cells = reporting.field(surface, names.InputNumberOfCells)
        data = model.GetOutput()
        model_cells = data.GetNumberOfPolys() + data.GetNumberOfStrips()
        if (data.GetNumberOfPoints(), model_cells) != (points, cells):
            raise PipelineError(
                "--original: the model has %d points and %d cells, the polycube %d and %d: a polycube map keeps the "
                "model's vertices and cells (vertex i of the polycube is vertex i of the model); is '%s' the model "
                "the polycube was made from?" % (data.GetNumberOfPoints(), model_cells, points, cells, original))
        return model

    def on_original(self, original, model, stages, report, model_port=0):
        """The output layout carried to the model (vtkLayoutTransfer; the model is `model`'s output
        `model_port`); adds its counts to the report."""
        transfer = F.vtkLayoutTransfer()
        transfer.SetInputConnection(stages["QuadGrid"].GetOutputPort(0))
        transfer.SetModelConnection(model.GetOutputPort(model_port))
        transfer.SetPolycubeSurfaceConnection(stages["PolycubeExtract"].GetOutputPort(1))
        self.timings["original"] = self.timings.get("original", 0.0) + update(transfer, "LayoutTransfer", self.log)
        transfer._model = model  # keep the reader alive
        report.update(reporting.original_report(original, transfer.GetOutput(0)))
        self.log("on the original: %d patches, %d singular vertices (%.3f s)" % (
            report["original_patches"], report["original_singular_vertices"], self.timings["original"]))
        return transfer


# The error bound of the distances from the user's mesh (--voxelize), relative to its diagonal: a report
# figure, read in % with two decimals.
MESH_DISTANCE_ERROR_BOUND = 1e-4
