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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", help="path of SpringBlend.so")
    parser.add_argument("--data", default=os.path.join(REPO, "examples", "data", "finger"),
                        help="folder with finger0.ply and finger1.ply")
    parser.add_argument("-o", "--output", default="springblend-animation", help="output folder")
    parser.add_argument("--steps", type=int, default=11, help="time steps over [0, 1] (>= 2)")
    parser.add_argument("--size", type=int, nargs=2, default=(800, 600), metavar=("W", "H"))
    args = parser.parse_args()

    LoadPlugin(find_plugin(args.plugin), ns=globals())
    os.makedirs(args.output, exist_ok=True)

    source = PLYReader(registrationName="finger0",
                       FileNames=[os.path.join(args.data, "finger0.ply")])
    target = PLYReader(registrationName="finger1",
                       FileNames=[os.path.join(args.data, "finger1.ply")])
    blend = SpringBlend(registrationName="SpringBlend", Source=source, Targets=[target])  # noqa: F405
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
    scene.AnimationTime = times[len(times) // 2]
    Render(view)
    display.RescaleTransferFunctionToDataRange(False, True)
    strain_lut = GetColorTransferFunction("Strain")
    strain_lut.AutomaticRescaleRangeMode = "Never"
    view.ResetCamera()

    entries = []
    for index, time in enumerate(times):
        scene.AnimationTime = time  # the view asks the filter for this time: Alpha = time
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
