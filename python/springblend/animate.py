# SPDX-License-Identifier: BSD-3-Clause
"""springblend animate: one blend per frame of an animation-channel table.

The channels file is a CSV with a `frame` column and one weight column per target, in the
command line's order (header names free); the source takes what the targets leave (1 - sum).
Frames are solved in order, each warm-started from the one before. Under `mpirun -np N` (mpi4py)
the frames are split into N contiguous chunks, one per rank, each warm-starting inside its
chunk; every rank writes its frames' files and rank 0 writes blend.pvd and report.csv.
"""
import csv
import math
import os
import shutil
import time

from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from . import meshio, rig, runs
from .messages import SpringBlendError, install


def add_parser(commands, shape_help, add_contact_options, add_solver_options):
    animate = commands.add_parser(
        "animate", help="one blend per frame of an animation-channel table (mpirun splits the "
        "frames over the ranks)", allow_abbrev=False)
    animate.add_argument("source", help="source " + shape_help)
    animate.add_argument("targets", nargs="+", metavar="TARGET",
                         help="target surface(s) with the source's points and cells")
    animate.add_argument("--channels", required=True, metavar="FILE.csv",
                         help="CSV: a 'frame' column and one weight column per target, in order")
    animate.add_argument("-o", "--output", required=True, help="output folder")
    rig.add_rig_options(animate)
    add_contact_options(animate)
    add_solver_options(animate)


def read_channels(path, target_count):
    """[(frame, [w_1, ..., w_K])] from the channels file; SpringBlendError naming the file and
    the row (the header is row 1) on a fault."""
    try:
        with open(path, newline="", encoding="utf-8-sig") as stream:
            table = [row for row in csv.reader(stream) if any(cell.strip() for cell in row)]
    except UnicodeDecodeError:
        raise SpringBlendError(f"{path}: not a text (CSV) file") from None
    if not table:
        raise SpringBlendError(f"{path}: empty: expected a header with a 'frame' column and "
                               f"{target_count} weight column(s)")
    header = [cell.strip() for cell in table[0]]
    if "frame" not in [h.lower() for h in header]:
        raise SpringBlendError(f"{path}: row 1: no 'frame' column in the header "
                               f"({', '.join(header)})")
    frame_column = [h.lower() for h in header].index("frame")
    weight_columns = [i for i in range(len(header)) if i != frame_column]
    if len(weight_columns) != target_count:
        raise SpringBlendError(f"{path}: row 1: {len(weight_columns)} weight column(s) for "
                               f"{target_count} target(s) (one per target, in order)")
    if len(table) == 1:
        raise SpringBlendError(f"{path}: no rows after the header")
    frames = []
    for number, row in enumerate(table[1:], start=2):
        if len(row) != len(header):
            raise SpringBlendError(f"{path}: row {number}: {len(row)} values, the header has "
                                   f"{len(header)} columns")
        values = []
        for i in [frame_column] + weight_columns:
            try:
                value = float(row[i])
            except ValueError:
                value = math.nan
            if not math.isfinite(value):
                raise SpringBlendError(f"{path}: row {number}: column '{header[i]}': "
                                       f"'{row[i].strip()}' is not a number")
            values.append(value)
        if frames and values[0] <= frames[-1][0]:
            raise SpringBlendError(f"{path}: row {number}: frame {values[0]:g} does not follow "
                                   f"frame {frames[-1][0]:g} (frames must increase)")
        frames.append((values[0], values[1:]))
    return frames


def _communicator():
    """mpi4py's COMM_WORLD under an MPI launcher with more than one rank, else None."""
    size = int(os.environ.get("OMPI_COMM_WORLD_SIZE") or os.environ.get("PMI_SIZE") or 1)
    if size <= 1:
        return None
    try:
        from mpi4py import MPI
    except ImportError:
        raise SpringBlendError("running under mpirun needs mpi4py (Debian: python3-mpi4py)") \
            from None
    return MPI.COMM_WORLD


def _chunk(count, rank, size):
    """The contiguous frames of `rank`: [count * rank // size, count * (rank + 1) // size)."""
    return range(count * rank // size, count * (rank + 1) // size)


def _frame_name(frame):
    return f"{int(frame):04d}" if float(frame).is_integer() else f"{frame:g}".replace(".", "_")


def _solve_frames(blend, frames, indices, output, ext, template, progress, messages):
    """Blend the frames `indices` in order; write their files; return their report rows."""
    writer = vtkXMLPolyDataWriter()
    writer.SetDataModeToBinary()  # VTK 9.2 cannot read back appended data with field data
    rows, label = [], {"text": ""}
    restart_clock = runs.watch(blend, progress, lambda: label["text"])
    for count, index in enumerate(indices):
        frame, channel = frames[index]
        weights = [1.0 - sum(channel)] + list(channel)
        label["text"] = f"[{count + 1:3d}/{len(indices)}] frame {frame:g}"
        restart_clock()
        blend.SetWeights(weights)
        blend.Update()
        messages.check()
        output(None)  # the inputs are accepted: the folder can be made
        surface = blend.GetSurfaceOutput()
        name = _frame_name(frame)
        writer.SetFileName(output(f"blend_{name}.vtp"))
        writer.SetInputData(surface)
        writer.Write()
        meshio.write_surface(output(f"surface_{name}{ext}"), surface, template=template)
        messages.check()
        for row in runs.report_rows(index, None, weights, blend.GetMeshOutput()):
            rows.append(dict(row, frame=f"{frame:g}"))
        mesh = blend.GetMeshOutput()
        progress.show(f"{label['text']}  weights {runs.weights_text(weights)}  "
                      f"{int(runs.field(mesh, 'Iterations')):3d} it  "
                      f"{1000 * runs.field(mesh, 'SolveSeconds'):7.1f} ms", result=True)
    return rows


def _write_index(out_dir, frames, rows, target_count):
    entries = [(frame, f"blend_{_frame_name(frame)}.vtp") for frame, _ in frames]
    runs.write_pvd(os.path.join(out_dir, "blend.pvd"), entries)
    columns = ["frame"] + runs.REPORT_COLUMNS[:3] + [f"weight_{k}" for k in
                                                    range(target_count + 1)] + runs.REPORT_COLUMNS[3:]
    with open(os.path.join(out_dir, "report.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        w.writerows(rows)


def run_animate(args, progress=None):
    comm = _communicator()
    rank, size = (comm.Get_rank(), comm.Get_size()) if comm else (0, 1)
    messages = install()
    progress = progress or (runs.Progress() if rank == 0 else runs.Progress(open(os.devnull, "w")))
    messages.on_warning = lambda line: progress.say(f"springblend: warning: {line}")
    if os.path.exists(args.output) and not os.path.isdir(args.output):
        raise SpringBlendError(f"{args.output}: exists and is not a folder (-o names the output "
                               "folder)")
    meshio.check_readable(args.source)
    if not os.path.isfile(args.channels):
        raise SpringBlendError(f"{args.channels}: no such file")
    frames = read_channels(args.channels, len(args.targets))
    source, targets, obstacles = runs.read_inputs(args.source, args.targets, args.obstacle or [],
                                                 messages, args)
    blend = runs.make_filter(source, targets, args, obstacles)
    ext = os.path.splitext(args.source)[1]
    template = args.source if ext.lower() == ".obj" else None
    existed, written = os.path.isdir(args.output), []

    def output(name):
        os.makedirs(args.output, exist_ok=True)
        if name:
            written.append(os.path.join(args.output, name))
            return written[-1]
        return None

    start, rows, fault = time.perf_counter(), [], None
    try:
        rows = _solve_frames(blend, frames, _chunk(len(frames), rank, size), output, ext,
                             template, progress, messages)
    except (SpringBlendError, OSError) as error:
        fault = error
    faults = comm.allgather(fault is not None) if comm else [fault is not None]
    if any(faults):
        progress.finish(erase=True)
        for path in written:
            if os.path.isfile(path):
                os.remove(path)
        if comm:
            comm.Barrier()
        if rank == 0 and not existed and os.path.isdir(args.output):
            shutil.rmtree(args.output, ignore_errors=True)
        if fault is not None:
            raise fault
        return 1
    all_rows = comm.gather(rows, root=0) if comm else [rows]
    if rank == 0:
        rows = [row for chunk in all_rows for row in chunk]
        _write_index(args.output, frames, rows, len(targets))
        ranks = f" on {size} ranks" if size > 1 else ""
        progress.finish(f"{len(frames)} frames{ranks} in {time.perf_counter() - start:.2f} s; "
                        f"wrote {args.output}/blend.pvd, surface_NNNN{ext} and report.csv")
    return 0
