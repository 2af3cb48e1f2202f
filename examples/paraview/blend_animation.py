# SPDX-License-Identifier: BSD-3-Clause
"""Play the spring blend of the bundled finger pair as a ParaView animation, headless.

    xvfb-run -a pvbatch examples/paraview/blend_animation.py [--plugin SpringBlend.so] [-o OUT]

The plugin is --plugin, else $SPRINGBLEND_PLUGIN, else build/paraview-plugins/SpringBlend/
SpringBlend.so in this checkout (installed: <prefix>/lib/paraview-plugins/SpringBlend/). With
Use Time As Alpha the filter offers time steps over [0, 1], so the animation scene plays the
blend from finger0 (straight) to finger1 (bent). For every step OUT gets frame_NNN.png (the
equilibrium mesh coloured by Strain, one colour scale for the whole sweep) and surface_NNN.vtp
(the blended surface with the source's cells); surface.pvd lists the .vtp files with their
times, so ParaView opens them as one animation.
"""
import argparse
import os
import sys

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (LoadPlugin adds SpringBlend here)

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))


def find_plugin(explicit):
    """The plugin path from the command line, the environment or this checkout's build tree."""
    candidates = [explicit, os.environ.get("SPRINGBLEND_PLUGIN"),
                  os.path.join(REPO, "build", "paraview-plugins", "SpringBlend", "SpringBlend.so")]
    for path in candidates:
        if path and os.path.isfile(path):
            return path
    sys.exit("SpringBlend plugin not found: pass --plugin PATH or set SPRINGBLEND_PLUGIN")


def write_pvd(path, entries):
    """A ParaView collection file listing (time, file name) pairs."""
    with open(path, "w") as pvd:
        pvd.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                  "  <Collection>\n")
        for time, name in entries:
            pvd.write('    <DataSet timestep="%.17g" part="0" file="%s"/>\n' % (time, name))
        pvd.write("  </Collection>\n</VTKFile>\n")


def place_sphere(blend, source, target):
    """A sphere on the path of the point that moves most, reached late in the sweep."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    p0 = vtk_to_numpy(source.GetPoints().GetData()).astype(float)
    p1 = vtk_to_numpy(target.GetPoints().GetData()).astype(float)
    tip = int(np.argmax(np.linalg.norm(p1 - p0, axis=1)))
    radius = 0.08 * np.linalg.norm(np.ptp(p0, axis=0))
    direction = (p1[tip] - p0[tip]) / np.linalg.norm(p1[tip] - p0[tip])
    blend.ObstacleFunction = "Sphere"
    blend.ObstacleFunction.Center = list(p1[tip] + 0.5 * radius * direction)
    blend.ObstacleFunction.Radius = radius


def look_at_bend(view, surface):
    """Point the camera along the smallest principal axis of the surface's points."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    points = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    center = points.mean(axis=0)
    _, _, axes = np.linalg.svd(points - center, full_matrices=False)
    view.CameraFocalPoint = list(center)
    view.CameraPosition = list(center + axes[2] * np.ptp(points, axis=0).max() * 2.0)
    view.CameraViewUp = list(axes[1])
    view.ResetCamera()


def set_time(scene, view, time):
    """Move the animation, its time keeper and the view to `time` (SaveScreenshot renders at
    the time keeper's time; a view made by CreateView does not always follow the scene)."""
    scene.AnimationTime = time
    GetTimeKeeper().Time = time  # noqa: F405
    view.ViewTime = time


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", help="path of SpringBlend.so")
    parser.add_argument("--data", default=os.path.join(REPO, "examples", "data", "finger"),
                        help="folder with finger0.ply and finger1.ply")
    parser.add_argument("-o", "--output", default="springblend-animation", help="output folder")
    parser.add_argument("--steps", type=int, default=11, help="time steps over [0, 1] (>= 2)")
    parser.add_argument("--size", type=int, nargs=2, default=(800, 600), metavar=("W", "H"))
    parser.add_argument("--obstacle", action="store_true",
                        help="press the finger tip against a sphere (ObstacleFunction, with its "
                             "3D widget shown)")
    args = parser.parse_args()

    LoadPlugin(find_plugin(args.plugin), ns=globals())
    os.makedirs(args.output, exist_ok=True)

    source = PLYReader(registrationName="finger0",
                       FileNames=[os.path.join(args.data, "finger0.ply")])
    target = PLYReader(registrationName="finger1",
                       FileNames=[os.path.join(args.data, "finger1.ply")])
    blend = SpringBlend(registrationName="SpringBlend", Source=source, Targets=[target])  # noqa: F405
    if args.obstacle:
        place_sphere(blend, servermanager.Fetch(source), servermanager.Fetch(target))
    blend.UseTimeAsAlpha = 1
    blend.NumberOfTimeSteps = args.steps
    blend.UpdatePipelineInformation()

    # The scene takes its steps from the data: the filter's TimestepValues.
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    times = list(GetTimeKeeper().TimestepValues)
    if len(times) < 2:
        sys.exit("the blend offers no time steps: %s" % times)

    view = CreateView("RenderView")
    view.ViewSize = list(args.size)
    display = Show(blend, view)  # output port 0: the equilibrium mesh, point data Strain
    ColorBy(display, ("POINTS", "Strain"))
    display.SetScalarBarVisibility(view, True)

    # One colour scale for the sweep: the range at the middle of the blend, where the springs
    # are furthest from both shapes' rest lengths, kept fixed while the animation plays.
    # One colour scale for the whole sweep, from the middle of the blend (the largest strain),
    # and a camera that looks at the plane in which the finger bends.
    middle = times[len(times) // 2]
    blend.UpdatePipeline(middle)
    strain = servermanager.Fetch(blend, 0, None, 0).GetPointData().GetArray("Strain")
    strain_lut = GetColorTransferFunction("Strain")  # noqa: F405
    strain_lut.AutomaticRescaleRangeMode = "Never"
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    strain_lut.RescaleTransferFunction(0.0, max(float(np.percentile(vtk_to_numpy(strain), 99)), 1e-9))
    look_at_bend(view, servermanager.Fetch(source))
    set_time(scene, view, middle)
    if args.obstacle:
        Show3DWidgets(proxy=blend)  # noqa: F405  (the sphere's widget, as in the GUI)
        # pvbatch draws no interactive widgets: show the obstacle as a translucent sphere too.
        ball = Sphere(Center=blend.ObstacleFunction.Center,  # noqa: F405
                      Radius=blend.ObstacleFunction.Radius, ThetaResolution=48, PhiResolution=48)
        ball_display = Show(ball, view)  # noqa: F405
        ball_display.Opacity = 0.35
        ball_display.AmbientColor = ball_display.DiffuseColor = [0.9, 0.9, 0.6]
    Render(view)
    entries = []
    for index, time in enumerate(times):
        set_time(scene, view, time)  # the view asks the filter for this time: Alpha = time
        Render(view)
        SaveScreenshot(os.path.join(args.output, "frame_%03d.png" % index), view,
                       ImageResolution=list(args.size))
        name = "surface_%03d.vtp" % index
        # Inline binary, not the default appended section: Debian 12's expat (2.5.0 with the
        # reparse-deferral fix) makes VTK 9.2's reader fail on appended files with field data.
        writer = CreateWriter(os.path.join(args.output, name), OutputPort(blend, 2),
                              DataMode="Binary")
        writer.UpdatePipeline(time)  # write this time step, not whatever was last updated
        del writer
        entries.append((time, name))

        alpha = servermanager.Fetch(blend, 0, None, 2).GetFieldData().GetArray("Alpha")
        print("step %d/%d: Alpha %.3f%s" % (index + 1, len(times), time,
                                           "" if alpha is None else
                                           " (field data Alpha %.3f)" % alpha.GetTuple1(0)))

    write_pvd(os.path.join(args.output, "surface.pvd"), entries)
    print("wrote %d frames and surface.pvd to %s" % (len(times), os.path.abspath(args.output)))


if __name__ == "__main__":
    main()
