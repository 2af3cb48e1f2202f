# SPDX-License-Identifier: BSD-3-Clause
"""Reading and writing surfaces without breaking the vertex correspondence.

Blendshapes are only meaningful when every shape has the same points in the same order. PLY,
VTP and legacy VTK files keep their vertex lists. VTK's OBJ reader makes one point per distinct
v/vt/vn corner, which destroys the correspondence, so OBJ is read and written with SpringBlend's
vtkSpringBlendOBJReader and vtkSpringBlendOBJWriter: the `v` list as the points, in file order.
STL cannot carry a correspondence at all and is refused.
"""
import os

from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOLegacy import vtkPolyDataReader, vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

SURFACE_EXTENSIONS = (".ply", ".obj", ".vtp", ".vtk")


class MeshIOError(RuntimeError):
    """A file that cannot be read or written as a corresponding surface."""


def _extension(path):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".stl":
        raise MeshIOError(f"{path}: STL files cannot carry a vertex correspondence; "
                          "use PLY, OBJ or VTP")
    if ext not in SURFACE_EXTENSIONS:
        raise MeshIOError(f"{path}: unsupported surface format '{ext}' "
                          f"(supported: {', '.join(SURFACE_EXTENSIONS)})")
    return ext


def _run_reporting_errors(algorithm, path):
    """Run a VTK reader or writer; raise MeshIOError with its error message, if any."""
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
    errors = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, message):
        errors.append(str(message).strip().splitlines()[-1].split("): ", 1)[-1])

    algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
    if hasattr(algorithm, "Write"):
        algorithm.Write()
    else:
        algorithm.Update()
    if errors:
        raise MeshIOError(errors[-1])


def read_obj(path):
    """An OBJ file's `v` list as points, in file order, and its faces as polygons
    (vtkSpringBlendOBJReader: `v`, `v/vt`, `v//vn`, `v/vt/vn` corners, negative indices)."""
    from .SpringBlendFilters import vtkSpringBlendOBJReader
    reader = vtkSpringBlendOBJReader()
    reader.SetFileName(path)
    _run_reporting_errors(reader, path)
    surface = vtkPolyData()
    surface.ShallowCopy(reader.GetOutput())
    return surface


def write_obj(path, surface):
    """Write the points as the `v` list, in order, and the polygons as faces."""
    from .SpringBlendFilters import vtkSpringBlendOBJWriter
    writer = vtkSpringBlendOBJWriter()
    writer.SetFileName(path)
    writer.SetInputData(surface)
    _run_reporting_errors(writer, path)


def read_surface(path):
    """Read a surface as vtkPolyData with the file's vertex list as its points, in order."""
    if not os.path.isfile(path):
        raise MeshIOError(f"{path}: no such file")
    ext = _extension(path)
    if ext == ".obj":
        return read_obj(path)
    reader = {".ply": vtkPLYReader, ".vtp": vtkXMLPolyDataReader, ".vtk": vtkPolyDataReader}[ext]()
    if ext == ".ply" and hasattr(reader, "DuplicatePointsForFaceTextureOff"):
        reader.DuplicatePointsForFaceTextureOff()  # one point per vertex, not per corner
    reader.SetFileName(path)
    reader.Update()
    output = reader.GetOutput()
    if output is None or output.GetNumberOfPoints() == 0:
        raise MeshIOError(f"{path}: no points could be read")
    surface = vtkPolyData()
    surface.ShallowCopy(output)
    return surface


def write_surface(path, surface):
    """Write a surface in the format its extension names, keeping points and cells."""
    ext = _extension(path)
    if ext == ".obj":
        write_obj(path, surface)
        return
    writer = {".ply": vtkPLYWriter, ".vtp": vtkXMLPolyDataWriter, ".vtk": vtkPolyDataWriter}[ext]()
    writer.SetFileName(path)
    writer.SetInputData(surface)
    if writer.Write() != 1:
        raise MeshIOError(f"{path}: could not be written")
