# SPDX-License-Identifier: BSD-3-Clause
"""Writes PLY surfaces as OBJ and OFF files into a folder (NAME.ply as FOLDER/NAME.obj and
FOLDER/NAME.off), every OBJ face corner as v/vt: VTK's own OBJ reader would make one point per
distinct corner, so only a reader that keeps the v list gets the PLY's points back.

    write_obj.py FOLDER IN.ply...
"""
import os
import sys

from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkIOPLY import vtkPLYReader


def write_obj(source, path):
    reader = vtkPLYReader()
    reader.SetFileName(source)
    reader.Update()
    surface = reader.GetOutput()
    lines = [f"# {source} as OBJ"]
    lines += ["v %.17g %.17g %.17g" % surface.GetPoint(i)
              for i in range(surface.GetNumberOfPoints())]
    lines += ["vt 0 0", "vt 1 0", "vt 0 1"]
    polys = surface.GetPolys()
    polys.InitTraversal()
    ids = vtkIdList()
    while polys.GetNextCell(ids):
        corners = [f"{ids.GetId(j) + 1}/{j % 3 + 1}" for j in range(ids.GetNumberOfIds())]
        lines.append("f " + " ".join(corners))
    with open(path, "w") as out:
        out.write("\n".join(lines) + "\n")


def write_off(source, path):
    reader = vtkPLYReader()
    reader.SetFileName(source)
    reader.Update()
    surface = reader.GetOutput()
    lines = ["OFF", f"# {source} as OFF",
             f"{surface.GetNumberOfPoints()} {surface.GetNumberOfPolys()} 0"]
    lines += ["%.17g %.17g %.17g" % surface.GetPoint(i) for i in range(surface.GetNumberOfPoints())]
    polys = surface.GetPolys()
    polys.InitTraversal()
    ids = vtkIdList()
    while polys.GetNextCell(ids):
        lines.append(" ".join([str(ids.GetNumberOfIds())] +
                              [str(ids.GetId(j)) for j in range(ids.GetNumberOfIds())]))
    with open(path, "w") as out:
        out.write("\n".join(lines) + "\n")


def main(folder, sources):
    os.makedirs(folder, exist_ok=True)
    for source in sources:
        name = os.path.splitext(os.path.basename(source))[0]
        write_obj(source, os.path.join(folder, name + ".obj"))
        write_off(source, os.path.join(folder, name + ".off"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
