r"""The PolycubeLayout chain, wired once:

    PolycubeExtract -> VoronoiAdjacency -> DummyEdges -> AlignmentSolve -> QuadGrid
                                                                      \-> HexGrid

as VTK algorithms (`connect_algorithms`, used by polycubelayout.pipeline and so by the command line) or as
paraview.simple proxies (`connect_proxies` and `connect_branch_proxies`, used by the ParaView macro and the
plugin tests). The plugin
embeds this module (`import polycube_chain` once the plugin is loaded); the Python package carries the same
file as `polycubelayout.chain`.

Parameters are given as an object with attributes named like polycubelayout.pipeline.Parameters (or a
dict); a missing or None value keeps the filter's own default. VoronoiAdjacency's CandidateMode, unless
given, is the one AlignmentSolve's Method takes (vtkAlignmentSolve::CandidateModeForMethod, the library's
rule: Voronoi pairs for the thesis, neighbouring planes for plane merging).
"""

# (stage, VTK class, ((property, parameter), ...)): the parameters each filter takes from the user.
STAGES = (
    ("PolycubeExtract", "vtkPolycubeExtract", (
        ("AngleTolerance", "angle_tolerance"), ("GridSpacing", "grid_spacing"),
        ("GridResolution", "grid_resolution"), ("HoldPlanesApart", "hold_planes_apart"))),
    ("VoronoiAdjacency", "vtkVoronoiAdjacency", (("CandidateMode", "candidate_mode"),)),
    ("DummyEdges", "vtkDummyEdges", ()),
    ("AlignmentSolve", "vtkAlignmentSolve", (
        ("Method", "method"), ("MaxDistance", "max_distance"), ("MaxDistanceUnit", "max_distance_unit"),
        ("Alpha", "alpha"), ("Beta", "beta"), ("MaxIterations", "max_iterations"),
        ("SolverTimeLimit", "time_limit"), ("SolverNodeLimit", "node_limit"),
        ("KeepFewerPatches", "keep_fewer_patches"))),
    ("QuadGrid", "vtkQuadGrid", ()),
)
STAGE_NAMES = tuple(stage for stage, _, _ in STAGES)
# (stage, VTK class, properties, upstream stage): filters on a stage's first output beside the chain.
BRANCHES = (
    ("HexGrid", "vtkHexGrid", (("Resolution", "hex_resolution"),), "AlignmentSolve"),
)
BRANCH_NAMES = tuple(stage for stage, _, _, _ in BRANCHES)


def _value(parameters, name):
    if parameters is None:
        return None
    if isinstance(parameters, dict):
        return parameters.get(name)
    return getattr(parameters, name, None)


def _properties(stage, parameters):
    """{property: value} of `stage` that `parameters` sets."""
    for name, _, props in STAGES + tuple(b[:3] for b in BRANCHES):
        if name == stage:
            values = ((prop, _value(parameters, param)) for prop, param in props)
            return {prop: value for prop, value in values if value is not None}
    raise KeyError(stage)


def connect_algorithms(source_port, classes, parameters=None):
    """The chain and its branches on `source_port` (a vtkAlgorithmOutput); `classes` maps a VTK class name
    to the class (the polycubelayout module). Returns {stage: algorithm}, not yet updated."""
    algorithms, upstream = {}, source_port

    def make(stage, class_name, port):
        algorithm = getattr(classes, class_name)() if not isinstance(classes, dict) else classes[class_name]()
        algorithm.SetInputConnection(port)
        for prop, value in _properties(stage, parameters).items():
            getattr(algorithm, "Set" + prop)(value)
        algorithms[stage] = algorithm
        return algorithm

    for stage, class_name, _ in STAGES:
        upstream = make(stage, class_name, upstream).GetOutputPort(0)
    for stage, class_name, _, parent in BRANCHES:
        make(stage, class_name, algorithms[parent].GetOutputPort(0))
    if _value(parameters, "candidate_mode") is None:
        algorithms["VoronoiAdjacency"].SetCandidateMode(algorithms["AlignmentSolve"].GetMethodCandidateMode())
    return algorithms


def connect_proxies(source, simple=None, parameters=None, registration_names=False):
    """The chain on the paraview.simple proxy `source` (the plugin must be loaded). Returns the proxies in
    chain order, not yet updated; `registration_names` names them after their stage in the pipeline
    browser."""
    if simple is None:
        from paraview import simple
    simple._add_functions(simple.__dict__)  # LoadPlugin adds the proxy functions to its caller only
    missing = [stage for stage in STAGE_NAMES if not hasattr(simple, stage)]
    if missing:
        raise RuntimeError("the PolycubeLayout plugin is not loaded (Tools > Manage Plugins); missing %s"
                           % ", ".join(missing))
    proxies, upstream = [], source
    for stage in STAGE_NAMES:
        options = dict(_properties(stage, parameters), Input=upstream)
        if registration_names:
            options["registrationName"] = stage
        upstream = getattr(simple, stage)(**options)
        proxies.append(upstream)
    if _value(parameters, "candidate_mode") is None:
        voronoi, solve = (proxies[STAGE_NAMES.index(s)] for s in ("VoronoiAdjacency", "AlignmentSolve"))
        solve.UpdateVTKObjects()
        solve.UpdatePropertyInformation()
        voronoi.CandidateMode = solve.GetProperty("MethodCandidateMode")[0]
    return proxies


def connect_branch_proxies(chain_proxies, simple=None, parameters=None, registration_names=False):
    """The branches (HexGrid) on the proxies connect_proxies returned: {stage: proxy}, not yet updated."""
    if simple is None:
        from paraview import simple
    simple._add_functions(simple.__dict__)
    by_stage = dict(zip(STAGE_NAMES, chain_proxies))
    branches = {}
    for stage, _, _, parent in BRANCHES:
        if not hasattr(simple, stage):
            raise RuntimeError("the PolycubeLayout plugin is not loaded (Tools > Manage Plugins); missing %s" % stage)
        options = dict(_properties(stage, parameters), Input=by_stage[parent])
        if registration_names:
            options["registrationName"] = stage
        branches[stage] = getattr(simple, stage)(**options)
    return branches
