"""Reading and writing surfaces without breaking the vertex correspondence.

Blendshapes are only meaningful when every shape has the same points in the same order. PLY,
VTP and legacy VTK files keep their vertex lists. VTK's OBJ reader makes one point per distinct
v/vt/vn corner, which destroys the correspondence, so OBJ is read and written here with the
`v` list as the points, in file order. STL cannot carry a correspondence at all and is refused.
"""
import os

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOGeometry import vtkSTLReader  # noqa: F401  (keeps vtkIOGeometry loaded)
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


def read_obj(path):
    """An OBJ file's `v` list as points, in file order, and its faces as polygons.

    Face corners may be `v`, `v/vt`, `v//vn` or `v/vt/vn`; negative indices count back from
    the last vertex read so far. Texture coordinates and normals are dropped.
    """
    points = vtkPoints()
    points.SetDataTypeToDouble()
    polys = vtkCellArray()
    count = 0
    with open(path, "r", encoding="utf-8", errors="replace") as stream:
        for number, line in enumerate(stream, 1):
            fields = line.split()
            if not fields:
                continue
            if fields[0] == "v":
                try:
                    points.InsertNextPoint(float(fields[1]), float(fields[2]), float(fields[3]))
                except (IndexError, ValueError):
                    raise MeshIOError(f"{path}:{number}: a vertex needs three numbers")
                count += 1
            elif fields[0] == "f":
                ids = []
                for corner in fields[1:]:
                    try:
                        index = int(corner.split("/")[0])
                    except ValueError:
                        raise MeshIOError(f"{path}:{number}: bad face corner '{corner}'")
                    index = index - 1 if index > 0 else count + index
                    if not 0 <= index < count:
                        raise MeshIOError(f"{path}:{number}: face refers to vertex "
                                          f"{corner} that does not exist")
                    ids.append(index)
                if len(ids) < 3:
                    raise MeshIOError(f"{path}:{number}: a face needs at least 3 corners")
                polys.InsertNextCell(len(ids), ids)
    surface = vtkPolyData()
    surface.SetPoints(points)
    surface.SetPolys(polys)
    return surface


def write_obj(path, surface):
    """Write the points as the `v` list, in order, and the polygons as faces."""
    with open(path, "w", encoding="utf-8") as stream:
        stream.write("# written by SpringBlend: vertex order and faces of the source kept\n")
        points = surface.GetPoints()
        for i in range(surface.GetNumberOfPoints()):
            x, y, z = points.GetPoint(i)
            stream.write(f"v {x:.9g} {y:.9g} {z:.9g}\n")
        polys = surface.GetPolys()
        polys.InitTraversal()
        from vtkmodules.vtkCommonCore import vtkIdList
        ids = vtkIdList()
        while polys.GetNextCell(ids):
            stream.write("f " + " ".join(str(ids.GetId(c) + 1) for c in range(ids.GetNumberOfIds()))
                         + "\n")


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
