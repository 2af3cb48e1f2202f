# SPDX-License-Identifier: BSD-3-Clause
"""docs/method.md section 8 is the one list of the spring filter's output arrays: every array
the filter writes is in it, and every array it lists is written (with an obstacle, so that the
contact arrays are there too)."""
import os
import re

import springblend
from conftest import SOURCE_DIR
from vtkmodules.vtkFiltersSources import vtkSphereSource


def documented_arrays():
    text = open(os.path.join(SOURCE_DIR, "docs", "method.md"), encoding="utf-8").read()
    section = text[text.index("### vtkSpringBlendFilter"):text.index("### vtkBlendDistortionFilter")]
    names = set()
    for line in section.splitlines():
        if not line.startswith("| "):
            continue
        cells = [c.strip() for c in line.strip("|").split("|")]
        # The outputs table names the array in its second column, the field data table in its
        # first; "points" and "cells" are not arrays.
        column = cells[1] if cells[0][:1].isdigit() else cells[0]
        names.update(re.findall(r"`(\w+)`", column))
    return names


def written_arrays(data):
    names = set()
    for attributes in (data.GetPointData(), data.GetCellData(), data.GetFieldData()):
        names.update(attributes.GetArrayName(i) for i in range(attributes.GetNumberOfArrays()))
    return names


def test_the_docs_list_exactly_the_arrays_the_filter_writes(fingers):
    ball = vtkSphereSource()
    ball.SetCenter(0.0, 0.0, 0.0)
    ball.SetRadius(0.2)
    ball.Update()
    blend = springblend.vtkSpringBlendFilter()
    blend.SetSourceData(fingers[0])
    blend.AddTargetData(fingers[1])
    blend.AddObstacleData(ball.GetOutput())
    blend.Update()
    written = set()
    for port in range(blend.GetNumberOfOutputPorts()):
        written |= written_arrays(blend.GetOutputDataObject(port))
    documented = documented_arrays()
    assert written - documented == set(), "written but not in docs/method.md section 8"
    assert documented - written == set(), "in docs/method.md section 8 but not written"


def test_the_docs_list_exactly_the_arrays_the_network_has(fingers, tmp_path):
    """Section 10 is the list of the network's arrays (a shell network, two targets: every
    array is there; per-target names as `Shape<k>`)."""
    from springblend import meshio
    text = open(os.path.join(SOURCE_DIR, "docs", "method.md"), encoding="utf-8").read()
    section = text[text.index("## 10 The network file"):]
    documented = set()
    for line in section.splitlines():
        if line.startswith("| ") and not line.startswith("| part"):
            column = [c.strip() for c in line.strip("|").split("|")][1]
            documented.update(re.findall(r"`([\w<>/]+)`", column))
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    painted = type(fingers[1])()
    painted.DeepCopy(fingers[1])
    paint = vtkDoubleArray()
    paint.SetName("paint")
    paint.SetNumberOfTuples(painted.GetNumberOfPoints())
    paint.Fill(0.5)
    painted.GetPointData().AddArray(paint)
    network = springblend.vtkSpringNetworkFilter()
    network.SetSourceData(fingers[0])
    network.AddTargetData(fingers[1])
    network.AddTargetData(painted)
    network.SetNetworkMode(network.NETWORK_SHELL)
    network.Update()
    path = str(tmp_path / "net.vtu")
    meshio.write_network(path, network.GetOutput())
    written = {re.sub(r"^Target\d+/.*$", "Target<k>/<name>",
                      re.sub(r"^(Shape|VolumeRatio|RestLengthRatio)\d+$", r"\1<k>", name))
               for name in written_arrays(meshio.read_network(path))}
    assert written - documented == set(), "in the network but not in docs/method.md section 10"
    assert documented - written == set(), "in docs/method.md section 10 but not in the network"
