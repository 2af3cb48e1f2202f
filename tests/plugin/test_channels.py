# SPDX-License-Identifier: BSD-3-Clause
"""Headless check of the Spring Blend filter's Channels input in ParaView.

    pvpython --force-offscreen-rendering tests/plugin/test_channels.py PLUGIN.so DATA_DIR

PLUGIN.so is the built plugin, DATA_DIR the bundled finger shapes (examples/data/finger). A
channels CSV (a frame column and one weight column per target, as `springblend animate
--channels` reads) is read with ParaView's CSV Reader and connected to Spring Blend's Channels
input: the frames must become the time steps that the animation scene plays, every frame must
be the blend at its row's weights (within 1e-5 of the diagonal of a separate blend with those
Weights), and bad tables must give one clear error and empty outputs. Exits non-zero on
failure.
"""
import os
import shutil
import sys
import tempfile

from paraview.simple import *  # noqa: F401,F403 (LoadPlugin adds SpringBlend here)

from pvchecks import FAILURES, check, fetch
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

import numpy as np


# Frames 1, 2, 3 and 5: the bend and the variation (finger1 and finger_var as the targets).
CHANNELS = "frame,bend,variation\n1,0.25,0\n2,0.5,0.2\n3,1,0\n5,0.75,0.1\n"
FRAMES = [1.0, 2.0, 3.0, 5.0]
WEIGHTS = {1.0: [0.25, 0.0], 2.0: [0.5, 0.2], 3.0: [1.0, 0.0], 5.0: [0.75, 0.1]}


def points(data):
    return vtk_to_numpy(data.GetPoints().GetData()).astype(float)


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    return [] if array is None else [array.GetValue(i) for i in range(array.GetNumberOfValues())]


class Messages:
    """VTK's error messages while it is entered (pvpython routes print() through the same
    output window, so nothing is printed inside)."""

    def __enter__(self):
        self.previous = vtkOutputWindow.GetInstance()
        self.window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self.window)
        return self

    def __exit__(self, *exc):
        vtkOutputWindow.SetInstance(self.previous)
        self.text = self.window.GetOutput()
        return False


def check_animation(ns, shapes, channels, diagonal):
    source, bend, variation = shapes
    blend = ns["SpringBlend"](Source=source, Targets=[bend, variation], Channels=channels)
    blend.UpdatePipelineInformation()
    check(list(blend.TimestepValues) == FRAMES,
          "the time steps are %s, not the frames %s" % (list(blend.TimestepValues), FRAMES))

    # Play it as the GUI does: the scene snaps to the data's time steps, the time keeper
    # gives the time of each, the pipeline updates there.
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    keeper = GetTimeKeeper()
    check(list(keeper.TimestepValues) == FRAMES,
          "the time keeper offers %s, not the frames" % list(keeper.TimestepValues))
    reference = ns["SpringBlend"](Source=source, Targets=[bend, variation])
    played = 0
    for frame in keeper.TimestepValues:
        scene.AnimationTime = frame
        blend.UpdatePipeline(keeper.Time)
        surface = fetch(blend, 2)
        where = " at frame %g" % frame
        if not check(surface.GetNumberOfPoints() == 2046,
                     "the surface has %d points" % surface.GetNumberOfPoints() + where):
            continue
        channel = WEIGHTS[frame]
        weights = [1.0 - sum(channel)] + channel
        check(np.allclose(field(surface, "Weights"), weights, atol=1e-12),
              "the surface's Weights are %s, not %s" % (field(surface, "Weights"), weights) + where)
        info = blend.GetDataInformation(2).DataInformation
        check(info.GetHasTime() and info.GetTime() == frame,
              "the output's time is %s, not the frame" % info.GetTime() + where)
        reference.Weights = weights
        reference.UpdatePipeline()
        expected = fetch(reference, 2)
        distance = np.linalg.norm(points(surface) - points(expected), axis=1).max()
        check(distance < 1e-5 * diagonal,
              "the frame is %.3g of the diagonal from the blend at %s" % (distance / diagonal,
                                                                          weights) + where)
        check(field(fetch(blend, 0), "Converged") == [1.0], "the blend did not converge" + where)
        played += 1
    check(played == len(FRAMES), "%d of %d frames played" % (played, len(FRAMES)))

    # Between frames the last frame holds; without the table, Weights blend again.
    blend.UpdatePipeline(2.5)
    check(np.allclose(field(fetch(blend, 2), "Weights"), [0.3, 0.5, 0.2], atol=1e-12),
          "time 2.5 did not take frame 2's row: %s" % field(fetch(blend, 2), "Weights"))
    blend.Channels = []
    blend.Weights = [0.5, 0.25, 0.25]
    blend.UpdatePipelineInformation()
    check(len(blend.TimestepValues) == 0,
          "time steps left without the table: %s" % list(blend.TimestepValues))
    blend.UpdatePipeline()
    check(np.allclose(field(fetch(blend, 2), "Weights"), [0.5, 0.25, 0.25], atol=1e-12),
          "without the table the Weights do not blend")
    Delete(reference)
    Delete(blend)
    return played


def check_bad_tables(ns, shapes, folder):
    source, bend, variation = shapes
    cases = [
        ("time,bend,variation\n1,0.5,0\n",
         "the channels table (input 4) has no 'frame' column (its columns: 'time', 'bend', "
         "'variation')"),
        ("frame,bend\n1,0.5\n2,1\n",
         "the channels table (input 4) has 1 weight column(s) ('bend') for 2 target(s)"),
        ("frame,bend,variation\n1,0.5,0\n2,abc,0.2\n",
         "the channels table (input 4): row 1 (CSV row 3): column 'bend': 'abc' is not a number"),
        ("frame,bend,variation\n", "the channels table (input 4) has no"),
        ("frame,bend,variation\n2,0.5,0\n1,1,0\n",
         "row 1 (CSV row 3): frame 1 does not follow frame 2 (frames must increase)"),
    ]
    for number, (text, message) in enumerate(cases):
        path = os.path.join(folder, "bad%d.csv" % number)
        with open(path, "w", encoding="utf-8") as stream:
            stream.write(text)
        table = CSVReader(FileName=[path])
        blend = ns["SpringBlend"](Source=source, Targets=[bend, variation], Channels=table)
        with Messages() as messages:
            blend.UpdatePipelineInformation()
            blend.UpdatePipeline(1.0)
            surface = fetch(blend, 2)
        first = text.splitlines()[0]
        check(message in messages.text,
              "the table %r gave %r, not %r" % (first, messages.text[:300], message))
        check(surface.GetNumberOfPoints() == 0,
              "the table %r left %d points in the output" % (first, surface.GetNumberOfPoints()))
        Delete(blend)
        Delete(table)


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    plugin, data_dir = argv[1], argv[2]
    ns = globals()
    LoadPlugin(plugin, ns=ns)  # raises RuntimeError if the plugin does not load
    shapes = [PLYReader(FileNames=[os.path.join(data_dir, name)])
              for name in ("finger0.ply", "finger1.ply", "finger_var.ply")]
    shapes[0].UpdatePipeline()
    bounds = shapes[0].GetDataInformation().GetBounds()
    diagonal = float(np.linalg.norm(np.subtract(bounds[1::2], bounds[0::2])))

    folder = tempfile.mkdtemp(prefix="springblend-channels-")
    try:
        path = os.path.join(folder, "channels.csv")
        with open(path, "w", encoding="utf-8") as stream:
            stream.write(CHANNELS)
        channels = CSVReader(FileName=[path])
        played = check_animation(ns, shapes, channels, diagonal)
        check_bad_tables(ns, shapes, folder)
    finally:
        shutil.rmtree(folder, ignore_errors=True)

    if FAILURES:
        print("%d check(s) failed" % len(FAILURES), file=sys.stderr)
        return 1
    print("channels OK: %d frames played from a CSV table" % played)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
