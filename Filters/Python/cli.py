"""polycube-layout: one command from a polycube (or, with --voxelize, any closed mesh) to its coarse layout.

    ./polycube-layout [INPUT] [-o DIR] [options]

Runs PolycubeExtract -> VoronoiAdjacency -> DummyEdges -> AlignmentSolve -> QuadGrid (and HexGrid) and
writes, into DIR (default out/), files with fixed names (see README.md, "Outputs"). Everything is written to
a temporary folder first and moved into DIR only when the whole run succeeded: a failure leaves nothing
half-written. Mistakes in the command (options, the output folder) are found before any work.
Exit status: 0 on success, 1 on bad input or a failed stage (the message says what and where), 2 on usage.
"""
import argparse
import math
import os
import shutil
import sys
import tempfile
import time

from . import outputs, pipeline

OUTPUTS = ("optimized_polycube.obj and .vtp, quadmesh.obj (one group per patch) and .vtp, separatrices.vtp, "
           "hexmesh.vtu and hexmesh.mesh (MEDIT) with hex_blocks.vtu and hex_singular_edges.vtp, report.json, "
           "report.md, before.png, after.png, after_hex.png, the input's structure and layout (input_*.vtp), "
           "the first step's pairs and dummies (first_step_*.vtp); for an ordinary mesh (mapped) or with --original "
           "also quadmesh_on_original.obj and .vtp, separatrices_on_original.vtp, after_original.png, and for a "
           "mapped mesh polycube.obj and original.obj")

# Options of the thesis method alone (--method thesis): given with plane merging they are a usage error,
# as --max-distance is with the thesis method.
THESIS_ONLY = ("--alpha", "--beta", "--max-iterations", "--node-limit", "--keep-optimized", "--save-models",
               "--hold-planes-apart")


# Options that name one model's files: a batch (polycube-layout batch) runs many models, so it has neither.
SINGLE_MODEL_ONLY = ("--original", "--save-models")


def parse_arguments(argv):
    p = argparse.ArgumentParser(
        prog="polycube-layout",
        description="The coarsest quad layout (and hex mesh) of a polycube within a distance you choose: its "
                    "neighbouring face planes merged while the polycube stays valid (plane merging, the default), "
                    "or the thesis's algorithm 5.1 (integer QP steps on a grid, --method thesis). "
                    "'polycube-layout batch --help': many models at once.",
        epilog="With no INPUT, runs on the bundled Data/bunny_polycube.obj. Outputs: " + OUTPUTS + ". "
               "Options marked (thesis) apply to --method thesis only.")
    p.add_argument("input", nargs="?", default=os.environ.get("POLYCUBE_DEFAULT_INPUT"),
                   help="a polycube surface, or any closed triangle mesh, which is mapped to a polycube first and "
                        "gets the layout on itself (OBJ, PLY, STL, VTP, VTK or OFF)")
    p.add_argument("-o", "--output", default="out", metavar="DIR",
                   help="output folder, made if missing (default: %(default)s)")
    add_run_options(p)
    p.add_argument("-q", "--quiet", action="store_true", help="print only errors")
    args = p.parse_args(argv)
    check_usage(p, args)
    return args


def add_run_options(p, single_model=True):
    """The options of one run (all but INPUT, -o and -q) on parser `p`; returns their argparse actions, from which
    run_options_argv gives them back as arguments. single_model=False leaves out SINGLE_MODEL_ONLY."""
    d = pipeline.Parameters()  # the filters' own defaults
    first = len(p._actions)
    p.add_argument("--method", choices=sorted(pipeline.METHODS), default=d.method_name,
                   help="planes: the coarsest layout found within --max-distance of the input (plane merging); "
                        "thesis: the thesis's algorithm 5.1 (integer QP steps on the grid) (default %(default)s)")
    limit = p.add_mutually_exclusive_group()
    limit.add_argument("--max-distance", type=distance, metavar="D",
                       help="(planes) how far the surface may move (symmetric Hausdorff distance to the input), in "
                            "world units; 0 keeps the input's layout")
    limit.add_argument("--max-distance-percent", type=distance, metavar="P",
                       # argparse %-formats help texts: "%%" is a percent sign
                       help="(planes) the same in %% of the input's bounding-box diagonal (default " + "%g" % (
                           d.max_distance if d.max_distance_unit == pipeline.PERCENT else float("nan")) + "%%)")
    p.add_argument("--alpha", type=float, help="(thesis) weight of E_shape in the alignment steps (default %g)" % d.alpha)
    p.add_argument("--beta", type=float, help="(thesis) weight of E_align in the alignment steps (default %g)" % d.beta)
    p.add_argument("--grid-spacing", type=float,
                   help="world units per grid cell (the thesis's integer grid; the quad mesh's cells): 0 uses "
                        "--grid-resolution (default %g)" % d.grid_spacing)
    p.add_argument("--grid-resolution", type=int,
                   help="grid cells along the longest side when --grid-spacing is 0 (default %d; with --voxelize N, "
                        "N)" % d.grid_resolution)
    p.add_argument("--hold-planes-apart", action="store_true",
                   help="(thesis) with --grid-spacing 0: raise --grid-resolution, when needed, to the smallest at which "
                        "every two planes of the input are a cell apart (said so), so rounding merges none of them; "
                        "for a grid too coarse for the input")
    p.add_argument("--max-iterations", type=int,
                   help="(thesis) alignment steps at most (default %d)" % d.max_iterations)
    p.add_argument("--angle-tolerance", type=float, default=d.angle_tolerance,
                   help="largest angle of a cell normal from its axis, degrees (default %(default)g)")
    p.add_argument("--time-limit", type=float, default=d.time_limit, metavar="SECONDS",
                   help="thesis: per solve, reached, the best solution found is used and reported as not proven, "
                        "with its gap; planes: the whole search, reached, the best found (default %(default)g: none)")
    p.add_argument("--node-limit", type=int, metavar="NODES",
                   help="(thesis) branch-and-bound nodes per solve, likewise (default %d)" % d.node_limit)
    p.add_argument("--keep-optimized", action="store_true",
                   help="(thesis) output the alignment steps' result even when quantization alone gives fewer "
                        "patches (by default the one with fewer patches is written; report.json says which)")
    p.add_argument("--count-only", action="store_true",
                   help="only count the input's own layout (patches, singular vertices, corners), from its faces "
                        "and planes without building quads: any size; writes report.json and the separatrices")
    p.add_argument("--fidelity", type=float, default=d.fidelity,
                   help="an ordinary mesh's polycube map (vtkPolycubeMap): weight of each triangle's distance from "
                        "its chart's axis (default %(default)g)")
    p.add_argument("--compactness", type=float, default=d.compactness,
                   help="the same map: weight of the chart boundaries, less along sharp features (default "
                        "%(default)g); when it gives no map, the map tries it times 1/2, 4, 1/4 and 2 in turn")
    p.add_argument("--fixed-compactness", action="store_true",
                   help="the same map: --compactness only, no other values tried when it gives no map")
    p.add_argument("--voxelize", type=int, default=d.voxelize, metavar="N",
                   help="make a polycube of any closed mesh first: N voxels along its longest side "
                        "(vtkVoxelPolycube; the report gives the distances from the mesh; default: the input is a "
                        "polycube)")
    p.add_argument("--plane-jitter", type=float, default=d.plane_jitter, metavar="J",
                   help="with --voxelize: move each face plane by a random offset of at most J voxels, < 0.5 "
                        "(default %(default)g)")
    p.add_argument("--seed", type=int, default=d.seed, help="with --voxelize: seed of the plane offsets "
                                                            "(default %(default)d)")
    p.add_argument("--no-pictures", action="store_true",
                   help="do not render before.png, after.png and after_hex.png (pictures need a display; the "
                        "command runs a private Xvfb when there is none)")
    if single_model:
        p.add_argument("--original", metavar="MODEL",
                       help="the model the polycube was made from (a polycube map: the polycube's vertices and cells, "
                            "other positions): also write the layout on it (quadmesh_on_original.obj, "
                            "after_original.png)")
    p.add_argument("--no-hex", action="store_true",
                   help="skip the hex meshes (hexmesh.vtu, hexmesh.mesh and, with a model, hexmesh_on_original.*) "
                        "and the hex block counts")
    p.add_argument("--hex-resolution", type=int, default=d.hex_resolution, metavar="N",
                   help="hexahedra along the output polycube's longest side (default: one per grid cell)")
    p.add_argument("--no-padding", action="store_true",
                   help="the hex mesh of the model without its padding layer (a hexahedron with two faces on a "
                        "smooth part of the surface is then flattened)")
    p.add_argument("--fixed-hex-boundary", action="store_true",
                   help="the hex mesh of the model: every boundary point where the surface map puts it (by default "
                        "they slide on it, and along its sharp features, while the boundary is evened out and the "
                        "inside untangled)")
    if single_model:
        p.add_argument("--save-models", metavar="DIR",
                       help="(thesis) write each step's model as an LP file into DIR, with the solver's start "
                            "(STEP.start, for polycube-solve --start); a step solved again keeps its earlier models as "
                            "STEP.solve1.lp, ...")
    return p._actions[first:]


def check_usage(p, args):
    """Every mistake in the command itself, before any work (argparse's error: exit status 2)."""
    if not args.input:
        p.error("no INPUT given and no bundled default")
    if getattr(args, "hex_resolution", 0) < 0:
        p.error("--hex-resolution must be >= 0 (hexahedra along the longest side; 0: one per grid cell), not %d"
                % args.hex_resolution)
    if args.original and args.count_only:
        p.error("--original carries the optimised layout to the model; --count-only does not optimise")
    check_run_options(p, args)
    if os.path.exists(args.output) and not os.path.isdir(args.output):
        p.error("-o %s: is a file; the output is a folder (give a new or existing folder)" % args.output)
    if args.save_models and os.path.exists(args.save_models) and not os.path.isdir(args.save_models):
        p.error("--save-models %s: is a file; the models go into a folder" % args.save_models)


def check_run_options(p, args):
    """The mistakes among add_run_options' options (a single run's and a batch's)."""
    if args.method == "thesis" and (args.max_distance is not None or args.max_distance_percent is not None):
        p.error("--max-distance and --max-distance-percent bound --method planes; the thesis method has no distance "
                "bound (its distance is reported)")
    if args.method == "planes":
        given = [option for option in THESIS_ONLY
                 if getattr(args, option[2:].replace("-", "_"), None) not in (None, False)]
        if given:
            p.error("%s %s the thesis method's (--method thesis); plane merging (the default) has no %s" % (
                ", ".join(given), "is" if len(given) == 1 else "are",
                "such option" if len(given) == 1 else "such options"))


def run_options_argv(args, actions):
    """The options among `actions` (add_run_options') that `args` sets to other than their defaults, as arguments
    again: what a batch gives each of its single runs."""
    argv = []
    for action in actions:
        value = getattr(args, action.dest)
        if value == action.default:
            continue
        option = action.option_strings[-1]
        if action.nargs == 0:  # a flag (store_true)
            argv.append(option)
        else:
            argv += [option, repr(value) if isinstance(value, float) else str(value)]
    return argv


def distance(text):
    """A distance argument: a finite number >= 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not a number" % text)
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError("a distance must be a finite number >= 0; got %s" % text)
    return value


def parameters_of(args):
    d = pipeline.Parameters()
    if args.max_distance is not None:
        max_distance, unit = args.max_distance, pipeline.WORLD
    elif args.max_distance_percent is not None:
        max_distance, unit = args.max_distance_percent, pipeline.PERCENT
    else:
        max_distance, unit = d.max_distance, d.max_distance_unit
    given = lambda value, default: default if value is None else value  # noqa: E731
    # A voxelized input is on the voxels' grid: N cells, so its planes stay a cell apart but for the jitter
    # (a coarser default grid crowds them: bunny00 at 40 voxels has no grid point at 32 cells).
    resolution = d.grid_resolution if not args.voxelize or args.grid_spacing is not None else args.voxelize
    return pipeline.Parameters(method=pipeline.METHODS[args.method], max_distance=max_distance,
                               max_distance_unit=unit, alpha=given(args.alpha, d.alpha), beta=given(args.beta, d.beta),
                               grid_spacing=given(args.grid_spacing, d.grid_spacing),
                               grid_resolution=given(args.grid_resolution, resolution),
                               hold_planes_apart=args.hold_planes_apart,
                               max_iterations=given(args.max_iterations, d.max_iterations),
                               angle_tolerance=args.angle_tolerance, time_limit=args.time_limit,
                               node_limit=given(args.node_limit, d.node_limit),
                               keep_fewer_patches=not args.keep_optimized, voxelize=args.voxelize,
                               plane_jitter=args.plane_jitter, seed=args.seed, hex=not args.no_hex,
                               hex_resolution=args.hex_resolution, padding=not args.no_padding,
                               slide_boundary=not args.fixed_hex_boundary,
                               fidelity=args.fidelity, compactness=args.compactness,
                               search_compactness=not args.fixed_compactness)


def staging_folder(output):
    """The temporary folder beside DIR that the outputs are written to first; an OSError names DIR."""
    parent = os.path.dirname(output)
    try:
        os.makedirs(parent, exist_ok=True)
        return tempfile.mkdtemp(prefix=".polycube-layout-", dir=parent)
    except OSError as e:
        raise UsageError("-o %s: cannot write there (%s)" % (output, e.strerror or e))


class UsageError(Exception):
    pass


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["batch"]:
        from . import batch
        return batch.main(argv[1:])
    args = parse_arguments(argv)
    say = (lambda *a: None) if args.quiet else (lambda *a: print(*a, flush=True))
    output = os.path.abspath(args.output)
    try:
        staging = staging_folder(output)
    except UsageError as e:
        print("polycube-layout: error: %s" % e, file=sys.stderr)
        return 2
    started = time.time()
    try:
        for path, what in ((args.input, "INPUT"), (args.original, "--original")):
            if path is not None and os.path.isdir(path):
                raise pipeline.PipelineError("%s '%s' is a folder, not a surface file" % (what, path))
            if path is not None and not os.path.isfile(path):
                raise pipeline.PipelineError("cannot read %s '%s': no such file" % (what, path))
        params = parameters_of(args)
        if args.count_only:
            outputs.write_count_outputs(pipeline.count(args.input, params, log=say), staging)
        else:
            result = pipeline.run(args.input, params, log=say, models_dir=args.save_models, original=args.original)
            outputs.write_outputs(result, staging, pictures=not args.no_pictures, log=say)
        os.makedirs(output, exist_ok=True)
        for name in sorted(os.listdir(staging)):
            os.replace(os.path.join(staging, name), os.path.join(output, name))
        say("wrote %s (%.2f s)" % (os.path.relpath(output), time.time() - started))
        return 0
    except (pipeline.PipelineError, outputs.OutputError) as e:
        print("polycube-layout: error: %s" % e, file=sys.stderr)
        return 1
    except OSError as e:  # the outputs could not be written or moved (a full disk, a vanished folder)
        print("polycube-layout: error: writing %s: %s" % (output, e), file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(staging, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
