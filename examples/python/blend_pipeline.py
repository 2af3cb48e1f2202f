#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Blend the bundled finger pair at Alpha 0.5 in a VTK pipeline and compare with the linear blend.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 examples/python/blend_pipeline.py [OUT.vtu]
"""
import os
import sys

from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

import springblend

data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "finger")
readers = []
for name in ("finger0.ply", "finger1.ply"):
    reader = vtkPLYReader()
    reader.SetFileName(os.path.join(data, name))
    readers.append(reader)

blend = springblend.vtkSpringBlendFilter()
blend.SetSourceConnection(readers[0].GetOutputPort())
blend.SetTargetConnection(readers[1].GetOutputPort())
blend.SetAlpha(0.5)
blend.Update()

mesh = blend.GetMeshOutput()
field = mesh.GetFieldData()
value = lambda name: field.GetArray(name).GetValue(0)  # noqa: E731
print(f"{mesh.GetNumberOfPoints()} points, {mesh.GetNumberOfCells()} tets, "
      f"{blend.GetNumberOfSprings()} springs; converged: {bool(value('Converged'))} "
      f"in {int(value('Iterations'))} Newton iterations")
print(f"volume error: spring {100 * value('VolumeError'):+.3f} %, "
      f"linear {100 * value('LinearVolumeError'):+.3f} %")
print(f"mean triangle area distortion: spring {100 * value('TriangleAreaDistortionMean'):.3f} %, "
      f"linear {100 * value('LinearTriangleAreaDistortionMean'):.3f} %")

writer = vtkXMLUnstructuredGridWriter()
writer.SetFileName(sys.argv[1] if len(sys.argv) > 1 else "finger-blend.vtu")
writer.SetInputConnection(blend.GetOutputPort(0))
writer.SetDataModeToBinary()  # Debian's VTK 9.2 cannot read appended data with field data back
writer.Write()
print(f"wrote {writer.GetFileName()}")
