# SPDX-License-Identifier: BSD-3-Clause
"""The SpringBlend command-line tool.

    python3 -m springblend blend SOURCE TARGET [--steps N | --alpha A] [--obstacle F]... [--anchors IDS|FILE] -o DIR
    python3 -m springblend blend SOURCE TARGET1 TARGET2 ... --weights W0,W1,W2,... -o DIR
    python3 -m springblend demo [-o DIR] [--steps N]
    python3 -m springblend analyze SOURCE TARGET [--steps N | --alpha A] [--peers] [--obstacle F]... -o DIR
    python3 -m springblend bake SOURCE TARGET... [--inbetweens 0.25,0.5,0.75] -o RIG.usd

`blend` writes one .vtu per step with a .pvd collection (ParaView opens it as an animation),
the blended surface of each step in the source's format (same points and cells; an OBJ source's
vt, vn and f lines are kept), and report.csv with the global metrics of the spring blend and of
the linear blend per step; with `-o FILE.usd` (.usda, .usdc) it writes the steps as one USD point
cache instead (springblend.usd). `bake` writes a USD blend-shape rig whose in-betweens are spring
blends (springblend.bake). `analyze` measures the distortion of both blends over Alpha and
writes distortion.csv, distortion.png and distortion-map.png.

A refusal is one line `springblend: error: FILE: what is wrong` and exit status 1, before any
output folder is made; a bad option is refused by the argument parser (exit status 2).
"""
import argparse
import csv
import functools
import math
import os
import sys
import time

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

from . import meshio, rig, usd
from .messages import SpringBlendError, install
from .runs import (REPORT_COLUMNS, OutputFolder, Progress, add_shape_arguments, field,
                   integer_in, make_filter, make_network, read_inputs, report_rows, shape_count,
                   surface_extension, watch, weights_text, write_pvd)

# The options that take a value: a value that looks like a negative number ("-0.2,0.7,0.5")
# is that value, not an option.
_VALUE_OPTIONS = ("--weights", "--alpha", "--steps", "--tolerance", "--max-iterations",
                  "--bending-stiffness", "--shell-thickness", "--anchors", "--obstacle", "--inbetween", "--channels",
                  "--inbetweens", "--fps", "--meters-per-unit", "--volume-stiffness",
                  "--area-stiffness")


# ---------------------------------------------------------------------------------------------
# Option values, checked by the argument parser before anything runs.

def _number(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got '{text}'")
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got '{text}'")
    return value


def _number_in(low, high, low_open=False):
    bounds = (f">= {low:g}" if high >= 1e299 else  # VTK_DOUBLE_MAX: no upper bound
              f"in ({low:g}, {high:g}]" if low_open else f"in [{low:g}, {high:g}]")

    def parse(text):
        value = _number(text)
        if value < low or value > high or (low_open and value == low):
            raise argparse.ArgumentTypeError(f"expected a number {bounds}, got '{text}'")
        return value
    return parse


def _weights(text):
    try:
        values = [float(w) for w in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers separated by commas, got '{text}'")
    if len(values) < 2 or not all(math.isfinite(w) for w in values):
        raise argparse.ArgumentTypeError(
            f"expected one finite number per shape, source first, got '{text}'")
    return values


def _join_negative_values(argv):
    """`--weights -0.2,0.7,0.5` as `--weights=-0.2,0.7,0.5` (argparse takes a word that starts
    with '-' for an option)."""
    out, i = [], 0
    while i < len(argv):
        word = argv[i]
        following = argv[i + 1] if i + 1 < len(argv) else ""
        if (word in _VALUE_OPTIONS and len(following) > 1 and following[0] == "-"
                and (following[1].isdigit() or following[1] == ".")):
            out.append(f"{word}={following}")
            i += 2
            continue
        out.append(word)
        i += 1
    return out


def run_blend(source_path, target_paths, out_dir, alphas, options, weights=None, progress=None):
    """Blend SOURCE into the TARGETs at each alpha (or once with `weights`); returns the rows.

    Raises SpringBlendError (nothing written) when an input or an option is refused."""
    messages = install()
    progress = progress or Progress()
    messages.on_warning = lambda line: progress.say(f"springblend: warning: {line}")
    obstacle_paths = list(getattr(options, "obstacle", None) or [])
    to_usd = usd.is_usd_path(out_dir)
    if to_usd:  # one USD file, checked before anything is solved
        output, stage_options = usd.prepare_output(out_dir, options)
        usd_frames = []
    else:
        output = OutputFolder(out_dir)
    source, targets, obstacles = read_inputs(source_path, target_paths, obstacle_paths, messages,
                                             options)
    blend = make_filter(source, targets, options, obstacles)
    if weights is not None:
        blend.SetWeights(weights)
        # Alpha means something only for one target: the weight of that target.
        alphas = [weights[1] if len(weights) == 2 else None]
    ext = surface_extension(source_path)
    template = source_path if ext.lower() == ".obj" else None
    writer = meshio.xml_writer(vtkXMLUnstructuredGridWriter)
    rows, entries, start = [], [], time.perf_counter()
    step_label = {"text": ""}
    restart_clock = watch(blend, progress, lambda: step_label["text"])
    try:
        for step, alpha in enumerate(alphas):
            step_weights = weights if weights is not None else [1.0 - alpha, alpha]
            what = (f"alpha {alpha:6.3f}" if weights is None
                    else f"weights {weights_text(step_weights)}")
            step_label["text"] = f"[{step + 1:3d}/{len(alphas)}] {what}"
            restart_clock()
            if weights is None:
                blend.SetAlpha(alpha)
            blend.Update()
            messages.check()
            output.make()  # the inputs are accepted: now there is something to write
            mesh = blend.GetMeshOutput()
            if to_usd:
                usd_frames.append((step, meshio.points_of(blend.GetSurfaceOutput())))
            else:
                name = f"blend_{step:03d}.vtu"
                writer.SetFileName(output.file(name))
                writer.SetInputData(mesh)
                writer.Write()
                entries.append((alpha if alpha is not None else step, name))
                meshio.write_surface(output.file(f"surface_{step:03d}{ext}"),
                                     blend.GetSurfaceOutput(), template=template)
            messages.check()
            rows += report_rows(step, alpha, step_weights, mesh)
            progress.show(
                f"{step_label['text']}  {int(field(mesh, 'Iterations')):3d} it  "
                f"{1000 * field(mesh, 'SolveSeconds'):7.1f} ms  volume error: spring "
                f"{100 * field(mesh, 'VolumeError'):+7.3f} %  linear "
                f"{100 * field(mesh, 'LinearVolumeError'):+7.3f} %", result=True)
        progress.finish(f"{blend.GetNumberOfNetworkPoints()} points "
                        f"({blend.GetSurfaceOutput().GetNumberOfPoints()} on the surface), "
                        f"{blend.GetNumberOfTets()} "
                        f"tets, {blend.GetNumberOfSprings()} springs; {len(alphas)} steps in "
                        f"{time.perf_counter() - start:.2f} s")
        if to_usd:
            usd.write_cache(out_dir, blend, source, source_path, usd_frames,
                            obstacles, obstacle_paths, stage_options)
            return rows
        write_pvd(output.file("blend.pvd"), entries)
        columns = REPORT_COLUMNS[:3] + [f"weight_{k}" for k in range(shape_count(source, targets))] \
            + REPORT_COLUMNS[3:]
        with open(output.file("report.csv"), "w", newline="", encoding="utf-8") as f:
            w = csv.DictWriter(f, fieldnames=columns)
            w.writeheader()
            w.writerows(rows)
    except BaseException:
        progress.finish(erase=True)
        output.discard()
        raise
    return rows


def run_network(args, progress=None):
    """Build the network of SOURCE and the TARGETs and write it to the -o file (.vtu)."""
    if not meshio.is_network_path(args.output):
        raise SpringBlendError(f"{args.output}: a network is written as .vtu")
    messages = install()
    progress = progress or Progress()
    messages.on_warning = lambda line: progress.say(f"springblend: warning: {line}")
    source, targets, _ = read_inputs(args.source, args.targets, [], messages, args)
    network = make_network(source, targets, args)

    def on_progress(obj, event):
        detail = obj.GetProgressText()
        progress.show(f"building the spring network{': ' + detail if detail else ''} "
                      f"{100 * obj.GetProgress():3.0f} %  "
                      f"{time.perf_counter() - progress.started:6.1f} s")

    from vtkmodules.vtkCommonCore import vtkCommand
    network.AddObserver(vtkCommand.ProgressEvent, on_progress)
    start = time.perf_counter()
    network.Update()
    messages.check()
    grid = network.GetOutput()
    meshio.write_network(args.output, grid)
    progress.finish(f"{grid.GetNumberOfPoints()} points ({source.GetNumberOfPoints()} on the "
                    f"surface), {len(targets) + 1} shapes, built in "
                    f"{time.perf_counter() - start:.2f} s; wrote {args.output}")
    return 0


def summary(rows):
    """The end-of-run lines: per method the worst volume error and triangle over the steps, the
    inverted tets where the filter counts them, and the steps that did not converge."""
    lines = []
    for method in ("spring", "linear"):
        r = [x for x in rows if x["method"] == method]
        if not r:
            continue
        volume = max(abs(float(x["volume_error"])) for x in r)
        triangle = max(float(x["tri_area_max"]) for x in r)
        text = (f"{method} blend: largest |volume error| {100 * volume:.3f} %, worst triangle "
                f"area distortion {100 * triangle:.2f} %")
        left_out = max(int(x["tri_left_out"]) for x in r)
        if left_out:
            text += (f" ({left_out} triangles left out: their reference area is not positive "
                     "at these weights)")
        inverted = [int(x["inverted_tets"]) for x in r if x["inverted_tets"] != ""]
        if inverted:
            text += f", inverted tets {max(inverted)}"
        failed = sum(1 for x in r if str(x["converged"]) != "1")
        if failed:
            text += f"; {failed} of {len(r)} steps did not converge"
        lines.append(text)
    return "\n".join(lines)


# ---------------------------------------------------------------------------------------------
# analyze

def run_analyze(args, progress=None):
    from . import analysis
    messages = install()
    progress = progress or Progress()
    messages.on_warning = lambda line: progress.say(f"springblend: warning: {line}")
    output = OutputFolder(args.output)
    source, targets, obstacles = read_inputs(args.source, [args.target], args.obstacle or [],
                                             messages, args)
    blend = make_filter(source, targets, args, obstacles)
    alphas = [args.alpha] if args.alpha is not None else [i / args.steps for i in range(args.steps + 1)]
    restart_clock = watch(blend, progress, lambda: f"[  1/{len(alphas)}] alpha {alphas[0]:6.3f}")
    try:
        restart_clock()
        blend.SetAlpha(alphas[0])
        blend.Update()  # the inputs are checked before the folder is made
        messages.check()
        output.make()
        rows = analysis.analyze(blend, [source] + targets, alphas, output.path,
                                status=lambda text: progress.show(text, result=True),
                                peers=args.peers)
        messages.check()
    except BaseException:
        progress.finish(erase=True)
        output.discard()
        raise
    progress.finish()
    print(analysis.summary(rows))
    if args.peers:
        print(analysis.peer_table(rows, analysis.map_alpha_of(alphas)))
    print(f"wrote {args.output}/distortion.csv, distortion.png and distortion-map.png")
    return 0


# ---------------------------------------------------------------------------------------------
# The command line

def demo_data_dir():
    """The bundled finger pair: installed share/ folder or the source tree."""
    from . import _paths
    here = os.path.dirname(os.path.abspath(__file__))
    # Installed: <prefix>/lib/python3/dist-packages/springblend -> <prefix>/share/springblend.
    installed = os.path.join(here, "..", "..", "..", "..", "share", "springblend", "data", "finger")
    for folder in [os.path.normpath(installed)] + list(_paths.DATA_DIRS):
        if os.path.isfile(os.path.join(folder, "finger0.ply")):
            return folder
    raise SpringBlendError("the bundled example shapes were not found in "
                           + ", ".join([installed] + list(_paths.DATA_DIRS)))


def _add_alpha_options(parser, weights):
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--steps", type=integer_in(1, 100000), default=10,
                       help="steps from alpha 0 to 1 (default 10)")
    group.add_argument("--alpha", type=_number,
                       help="one blend at this alpha (outside [0, 1] extrapolates)")
    if weights:
        group.add_argument("--weights", type=_weights, metavar="W0,W1,...",
                           help="one blend with one weight per shape, source first (summing to "
                                "1; negative weights extrapolate); needed with several targets")


@functools.lru_cache(maxsize=None)
def _fresh_filter():
    from .SpringBlendFilters import vtkSpringBlendFilter
    return vtkSpringBlendFilter()


def _filter_default(name):
    """The filter's own default of property `name`: the options have none of their own (an
    option not given leaves the filter's default), so CLI, filter and panel agree."""
    return getattr(_fresh_filter(), "Get" + name)()


def _filter_number(name, integer=False):
    """A parser of values in the filter's own range of property `name`."""
    fresh = _fresh_filter()
    low, high = getattr(fresh, f"Get{name}MinValue")(), getattr(fresh, f"Get{name}MaxValue")()
    return integer_in(int(low), int(high)) if integer else _number_in(low, high)


def _add_contact_options(parser):
    parser.add_argument("--obstacle", action="append", metavar="FILE",
                        help="a closed obstacle surface the blend presses against (repeatable)")
    parser.add_argument("--anchors", metavar="IDS|FILE",
                        help="point ids that follow the linear blend: '3,17,42' or a file of ids "
                             "(default with obstacles: the points that move least)")
    on = "on" if _filter_default("SelfCollision") else "off"
    parser.add_argument("--self-collision", action=argparse.BooleanOptionalAction,
                        help=f"keep the blended surface from passing through itself (default {on}; "
                             "it changes no blend that does not touch itself)")
    parser.add_argument("--self-contact-distance", type=_filter_number("SelfContactDistance"),
                        help="parts of the surface closer than this fraction of the diagonal "
                             "push each other apart "
                             f"(default {_filter_default('SelfContactDistance'):g})")


def _add_solver_options(parser):
    parser.add_argument("--tolerance", type=_filter_number("Tolerance"),
                        help="convergence tolerance relative to the diagonal "
                             f"(default {_filter_default('Tolerance'):g})")
    parser.add_argument("--max-iterations", type=_filter_number("MaxIterations", integer=True),
                        help="iterations at most per solve "
                             f"(default {_filter_default('MaxIterations')})")
    parser.add_argument("--bending-stiffness", type=_filter_number("BendingStiffness"),
                        help="bending spring stiffness, structure springs have "
                             f"{_filter_default('StructureStiffness'):g} "
                             f"(default {_filter_default('BendingStiffness'):g})")
    parser.add_argument("--volume-stiffness", type=_filter_number("VolumeStiffness"),
                        help="stiffness of the term that holds each tet's volume to the blend of "
                             "the shapes' (0 with --area-stiffness 0: the paper's pure spring "
                             f"network; default {_filter_default('VolumeStiffness'):g})")
    parser.add_argument("--area-stiffness", type=_filter_number("AreaStiffness"),
                        help="stiffness of the term that holds each surface triangle's area to "
                             "the blend of the shapes' (plain blends; default "
                             f"{_filter_default('AreaStiffness'):g})")
    parser.add_argument("--shell-thickness", type=_filter_number("ShellThickness"),
                        help="thickness of the shell of tets behind an open source (a face), "
                             "as a fraction of its diagonal "
                             f"(default {_filter_default('ShellThickness'):g})")


SHAPE_HELP = "surface (" + ", ".join(meshio.SURFACE_EXTENSIONS) + ")"


def make_parser():
    from ._paths import VERSION
    parser = argparse.ArgumentParser(prog="springblend", description=__doc__.split("\n\n")[0],
                                     allow_abbrev=False)
    parser.add_argument("--version", action="version", version=f"springblend {VERSION}")
    commands = parser.add_subparsers(dest="command",
                                     metavar="{blend,analyze,animate,bake,network,demo}")
    blend = commands.add_parser("blend", help="blend a source shape into target shapes",
                                allow_abbrev=False)
    add_shape_arguments(blend, SHAPE_HELP)
    _add_alpha_options(blend, weights=True)
    blend.add_argument("-o", "--output", required=True,
                       help="output folder, or a USD file (.usd, .usda, .usdc) of the steps as "
                       "a point cache")
    usd.add_stage_options(blend)
    rig.add_rig_options(blend)
    _add_contact_options(blend)
    _add_solver_options(blend)
    analyze = commands.add_parser("analyze", help="measure the distortion of the spring blend "
                                  "and the linear blend over alpha", allow_abbrev=False)
    analyze.add_argument("source", help="source " + SHAPE_HELP)
    analyze.add_argument("target", help="target surface with the source's points and cells")
    _add_alpha_options(analyze, weights=False)
    analyze.add_argument("--peers", action="store_true",
                         help="measure the as-rigid-as-possible interpolation (Xu et al. 2005) "
                         "too, and print the methods side by side")
    analyze.add_argument("-o", "--output", required=True, help="output folder")
    rig.add_rig_options(analyze)
    _add_contact_options(analyze)
    _add_solver_options(analyze)
    from . import animate, bake
    animate.add_parser(commands, SHAPE_HELP, _add_contact_options, _add_solver_options)
    bake.add_parser(commands, SHAPE_HELP, _add_solver_options)
    network = commands.add_parser("network", help="build the spring network of the shapes once "
                                  "and save it (.vtu) for `blend` and `animate`",
                                  allow_abbrev=False)
    network.add_argument("source", help="source " + SHAPE_HELP)
    network.add_argument("targets", nargs="+", metavar="TARGET",
                         help="target surface(s) with the source's points and cells")
    network.add_argument("-o", "--output", required=True, metavar="NET.vtu",
                         help="the network file to write (.vtu)")
    _add_solver_options(network)
    demo = commands.add_parser("demo", help="blend the bundled finger pair", allow_abbrev=False)
    demo.add_argument("--steps", type=integer_in(1, 100000), default=10,
                      help="steps from alpha 0 to 1 (default 10)")
    demo.add_argument("-o", "--output", default="springblend-demo", help="output folder")
    _add_solver_options(demo)
    return parser


def _blend_command(args, parser):
    weights = None
    if args.command == "demo":
        folder = demo_data_dir()
        args.source = os.path.join(folder, "finger0.ply")
        args.targets = [os.path.join(folder, "finger1.ply")]
        args.alpha = None
    elif args.weights is not None:
        weights = args.weights
        if len(weights) != len(args.targets) + 1 and not meshio.is_network_path(args.source):
            parser.error(f"--weights: {len(weights)} weights for {len(args.targets) + 1} shapes "
                         "(one per shape, source first)")
    elif len(args.targets) > 1:
        parser.error("with several targets, give --weights (one per shape, source first)")
    alphas = [args.alpha] if args.alpha is not None else [i / args.steps for i in range(args.steps + 1)]
    rows = run_blend(args.source, args.targets, args.output, alphas, args, weights=weights)
    print(summary(rows))
    if usd.is_usd_path(args.output):
        print(f"wrote {args.output} (a USD point cache, one time sample per step)")
    else:
        print(f"wrote {args.output}/blend.pvd (open it in ParaView), the blended surfaces and "
              f"{args.output}/report.csv")
    return 0


def main(argv=None):
    parser = make_parser()
    args = parser.parse_args(_join_negative_values(sys.argv[1:] if argv is None else list(argv)))
    if args.command is None:
        parser.print_help(sys.stderr)
        return 2
    try:
        if args.command == "analyze":
            return run_analyze(args)
        if args.command == "animate":
            from . import animate
            return animate.run_animate(args)
        if args.command == "network":
            return run_network(args)
        if args.command == "bake":
            from . import bake
            return bake.run_bake(args)
        return _blend_command(args, parser)
    except SpringBlendError as error:
        sys.stderr.write(f"springblend: error: {error}\n")
    except OSError as error:
        where = f"{error.filename}: " if error.filename else ""
        sys.stderr.write(f"springblend: error: {where}{error.strerror or error}\n")
    except KeyboardInterrupt:
        sys.stderr.write("springblend: interrupted\n")
        return 130
    return 1
