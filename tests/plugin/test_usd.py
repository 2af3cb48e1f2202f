# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: a Spring Blend animation (a channels CSV through ParaView's CSV Reader) written as
a USD point cache with springblend.usd, and read back with pxr.

    pvpython --force-offscreen-rendering tests/plugin/test_usd.py PLUGIN.so DATA_DIR OUT_DIR

The package comes from PYTHONPATH (the build's), OpenUSD from where `./run build` installed
it. Every time step of the proxy must be a time sample of the cache, equal to the surface
ParaView shows at that time within 1e-6 of the diagonal. Exits non-zero on failure.
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (LoadPlugin adds SpringBlend here)

from pvchecks import FAILURES, check, fetch
from vtkmodules.util.numpy_support import vtk_to_numpy

import numpy as np

CHANNELS = "frame,bend\n1,0\n2,0.3\n4,0.6\n5,1\n"


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    plugin, data_dir, out_dir = argv[1:]
    ns = globals()
    LoadPlugin(plugin, ns=ns)
    from springblend import usd

    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "channels.csv")
    with open(path, "w", encoding="utf-8") as stream:
        stream.write(CHANNELS)
    source, target = (PLYReader(FileNames=[os.path.join(data_dir, name)])
                      for name in ("finger0.ply", "finger1.ply"))
    blend = ns["SpringBlend"](Source=source, Targets=[target], Channels=CSVReader(FileName=[path]))
    blend.UpdatePipelineInformation()
    times = list(blend.TimestepValues)
    cache = os.path.join(out_dir, "finger.usdc")
    written = usd.write_animation(blend, cache, name="finger")
    check(written == times, "wrote the times %s, the proxy has %s" % (written, times))

    p = usd.pxr()
    stage = p.Usd.Stage.Open(cache)
    mesh = p.UsdGeom.Mesh(stage.GetPrimAtPath("/SpringBlend/finger"))
    check(mesh.GetPointsAttr().GetTimeSamples() == times,
          "the cache's samples are %s" % mesh.GetPointsAttr().GetTimeSamples())
    worst, diagonal = 0.0, None
    for t in times:
        blend.UpdatePipeline(t)
        shown = vtk_to_numpy(fetch(blend, 2).GetPoints().GetData()).astype(float)
        if diagonal is None:
            diagonal = float(np.linalg.norm(shown.max(axis=0) - shown.min(axis=0)))
        cached = np.array(mesh.GetPointsAttr().Get(t), dtype=float)
        worst = max(worst, float(np.linalg.norm(cached - shown, axis=1).max()) / diagonal)
    check(worst < 1e-6, "a frame differs from ParaView's by %.2e of the diagonal" % worst)
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES), file=sys.stderr)
        return 1
    print("usd OK: %d frames written from pvpython, largest difference %.1e of the diagonal"
          % (len(times), worst))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
