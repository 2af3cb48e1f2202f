# SPDX-License-Identifier: BSD-3-Clause
"""Headless check of the SpringBlend ParaView plugin.

    pvpython --force-offscreen-rendering tests/plugin/test_plugin.py PLUGIN.so DATA_DIR

PLUGIN.so is the built plugin (build/paraview-plugins/SpringBlend/SpringBlend.so), DATA_DIR the
bundled finger pair (examples/data/finger). Loads the plugin, blends finger0 -> finger1 with the
time as Alpha, and checks the time steps, the outputs and their arrays. Exits non-zero on failure.
"""
import os
import sys

from paraview.simple import *  # noqa: F401,F403 (LoadPlugin adds SpringBlend here)

from pvchecks import FAILURES, check, fetch


def field_value(data, name):
    array = data.GetFieldData().GetArray(name)
    return None if array is None else array.GetTuple1(0)


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    plugin, data_dir = argv[1], argv[2]
    if not os.path.isfile(plugin):
        print("no plugin at " + plugin, file=sys.stderr)
        return 1

    ns = globals()
    LoadPlugin(plugin, ns=ns)  # raises RuntimeError if the plugin does not load
    if not check("SpringBlend" in ns and "BlendDistortion" in ns,
                 "the plugin did not add SpringBlend and BlendDistortion to paraview.simple"):
        return 1

    source = PLYReader(FileNames=[os.path.join(data_dir, "finger0.ply")])
    target = PLYReader(FileNames=[os.path.join(data_dir, "finger1.ply")])
    blend = ns["SpringBlend"](Source=source, Targets=[target])
    check(abs(blend.Alpha - 0.5) < 1e-12, "Alpha default is %s, not 0.5" % blend.Alpha)
    check(blend.NumberOfTimeSteps == 11, "NumberOfTimeSteps default is %s" % blend.NumberOfTimeSteps)
    check(blend.GetNumberOfOutputPorts() == 3, "SpringBlend has %d output ports"
          % blend.GetNumberOfOutputPorts())
    port_names = [blend.SMProxy.GetOutputPortName(i) for i in range(blend.GetNumberOfOutputPorts())]
    check(port_names == ["Mesh", "Springs", "Surface"], "output ports are %s" % port_names)
    check(blend.SelfCollision == 1 and abs(blend.SelfContactDistance - 0.002) < 1e-15,
          "SelfCollision / SelfContactDistance defaults are %s / %s"
          % (blend.SelfCollision, blend.SelfContactDistance))

    # Without UseTimeAsAlpha the filter offers no time.
    blend.UpdatePipelineInformation()
    check(len(blend.TimestepValues) == 0,
          "time steps offered with UseTimeAsAlpha off: %s" % list(blend.TimestepValues))

    blend.UseTimeAsAlpha = 1
    blend.UpdatePipelineInformation()
    times = list(blend.TimestepValues)
    if not check(len(times) >= 2, "UseTimeAsAlpha gives the time steps %s" % times):
        return 1
    check(len(times) == 11 and abs(times[0]) < 1e-12 and abs(times[-1] - 1) < 1e-12,
          "expected 11 time steps over [0, 1], got %s" % times)

    # The middle step (0.5 = the default Alpha, so it cannot tell time from Alpha) and an
    # off-centre one, which can.
    for t in (times[len(times) // 2], times[len(times) // 2 - 2]):
        blend.UpdatePipeline(t)
        mesh = fetch(blend, 0)
        springs = fetch(blend, 1)
        surface = fetch(blend, 2)
        where = " at t = %g" % t

        check(mesh.IsA("vtkUnstructuredGrid"), "Mesh is a %s" % mesh.GetClassName() + where)
        check(mesh.GetNumberOfPoints() > 2046,
              "Mesh has %d points, no interior points beyond the 2046 surface points"
              % mesh.GetNumberOfPoints() + where)
        check(mesh.GetNumberOfCells() > 0, "Mesh has no cells" + where)
        check(mesh.GetCellData().GetArray("VolumeError") is not None,
              "Mesh has no cell data VolumeError" + where)
        check(mesh.GetPointData().GetArray("Strain") is not None,
              "Mesh has no point data Strain" + where)
        check(mesh.GetPointData().GetArray("SelfContact") is not None,
              "Mesh has no point data SelfContact" + where)
        check(field_value(mesh, "SelfIntersections") == 0,
              "Mesh field data SelfIntersections is %s" % field_value(mesh, "SelfIntersections")
              + where)
        alpha = field_value(mesh, "Alpha")
        check(alpha is not None and abs(alpha - t) < 1e-9,
              "Mesh field data Alpha is %s, not the time" % alpha + where)
        check(field_value(mesh, "Converged") == 1, "the blend did not converge" + where)

        check(springs.GetNumberOfCells() > 0
              and springs.GetCellData().GetArray("Strain") is not None,
              "Springs has no lines with cell data Strain" + where)

        check(surface.IsA("vtkPolyData") and surface.GetNumberOfPoints() == 2046
              and surface.GetNumberOfPolys() == 4088,
              "Surface is not the source's 2046 points and 4088 triangles: %s with %d points, "
              "%d polygons" % (surface.GetClassName(), surface.GetNumberOfPoints(),
                               surface.GetNumberOfPolys()) + where)
        alpha = field_value(surface, "Alpha")
        check(alpha is not None and abs(alpha - t) < 1e-9,
              "Surface field data Alpha is %s, not the time" % alpha + where)

    # The linear algebra: Automatic takes Cholesky at the finger's size, Multigrid on request.
    check(blend.LinearSolver == "Automatic", "LinearSolver default is %s" % blend.LinearSolver)
    check(field_value(mesh, "LinearSolver") == 0,
          "Automatic used %s, not Cholesky (0)" % field_value(mesh, "LinearSolver"))
    blend.LinearSolver = "Multigrid"
    blend.UpdatePipeline(times[len(times) // 2])
    mesh = fetch(blend, 0)
    check(field_value(mesh, "LinearSolver") == 1 and field_value(mesh, "Converged") == 1,
          "with LinearSolver Multigrid: field data LinearSolver %s, Converged %s"
          % (field_value(mesh, "LinearSolver"), field_value(mesh, "Converged")))
    blend.LinearSolver = "Automatic"

    # Blend Distortion measures the Surface output against the two shapes.
    blend.UseTimeAsAlpha = 0
    blend.Alpha = 0.5
    try:
        distortion = ns["BlendDistortion"](Blend=OutputPort(blend, 2),
                                           References=[source, target], Alpha=0.5)
        distortion.UpdatePipeline()
        metrics = fetch(distortion, 0)
        check(metrics.IsA("vtkTable") and metrics.GetNumberOfRows() >= 1
              and metrics.GetColumnByName("VolumeError") is not None,
              "Blend Distortion's Metrics is not a table with a VolumeError column")
    except Exception as error:  # a proxy whose class is missing fails in many ways
        check(False, "Blend Distortion failed: %s" % error)

    # The plugin's OBJ and OFF readers keep the vertex list (VTK's OBJ reader would make one
    # point per v/vt/vn corner).
    data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python", "data")
    for kind in ("OBJ", "OFF"):
        reader = ns["SpringBlend%sReader" % kind](FileName=os.path.join(data, "tetra." + kind.lower()))
        reader.UpdatePipeline()
        tetra = fetch(reader, 0)
        check(tetra.GetNumberOfPoints() == 4 and tetra.GetNumberOfPolys() == 4,
              "the %s reader gave %d points and %d polygons, not 4 and 4"
              % (kind, tetra.GetNumberOfPoints(), tetra.GetNumberOfPolys()))

    if FAILURES:
        print("%d check(s) failed" % len(FAILURES), file=sys.stderr)
        return 1
    print("plugin OK: %d time steps, %d mesh points" % (len(times), mesh.GetNumberOfPoints()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
