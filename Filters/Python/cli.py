"""polycube-layout: one command from a polycube file to its optimised quad layout.

    ./polycube-layout [INPUT] [-o DIR] [options]

Runs PolycubeExtract -> VoronoiAdjacency -> DummyEdges -> AlignmentSolve -> QuadGrid and writes, into DIR
(default out/), files with fixed names (see README.md, "Outputs"). Everything is written to a temporary
folder first and moved into DIR only when the whole run succeeded: a failure leaves nothing half-written.
Exit status: 0 on success, 1 on bad input or a failed stage (the message says what and where), 2 on usage.
"""
import argparse
import math
import os
import shutil
import sys
import tempfile
import time

from . import pipeline


def parse_arguments(argv):
    d = pipeline.Parameters()  # the filters' own defaults
    p = argparse.ArgumentParser(
        prog="polycube-layout",
        description="Align a polycube's corners (integer QP) and extract a coarse quad layout.",
        epilog="With no INPUT, runs on the bundled Data/bunny_polycube.obj. Outputs: optimized_polycube.obj, "
               "quadmesh.obj (one group per patch), report.json, report.md, before.png, after.png, and VTP "
               "files with every array.")
    p.add_argument("input", nargs="?", default=os.environ.get("POLYCUBE_DEFAULT_INPUT"),
                   help="polycube surface (OBJ, PLY, STL, VTP, VTK or OFF)")
    p.add_argument("-o", "--output", default="out", metavar="DIR", help="output folder (default: %(default)s)")
    p.add_argument("--method", choices=sorted(pipeline.METHODS), default=method_name(d.method),
                   help="planes: the coarsest layout found within --max-distance of the input (plane merging); "
                        "thesis: the thesis's algorithm 5.1 (integer QP steps on the grid) (default %(default)s)")
    limit = p.add_mutually_exclusive_group()
    limit.add_argument("--max-distance", type=distance, metavar="D",
                       help="with --method planes: how far the surface may move (symmetric Hausdorff distance to "
                            "the input), in world units; 0 keeps the input's layout")
    limit.add_argument("--max-distance-percent", type=distance, metavar="P",
                       # argparse %-formats help texts: "%%" is a percent sign
                       help="the same in %% of the input's bounding-box diagonal (default " + "%g" % (
                           d.max_distance if d.max_distance_unit == pipeline.PERCENT else float("nan")) + "%%)")
    p.add_argument("--alpha", type=float, default=d.alpha,
                   help="weight of E_shape in the alignment steps (default %(default)g)")
    p.add_argument("--beta", type=float, default=d.beta,
                   help="weight of E_align in the alignment steps (default %(default)g)")
    p.add_argument("--grid-spacing", type=float, default=d.grid_spacing,
                   help="world units per grid cell; 0 uses --grid-resolution (default %(default)g)")
    p.add_argument("--grid-resolution", type=int, default=d.grid_resolution,
                   help="grid cells along the longest side when --grid-spacing is 0 (default %(default)d)")
    p.add_argument("--max-iterations", type=int, default=d.max_iterations,
                   help="alignment steps at most (default %(default)d)")
    p.add_argument("--angle-tolerance", type=float, default=d.angle_tolerance,
                   help="largest angle of a cell normal from its axis, degrees (default %(default)g)")
    p.add_argument("--time-limit", type=float, default=d.time_limit, metavar="SECONDS",
                   help="per solve; reached, the best solution found is used and reported as not proven, with "
                        "its gap (default %(default)g: none)")
    p.add_argument("--node-limit", type=int, default=d.node_limit, metavar="NODES",
                   help="branch-and-bound nodes per solve, likewise (default %(default)d)")
    p.add_argument("--keep-optimized", action="store_true",
                   help="output the alignment steps' result even when quantization alone gives fewer patches "
                        "(by default the one with fewer patches is written; report.json says which)")
    p.add_argument("--count-only", action="store_true",
                   help="only count the input's own layout (patches, singular vertices, corners), from its faces "
                        "and planes without building quads: any size; writes report.json and the separatrices")
    p.add_argument("--voxelize", type=int, default=d.voxelize, metavar="N",
                   help="make a polycube of any closed mesh first: N voxels along its longest side "
                        "(vtkVoxelPolycube; default: the input is a polycube)")
    p.add_argument("--plane-jitter", type=float, default=d.plane_jitter, metavar="J",
                   help="with --voxelize: move each face plane by a random offset of at most J voxels, < 0.5 "
                        "(default %(default)g)")
    p.add_argument("--seed", type=int, default=d.seed, help="with --voxelize: seed of the plane offsets "
                                                            "(default %(default)d)")
    p.add_argument("--no-pictures", action="store_true",
                   help="do not render before.png, after.png and after_hex.png")
    p.add_argument("--original", metavar="MODEL",
                   help="the model the polycube was made from (a polycube map: the polycube's vertices and cells, "
                        "other positions): also write the layout on it (quadmesh_on_original.obj, "
                        "after_original.png)")
    p.add_argument("--no-hex", action="store_true",
                   help="skip the hex mesh (hexmesh.vtu, hexmesh.mesh) and the hex block counts")
    p.add_argument("--save-models", metavar="DIR",
                   help="write each step's model as an LP file into DIR, with the solver's start (STEP.start, for "
                   "polycube-solve --start); a step solved again keeps its earlier models as STEP.solve1.lp, ...")
    p.add_argument("-q", "--quiet", action="store_true", help="print only errors")
    args = p.parse_args(argv)
    if not args.input:
        p.error("no INPUT given and no bundled default")
    if args.original and args.count_only:
        p.error("--original carries the optimised layout to the model; --count-only does not optimise")
    if args.method == "thesis" and (args.max_distance is not None or args.max_distance_percent is not None):
        p.error("--max-distance and --max-distance-percent bound --method planes; the thesis method has no distance "
                "bound (its distance is reported)")
    return args


def distance(text):
    """A distance argument: a finite number >= 0."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not a number" % text)
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError("a distance must be a finite number >= 0; got %s" % text)
    return value


def method_name(value):
    return [name for name, v in pipeline.METHODS.items() if v == value][0]


def parameters_of(args):
    method = pipeline.METHODS[args.method]
    d = pipeline.Parameters()
    if args.max_distance is not None:
        max_distance, unit = args.max_distance, pipeline.WORLD
    elif args.max_distance_percent is not None:
        max_distance, unit = args.max_distance_percent, pipeline.PERCENT
    else:
        max_distance, unit = d.max_distance, d.max_distance_unit
    return pipeline.Parameters(method=method, candidate_mode=pipeline.CANDIDATES[method], max_distance=max_distance,
                               max_distance_unit=unit, alpha=args.alpha, beta=args.beta, grid_spacing=args.grid_spacing,
                               grid_resolution=args.grid_resolution, max_iterations=args.max_iterations,
                               angle_tolerance=args.angle_tolerance, time_limit=args.time_limit,
                               node_limit=args.node_limit, keep_fewer_patches=not args.keep_optimized,
                               voxelize=args.voxelize, plane_jitter=args.plane_jitter, seed=args.seed,
                               hex=not args.no_hex)


def main(argv=None):
    args = parse_arguments(sys.argv[1:] if argv is None else argv)
    say = (lambda *a: None) if args.quiet else (lambda *a: print(*a, flush=True))
    output = os.path.abspath(args.output)
    parent = os.path.dirname(output)
    os.makedirs(parent, exist_ok=True)
    staging = tempfile.mkdtemp(prefix=".polycube-layout-", dir=parent)
    started = time.time()
    try:
        params = parameters_of(args)
        if args.count_only:
            pipeline.write_count_outputs(pipeline.count(args.input, params, log=say), staging)
        else:
            result = pipeline.run(args.input, params, log=say, models_dir=args.save_models, original=args.original)
            pipeline.write_outputs(result, staging, pictures=not args.no_pictures, log=say)
        os.makedirs(output, exist_ok=True)
        for name in sorted(os.listdir(staging)):
            os.replace(os.path.join(staging, name), os.path.join(output, name))
        say("wrote %s (%.2f s)" % (os.path.relpath(output), time.time() - started))
        return 0
    except pipeline.PipelineError as e:
        print("polycube-layout: error: %s" % e, file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(staging, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
