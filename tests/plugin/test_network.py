# SPDX-License-Identifier: BSD-3-Clause
"""Headless check of the Spring Network filter in ParaView.

    pvpython --force-offscreen-rendering tests/plugin/test_network.py PLUGIN.so DATA_DIR OUT_DIR

Builds the finger's network with Spring Network, saves it (.vtu), reads it back with ParaView's
XML reader and blends on it with Spring Blend; the blends at three Alphas must equal those of
Spring Blend on the network filter's output and of Spring Blend on the shapes (the single-filter
way), and a state that reads the saved network blends the same after a reload. The network
shows its quality arrays. Exits non-zero on failure.
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (LoadPlugin adds SpringNetwork here)

from pvchecks import FAILURES, check, fetch


def largest_difference(a, b):
    if a.GetNumberOfPoints() != b.GetNumberOfPoints() or a.GetNumberOfPoints() == 0:
        return float("inf")
    worst = 0.0
    for i in range(a.GetNumberOfPoints()):
        p, q = a.GetPoint(i), b.GetPoint(i)
        worst = max(worst, max(abs(p[k] - q[k]) for k in range(3)))
    return worst


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    plugin, data_dir, out_dir = argv[1], argv[2], argv[3]
    os.makedirs(out_dir, exist_ok=True)
    ns = globals()
    LoadPlugin(plugin, ns=ns)
    if not check("SpringNetwork" in ns, "the plugin did not add SpringNetwork to paraview.simple"):
        return 1
    source = PLYReader(FileNames=[os.path.join(data_dir, "finger0.ply")])
    target = PLYReader(FileNames=[os.path.join(data_dir, "finger1.ply")])
    network = ns["SpringNetwork"](Source=source, Targets=[target])
    network.UpdatePipeline()
    grid = fetch(network, 0)
    for name in ("NetworkCell", "VolumeRatio1", "RestLengthRatio1", "InvertingShapes"):
        check(grid.GetCellData().GetArray(name) is not None, "the network has no cell data " + name)
    check(grid.GetPointData().GetArray("Shape1") is not None, "the network has no Shape1")
    path = os.path.join(out_dir, "finger-network.vtu")
    SaveData(path, proxy=network, DataMode="Binary")
    reader = XMLUnstructuredGridReader(FileName=[path])

    from_file = ns["SpringBlend"](Source=reader)
    from_network = ns["SpringBlend"](Source=network)
    from_shapes = ns["SpringBlend"](Source=source, Targets=[target])
    for alpha in (0.3, 0.5, 0.8):
        surfaces = []
        for blend in (from_file, from_network, from_shapes):
            blend.Alpha = alpha
            blend.UpdatePipeline()
            surfaces.append(fetch(blend, 2))
        check(surfaces[0].GetNumberOfPoints() == 2046,
              "the blend on the saved network has %d surface points at Alpha %g"
              % (surfaces[0].GetNumberOfPoints(), alpha))
        for other, what in ((surfaces[1], "the network filter's output"),
                            (surfaces[2], "the shapes")):
            difference = largest_difference(surfaces[0], other)
            check(difference <= 1e-12, "at Alpha %g the saved network's blend differs from %s's "
                  "by %g" % (alpha, what, difference))
    # A state that reads the saved network: loaded in a fresh session, it blends as before
    # (reader -> Spring Blend: no network stage in that pipeline to build anything), to the
    # tolerance (the session's blend was warm-started by the Alphas before it, this one cold).
    expected = fetch(from_file, 2)
    state = os.path.join(out_dir, "finger-network.pvsm")
    SaveState(state)
    ResetSession()
    LoadPlugin(plugin, ns=ns)
    LoadState(state)
    blends = [p for p in GetSources().values() if p.GetXMLName() == "SpringBlend"
              and p.Source.GetXMLName() == "XMLUnstructuredGridReader"]
    if check(len(blends) == 1, "the loaded state has %d Spring Blends on the reader" % len(blends)):
        blends[0].UpdatePipeline()
        difference = largest_difference(fetch(blends[0], 2), expected)
        diagonal = expected.GetLength()
        check(difference <= 1e-5 * diagonal, "the loaded state's blend differs by %g of the "
              "diagonal" % (difference / diagonal))
    print("saved network: %d points, %d cells; blends equal at three Alphas and after a state "
          "reload" % (grid.GetNumberOfPoints(), grid.GetNumberOfCells()))
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
