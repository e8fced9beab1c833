"""The files of a run, with fixed names (README, "Outputs"), from a pipeline.RunResult or CountResult."""
import json
import os

from . import io
from . import arraynames as names
from . import report as reporting


class OutputError(Exception):
    pass


# after_hex.png: each block shrunk to this fraction about its centre.
HEX_PICTURE_SHRINK = 0.8


def write_outputs(result, folder, pictures=True, log=print):
    """Every file of a whole run into `folder`; pictures need a display (an X server or Xvfb). Raises
    OutputError when a picture cannot be rendered."""
    os.makedirs(folder, exist_ok=True)
    out = lambda name: os.path.join(folder, name)  # noqa: E731
    io.write_vtp(result.optimized_structure, out("optimized_structure.vtp"))
    io.write_vtp(result.optimized_surface, out("optimized_polycube.vtp"))
    io.write_obj(result.optimized_surface, out("optimized_polycube.obj"), group_array=None)
    io.write_vtp(result.quadmesh, out("quadmesh.vtp"))
    io.write_vtp(result.separatrices, out("separatrices.vtp"))
    io.write_obj(result.quadmesh, out("quadmesh.obj"))
    io.write_vtp(result.first_step, out("first_step_pairs_dummies.vtp"))
    io.write_vtp(result.voronoi_edges, out("first_step_voronoi.vtp"))
    io.write_vtp(result.structure, out("input_structure.vtp"))
    input_quads = result.input_quadmesh.GetNumberOfCells() > 0  # not built for huge inputs
    if input_quads:
        io.write_vtp(result.input_quadmesh, out("input_quadmesh.vtp"))
    io.write_vtp(result.input_separatrices, out("input_separatrices.vtp"))
    if result.hexmesh is not None:
        io.write_vtu(result.hexmesh, out("hexmesh.vtu"))
        io.write_medit(result.hexmesh, out("hexmesh.mesh"))
        io.write_vtu(result.hex_blocks, out("hex_blocks.vtu"))
        io.write_vtp(result.hex_singular_edges, out("hex_singular_edges.vtp"))
    if result.map_polycube is not None:  # the polycube map of the user's mesh, same points and triangles
        io.write_obj(result.map_polycube, out("polycube.obj"), group_array=None)
        io.write_obj(result.map_model, out("original.obj"), group_array=None)
        io.write_vtp(result.map_polycube, out("polycube.vtp"))
        io.write_vtp(result.map_model, out("original.vtp"))
    if result.quadmesh_on_original is not None:
        io.write_vtp(result.quadmesh_on_original, out("quadmesh_on_original.vtp"))
        io.write_obj(result.quadmesh_on_original, out("quadmesh_on_original.obj"))
        io.write_vtp(result.separatrices_on_original, out("separatrices_on_original.vtp"))
    if result.hexmesh_on_original is not None:
        io.write_vtu(result.hexmesh_on_original, out("hexmesh_on_original.vtu"))
        io.write_medit(result.hexmesh_on_original, out("hexmesh_on_original.mesh"))
    if pictures:
        _pictures(result, out, input_quads)
    _write_reports(result.report, out, reporting.report_markdown(result.report))


def write_count_outputs(result, folder):
    """The files of a count-only run: report.json, report.md, input_structure.vtp, input_separatrices.vtp."""
    os.makedirs(folder, exist_ok=True)
    out = lambda name: os.path.join(folder, name)  # noqa: E731
    io.write_vtp(result.structure, out("input_structure.vtp"))
    io.write_vtp(result.separatrices, out("input_separatrices.vtp"))
    _write_reports(result.report, out, reporting.count_markdown(result.report))


def _write_reports(report, out, markdown):
    with open(out("report.json"), "w") as f:
        json.dump(report, f, indent=1)
        f.write("\n")
    with open(out("report.md"), "w") as f:
        f.write(markdown)


def _pictures(result, out, input_quads):
    from .rendering import render_vtp_in_subprocess
    bounds = list(result.surface.GetBounds())  # the same camera for every picture of the polycube
    try:
        if input_quads:
            render_vtp_in_subprocess(out("input_quadmesh.vtp"), names.PatchColor, out("before.png"), bounds=bounds,
                                     lines_vtp=out("input_separatrices.vtp"))
        render_vtp_in_subprocess(out("quadmesh.vtp"), names.PatchColor, out("after.png"), bounds=bounds,
                                 lines_vtp=out("separatrices.vtp"))
        if result.hexmesh is not None:  # the blocks apart (shrunk), so the inside shows
            render_vtp_in_subprocess(out("hex_blocks.vtu"), names.BlockColor, out("after_hex.png"), bounds=bounds,
                                     lines_vtp=out("hex_singular_edges.vtp"), shrink=HEX_PICTURE_SHRINK)
        if result.quadmesh_on_original is not None:
            model = result.quadmesh_on_original.GetBounds()
            # The same camera, unless the model lies elsewhere (a polycube map in its own unit box).
            centre = [(model[2 * a] + model[2 * a + 1]) / 2 for a in range(3)]
            inside = all(bounds[2 * a] <= centre[a] <= bounds[2 * a + 1] for a in range(3))
            render_vtp_in_subprocess(out("quadmesh_on_original.vtp"), names.PatchColor, out("after_original.png"),
                                     bounds=bounds if inside else list(model),
                                     lines_vtp=out("separatrices_on_original.vtp"))
        if result.hexmesh_on_original is not None:  # the model's hexahedra, shrunk each about its centre
            render_vtp_in_subprocess(out("hexmesh_on_original.vtu"), names.BlockColor, out("after_hex_original.png"),
                                     bounds=list(result.hexmesh_on_original.GetBounds()), shrink=HEX_PICTURE_SHRINK)
    except (RuntimeError, OSError) as e:
        raise OutputError("%s (use --no-pictures to skip the pictures)" % e)
