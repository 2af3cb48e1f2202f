# SPDX-License-Identifier: BSD-3-Clause
"""springblend animate: one blend per frame of an animation-channel table.

The channels file is a CSV with a `frame` column and one weight column per target, in the
command line's order (header names free); the source takes what the targets leave (1 - sum).
It is the filter's channels input (port 4), checked there, and its frames are the filter's
time steps.
Frames are solved one after another, each warm-started from the one before, from the end nearer
a shape's pose. Under `mpirun -np N` (mpi4py) the frames are split into N contiguous chunks, one
per rank, each solved so inside its chunk; every rank writes its frames' files and rank 0 writes
blend.pvd and report.csv.
"""
import csv
import os
import shutil
import time

from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkIOInfovis import vtkDelimitedTextReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

from . import meshio, rig, runs, usd
from .messages import SpringBlendError, install


def add_parser(commands, shape_help, add_contact_options, add_solver_options):
    animate = commands.add_parser(
        "animate", help="one blend per frame of an animation-channel table (mpirun splits the "
        "frames over the ranks)", allow_abbrev=False)
    runs.add_shape_arguments(animate, shape_help)
    animate.add_argument("--channels", required=True, metavar="FILE.csv",
                         help="CSV: a 'frame' column and one weight column per target, in order")
    animate.add_argument("-o", "--output", required=True,
                         help="output folder, or a USD file (.usd, .usda, .usdc) of the frames "
                         "as a point cache")
    usd.add_stage_options(animate)
    rig.add_rig_options(animate)
    add_contact_options(animate)
    add_solver_options(animate)


def read_channels(path):
    """The channels file as ParaView's CSV Reader reads it (VTK's vtkDelimitedTextReader: a
    header row, numeric columns detected, an empty cell of a numeric column 0): a vtkTable for
    the filter's input 4. The filter checks it, as it does in ParaView."""
    reader = vtkDelimitedTextReader()
    reader.SetFileName(path)
    reader.SetHaveHeaders(True)
    reader.SetDetectNumericColumns(True)
    reader.SetFieldDelimiterCharacters(",")
    reader.SetUseStringDelimiter(True)
    reader.Update()
    return reader.GetOutput()


def channel_frames(blend, messages):
    """The frames of the filter's channels table, which are its time steps; SpringBlendError
    with the filter's message (naming the file and the row) where the table is at fault."""
    blend.UpdateInformation()
    frames = blend.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
    if not frames:
        blend.Update()  # no time steps: the blend says why (before any network is built)
        messages.check()
        raise SpringBlendError("the channels table has no frames")
    return list(frames)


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


def _network_once(source, targets, args, comm, messages):
    """Under mpirun: the network of the shapes, built by rank 0 only and sent to every rank (as
    the bytes of its .vtu file), so that N ranks cost one build, not N."""
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter
    data, fault = None, None
    if comm.Get_rank() == 0:
        network = runs.make_network(source, targets, args)
        try:
            network.Update()
            messages.check()
            writer = meshio.xml_writer(vtkXMLUnstructuredGridWriter)  # text, every double exact
            writer.SetWriteToOutputString(True)
            writer.SetInputData(network.GetOutput())
            writer.Write()
            data = writer.GetOutputString()
        except SpringBlendError as error:
            fault = str(error)
    data, fault = comm.bcast((data, fault), root=0)
    if fault is not None:
        raise SpringBlendError(fault)
    reader = vtkXMLUnstructuredGridReader()
    reader.ReadFromInputStringOn()
    reader.SetInputString(data)
    reader.Update()
    return reader.GetOutput()


def _chunk(count, rank, size):
    """The contiguous frames of `rank`: [count * rank // size, count * (rank + 1) // size)."""
    return range(count * rank // size, count * (rank + 1) // size)


def _shape_distance(table, row):
    """How far the weights of the channels table's `row` are from the nearest shape's (the
    source: every channel 0; target k: channel k 1, the others 0), as the largest weight
    difference."""
    columns = [table.GetColumn(c) for c in range(table.GetNumberOfColumns())
               if table.GetColumnName(c) != "frame"]
    channels = [float(column.GetVariantValue(row).ToDouble()) for column in columns]
    weights = [1.0 - sum(channels)] + channels
    return min(max(abs(w - (1.0 if j == k else 0.0)) for j, w in enumerate(weights))
               for k in range(len(weights)))


def _solving_order(table, indices):
    """The frames `indices` in the order they are solved: from the end of the chunk nearer a
    shape toward the other, each warm-started from the one before. A chunk that starts at a
    shape's pose (as the last of an animation ending at a target does) has no cold solve: on
    the 16-frame finger, the second of 2 ranks started cold at frame 9 (57 iterations, about 3
    frames' work) and starts at frame 16 (a target, 0 iterations) from its end."""
    if len(indices) > 1 and _shape_distance(table, indices[-1]) < _shape_distance(table,
                                                                                  indices[0]):
        return list(reversed(indices))
    return list(indices)


def _frame_name(frame):
    return f"{int(frame):04d}" if float(frame).is_integer() else f"{frame:g}".replace(".", "_")


def _solve_frames(blend, frames, indices, output, ext, template, progress, messages, kept=None):
    """Blend the frames `indices` in order; write their files (or, with the list `kept`, keep
    their surface points there instead, for a USD cache); return their report rows."""
    writer = meshio.xml_writer(vtkXMLPolyDataWriter)
    rows, label = {}, {"text": ""}
    restart_clock = runs.watch(blend, progress, lambda: label["text"])
    for count, index in enumerate(indices):
        frame = frames[index]
        label["text"] = f"[{count + 1:3d}/{len(indices)}] frame {frame:g}"
        restart_clock()
        blend.UpdateTimeStep(frame)  # the filter takes the weights of the frame's row
        messages.check()
        weights = list(runs.field_array(blend.GetMeshOutput(), "Weights"))
        output(None)  # the inputs are accepted: the folder can be made
        surface = blend.GetSurfaceOutput()
        if kept is not None:
            kept.append((frame, meshio.points_of(surface)))
        else:
            name = _frame_name(frame)
            writer.SetFileName(output(f"blend_{name}.vtp"))
            writer.SetInputData(surface)
            writer.Write()
            meshio.write_surface(output(f"surface_{name}{ext}"), surface, template=template)
        messages.check()
        rows[index] = [dict(row, frame=f"{frame:g}") for row in
                       runs.report_rows(index, None, weights, blend.GetMeshOutput())]
        mesh = blend.GetMeshOutput()
        progress.show(f"{label['text']}  weights {runs.weights_text(weights)}  "
                      f"{int(runs.field(mesh, 'Iterations')):3d} it  "
                      f"{1000 * runs.field(mesh, 'SolveSeconds'):7.1f} ms", result=True)
    if kept is not None:
        kept.sort(key=lambda entry: entry[0])  # in frame order, whatever the solving order
    return [row for index in sorted(rows) for row in rows[index]]  # in frame order


def _write_index(out_dir, frames, rows, target_count):
    entries = [(frame, f"blend_{_frame_name(frame)}.vtp") for frame in frames]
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
    to_usd = usd.is_usd_path(args.output)
    if to_usd:  # one USD file, checked before anything is solved
        _, stage_options = usd.prepare_output(args.output, args)
    elif os.path.exists(args.output) and not os.path.isdir(args.output):
        raise SpringBlendError(f"{args.output}: exists and is not a folder (-o names the output "
                               "folder)")
    if not meshio.is_network_path(args.source):
        meshio.check_readable(args.source)
    if not os.path.isfile(args.channels):
        raise SpringBlendError(f"{args.channels}: no such file")
    source, targets, obstacles = runs.read_inputs(args.source, args.targets, args.obstacle or [],
                                                 messages, args)
    messages.name_channels(args.channels)
    if comm and targets:
        source, targets = _network_once(source, targets, args, comm, messages), []
    blend = runs.make_filter(source, targets, args, obstacles)
    channels = read_channels(args.channels)
    blend.SetChannelsData(channels)
    frames = channel_frames(blend, messages)
    shapes = runs.shape_count(source, targets)
    ext = runs.surface_extension(args.source)
    template = args.source if ext.lower() == ".obj" else None
    existed, written = os.path.isdir(args.output), []
    kept = [] if to_usd else None

    def output(name):
        if to_usd:
            return None
        os.makedirs(args.output, exist_ok=True)
        if name:
            written.append(os.path.join(args.output, name))
            return written[-1]
        return None

    if comm:
        comm.Barrier()  # the clock starts with every rank ready (their start-ups differ)
    start, rows, fault = time.perf_counter(), [], None
    try:
        order = _solving_order(channels, _chunk(len(frames), rank, size))
        rows = _solve_frames(blend, frames, order, output, ext, template, progress, messages,
                             kept)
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
        if rank == 0 and not to_usd and not existed and os.path.isdir(args.output):
            shutil.rmtree(args.output, ignore_errors=True)
        if fault is not None:
            raise fault
        return 1
    all_rows = comm.gather(rows, root=0) if comm else [rows]
    all_kept = (comm.gather(kept, root=0) if comm else [kept]) if to_usd else None
    if rank == 0:
        rows = [row for chunk in all_rows for row in chunk]
        ranks = f" on {size} ranks" if size > 1 else ""
        if to_usd:
            usd.write_cache(args.output, blend, source, args.source,
                            [frame for chunk in all_kept for frame in chunk], obstacles,
                            args.obstacle or [], stage_options)
            progress.finish(f"{len(frames)} frames{ranks} in {time.perf_counter() - start:.2f} "
                            f"s; wrote {args.output}")
            return 0
        _write_index(args.output, frames, rows, shapes - 1)
        progress.finish(f"{len(frames)} frames{ranks} in {time.perf_counter() - start:.2f} s; "
                        f"wrote {args.output}/blend.pvd, surface_NNNN{ext} and report.csv")
    return 0
