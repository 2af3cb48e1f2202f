# SPDX-License-Identifier: BSD-3-Clause
"""The SpringBlend command-line tool.

    python3 -m springblend blend SOURCE TARGET [--steps N | --alpha A] [--obstacle F]... [--anchors IDS|FILE] -o DIR
    python3 -m springblend blend SOURCE TARGET1 TARGET2 ... --weights W0,W1,W2,... -o DIR
    python3 -m springblend demo [-o DIR] [--steps N]
    python3 -m springblend analyze SOURCE TARGET [--steps N] [--obstacle F]... -o DIR

`blend` writes one .vtu per step with a .pvd collection (ParaView opens it as an animation),
the blended surface of each step in the source's format (same points and cells), and
report.csv with the global metrics of the spring blend and of the linear blend per step.
`analyze` measures the distortion of both blends over Alpha and writes distortion.csv,
distortion.png and distortion-map.png.
"""
import argparse
import csv
import os
import sys
import time

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

from . import meshio
from .SpringBlendFilters import vtkSpringBlendFilter

REPORT_COLUMNS = ["step", "alpha", "method", "converged", "iterations", "seconds",
                  "volume_error", "area_error", "tri_area_mean", "tri_area_max", "inverted_tets",
                  "max_penetration", "contact_points"]


def _field(data, name):
    array = data.GetFieldData().GetArray(name)
    return array.GetValue(0) if array is not None else float("nan")


class _ErrorCollector:
    """Collects the filter's error and warning messages instead of letting VTK print them."""

    def __init__(self, algorithm):
        self.errors, self.warnings = [], []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, message):
            self.errors.append(str(message).strip())

        @calldata_type(VTK_STRING)
        def on_warning(obj, event, message):
            self.warnings.append(str(message).strip())

        algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
        algorithm.AddObserver(vtkCommand.WarningEvent, on_warning)


def _short(message):
    """The message without VTK's 'ERROR: In file, line N ... vtkClass (0x..): ' prefix."""
    return message.strip().splitlines()[-1].split("): ", 1)[-1] if message else message


def _alphas(args):
    if args.alpha is not None:
        return [args.alpha]
    return [i / args.steps for i in range(args.steps + 1)]


def _write_pvd(path, entries):
    with open(path, "w", encoding="utf-8") as stream:
        stream.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                     "  <Collection>\n")
        for alpha, name in entries:
            stream.write(f'    <DataSet timestep="{alpha:.6g}" part="0" file="{name}"/>\n')
        stream.write("  </Collection>\n</VTKFile>\n")


def parse_anchors(text):
    """Point ids from "3,17,42" or from a file of ids separated by spaces, commas or lines."""
    if text is None:
        return []
    if os.path.isfile(text):
        with open(text, encoding="utf-8") as stream:
            text = stream.read()
    try:
        return [int(t) for t in text.replace(",", " ").split()]
    except ValueError:
        raise RuntimeError(f"--anchors: expected point ids or a file of them, got '{text[:40]}'")


def make_filter(source, targets, options):
    """A vtkSpringBlendFilter set up from the command-line options, and its message collector."""
    blend = vtkSpringBlendFilter()
    blend.SetSourceData(source)
    for target in targets if isinstance(targets, (list, tuple)) else [targets]:
        blend.AddTargetData(target)
    blend.SetTolerance(options.tolerance)
    blend.SetMaxIterations(options.max_iterations)
    blend.SetBendingStiffness(options.bending_stiffness)
    for path in getattr(options, "obstacle", None) or []:
        blend.AddObstacleData(meshio.read_surface(path))
    anchors = parse_anchors(getattr(options, "anchors", None))
    if anchors:
        from vtkmodules.vtkCommonCore import vtkIdList
        ids = vtkIdList()
        for a in anchors:
            ids.InsertNextId(a)
        blend.SetAnchorPointIds(ids)
    return blend, _ErrorCollector(blend)


def run_blend(source_path, target_paths, out_dir, alphas, options, stream=sys.stderr,
              weights=None):
    """Blend SOURCE into the TARGETs at each alpha (or once with `weights`); returns the rows."""
    source = meshio.read_surface(source_path)
    if isinstance(target_paths, str):
        target_paths = [target_paths]
    targets = [meshio.read_surface(p) for p in target_paths]
    os.makedirs(out_dir, exist_ok=True)
    blend, messages = make_filter(source, targets, options)
    if weights is not None:
        blend.SetWeights(weights)
        alphas = [1.0 - weights[0]]
    ext = os.path.splitext(source_path)[1].lower()
    rows, entries = [], []
    writer = vtkXMLUnstructuredGridWriter()
    # Inline binary: Debian 12's VTK 9.2 cannot read back an appended-mode file that carries
    # field data (it reads an empty grid), and ParaView 5.11 on Debian is that VTK.
    writer.SetDataModeToBinary()
    start = time.perf_counter()
    for step, alpha in enumerate(alphas):
        if weights is None:
            blend.SetAlpha(alpha)
        blend.Update()
        if messages.errors:
            raise RuntimeError(_short(messages.errors[-1]))
        mesh = blend.GetMeshOutput()
        surface = blend.GetSurfaceOutput()
        name = f"blend_{step:03d}.vtu"
        writer.SetFileName(os.path.join(out_dir, name))
        writer.SetInputData(mesh)
        writer.Write()
        entries.append((alpha, name))
        meshio.write_surface(os.path.join(out_dir, f"surface_{step:03d}{ext}"), surface)
        common = dict(step=step, alpha=f"{alpha:.6g}")
        rows.append(dict(common, method="spring", converged=int(_field(mesh, "Converged")),
                         iterations=int(_field(mesh, "Iterations")),
                         seconds=f"{_field(mesh, 'SolveSeconds'):.4f}",
                         volume_error=f"{_field(mesh, 'VolumeError'):.6e}",
                         area_error=f"{_field(mesh, 'AreaError'):.6e}",
                         tri_area_mean=f"{_field(mesh, 'TriangleAreaDistortionMean'):.6e}",
                         tri_area_max=f"{_field(mesh, 'TriangleAreaDistortionMax'):.6e}",
                         inverted_tets=int(_field(mesh, "InvertedTets")),
                         max_penetration=f"{_field(mesh, 'MaxPenetration'):.3e}",
                         contact_points=int(_field(mesh, "ContactPoints"))))
        rows.append(dict(common, method="linear", converged=1, iterations=0, seconds="0",
                         volume_error=f"{_field(mesh, 'LinearVolumeError'):.6e}",
                         area_error=f"{_field(mesh, 'LinearAreaError'):.6e}",
                         tri_area_mean=f"{_field(mesh, 'LinearTriangleAreaDistortionMean'):.6e}",
                         tri_area_max=f"{_field(mesh, 'LinearTriangleAreaDistortionMax'):.6e}",
                         inverted_tets=0, max_penetration="", contact_points=""))
        stream.write(
            f"\r[{step + 1:3d}/{len(alphas)}] alpha {alpha:6.3f}  "
            f"{int(_field(mesh, 'Iterations')):3d} it  {1000 * _field(mesh, 'SolveSeconds'):7.1f} ms  "
            f"volume error: spring {100 * _field(mesh, 'VolumeError'):+7.3f} %  "
            f"linear {100 * _field(mesh, 'LinearVolumeError'):+7.3f} %")
        stream.flush()
    stream.write(f"\n{blend.GetNumberOfNetworkPoints()} points "
                 f"({source.GetNumberOfPoints()} on the surface), {blend.GetNumberOfTets()} tets, "
                 f"{blend.GetNumberOfSprings()} springs; {len(alphas)} steps in "
                 f"{time.perf_counter() - start:.2f} s\n")
    for warning in dict.fromkeys(messages.warnings):
        stream.write(f"warning: {_short(warning)}\n")
    _write_pvd(os.path.join(out_dir, "blend.pvd"), entries)
    with open(os.path.join(out_dir, "report.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=REPORT_COLUMNS)
        w.writeheader()
        w.writerows(rows)
    return rows


def run_analyze(args):
    from . import analysis
    source = meshio.read_surface(args.source)
    target = meshio.read_surface(args.target)
    blend, messages = make_filter(source, target, args)
    alphas = [i / args.steps for i in range(args.steps + 1)]
    try:
        rows = analysis.analyze(blend, [source, target], alphas, args.output)
    except RuntimeError as error:
        raise RuntimeError(_short(messages.errors[-1]) if messages.errors else str(error))
    print(analysis.summary(rows))
    print(f"wrote {args.output}/distortion.csv, distortion.png and distortion-map.png")
    return 0


def _summary(rows, stream):
    worst = {}
    for row in rows:
        m = row["method"]
        worst[m] = max(worst.get(m, 0.0), abs(float(row["volume_error"])))
    stream.write("largest |volume error| over the steps: " +
                 ", ".join(f"{m} {100 * v:.3f} %" for m, v in worst.items()) + "\n")


def demo_data_dir():
    """The bundled finger pair: installed share/ folder or the source tree."""
    from . import _paths
    here = os.path.dirname(os.path.abspath(__file__))
    # Installed: <prefix>/lib/python3/dist-packages/springblend -> <prefix>/share/springblend.
    installed = os.path.join(here, "..", "..", "..", "..", "share", "springblend", "data", "finger")
    for folder in [os.path.normpath(installed)] + list(_paths.DATA_DIRS):
        if os.path.isfile(os.path.join(folder, "finger0.ply")):
            return folder
    raise FileNotFoundError("the bundled example shapes were not found in "
                            + ", ".join([installed] + list(_paths.DATA_DIRS)))


def _add_contact_options(parser):
    parser.add_argument("--obstacle", action="append", metavar="FILE",
                        help="a closed obstacle surface the blend presses against (repeatable)")
    parser.add_argument("--anchors", metavar="IDS|FILE",
                        help="point ids that follow the linear blend: '3,17,42' or a file of ids "
                             "(default with obstacles: the points that move least)")


def _add_solver_options(parser):
    parser.add_argument("--tolerance", type=float, default=1e-6,
                        help="convergence tolerance relative to the diagonal (default 1e-6)")
    parser.add_argument("--max-iterations", type=int, default=1000,
                        help="Newton iterations at most per solve (default 1000)")
    parser.add_argument("--bending-stiffness", type=float, default=0.1,
                        help="bending spring stiffness, structure springs have 1 (default 0.1)")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="springblend", description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    blend = commands.add_parser("blend", help="blend a source shape into a target shape")
    blend.add_argument("source", help="source surface (.ply, .obj, .vtp, .vtk)")
    blend.add_argument("targets", nargs="+", metavar="TARGET",
                       help="target surface(s) with the source's points and cells")
    group = blend.add_mutually_exclusive_group()
    group.add_argument("--steps", type=int, default=10, help="steps from alpha 0 to 1 (default 10)")
    group.add_argument("--alpha", type=float, help="one blend at this alpha")
    group.add_argument("--weights", metavar="W0,W1,...",
                       help="one blend with one weight per shape, source first (summing to 1); "
                            "needed with several targets")
    blend.add_argument("-o", "--output", required=True, help="output folder")
    _add_contact_options(blend)
    _add_solver_options(blend)
    demo = commands.add_parser("demo", help="blend the bundled finger pair")
    demo.add_argument("--steps", type=int, default=10, help="steps from alpha 0 to 1 (default 10)")
    demo.add_argument("-o", "--output", default="springblend-demo", help="output folder")
    _add_solver_options(demo)
    analyze = commands.add_parser("analyze", help="measure the distortion of the spring blend "
                                  "and the linear blend over alpha")
    analyze.add_argument("source", help="source surface (.ply, .obj, .vtp, .vtk)")
    analyze.add_argument("target", help="target surface with the source's points and cells")
    analyze.add_argument("--steps", type=int, default=10, help="steps from alpha 0 to 1 (default 10)")
    analyze.add_argument("-o", "--output", required=True, help="output folder")
    _add_contact_options(analyze)
    _add_solver_options(analyze)
    args = parser.parse_args(argv)
    if getattr(args, "steps", 1) is not None and getattr(args, "steps", 1) < 1:
        parser.error("--steps must be at least 1")
    if args.command == "analyze":
        try:
            return run_analyze(args)
        except (meshio.MeshIOError, RuntimeError) as error:
            sys.stderr.write(f"springblend: error: {error}\n")
            return 1
    weights = None
    if args.command == "demo":
        folder = demo_data_dir()
        args.source = os.path.join(folder, "finger0.ply")
        args.targets = [os.path.join(folder, "finger1.ply")]
        args.alpha = None
    elif args.weights is not None:
        try:
            weights = [float(w) for w in args.weights.split(",")]
        except ValueError:
            parser.error(f"--weights: expected numbers separated by commas, got '{args.weights}'")
    elif len(args.targets) > 1:
        parser.error("with several targets, give --weights (one per shape, source first)")
    try:
        rows = run_blend(args.source, args.targets, args.output, _alphas(args), args,
                         weights=weights)
    except (meshio.MeshIOError, RuntimeError, FileNotFoundError) as error:
        sys.stderr.write(f"springblend: error: {error}\n")
        return 1
    _summary(rows, sys.stdout)
    print(f"wrote {args.output}/blend.pvd (open it in ParaView), the blended surfaces and "
          f"{args.output}/report.csv")
    return 0
