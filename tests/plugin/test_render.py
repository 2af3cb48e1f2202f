# SPDX-License-Identifier: BSD-3-Clause
"""Render check of the SpringBlend ParaView plugin (pvbatch needs an X display).

    xvfb-run -a pvbatch tests/plugin/test_render.py PLUGIN.so DATA_DIR OUT.png

Loads the plugin, blends the bundled finger pair at Alpha 0.5, shows the equilibrium mesh
coloured by its point data Strain on a black background, saves a screenshot to OUT.png and checks
the picture: the shape covers part of it, and part of it is coloured (a surface without scalar
colouring renders in greys only). Exits non-zero on failure.
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (LoadPlugin adds SpringBlend here)

SIZE = (480, 360)


def check_image(path, min_foreground=0.02, min_coloured=0.05):
    """Return a list of faults of the screenshot at path (empty when it is fine).

    Foreground: pixels that differ from the black background. Coloured: foreground pixels whose
    channels differ by more than 40 (grey shading of an uncoloured surface has R = G = B)."""
    from vtkmodules.vtkIOImage import vtkPNGReader

    if not os.path.isfile(path):
        return ["no screenshot at " + path]
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    if scalars is None or image.GetNumberOfPoints() == 0:
        return ["the screenshot %s could not be read" % path]
    components = min(3, scalars.GetNumberOfComponents())
    total = image.GetNumberOfPoints()
    foreground = coloured = 0
    first = scalars.GetTuple(0)[:components]
    uniform = True
    for i in range(total):
        pixel = scalars.GetTuple(i)[:components]
        if uniform and pixel != first:
            uniform = False
        if max(pixel) > 10:
            foreground += 1
            if components == 3 and max(pixel) - min(pixel) > 40:
                coloured += 1
    faults = []
    if uniform:
        faults.append("the screenshot is uniform")
    if foreground < min_foreground * total:
        faults.append("the shape covers %d of %d pixels" % (foreground, total))
    elif coloured < min_coloured * foreground:
        faults.append("only %d of %d shape pixels are coloured: no scalar colouring?"
                      % (coloured, foreground))
    return faults


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    plugin, data_dir, out = argv[1], argv[2], argv[3]
    ns = globals()
    LoadPlugin(plugin, ns=ns)

    source = PLYReader(FileNames=[os.path.join(data_dir, "finger0.ply")])
    target = PLYReader(FileNames=[os.path.join(data_dir, "finger1.ply")])
    blend = ns["SpringBlend"](Source=source, Targets=[target], Alpha=0.5)

    view = CreateView("RenderView")
    view.ViewSize = list(SIZE)
    view.OrientationAxesVisibility = 0  # its red/green/yellow axes would count as coloured
    if view.GetProperty("UseColorPaletteForBackground") is not None:
        view.UseColorPaletteForBackground = 0  # ParaView 5.11: else the palette wins
    view.Background = [0.0, 0.0, 0.0]

    display = Show(blend, view)  # output port 0, the equilibrium mesh
    ColorBy(display, ("POINTS", "Strain"))
    display.RescaleTransferFunctionToDataRange(True, False)
    view.ResetCamera()
    Render(view)

    out_dir = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(out_dir):
        os.makedirs(out_dir)
    SaveScreenshot(out, view, ImageResolution=list(SIZE))

    # Release the view's OpenGL context while the X display is still there (Xvfb goes away
    # with the process; a context destroyed at interpreter exit gives GLXBadContext).
    Delete(view)
    del view, display

    faults = check_image(out)
    for fault in faults:
        print("FAIL: " + fault, file=sys.stderr)
    if faults:
        return 1
    print("render OK: " + out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
