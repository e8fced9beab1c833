"""The report of a run (report.json's dict, report.md's text and the one-line summary), read from the
filters' outputs. What it says is about the user's input: with --voxelize, the distances from the user's
mesh as well as from the voxel polycube the method worked on."""
import os

from . import arraynames as names


def field(data, name):
    """The first value of a field array, or None."""
    array = data.GetFieldData().GetArray(name)
    return None if array is None else array.GetValue(0)


def column(fd, name):
    a = fd.GetAbstractArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfValues())] if a is not None else []


def or_dash(value):
    return "-" if value is None else str(value)


def diagonal(structure):
    """A dataset's bounding-box diagonal (world units)."""
    b = structure.GetBounds()
    return sum((b[2 * a + 1] - b[2 * a]) ** 2 for a in range(3)) ** 0.5


def steps_table(fd):
    """The results table (field data of AlignmentSolve's output) as a list of dicts."""
    steps, columns = [], {}

    def value(array):
        if array not in columns:
            columns[array] = column(fd, array)
        return columns[array][i]

    for i, name in enumerate(column(fd, names.StepName)):
        steps.append({
            "step": int(name) if name.isdigit() else name,
            "alpha": value(names.StepAlpha), "beta": value(names.StepBeta),
            "alignments": value(names.StepAlignments), "attempts": value(names.StepAttempts),
            "dropped_attempts": value(names.StepDroppedAttempts),
            "objective": value(names.StepObjective), "bound": value(names.StepBound),
            "status": value(names.StepStatus), "gap": value(names.StepGap),
            "nodes": value(names.StepNodes), "time_s": value(names.StepSeconds), "wall_s": value(names.StepWallSeconds),
            "solves": value(names.StepSolves),
            "distance": value(names.StepDistance), "accepted": bool(value(names.StepAccepted)),
            "patches": value(names.StepPatches), "hausdorff": value(names.StepHausdorff),
            "validation": value(names.StepValidation),
        })
    return steps


def run_report(input_path, params, structure, input_layout, pairs, stages, timings):
    """report.json of a whole run, from the chain's filters once AlignmentSolve and QuadGrid ran."""
    solved = stages["AlignmentSolve"].GetOutput(0)
    fd = solved.GetFieldData()
    input_patches = field(input_layout.GetOutput(0), names.NumberOfPatches)
    output_patches = field(stages["QuadGrid"].GetOutput(0), names.NumberOfPatches)
    quantized = fd.GetArray(names.QuantizedPatches)
    allowed = field(solved, names.MaxDistance)
    bounded = allowed is not None and allowed >= 0
    size = diagonal(structure)
    method = params.method_name
    return {
        "input": os.path.abspath(input_path),
        "method": method,
        "parameters": {"method": method,
                       "max_distance": allowed if bounded else None,
                       "max_distance_percent": 100.0 * allowed / size if bounded else None,
                       "alpha": params.alpha, "beta": params.beta,
                       "grid_spacing": field(structure, names.GridSpacing),
                       "grid_resolution": field(structure, names.GridResolutionUsed) or None,
                       "hold_planes_apart": params.hold_planes_apart,
                       "max_iterations": params.max_iterations, "angle_tolerance": params.angle_tolerance,
                       "time_limit": params.time_limit, "node_limit": params.node_limit,
                       "keep_fewer_patches": params.keep_fewer_patches, "voxelize": params.voxelize or None},
        "grid_origin": list(structure.GetFieldData().GetArray(names.GridOrigin).GetTuple3(0)),
        "corners": structure.GetNumberOfPoints(),
        "edges": structure.GetNumberOfLines(),
        "faces": structure.GetFieldData().GetArray(names.FaceLabels).GetNumberOfTuples(),
        "genus": field(structure, names.Genus),
        "pairs": field(pairs, names.NumberOfPairs),
        "attracting_pairs": list(pairs.GetFieldData().GetArray(names.AttractPairs).GetTuple3(0)),
        "dummies": field(stages["DummyEdges"].GetOutput(), names.NumberOfDummies),
        "steps": steps_table(fd),
        "input_patches": input_patches,
        "quantized_patches": int(quantized.GetValue(0)) if quantized else None,
        "output_patches": output_patches,
        "optimized_patches": int(field(solved, names.OptimizedPatches) or output_patches),
        "output_source": "quantized" if field(solved, names.OutputIsQuantized) else "optimized",
        "reduction_percent": round(100.0 * (input_patches - output_patches) / input_patches, 2)
        if input_patches else 0.0,
        "total_alignments": int(fd.GetArray(names.TotalAlignments).GetValue(0)),
        "hausdorff": field(solved, names.HausdorffDistance),
        "hausdorff_percent": field(solved, names.HausdorffDistancePercent),
        "diagonal": size,
        "total_time_s": sum(timings.values()),
        "timings_s": timings,
        "valid": bool(fd.GetArray(names.Valid).GetValue(0)),
    }


def count_report(input_path, params, structure, counted, timings):
    """report.json of a count-only run: `counted` is QuadGrid's output without quads."""
    return {
        "input": os.path.abspath(input_path),
        "parameters": {"angle_tolerance": params.angle_tolerance, "voxelize": params.voxelize or None},
        "corners": structure.GetNumberOfPoints(),
        "edges": structure.GetNumberOfLines(),
        "faces": structure.GetFieldData().GetArray(names.FaceLabels).GetNumberOfTuples(),
        "genus": field(structure, names.Genus),
        "patches": field(counted, names.NumberOfPatches),
        "singular_vertices": field(counted, names.NumberOfSingularVertices),
        "separatrices": field(counted, names.NumberOfSeparatrices),
        "total_time_s": sum(timings.values()),
        "timings_s": timings,
    }


def map_report(mapping, seconds):
    """report.json's `polycube_map`: what vtkPolycubeMap made of the user's mesh."""
    polycube = mapping.GetOutput(0)
    repairs = polycube.GetFieldData().GetAbstractArray(names.MapRepairs)
    return {
        "charts": field(polycube, names.NumberOfCharts),
        "corners": field(polycube, names.NumberOfCorners),
        "repairs": [repairs.GetValue(i) for i in range(repairs.GetNumberOfValues())],
        "flipped": field(polycube, names.FlippedTriangles),
        "split_edges": field(polycube, names.SplitEdges),
        "deformed_from": "label flow" if field(polycube, names.MapGuided) else "mesh",
        "label_flow_iterations": field(polycube, names.LabelFlowIterations),
        "compactness": field(polycube, names.MapCompactness),
        "area_distortion": {"mean": field(polycube, names.AreaDistortionMean),
                            "max": field(polycube, names.AreaDistortionMax)},
        "angle_distortion": {"mean": field(polycube, names.AngleDistortionMean),
                             "max": field(polycube, names.AngleDistortionMax)},
        "triangles_in": mapping.GetInput().GetNumberOfCells(),
        "triangles_out": polycube.GetNumberOfCells(),
        "time_s": seconds,
    }


def original_report(original, mapped):
    """The keys of the layout on --original (LayoutTransfer's output)."""
    return {"original": os.path.abspath(original),
            "original_patches": field(mapped, names.NumberOfPatches),
            "original_singular_vertices": field(mapped, names.NumberOfSingularVertices),
            "original_unlocated_points": field(mapped, names.ModelUnlocatedPoints)}


def original_hex_report(hexes, seconds, error=None):
    """report.json's keys of the hex mesh carried into the model (HexTransfer's output; None with `error`)."""
    if hexes is None:
        return {"original_hex_cells": None, "original_hex_blocks": None, "original_hex_min_scaled_jacobian": None,
                "original_hex_mean_scaled_jacobian": None, "original_hex_inverted": None,
                "original_hex": {"error": error, "time_s": seconds}}
    value = lambda name: field(hexes, name)  # noqa: E731
    return {"original_hex_cells": value(names.NumberOfHexahedra),
            "original_hex_blocks": value(names.NumberOfBlocks),
            "original_hex_min_scaled_jacobian": value(names.MinScaledJacobian),
            "original_hex_mean_scaled_jacobian": value(names.MeanScaledJacobian),
            "original_hex_inverted": value(names.InvertedHexahedra),
            "original_hex": {"error": None, "padding_hexahedra": value(names.PaddingHexahedra),
                             "sliding_points": value(names.SlidingPoints),
                             "untangle_rounds": value(names.UntangleRounds),
                             "boundary_relax": {"rounds": value(names.RelaxRounds),
                                                "least_corner_before": value(names.RelaxLeastCornerBefore),
                                                "least_corner_after": value(names.RelaxLeastCornerAfter)},
                             "reshape_worst": {"passes": value(names.ReshapePasses),
                                               "min_scaled_jacobian_before": value(names.UntangledMinScaledJacobian),
                                               "mean_scaled_jacobian_before":
                                                   value(names.UntangledMeanScaledJacobian)},
                             "improve_worst": {"sweeps": value(names.ImproveSweeps),
                                               "moves": value(names.ImproveMoves),
                                               "min_scaled_jacobian_before": value(names.ReshapedMinScaledJacobian),
                                               "mean_scaled_jacobian_before":
                                                   value(names.ReshapedMeanScaledJacobian)},
                             "raise_mean": {"sweeps": value(names.SmoothSweeps),
                                            "moves": value(names.SmoothMoves),
                                            "min_scaled_jacobian_before": value(names.ImprovedMinScaledJacobian),
                                            "mean_scaled_jacobian_before": value(names.ImprovedMeanScaledJacobian)},
                             "harmonic": {"min_scaled_jacobian": value(names.HarmonicMinScaledJacobian),
                                          "mean_scaled_jacobian": value(names.HarmonicMeanScaledJacobian),
                                          "inverted": value(names.HarmonicInvertedHexahedra)},
                             "model_volume": value(names.ModelVolume), "hex_volume": value(names.HexMeshVolume),
                             "time_s": seconds}}


def original_hex_summary(report):
    """The hex mesh on the model in one line (the command line prints it)."""
    h = report["original_hex"]
    return ("hex on the original: %d hexahedra (%d padding), %d blocks; scaled Jacobian min %.3f, mean %.3f, %d "
            "inverted (after the harmonic extension: min %.3f, %d inverted; untangled: min %.3f, mean %.3f; reshaped "
            "around the worst, %d passes: min %.3f; worst improved: min %.3f, mean %.3f; mean raised, %d sweeps); "
            "volume %.4g of the model's %.4g (%.3f s)"
            % (report["original_hex_cells"], h["padding_hexahedra"], report["original_hex_blocks"],
               report["original_hex_min_scaled_jacobian"], report["original_hex_mean_scaled_jacobian"],
               report["original_hex_inverted"], h["harmonic"]["min_scaled_jacobian"], h["harmonic"]["inverted"],
               h["reshape_worst"]["min_scaled_jacobian_before"], h["reshape_worst"]["mean_scaled_jacobian_before"],
               h["reshape_worst"]["passes"], h["improve_worst"]["min_scaled_jacobian_before"],
               h["raise_mean"]["min_scaled_jacobian_before"], h["raise_mean"]["mean_scaled_jacobian_before"],
               h["raise_mean"]["sweeps"], h["hex_volume"], h["model_volume"], h["time_s"]))


def _distance(report):
    return "moved %.4g (%.2f%% of the diagonal)" % (report["hausdorff"], report["hausdorff_percent"])


def _from_mesh(report):
    if report.get("distance_from_mesh") is None:
        return ""
    return "; %.2f%% of the mesh's diagonal from the mesh" % report["distance_from_mesh_percent"]


def summary(report):
    """The run's result in one line (the command line prints it)."""
    if report["method"] == "planes":
        limit = report["parameters"]
        return "layout: %d patches in the input, %d within %.4g (%.2f%% of the diagonal): %s, %d planes merged%s" % (
            report["input_patches"], report["output_patches"], limit["max_distance"], limit["max_distance_percent"],
            _distance(report), report["total_alignments"], _from_mesh(report))
    if report["output_source"] == "quantized":
        return ("layout: %d patches in the input, %s by quantization alone, %d by the alignment steps (%d "
                "alignments): the output is the quantized polycube (%.2f%% fewer; --keep-optimized keeps the "
                "steps' result)%s" % (report["input_patches"], report["quantized_patches"],
                                      report["optimized_patches"], report["total_alignments"],
                                      report["reduction_percent"], _from_mesh(report)))
    return "layout: %d patches in the input, %s by quantization alone, %d optimised (%.2f%% fewer), %d alignments; %s%s" % (
        report["input_patches"], report["quantized_patches"], report["output_patches"],
        report["reduction_percent"], report["total_alignments"], _distance(report), _from_mesh(report))


def _input_lines(report):
    """Where the input came from: the file, and with --voxelize what the voxel polycube is."""
    lines = ["Input: `%s`" % report["input"]]
    mapped = report.get("polycube_map")
    if mapped is not None:
        lines += ["", "The input is an ordinary mesh, mapped to a polycube (`polycube.obj`; the mesh after the map's "
                  "splits: `original.obj`): %d charts, %d corners, %d repairs, %d flipped triangles; distortion: "
                  "area %.3f mean, %.3f max; angle %.3f mean, %.3f max. The layout below is computed on that "
                  "polycube and carried onto the mesh (`quadmesh_on_original.obj`); its distances are the "
                  "polycube's." % (mapped["charts"], mapped["corners"], len(mapped["repairs"]), mapped["flipped"],
                                   mapped["area_distortion"]["mean"], mapped["area_distortion"]["max"],
                                   mapped["angle_distortion"]["mean"], mapped["angle_distortion"]["max"])]
    voxel = report.get("voxelized")
    if voxel is not None:
        lines += ["", "The input is an ordinary mesh, voxelized (`--voxelize %d`, plane jitter %g, seed %d): the "
                  "voxel polycube is %.6g from the mesh (%.3f%% of the mesh's bounding-box diagonal); genus %d, the "
                  "mesh's %d.%s" % (voxel["resolution"], voxel["plane_jitter"], voxel["seed"], voxel["distance"],
                                    voxel["distance_percent"], voxel["polycube_genus"], voxel["mesh_genus"],
                                    "" if voxel["polycube_genus"] == voxel["mesh_genus"] else
                                    " **The voxels changed the shape's topology: use a larger N.**")]
        if report.get("distance_from_mesh") is not None:
            lines += ["", "The output is %.6g from the mesh (%.3f%% of its diagonal). The distances below are from "
                      "the voxel polycube, the input of the optimisation." % (
                          report["distance_from_mesh"], report["distance_from_mesh_percent"])]
    return lines


def report_markdown(report):
    """The results table as Markdown: the thesis's (chapter 6), or the plane-merging search's."""
    if report["method"] == "planes":
        return _planes_markdown(report)
    lines = ["# PolycubeLayout report", ""] + _input_lines(report) + ["",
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
              "", "Distance of the output from the input polycube (symmetric Hausdorff): %.6g world units, %.3f%% of "
              "its bounding-box diagonal (the Thesis method has no distance bound)." % (report["hausdorff"],
                                                                                      report["hausdorff_percent"]),
              ] + _hex_markdown(report) + _original_markdown(report) + _original_hex_markdown(report) + [
              "", "\"# quantized quad\" is the quantization-only reference (alpha = 1, beta = 0 from the start, same "
              "grid and constraints): how much of the reduction rounding alone gives."]
    if report.get("output_source") == "quantized":
        lines += ["", "The alignment steps ended with %d patches, more than quantization alone: the output (and "
                  "\"# opt. quad\") is the quantized polycube (`--keep-optimized` writes the steps' result)."
                  % report["optimized_patches"]]
    return "\n".join(lines) + "\n"


def _planes_markdown(report):
    limit = report["parameters"]
    lines = ["# PolycubeLayout report", ""] + _input_lines(report) + ["",
             "Method: plane merging, the coarsest layout found within %.6g world units (%.3f%% of the bounding-box "
             "diagonal) of the input polycube." % (limit["max_distance"], limit["max_distance_percent"]), "",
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
    lines += _hex_markdown(report) + _original_markdown(report) + _original_hex_markdown(report)
    return "\n".join(lines) + "\n"


def count_markdown(report):
    """report.md of a count-only run."""
    lines = ["# PolycubeLayout input layout", ""] + _input_lines(report) + [
        "", "| corners | edges | faces | genus | patches | singular vertices | separatrices |",
        "|---|---|---|---|---|---|---|",
        "| %d | %d | %d | %d | %d | %d | %d |" % (report["corners"], report["edges"], report["faces"], report["genus"],
                                              report["patches"], report["singular_vertices"], report["separatrices"])]
    return "\n".join(lines) + "\n"


def _original_markdown(report):
    if report.get("original") is None:
        return []
    return ["", "On the original model `%s` (`quadmesh_on_original.obj`): %d patches, %d singular vertices, as on "
            "the polycube." % (report["original"], report["original_patches"], report["original_singular_vertices"])]


def _original_hex_markdown(report):
    hexes = report.get("original_hex")
    if hexes is None:
        return []
    if hexes["error"] is not None:
        return ["", "No hex mesh of the model: %s" % hexes["error"]]
    return ["", "Hex mesh of the model (`hexmesh_on_original.vtu`, `hexmesh_on_original.mesh`): %d hexahedra (%d in "
            "the padding layer), %d blocks; scaled Jacobian min %.3f, mean %.3f, %d inverted (after the harmonic "
            "extension, before untangling: min %.3f, mean %.3f, %d inverted; %d rounds, %d boundary points slid; "
            "untangled: min %.3f, mean %.3f; reshaped around the worst, %d passes: min %.3f, mean %.3f; then %d "
            "sweeps improving the worst, %d moves: min %.3f, mean %.3f; then %d sweeps raising the mean, %d moves); "
            "volume %.6g, the model's %.6g." % (
                report["original_hex_cells"], hexes["padding_hexahedra"], report["original_hex_blocks"],
                report["original_hex_min_scaled_jacobian"], report["original_hex_mean_scaled_jacobian"],
                report["original_hex_inverted"], hexes["harmonic"]["min_scaled_jacobian"],
                hexes["harmonic"]["mean_scaled_jacobian"], hexes["harmonic"]["inverted"], hexes["untangle_rounds"],
                hexes["sliding_points"], hexes["reshape_worst"]["min_scaled_jacobian_before"],
                hexes["reshape_worst"]["mean_scaled_jacobian_before"], hexes["reshape_worst"]["passes"],
                hexes["improve_worst"]["min_scaled_jacobian_before"],
                hexes["improve_worst"]["mean_scaled_jacobian_before"], hexes["improve_worst"]["sweeps"],
                hexes["improve_worst"]["moves"], hexes["raise_mean"]["min_scaled_jacobian_before"],
                hexes["raise_mean"]["mean_scaled_jacobian_before"], hexes["raise_mean"]["sweeps"],
                hexes["raise_mean"]["moves"], hexes["hex_volume"], hexes["model_volume"])]


def _hex_markdown(report):
    if report.get("hex_cells") is None:
        return []
    quantized = "" if report.get("quantized_hex_blocks") is None else \
        ", %d in the quantized polycube" % report["quantized_hex_blocks"]
    return ["", "Hex mesh of the output (`hexmesh.vtu`, `hexmesh.mesh`): %d hexahedra; base-complex blocks: %s in "
            "the input%s, %d in the output." % (report["hex_cells"], or_dash(report["input_hex_blocks"]), quantized,
                                                 report["output_hex_blocks"])]

