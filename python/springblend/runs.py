# SPDX-License-Identifier: BSD-3-Clause
"""What the command-line tool's commands share: the filter set up from the options, the inputs
read, the progress line, the output folder, and the report rows and collections they write.

`cli` (blend, demo, analyze) and `animate` both build on this module; it imports neither."""
import argparse
import os
import shutil
import sys
import time

from vtkmodules.vtkCommonCore import vtkCommand, vtkIdList

from . import meshio, rig
from .messages import SpringBlendError

REPORT_COLUMNS = ["step", "alpha", "weights", "method", "converged", "iterations", "seconds",
                  "volume_error", "area_error", "tri_area_mean", "tri_area_max", "tri_left_out",
                  "inverted_tets", "max_penetration", "contact_points", "self_intersections"]

# The command-line options that set a filter property, and its setter.
FILTER_OPTIONS = {"tolerance": "SetTolerance", "max_iterations": "SetMaxIterations",
                  "bending_stiffness": "SetBendingStiffness", "shell_thickness": "SetShellThickness",
                  "self_collision": "SetSelfCollision",
                  "self_contact_distance": "SetSelfContactDistance",
                  "volume_stiffness": "SetVolumeStiffness", "area_stiffness": "SetAreaStiffness"}


def field(data, name, default=float("nan")):
    array = data.GetFieldData().GetArray(name)
    return array.GetValue(0) if array is not None else default


def field_array(data, name):
    """The values of the field data array `name` (empty where there is none)."""
    array = data.GetFieldData().GetArray(name)
    return [array.GetValue(i) for i in range(array.GetNumberOfTuples())] if array else []


def integer_in(low, high):
    """An argparse type: an integer in [low, high]."""
    def parse(text):
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer, got '{text}'")
        if value < low or value > high:
            raise argparse.ArgumentTypeError(f"expected an integer in [{low}, {high}], got '{text}'")
        return value
    return parse


def add_shape_arguments(parser, shape_help):
    """SOURCE (a surface or a network file) and the TARGETs, as blend, animate and bake take them."""
    parser.add_argument("source", help="source " + shape_help + ", or a network (.vtu) made by "
                        "`springblend network`")
    parser.add_argument("targets", nargs="*", metavar="TARGET",
                        help="target surface(s) with the source's points and cells (none after "
                        "a network)")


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
        raise SpringBlendError(f"--anchors: expected point ids or a file of them, got '{text[:40]}'")


# ---------------------------------------------------------------------------------------------
# The terminal: one progress line, redrawn, with warnings and the results above it.

class Progress:
    """The progress line on stderr. On a terminal it is redrawn in place and erased when the
    run is refused; in a log, a step's line appears only once the step has taken `interval`
    seconds, then at most once per interval (a quick refusal prints its error line alone)."""

    def __init__(self, stream=None, interval=2.0):
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty()
        self.interval = interval
        self.text, self.width = "", 0
        self.started = self.drawn_at = time.perf_counter()

    def restart(self):
        """A new step: its clock starts now."""
        self.started = time.perf_counter()

    def show(self, text, force=False, result=False):
        """Show `text` as the progress line: a phase change (`force`) at once on a terminal,
        a step's `result` at once everywhere, anything else at most once per interval."""
        now = time.perf_counter()
        if not result:
            waited = now - self.drawn_at >= self.interval
            if self.tty and not (force or waited):
                return
            if not self.tty and (now - self.started < self.interval or not waited):
                return
        self.text, self.drawn_at = text, now
        if self.tty:
            self.stream.write("\r" + text.ljust(self.width))
            self.width = len(text)
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def say(self, line):
        """A line of its own above the progress line (a warning)."""
        if self.tty and self.width:
            self.stream.write("\r" + " " * self.width + "\r")
        self.stream.write(line + "\n")
        if self.tty and self.width:
            self.stream.write(self.text)
        self.stream.flush()

    def finish(self, line=None, erase=False):
        """The progress line stays (or is erased); `line` below it."""
        if self.tty and self.width:
            self.stream.write("\r" + " " * self.width + "\r" if erase else "\n")
        self.width = 0
        if line:
            self.stream.write(line + "\n")
        self.stream.flush()


def watch(blend, progress, label):
    """Show the filter's phase while it works: building the network, then the blend's."""
    phase_shown = {"phase": None}

    def on_progress(obj, event):
        fraction = obj.GetProgress()
        building = fraction < 0.5
        # The filter names the phase under way: within the network build (tetrahedralizing,
        # embedding target 2 of 3, untangling 5 tets in target 2, ...) and within the blend
        # (solving the equilibrium, resolving self-contact, pressing against the obstacles).
        detail = obj.GetProgressText()
        if building:
            phase = "building the spring network" + (f": {detail}" if detail else "")
        else:
            phase = detail or "solving the equilibrium"
        changed = phase != phase_shown["phase"]
        phase_shown["phase"] = phase
        done = fraction / 0.5 if building else (fraction - 0.5) / 0.5
        progress.show(f"{label()}  {phase} {100 * min(done, 1.0):3.0f} %  "
                      f"{time.perf_counter() - progress.started:6.1f} s", force=changed)

    blend.AddObserver(vtkCommand.ProgressEvent, on_progress)

    def restart():
        progress.restart()
        phase_shown["phase"] = None

    return restart


# ---------------------------------------------------------------------------------------------
# The output folder: made only once the inputs are accepted, removed again on failure.

class OutputFolder:
    def __init__(self, path):
        if os.path.exists(path) and not os.path.isdir(path):
            raise SpringBlendError(f"{path}: exists and is not a folder (-o names the output folder)")
        self.path, self.created, self.written = path, False, []

    def make(self):
        if not os.path.isdir(self.path):
            os.makedirs(self.path)
            self.created = True

    def file(self, name):
        path = os.path.join(self.path, name)
        self.written.append(path)
        return path

    def discard(self):
        """What this run made: the folder it created, or the files it wrote into one there."""
        if self.created:
            shutil.rmtree(self.path, ignore_errors=True)
        else:
            for path in self.written:
                if os.path.isfile(path):
                    os.remove(path)


# ---------------------------------------------------------------------------------------------
# blend

# The options that shape the network: a network file was built with its own.
NETWORK_OPTIONS = {"bending_stiffness": "--bending-stiffness", "shell_thickness": "--shell-thickness"}


def make_filter(source, targets, options, obstacles=()):
    """A vtkSpringBlendFilter set up from the command-line options; `source` is the source
    surface (the targets then follow) or a network (vtkUnstructuredGrid, no targets)."""
    from .SpringBlendFilters import vtkSpringBlendFilter
    blend = vtkSpringBlendFilter()
    blend.SetInputData(0, source)
    for target in targets:
        blend.AddTargetData(target)
    # An option not given keeps the filter's own default.
    for option, setter in FILTER_OPTIONS.items():
        value = getattr(options, option, None)
        if value is not None:
            getattr(blend, setter)(value)
    for obstacle in obstacles:
        blend.AddObstacleData(obstacle)
    anchors = parse_anchors(getattr(options, "anchors", None))
    if anchors:
        ids = vtkIdList()
        for a in anchors:
            ids.InsertNextId(a)
        blend.SetAnchorPointIds(ids)
    rig.apply_rig(blend, options, len(targets))
    return blend


def make_network(source, targets, options):
    """A vtkSpringNetworkFilter on the shapes, set up from the command-line options (the
    network's and the embedding's)."""
    from .SpringBlendFilters import vtkSpringNetworkFilter
    network = vtkSpringNetworkFilter()
    network.SetSourceData(source)
    for target in targets:
        network.AddTargetData(target)
    # The filter's options the network stage has too (the embedding's and the network's).
    for option, setter in FILTER_OPTIONS.items():
        value = getattr(options, option, None)
        if value is not None and hasattr(network, setter):
            getattr(network, setter)(value)
    return network


def read_inputs(source_path, target_paths, obstacle_paths, messages, options=None):
    """The shapes and obstacles, every path checked first; messages name them by their files.
    The targets keep the --weight-map array of `options`. A network file as the source (made by
    `springblend network`) comes back in the source's place, with no targets."""
    if meshio.is_network_path(source_path):
        if target_paths:
            raise SpringBlendError(f"{source_path}: a network carries its shapes: give no "
                                   f"targets ({', '.join(target_paths)})")
        for option, flag in NETWORK_OPTIONS.items():
            if getattr(options, option, None) is not None:
                raise SpringBlendError(f"{flag}: {source_path} is a network, built with its own "
                                       "(give it to `springblend network`)")
        for path in obstacle_paths:
            meshio.check_readable(path)
        network = meshio.read_network(source_path)
        messages.name_inputs(None, [], obstacle_paths)
        messages.name_network(source_path)
        return network, [], [meshio.read_surface(p) for p in obstacle_paths]
    if not target_paths:
        raise SpringBlendError(f"{source_path}: no target: give at least one (or a network made "
                               "by `springblend network` in the source's place)")
    for path in [source_path, *target_paths, *obstacle_paths]:
        meshio.check_readable(path)
    messages.name_inputs(source_path, target_paths, obstacle_paths)
    return (meshio.read_surface(source_path), rig.read_targets(target_paths, options),
            [meshio.read_surface(p) for p in obstacle_paths])


def shape_count(source, targets):
    """The shapes a blend weighs: a network's own, or the source and the targets."""
    if source.IsA("vtkUnstructuredGrid"):
        return int(field(source, "NumberOfShapes", 0))
    return len(targets) + 1


def surface_extension(source_path):
    """Blended surfaces are written in the source's format; from a network, as .vtp."""
    return ".vtp" if meshio.is_network_path(source_path) else os.path.splitext(source_path)[1]


def weights_text(weights):
    return ", ".join(f"{w:g}" for w in weights)


def report_rows(step, alpha, weights, mesh):
    common = dict(step=step, alpha="" if alpha is None else f"{alpha:.6g}",
                  weights=" ".join(f"{w:.6g}" for w in weights),
                  **{f"weight_{k}": f"{w:.6g}" for k, w in enumerate(weights)})
    inverted = field(mesh, "InvertedTets", None)
    linear_inverted = field(mesh, "LinearInvertedTets", None)
    spring = dict(common, method="spring", converged=int(field(mesh, "Converged")),
                  iterations=int(field(mesh, "Iterations")),
                  seconds=f"{field(mesh, 'SolveSeconds'):.4f}",
                  volume_error=f"{field(mesh, 'VolumeError'):.6e}",
                  area_error=f"{field(mesh, 'AreaError'):.6e}",
                  tri_area_mean=f"{field(mesh, 'TriangleAreaDistortionMean'):.6e}",
                  tri_area_max=f"{field(mesh, 'TriangleAreaDistortionMax'):.6e}",
                  tri_left_out=int(field(mesh, "TrianglesLeftOut", 0)),
                  inverted_tets="" if inverted is None else int(inverted),
                  max_penetration=f"{field(mesh, 'MaxPenetration'):.3e}",
                  contact_points=int(field(mesh, "ContactPoints", 0)),
                  self_intersections=int(field(mesh, "SelfIntersections", 0)))
    linear = dict(common, method="linear", converged=1, iterations=0, seconds="0",
                  volume_error=f"{field(mesh, 'LinearVolumeError'):.6e}",
                  area_error=f"{field(mesh, 'LinearAreaError'):.6e}",
                  tri_area_mean=f"{field(mesh, 'LinearTriangleAreaDistortionMean'):.6e}",
                  tri_area_max=f"{field(mesh, 'LinearTriangleAreaDistortionMax'):.6e}",
                  tri_left_out=int(field(mesh, "LinearTrianglesLeftOut", 0)),
                  inverted_tets="" if linear_inverted is None else int(linear_inverted),
                  max_penetration="", contact_points="", self_intersections="")
    return [spring, linear]


def write_pvd(path, entries):
    with open(path, "w", encoding="utf-8") as stream:
        stream.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                     "  <Collection>\n")
        for time_value, name in entries:
            stream.write(f'    <DataSet timestep="{time_value:.6g}" part="0" file="{name}"/>\n')
        stream.write("  </Collection>\n</VTKFile>\n")
