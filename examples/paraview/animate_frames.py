# SPDX-License-Identifier: BSD-3-Clause
"""Blend the frames of an animation-channel table with ParaView's Spring Blend filter, one
contiguous chunk of frames per MPI rank (the pvbatch counterpart of `springblend animate`).

    xvfb-run -a -s "-screen 0 1280x1024x24" pvbatch examples/paraview/animate_frames.py \\
        --channels CHANNELS.csv -o OUT SOURCE TARGET...
    xvfb-run -a -s "-screen 0 1280x1024x24" mpirun -np N pvbatch --sym \\
        examples/paraview/animate_frames.py --channels CHANNELS.csv -o OUT SOURCE TARGET...

CHANNELS.csv has a `frame` column and one weight column per target, in the command line's
order (header names free), one row per frame; the source takes 1 - the targets' sum. Without
SOURCE and TARGET the bundled finger0.ply and finger1.ply are blended. Under `mpirun -np N
pvbatch --sym` every rank runs this script: rank r takes the frames [F r / N, F (r + 1) / N)
and solves them in order, each warm-started from the one before; the blend is updated on the
rank's own copy of the filter (its VTK object, as one piece), so the ranks never wait for one
another until the end. Every rank writes its frames' files into OUT:

    blend_NNNN.vtp   the blended surface (output 2, the source's points and cells)
    frame_NNNN.png   a render of the equilibrium mesh coloured by Strain (unless --no-render)

and rank 0 writes OUT/blend.pvd (time = frame) and OUT/report.csv (one row per frame: the
weights, Iterations, Converged, VolumeError, SolveSeconds, and the rank that solved it).
Plain `pvbatch` (one process) does every frame. The plugin is --plugin, else
$SPRINGBLEND_PLUGIN, else build/paraview-plugins/SpringBlend/SpringBlend.so in this checkout.
"""
import argparse
import csv
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (LoadPlugin adds SpringBlend here)

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
FINGER = os.path.join(REPO, "examples", "data", "finger")
READERS = {".ply": "PLYReader", ".vtp": "XMLPolyDataReader", ".vtk": "LegacyVTKReader",
           ".obj": "SpringBlendOBJReader", ".off": "SpringBlendOFFReader"}


def find_plugin(explicit):
    candidates = [explicit, os.environ.get("SPRINGBLEND_PLUGIN"),
                  os.path.join(REPO, "build", "paraview-plugins", "SpringBlend", "SpringBlend.so")]
    for path in candidates:
        if path and os.path.isfile(path):
            return path
    sys.exit("SpringBlend plugin not found: pass --plugin PATH or set SPRINGBLEND_PLUGIN")


def ranks():
    """(rank, size) of this process: the MPI ranks under `pvbatch --sym`, else (0, 1) (without
    --sym only rank 0 runs the script, and it does every frame)."""
    from paraview.modules.vtkRemotingCore import vtkProcessModule
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    controller = vtkMultiProcessController.GetGlobalController()
    if controller is None or not vtkProcessModule.GetProcessModule().GetSymmetricMPIMode():
        return 0, 1, None
    return controller.GetLocalProcessId(), controller.GetNumberOfProcesses(), controller


def read_channels(path, target_count):
    """[(frame, [w_1, ..., w_K])]; exits with one line naming the file and the row on a fault."""
    def fail(message):
        sys.exit("%s: %s" % (path, message))
    try:
        with open(path, newline="", encoding="utf-8-sig") as stream:
            table = [row for row in csv.reader(stream) if any(cell.strip() for cell in row)]
    except (OSError, UnicodeDecodeError) as error:
        fail("cannot read it (%s)" % error)
    if not table:
        fail("empty: expected a header with a 'frame' column")
    header = [cell.strip().lower() for cell in table[0]]
    if "frame" not in header:
        fail("row 1: no 'frame' column in the header")
    frame_column = header.index("frame")
    weight_columns = [i for i in range(len(header)) if i != frame_column]
    if len(weight_columns) != target_count:
        fail("row 1: %d weight column(s) for %d target(s)" % (len(weight_columns), target_count))
    if len(table) == 1:
        fail("no rows after the header")
    frames = []
    for number, row in enumerate(table[1:], start=2):
        if len(row) != len(header):
            fail("row %d: %d values, the header has %d columns" % (number, len(row), len(header)))
        try:
            values = [float(row[i]) for i in [frame_column] + weight_columns]
        except ValueError:
            values = [math.nan]
        if not all(math.isfinite(v) for v in values):
            fail("row %d: a value is not a number" % number)
        if frames and values[0] <= frames[-1][0]:
            fail("row %d: frame %g does not follow frame %g" % (number, values[0], frames[-1][0]))
        frames.append((values[0], values[1:]))
    return frames


def frame_name(frame):
    return "%04d" % frame if float(frame).is_integer() else ("%g" % frame).replace(".", "_")


def reader(path):
    ext = os.path.splitext(path)[1].lower()
    if ext not in READERS:
        sys.exit("%s: not a .ply, .vtp, .vtk, .obj or .off surface" % path)
    if not os.path.isfile(path):
        sys.exit("%s: no such file" % path)
    make = globals()[READERS[ext]]
    return make(FileName=path) if ext in (".obj", ".off") else make(FileNames=[path])


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    return float("nan") if array is None else array.GetTuple1(0)


class Renderer:
    """An off-screen VTK render window of this rank alone (ParaView's views composite over all
    ranks): the mesh coloured by Strain on one fixed scale, the camera fixed by the source."""

    def __init__(self, size, strain_range, shapes):
        import numpy as np
        import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkRenderingCore import (vtkDataSetMapper, vtkActor, vtkRenderer,
                                                 vtkRenderWindow, vtkWindowToImageFilter)
        from vtkmodules.vtkIOImage import vtkPNGWriter
        self.mapper = vtkDataSetMapper()
        self.mapper.SetScalarModeToUsePointFieldData()
        self.mapper.SelectColorArray("Strain")
        self.mapper.SetScalarRange(0.0, strain_range)
        self.mapper.GetLookupTable().SetHueRange(0.667, 0.0)
        actor = vtkActor()
        actor.SetMapper(self.mapper)
        self.renderer = vtkRenderer()
        self.renderer.SetBackground(0.32, 0.34, 0.43)
        self.renderer.AddActor(actor)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(*size)
        self.window.AddRenderer(self.renderer)
        # One view for every frame and every rank: along the source's smallest principal axis,
        # framing every shape (the blends stay near them).
        every = [vtk_to_numpy(shape.GetPoints().GetData()).astype(float) for shape in shapes]
        points = every[0]
        center = points.mean(axis=0)
        _, _, axes = np.linalg.svd(points - center, full_matrices=False)
        camera = self.renderer.GetActiveCamera()
        camera.SetFocalPoint(*center)
        camera.SetPosition(*(center + axes[2]))
        camera.SetViewUp(*axes[1])
        union = np.vstack(every)
        self.renderer.ResetCamera([v for pair in zip(union.min(axis=0), union.max(axis=0))
                                   for v in pair])
        camera.Zoom(1.3)
        self.grab = vtkWindowToImageFilter()
        self.grab.SetInput(self.window)
        self.grab.ReadFrontBufferOff()
        self.png = vtkPNGWriter()
        self.png.SetInputConnection(self.grab.GetOutputPort())

    def save(self, mesh, path):
        self.mapper.SetInputData(mesh)
        self.window.Render()
        self.grab.Modified()
        self.png.SetFileName(path)
        self.png.Write()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("shapes", nargs="*", metavar="SOURCE TARGET",
                        help="source and target surfaces (default: the bundled finger pair)")
    parser.add_argument("--channels", required=True, metavar="FILE.csv",
                        help="a 'frame' column and one weight column per target, in order")
    parser.add_argument("-o", "--output", required=True, help="output folder")
    parser.add_argument("--plugin", help="path of SpringBlend.so")
    parser.add_argument("--inbetween", action="append", default=[],
                        metavar="TARGET:POSITION:FILE",
                        help="an in-between of target TARGET (from 1) at 0 < POSITION < 1")
    parser.add_argument("--weight-map", metavar="NAME",
                        help="the targets' point array that scales their weights per point")
    parser.add_argument("--no-render", action="store_true", help="write no PNG frames")
    parser.add_argument("--size", type=int, nargs=2, default=(640, 480), metavar=("W", "H"))
    parser.add_argument("--strain-range", type=float, default=0.02,
                        help="Strain at the top of the colour scale (default 0.02)")
    args = parser.parse_args()

    rank, size, controller = ranks()
    shapes = args.shapes or [os.path.join(FINGER, "finger0.ply"),
                             os.path.join(FINGER, "finger1.ply")]
    if len(shapes) < 2:
        sys.exit("give a SOURCE and at least one TARGET (or none: the bundled finger pair)")
    frames = read_channels(args.channels, len(shapes) - 1)
    LoadPlugin(find_plugin(args.plugin), ns=globals())  # noqa: F405

    readers = [reader(path) for path in shapes]
    blend = SpringBlend(Source=readers[0], Targets=readers[1:])  # noqa: F405
    if args.weight_map:
        blend.WeightMapArrayName = args.weight_map
    if args.inbetween:
        specs = [spec.split(":", 2) for spec in args.inbetween]
        blend.InBetweens = [reader(path) for _, _, path in specs]
        blend.InBetweenTargets = [int(target) for target, _, _ in specs]
        blend.InBetweenPositions = [float(position) for _, position, _ in specs]

    # This rank's frames, solved on its own filter object as one piece: a proxy update would
    # ask for piece `rank` of `size` and make the ranks update together.
    filter_object = blend.GetClientSideObject()
    chunk = range(len(frames) * rank // size, len(frames) * (rank + 1) // size)
    os.makedirs(args.output, exist_ok=True)
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    writer = vtkXMLPolyDataWriter()
    writer.SetDataModeToBinary()  # VTK 9.2 cannot read back appended data with field data
    renderer = None
    rows = []
    for count, index in enumerate(chunk):
        frame, channel = frames[index]
        weights = [1.0 - sum(channel)] + list(channel)
        blend.Weights = weights
        filter_object.UpdatePiece(0, 1, 0)
        mesh, surface = filter_object.GetOutputDataObject(0), filter_object.GetOutputDataObject(2)
        if surface is None or surface.GetNumberOfPoints() == 0:
            sys.exit("rank %d: frame %g: the blend failed (see the error above)" % (rank, frame))
        name = frame_name(frame)
        writer.SetFileName(os.path.join(args.output, "blend_%s.vtp" % name))
        writer.SetInputData(surface)
        writer.Write()
        if not args.no_render:
            if renderer is None:
                renderer = Renderer(args.size, args.strain_range,
                                    [r.GetClientSideObject().GetOutputDataObject(0)
                                     for r in readers])
            renderer.save(mesh, os.path.join(args.output, "frame_%s.png" % name))
        rows.append(["%g" % frame] +
                    ["%.17g" % w for w in weights] +
                    ["%d" % field(mesh, "Iterations"), "%d" % field(mesh, "Converged"),
                     "%.9g" % field(mesh, "VolumeError"), "%.6f" % field(mesh, "SolveSeconds"),
                     "%d" % rank])
        print("rank %d: [%d/%d] frame %g  weights %s  %d it" % (
            rank, count + 1, len(chunk), frame, ",".join("%.3g" % w for w in weights),
            field(mesh, "Iterations")), flush=True)

    # Rank 0 collects the report rows and writes the index once every rank has written its
    # files (each rank leaves its rows in a file of its own, removed here).
    if size > 1:
        with open(os.path.join(args.output, ".report_rank%d.csv" % rank), "w", newline="") as f:
            csv.writer(f).writerows(rows)
        controller.Barrier()
        if rank == 0:
            rows = []
            for other in range(size):
                part = os.path.join(args.output, ".report_rank%d.csv" % other)
                with open(part, newline="") as f:
                    rows += list(csv.reader(f))
                os.remove(part)
    if rank == 0:
        with open(os.path.join(args.output, "blend.pvd"), "w") as pvd:
            pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                      "  <Collection>\n")
            for frame, _ in frames:
                pvd.write('    <DataSet timestep="%.17g" part="0" file="blend_%s.vtp"/>\n'
                          % (frame, frame_name(frame)))
            pvd.write("  </Collection>\n</VTKFile>\n")
        with open(os.path.join(args.output, "report.csv"), "w", newline="") as report:
            out = csv.writer(report)
            out.writerow(["frame"] + ["weight_%d" % k for k in range(len(shapes))] +
                         ["iterations", "converged", "volume_error", "solve_seconds", "rank"])
            out.writerows(sorted(rows, key=lambda row: float(row[0])))
        print("%d frames on %d rank(s): wrote %s/blend.pvd, blend_NNNN.vtp%s and report.csv"
              % (len(frames), size, args.output, "" if args.no_render else ", frame_NNNN.png"),
              flush=True)


if __name__ == "__main__":
    main()
