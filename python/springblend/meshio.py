# SPDX-License-Identifier: BSD-3-Clause
"""Reading and writing surfaces without breaking the vertex correspondence.

Blendshapes are only meaningful when every shape has the same points in the same order. PLY,
VTP and legacy VTK files keep their vertex lists. VTK's OBJ reader makes one point per distinct
v/vt/vn corner, which destroys the correspondence, so OBJ is read and written with SpringBlend's
vtkSpringBlendOBJReader and vtkSpringBlendOBJWriter (the `v` list as the points, in file order),
and OFF (the format of TOSCA and many research sets) with vtkSpringBlendOFFReader and
vtkSpringBlendOFFWriter. A blend written as OBJ with the source's file as `template` differs
from the source file only in its `v` lines: texture coordinates, normals and face corners are
carried through unchanged. STL cannot carry a correspondence at all and is refused.
Extensions are matched in any case (`.PLY` is PLY).
"""
import os

from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import (vtkXMLPolyDataWriter, vtkXMLUnstructuredGridReader,
                                 vtkXMLUnstructuredGridWriter)

from . import messages
from .SpringBlendIO import vtkSpringBlendSurfaceReader

# The one map from extension to reader is vtkSpringBlendSurfaceReader's (C++): its extensions
# and its refusals (STL, a .vtu grid, anything else) are the ones here.
SURFACE_EXTENSIONS = tuple(vtkSpringBlendSurfaceReader.GetSupportedExtensions().split(", "))


class MeshIOError(messages.SpringBlendError):
    """A file that cannot be read or written as a corresponding surface."""


def _extension(path):
    refusal = vtkSpringBlendSurfaceReader.GetRefusal(path)
    if refusal:
        raise MeshIOError(refusal)
    return os.path.splitext(path)[1].lower()


def _run(algorithm, path):
    """Run a VTK reader or writer; raise MeshIOError naming `path` with its first error."""
    with messages.collecting() as collected:
        ok = algorithm.Write() if hasattr(algorithm, "Write") else algorithm.Update()
        try:
            collected.check(MeshIOError)
        except MeshIOError as error:
            text = str(error)
            raise MeshIOError(text if path in text else f"{path}: {text}") from None
    if hasattr(algorithm, "Write") and ok != 1:
        raise MeshIOError(f"{path}: could not be written")


def xml_writer(kind):
    """A VTK XML writer of the class `kind` set up as SpringBlend writes every XML file:
    binary inline (Debian 12's VTK 9.2, ParaView 5.11's, cannot read field data back from
    appended data) and LZ4-compressed (VTK's default, zlib, took most of a sweep's writing time
    for a quarter fewer bytes; bench/README.md). VTK and ParaView read either."""
    writer = kind()
    writer.SetDataModeToBinary()
    writer.SetCompressorTypeToLZ4()
    return writer


def _writers():
    from .SpringBlendIO import vtkSpringBlendOBJWriter, vtkSpringBlendOFFWriter
    return {".ply": vtkPLYWriter, ".obj": vtkSpringBlendOBJWriter, ".off": vtkSpringBlendOFFWriter,
            ".vtp": lambda: xml_writer(vtkXMLPolyDataWriter), ".vtk": vtkPolyDataWriter}


def check_readable(path):
    """Raise MeshIOError unless `path` is a file in a format SpringBlend reads."""
    if os.path.isdir(path):
        raise MeshIOError(f"{path}: is a folder, not a surface file")
    if not os.path.exists(path):
        raise MeshIOError(f"{path}: no such file")
    _extension(path)


_PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2",
              "int16": "i2", "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4",
              "uint": "u4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
              "float64": "f8"}


def read_ply_vertex_property(path, name):
    """The values of the vertex property `name` of a PLY file (ASCII or binary) as a numpy
    array, or None where the vertices have no such property. VTK's PLY reader keeps only the
    properties it knows (normals, colours, texture coordinates): painted weight maps are
    read here."""
    import numpy
    with open(path, "rb") as stream:
        header = []
        while True:
            line = stream.readline()
            if not line:
                raise MeshIOError(f"{path}: the PLY header has no end_header line")
            line = line.decode("ascii", "replace").strip()
            if line == "end_header":
                break
            header.append(line.split())
        body = stream.read()
    fmt = next((h[1] for h in header if h[:1] == ["format"]), "ascii")
    elements = [h for h in header if h[:1] == ["element"]]
    if not elements or elements[0][1] != "vertex":
        return None
    count, props, in_vertex = int(elements[0][2]), [], False
    for h in header:
        if h[:1] == ["element"]:
            in_vertex = h[1] == "vertex"
        elif h[:1] == ["property"] and in_vertex:
            if h[1] == "list" or h[1] not in _PLY_TYPES:
                raise MeshIOError(f"{path}: vertex property '{h[-1]}' of type {h[1]} is not "
                                  "readable as a weight map")
            props.append((h[2], _PLY_TYPES[h[1]]))
    names = [p[0] for p in props]
    if name not in names:
        return None
    if fmt == "ascii":
        rows = body.decode("ascii", "replace").split("\n")[:count]
        column = names.index(name)
        try:
            return numpy.array([float(r.split()[column]) for r in rows])
        except (IndexError, ValueError):
            raise MeshIOError(f"{path}: the vertex list is shorter than its {count} vertices "
                              "or not numeric") from None
    order = "<" if fmt == "binary_little_endian" else ">"
    dtype = numpy.dtype([(n, order + t) for n, t in props])
    if len(body) < count * dtype.itemsize:
        raise MeshIOError(f"{path}: the file ends inside its vertex list")
    return numpy.frombuffer(body, dtype=dtype, count=count)[name].astype(float)


def read_surface(path, point_arrays=()):
    """Read a surface as vtkPolyData with the file's vertex list as its points, in order
    (.ply, .obj, .off, .vtp, .vtk in any case). The PLY vertex properties named in
    `point_arrays` are kept as point-data arrays (VTP and VTK keep all point data anyway)."""
    check_readable(path)
    reader = vtkSpringBlendSurfaceReader()
    reader.SetFileName(path)
    _run(reader, path)
    output = reader.GetOutput()
    if output is None or output.GetNumberOfPoints() == 0:
        raise MeshIOError(f"{path}: no points could be read")
    surface = vtkPolyData()
    surface.ShallowCopy(output)
    if _extension(path) == ".ply":
        from vtkmodules.util.numpy_support import numpy_to_vtk
        for name in point_arrays:
            values = read_ply_vertex_property(path, name)
            if values is not None:
                array = numpy_to_vtk(values, deep=True)
                array.SetName(name)
                surface.GetPointData().AddArray(array)
    return surface


def points_of(surface):
    """The points of a vtkPolyData (or any point set) as a #P by 3 float array."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(surface.GetPoints().GetData()).astype(float).reshape(-1, 3)


def polygons(surface):
    """The polygons of a vtkPolyData as (face vertex counts, vertex indices), in cell order."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy
    polys = surface.GetPolys()
    counts = numpy.diff(vtk_to_numpy(polys.GetOffsetsArray()).astype(int))
    return counts, vtk_to_numpy(polys.GetConnectivityArray()).astype(int)


def fan_triangles(counts, indices):
    """Polygons (counts, indices) split as fans from each one's first corner, #T by 3 in cell
    order (the split the metrics and the solver use)."""
    import numpy
    starts = numpy.concatenate([[0], numpy.cumsum(counts)[:-1]]).astype(int)
    polygon, corner = [], []  # per triangle: its polygon, and its second corner's place
    for k in range(3, int(counts.max(initial=2)) + 1):
        polygon.append(numpy.nonzero(counts >= k)[0])
        corner.append(starts[polygon[-1]] + k - 2)
    if not polygon:
        return numpy.zeros((0, 3), dtype=int)
    polygon, corner = numpy.concatenate(polygon), numpy.concatenate(corner)
    order = numpy.argsort(polygon, kind="stable")  # the fans of one polygon together
    polygon, corner = polygon[order], corner[order]
    return numpy.stack([indices[starts[polygon]], indices[corner], indices[corner + 1]], axis=1)


def write_surface(path, surface, template=None):
    """Write a surface in the format its extension names, keeping points and cells. With
    `template`, an OBJ file with the surface's points as its `v` list, the OBJ is that file with
    only its `v` coordinates replaced (its vt, vn, f, groups and materials kept)."""
    ext = _extension(path)
    writer = _writers()[ext]()
    # VTK's PLY writer appends ".ply" to a name that does not end so (x.PLY -> x.PLY.ply).
    target = path + ".ply" if ext == ".ply" and not path.endswith(".ply") else path
    writer.SetFileName(target)
    writer.SetInputData(surface)
    if ext == ".obj" and template is not None and os.path.splitext(template)[1].lower() == ".obj":
        writer.SetTemplateFileName(template)
    _run(writer, path)
    if target != path:
        os.replace(target, path)


# ---------------------------------------------------------------------------------------------
# Spring networks (vtkSpringNetworkFilter's output), kept as VTK XML unstructured grids.

NETWORK_EXTENSION = ".vtu"


def is_network_path(path):
    """Whether `path` names a network file (.vtu, any case) rather than a surface."""
    return os.path.splitext(path)[1].lower() == NETWORK_EXTENSION


def read_network(path):
    """The spring network saved in `path`; MeshIOError in one line where it is no file, cannot
    be read (truncated, say) or is not a network."""
    from .SpringBlendFilters import vtkSpringNetworkFilter
    if os.path.isdir(path):
        raise MeshIOError(f"{path}: is a folder, not a network file")
    if not os.path.exists(path):
        raise MeshIOError(f"{path}: no such file")
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    try:
        _run(reader, path)
    except MeshIOError:
        raise MeshIOError(f"{path}: cannot be read as a VTK XML unstructured grid (a truncated "
                          "or damaged file?)") from None
    network = reader.GetOutput()
    if not vtkSpringNetworkFilter.IsNetwork(network):
        raise MeshIOError(f"{path}: not a spring network (make one with `springblend network`)")
    return network


def write_network(path, network):
    """Write a network as a VTK XML unstructured grid (xml_writer)."""
    writer = xml_writer(vtkXMLUnstructuredGridWriter)
    writer.SetFileName(path)
    writer.SetInputData(network)
    _run(writer, path)
