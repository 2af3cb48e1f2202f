# SPDX-License-Identifier: BSD-3-Clause
"""OpenUSD output: a blend's frames as a point cache, and a baked blend-shape rig.

The tools animators and game engines use (Blender, Maya, Houdini, Unity, Omniverse, usdview)
share OpenUSD. SpringBlend writes two things there:

- a **point cache** (`PointCache`, `write_animation`): one UsdGeomMesh with the source's faces
  as the source has them (quads stay quads), its texture coordinates (`primvars:st`) and
  normals where the source has them, and the blended points time-sampled per frame; obstacles
  as static meshes beside it. `springblend animate ... -o anim.usdc` and `springblend blend
  --steps N ... -o blend.usda` write one; from Python or pvpython, `write_animation` plays a
  Spring Blend filter's time steps into one.
- a **baked rig** (`write_rig`): a UsdSkel skeleton root whose mesh has one UsdSkelBlendShape
  per target (offsets: the target's) with in-between shapes that are spring blends, so that a
  DCC's ordinary blend-shape deformer plays the spring blend exactly at the baked weights and
  piecewise linearly between them. `springblend bake` writes one and measures the
  approximation (`Playback` plays a rig back with UsdSkel's own blend-shape query).

The format follows the extension: `.usda` text, `.usdc` and `.usd` binary (crate). The stage
says its time codes per second, up axis and meters per unit (`STAGE_DEFAULTS`: 24, Y, 0.01,
which are USD's own fallbacks: options only state them). Points are single precision, as USD
stores them (UsdGeomMesh's point3f[]).

OpenUSD's Python package (PyPI `usd-core`) is imported only when USD is asked for: from the
path Python already has, else from the folder `./run build` installs it in
(build/python-packages), else from `_packages` next to this module in an install.
"""
import os
import re
import sys

import numpy

from . import meshio
from .messages import SpringBlendError

EXTENSIONS = (".usd", ".usda", ".usdc")
PIP_PACKAGE = "usd-core"
UP_AXES = ("Y", "Z")
STAGE_DEFAULTS = {"fps": 24.0, "up_axis": "Y", "meters_per_unit": 0.01}
ROOT = "/SpringBlend"


def is_usd_path(path):
    """Whether `path` names a USD file (.usd, .usda, .usdc, any case)."""
    return os.path.splitext(str(path))[1].lower() in EXTENSIONS


def _package_dirs():
    from . import _paths
    here = os.path.dirname(os.path.abspath(__file__))
    return [os.path.join(here, "_packages")] + list(getattr(_paths, "PACKAGE_DIRS", []))


def pxr():
    """OpenUSD's Python modules as a namespace (Usd, UsdGeom, UsdSkel, Sdf, Vt, Gf); a
    SpringBlendError in one line, naming the package, where Python cannot import them."""
    for attempt in range(2):
        try:
            from pxr import Gf, Sdf, Usd, UsdGeom, UsdSkel, Vt
            return type("pxr", (), dict(Gf=Gf, Sdf=Sdf, Usd=Usd, UsdGeom=UsdGeom,
                                        UsdSkel=UsdSkel, Vt=Vt))
        except ImportError:
            if attempt:
                break
            added = [d for d in _package_dirs()
                     if os.path.isdir(os.path.join(d, "pxr")) and d not in sys.path]
            if not added:
                break
            sys.path.extend(added)
    raise SpringBlendError(
        f"USD output needs OpenUSD's Python package pxr (PyPI: {PIP_PACKAGE}), which this Python "
        f"cannot import: `./run build` installs it in build/python-packages, or "
        f"`python3 -m pip install {PIP_PACKAGE}`")


def check_stage_options(fps=None, up_axis=None, meters_per_unit=None):
    """The stage's options with the defaults filled in; SpringBlendError where one is wrong."""
    fps = STAGE_DEFAULTS["fps"] if fps is None else float(fps)
    up_axis = (STAGE_DEFAULTS["up_axis"] if up_axis is None else str(up_axis)).upper()
    meters = STAGE_DEFAULTS["meters_per_unit"] if meters_per_unit is None else float(meters_per_unit)
    if not (fps > 0 and numpy.isfinite(fps)):
        raise SpringBlendError(f"--fps: expected a positive number, got {fps:g}")
    if up_axis not in UP_AXES:
        raise SpringBlendError(f"--up-axis: expected Y or Z, got '{up_axis}'")
    if not (meters > 0 and numpy.isfinite(meters)):
        raise SpringBlendError(f"--meters-per-unit: expected a positive number, got {meters:g}")
    return {"fps": fps, "up_axis": up_axis, "meters_per_unit": meters}


def add_stage_options(parser):
    """--fps, --up-axis and --meters-per-unit for the commands that write USD."""
    d = STAGE_DEFAULTS
    parser.add_argument("--fps", type=float, help="USD output: time codes (frames) per second "
                        f"(default {d['fps']:g})")
    parser.add_argument("--up-axis", choices=UP_AXES, type=str.upper,
                        help=f"USD output: the stage's up axis (default {d['up_axis']})")
    parser.add_argument("--meters-per-unit", type=float,
                        help="USD output: meters per unit of the shapes' coordinates (default "
                        f"{d['meters_per_unit']:g}: centimeters)")


def stage_options_of(args):
    return check_stage_options(getattr(args, "fps", None), getattr(args, "up_axis", None),
                               getattr(args, "meters_per_unit", None))


def identifier(text, taken=()):
    """A valid, unused USD prim name made of `text` (a file's stem, a target's name)."""
    name = re.sub(r"[^A-Za-z0-9_]", "_", os.path.splitext(os.path.basename(str(text)))[0]) or "shape"
    if name[0].isdigit():
        name = "_" + name
    unique, k = name, 1
    while unique in taken:
        k += 1
        unique = f"{name}_{k}"
    return unique


# ---------------------------------------------------------------------------------------------
# The source's topology, texture coordinates and normals.

def _obj_corners(path, counts, indices):
    """The `vt` and `vn` lists of an OBJ file and the vt and vn index of every face corner, in
    face order; (None, None) for each list the faces do not all have. A file whose faces are
    not `counts`/`indices` (not the surface's source) gives no attributes."""
    vt, vn, corner_vt, corner_vn, corner_v = [], [], [], [], []
    vertices = 0
    with open(path, encoding="utf-8", errors="replace") as stream:
        for line in stream:
            word = line.split(maxsplit=1)
            if not word:
                continue
            if word[0] == "v":
                vertices += 1
            elif word[0] == "vt":
                vt.append([float(x) for x in word[1].split()[:2]])
            elif word[0] == "vn":
                vn.append([float(x) for x in word[1].split()[:3]])
            elif word[0] == "f":
                for corner in word[1].split():
                    parts = corner.split("/")
                    refs = (vertices, len(vt), len(vn))

                    def index(k):
                        if len(parts) <= k or not parts[k]:
                            return None
                        i = int(parts[k])
                        return i - 1 if i > 0 else refs[k] + i
                    corner_v.append(index(0))
                    corner_vt.append(index(1))
                    corner_vn.append(index(2))
    if len(corner_v) != len(indices) or numpy.any(numpy.asarray(corner_v) != indices):
        return (None, None), (None, None)

    def attribute(values, corners, width):
        if not values or any(c is None for c in corners):
            return None, None
        return numpy.array(values, float).reshape(-1, width), numpy.asarray(corners, int)
    return attribute(vt, corner_vt, 2), attribute(vn, corner_vn, 3)


def vertex_normals(points, triangles):
    """Area-weighted vertex normals of the triangles (#T by 3: a polygon's fan triangles)."""
    normals = numpy.zeros_like(points)
    a, b, c = (triangles[:, i] for i in range(3))
    n = numpy.cross(points[b] - points[a], points[c] - points[a])
    for v in (a, b, c):
        numpy.add.at(normals, v, n)
    length = numpy.linalg.norm(normals, axis=1, keepdims=True)
    return normals / numpy.where(length > 0, length, 1.0)


def _rotate(vectors, a, b):
    """Each vector turned by the least rotation taking unit vector a to unit vector b (rows)."""
    axis, cos = numpy.cross(a, b), numpy.einsum("ij,ij->i", a, b)
    turned = (vectors * cos[:, None] + numpy.cross(axis, vectors)
              + axis * (numpy.einsum("ij,ij->i", axis, vectors) / numpy.maximum(1.0 + cos, 1e-12))[:, None])
    opposite = cos < -0.999999
    turned[opposite] = b[opposite]
    return turned


class Topology:
    """The source surface as USD wants it: face vertex counts and indices (the source's
    polygons, in order), texture coordinates and normals where it has them.

    - `obj_path`: the source's OBJ file, for its `vt` and `vn` face corners (faceVarying);
      otherwise point data TCoords and Normals (vertex), as PLY and VTP files carry them.
    - Normals follow the points: a frame's normals are the source's turned, vertex by vertex,
      by the least rotation from the source's vertex normal to the frame's (hard edges stay)."""

    def __init__(self, surface, obj_path=None):
        from vtkmodules.util.numpy_support import vtk_to_numpy
        if surface.GetNumberOfPoints() == 0 or surface.GetPolys().GetNumberOfCells() == 0:
            raise SpringBlendError("USD output: the surface has no points or no polygons")
        self.counts, self.indices = meshio.polygons(surface)
        self.triangles = meshio.fan_triangles(self.counts, self.indices)
        self.source = meshio.points_of(surface)
        self.uv = self.normals = None  # (values, per-corner indices or None, interpolation)
        if obj_path and os.path.splitext(obj_path)[1].lower() == ".obj":
            (uv, uv_index), (vn, vn_index) = _obj_corners(obj_path, self.counts, self.indices)
            if uv is not None:
                self.uv = (uv, uv_index, "faceVarying")
            if vn is not None:
                self.normals = (vn, vn_index, "faceVarying")
        data = surface.GetPointData()
        if self.uv is None and data.GetTCoords() is not None:
            self.uv = (vtk_to_numpy(data.GetTCoords()).astype(float)[:, :2], None, "vertex")
        if self.normals is None and data.GetNormals() is not None:
            self.normals = (vtk_to_numpy(data.GetNormals()).astype(float), None, "vertex")
        if self.normals is not None:
            values, index, _ = self.normals
            length = numpy.linalg.norm(values, axis=1, keepdims=True)
            self.normals = (values / numpy.where(length > 0, length, 1.0), index, self.normals[2])
            self._source_vertex = vertex_normals(self.source, self.triangles)

    def normals_at(self, points):
        """The normals of a frame (None where the source has none), one per value of the
        source's normals (per corner or per point)."""
        if self.normals is None:
            return None
        values, index, interpolation = self.normals
        now = vertex_normals(points, self.triangles)
        vertex = self.indices if interpolation == "faceVarying" else numpy.arange(len(points))
        corner_values = values[index] if index is not None else values
        return _rotate(corner_values, self._source_vertex[vertex], now[vertex])


def _vec3f(p, values):
    return p.Vt.Vec3fArray.FromNumpy(numpy.ascontiguousarray(values, dtype=numpy.float32))


def _define_mesh(p, stage, path, topology, points):
    mesh = p.UsdGeom.Mesh.Define(stage, path)
    mesh.CreateSubdivisionSchemeAttr(p.UsdGeom.Tokens.none)  # polygons, not a subdivision cage
    mesh.CreateFaceVertexCountsAttr(p.Vt.IntArray.FromNumpy(topology.counts.astype(numpy.int32)))
    mesh.CreateFaceVertexIndicesAttr(p.Vt.IntArray.FromNumpy(topology.indices.astype(numpy.int32)))
    mesh.CreatePointsAttr(_vec3f(p, points))
    mesh.CreateExtentAttr([tuple(points.min(axis=0)), tuple(points.max(axis=0))])
    if topology.uv is not None:
        values, index, interpolation = topology.uv
        st = p.UsdGeom.PrimvarsAPI(mesh).CreatePrimvar("st", p.Sdf.ValueTypeNames.TexCoord2fArray,
                                                     interpolation)
        st.Set(p.Vt.Vec2fArray.FromNumpy(numpy.ascontiguousarray(values, dtype=numpy.float32)))
        if index is not None:
            st.SetIndices(p.Vt.IntArray.FromNumpy(index.astype(numpy.int32)))
    if topology.normals is not None:
        mesh.CreateNormalsAttr(_vec3f(p, topology.normals_at(points)))
        mesh.SetNormalsInterpolation(topology.normals[2])
    return mesh


def _new_stage(p, options):
    stage = p.Usd.Stage.CreateInMemory()
    p.UsdGeom.SetStageUpAxis(stage, p.UsdGeom.Tokens.y if options["up_axis"] == "Y"
                             else p.UsdGeom.Tokens.z)
    p.UsdGeom.SetStageMetersPerUnit(stage, options["meters_per_unit"])
    stage.SetTimeCodesPerSecond(options["fps"])
    stage.SetFramesPerSecond(options["fps"])
    return stage


def _export(stage, path):
    """Write the stage to `path` (format by extension) through a temporary file, so that a
    failure leaves no half-written file."""
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise SpringBlendError(f"{path}: the folder {folder} does not exist")
    base, ext = os.path.splitext(path)
    temporary = f"{base}.partial{os.getpid()}{ext}"
    try:
        if not stage.GetRootLayer().Export(temporary):
            raise SpringBlendError(f"{path}: could not be written")
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


class PointCache:
    """A UsdGeomMesh with the source's topology and time-sampled points, written on `save`.

        cache = PointCache("anim.usdc", Topology(source, obj_path), name="finger")
        cache.add_frame(1, points); cache.add_frame(2, points); cache.save()
    """

    def __init__(self, path, topology, name="blend", **stage_options):
        if not is_usd_path(path):
            raise SpringBlendError(f"{path}: a USD file ends in " + ", ".join(EXTENSIONS))
        self.p = pxr()
        self.path, self.topology = str(path), topology
        self.options = check_stage_options(**stage_options)
        self.stage = _new_stage(self.p, self.options)
        root = self.p.UsdGeom.Xform.Define(self.stage, ROOT)
        self.stage.SetDefaultPrim(root.GetPrim())
        self.names = set()
        self.name = identifier(name, self.names)
        self.names.add(self.name)
        self.mesh = _define_mesh(self.p, self.stage, f"{ROOT}/{self.name}", topology,
                                 topology.source)
        self.times = []

    def add_frame(self, time, points):
        """The blended points at time code `time` (frames in increasing order)."""
        points = numpy.asarray(points, float).reshape(-1, 3)
        if len(points) != len(self.topology.source):
            raise SpringBlendError(f"USD output: frame {time:g} has {len(points)} points, the "
                                   f"source {len(self.topology.source)}")
        t = float(time)
        self.mesh.GetPointsAttr().Set(_vec3f(self.p, points), t)
        self.mesh.GetExtentAttr().Set([tuple(points.min(axis=0)), tuple(points.max(axis=0))], t)
        normals = self.topology.normals_at(points)
        if normals is not None:
            self.mesh.GetNormalsAttr().Set(_vec3f(self.p, normals), t)
        self.times.append(t)

    def add_obstacle(self, surface, name="obstacle"):
        """A static obstacle mesh beside the blend, under /SpringBlend/Obstacles."""
        if not self.stage.GetPrimAtPath(f"{ROOT}/Obstacles"):
            self.p.UsdGeom.Scope.Define(self.stage, f"{ROOT}/Obstacles")
        taken = {c.GetName() for c in self.stage.GetPrimAtPath(f"{ROOT}/Obstacles").GetChildren()}
        topology = Topology(surface)
        _define_mesh(self.p, self.stage, f"{ROOT}/Obstacles/{identifier(name, taken)}", topology,
                     topology.source)

    def save(self):
        if self.times:
            self.stage.SetStartTimeCode(min(self.times))
            self.stage.SetEndTimeCode(max(self.times))
        _export(self.stage, self.path)
        return self.path


def write_animation(blend, path, source_file=None, name=None, **stage_options):
    """Play every time step of a Spring Blend filter (a vtkSpringBlendFilter, or its ParaView
    proxy in pvpython) into a USD point cache at `path`, with its obstacles; returns the
    frames written. The time steps are the channels table's frames (input 4); `source_file`,
    the source's OBJ file, gives the cache its texture coordinates and normals (a PLY or VTP
    source carries its own)."""
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
    algorithm = blend.GetClientSideObject() if hasattr(blend, "GetClientSideObject") else blend
    if not (hasattr(algorithm, "IsA") and algorithm.IsA("vtkSpringBlendFilter")):
        raise SpringBlendError("write_animation: expected a Spring Blend filter "
                               "(vtkSpringBlendFilter or its ParaView proxy)")
    algorithm.UpdateInformation()
    info = algorithm.GetOutputInformation(2)
    times = list(info.Get(sddp.TIME_STEPS()) or []) if info.Has(sddp.TIME_STEPS()) else []
    if not times:
        raise SpringBlendError("write_animation: the blend has no time steps (connect a "
                               "channels table to its input 4)")
    cache = None
    for t in times:
        algorithm.UpdateTimeStep(t)
        surface = algorithm.GetOutputDataObject(2)  # the blended surface
        if surface is None or surface.GetNumberOfPoints() == 0:
            raise SpringBlendError(f"write_animation: the blend at time {t:g} is empty (the "
                                   "filter's error says why)")
        if cache is None:
            topology = topology_of(surface, algorithm.GetInputDataObject(0, 0), source_file)
            cache = PointCache(path, topology, name or source_file or "blend", **stage_options)
            for k in range(algorithm.GetNumberOfInputConnections(2)):
                cache.add_obstacle(algorithm.GetInputDataObject(2, k), f"obstacle_{k + 1}")
        cache.add_frame(t, meshio.points_of(surface))
    cache.save()
    return times


def topology_of(surface, source=None, source_file=None):
    """The Topology of a blend: the cells of its surface output (the source's), with the
    source's points, texture coordinates and normals where the source is a surface (a network
    on input 0 has none), or the source file's (`source_file`, an OBJ's face corners)."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    if (surface is None or surface.GetNumberOfPoints() == 0) and source is not None \
            and source.IsA("vtkPolyData"):
        surface = source  # nothing solved here (a rank without frames): the source's own cells
    copy = vtkPolyData()
    copy.ShallowCopy(surface)
    n = surface.GetNumberOfPoints()
    if source is not None and source.IsA("vtkUnstructuredGrid") and source.GetNumberOfPoints() >= n:
        from vtkmodules.util.numpy_support import numpy_to_vtk
        from vtkmodules.vtkCommonCore import vtkPoints
        points = vtkPoints()  # a network: its first points are the source's surface, in order
        points.SetData(numpy_to_vtk(meshio.points_of(source)[:n].copy(), deep=True))
        copy.SetPoints(points)
    elif source is not None and source.IsA("vtkPolyData") and source.GetNumberOfPoints() == n:
        copy.SetPoints(source.GetPoints())
        data = source.GetPointData()
        if data.GetTCoords() is not None:
            copy.GetPointData().SetTCoords(data.GetTCoords())
        if data.GetNormals() is not None:
            copy.GetPointData().SetNormals(data.GetNormals())
    return Topology(copy, source_file)


def write_cache(path, blend, source, source_file, frames, obstacles=(), obstacle_names=(),
                stage_options=None):
    """The command line's point cache: `frames` [(time, points)] of the filter `blend`, whose
    source is `source` (a surface or a network) read from `source_file`, with its obstacles."""
    topology = topology_of(blend.GetSurfaceOutput(), source, source_file)
    cache = PointCache(path, topology, source_file or "blend", **(stage_options or {}))
    for k, obstacle in enumerate(obstacles):
        names = list(obstacle_names)
        cache.add_obstacle(obstacle, names[k] if k < len(names) else f"obstacle_{k + 1}")
    for time, points in frames:
        cache.add_frame(time, points)
    return cache.save()


def prepare_output(path, args):
    """What a command writing the USD file `path` checks before it solves anything: the stage
    options of `args`, the package and the file's folder. Returns (FileOutput, options)."""
    options = stage_options_of(args)
    pxr()
    return FileOutput(path), options


class FileOutput:
    """The output of a command that writes one USD file (the command line's OutputFolder for a
    folder): its folder must exist; the file appears whole or not at all."""

    def __init__(self, path):
        if os.path.isdir(path):
            raise SpringBlendError(f"{path}: is a folder (a USD output names a file)")
        folder = os.path.dirname(os.path.abspath(path))
        if not os.path.isdir(folder):
            raise SpringBlendError(f"{path}: the folder {folder} does not exist")
        self.path = path

    def make(self):
        pass

    def discard(self):
        pass  # _export writes through a temporary file: nothing half-written stays


# ---------------------------------------------------------------------------------------------
# The baked rig: UsdSkel blend shapes whose in-betweens are spring blends.

def write_rig(path, topology, targets, inbetweens, name="blend", sweep_seconds=1.0,
              **stage_options):
    """Write a UsdSkel rig: the source mesh bound to a one-joint skeleton, one
    UsdSkelBlendShape per target with the target's offsets and its in-betweens.

    - `targets`: [(name, target points)]; `inbetweens`: per target, [(weight, blended points)]
      with 0 < weight < 1 (the spring blends at those weights).
    - The skeleton's animation sweeps each target from 0 to 1 in turn (`sweep_seconds` each),
      so a viewer shows the rig moving; a DCC's own channels drive it as usual."""
    p = pxr()
    if not is_usd_path(path):
        raise SpringBlendError(f"{path}: a USD file ends in " + ", ".join(EXTENSIONS))
    options = check_stage_options(**stage_options)
    stage = _new_stage(p, options)
    root = p.UsdSkel.Root.Define(stage, ROOT)
    stage.SetDefaultPrim(root.GetPrim())
    identity = p.Gf.Matrix4d(1.0)
    skeleton = p.UsdSkel.Skeleton.Define(stage, f"{ROOT}/Skeleton")
    skeleton.CreateJointsAttr(["root"])
    skeleton.CreateBindTransformsAttr(p.Vt.Matrix4dArray([identity]))
    skeleton.CreateRestTransformsAttr(p.Vt.Matrix4dArray([identity]))
    mesh_name = identifier(name)
    mesh = _define_mesh(p, stage, f"{ROOT}/{mesh_name}", topology, topology.source)
    binding = p.UsdSkel.BindingAPI.Apply(mesh.GetPrim())
    binding.CreateSkeletonRel().SetTargets([skeleton.GetPath()])
    binding.CreateJointIndicesPrimvar(True, 1).Set(p.Vt.IntArray([0]))
    binding.CreateJointWeightsPrimvar(True, 1).Set(p.Vt.FloatArray([1.0]))
    binding.CreateGeomBindTransformAttr(identity)
    names, taken = [], set()
    for target_name, target_points in targets:
        shape_name = identifier(target_name, taken)
        taken.add(shape_name)
        names.append(shape_name)
    binding.CreateBlendShapesAttr(names)
    binding.CreateBlendShapeTargetsRel().SetTargets(
        [mesh.GetPath().AppendChild(n) for n in names])
    for shape_name, (_, target_points), shape_inbetweens in zip(names, targets, inbetweens):
        shape = p.UsdSkel.BlendShape.Define(stage, mesh.GetPath().AppendChild(shape_name))
        shape.CreateOffsetsAttr(_vec3f(p, numpy.asarray(target_points) - topology.source))
        for weight, points in shape_inbetweens:
            label = "IB_" + f"{weight:g}".replace(".", "_").replace("-", "m")
            inbetween = shape.CreateInbetween(label)
            inbetween.SetWeight(float(weight))
            inbetween.SetOffsets(_vec3f(p, numpy.asarray(points) - topology.source))
    animation = p.UsdSkel.Animation.Define(stage, f"{ROOT}/Skeleton/Animation")
    animation.CreateJointsAttr(["root"])
    animation.CreateTranslationsAttr(p.Vt.Vec3fArray([p.Gf.Vec3f(0.0)]))
    animation.CreateRotationsAttr(p.Vt.QuatfArray([p.Gf.Quatf(1.0)]))
    animation.CreateScalesAttr(p.Vt.Vec3hArray([p.Gf.Vec3h(1.0)]))
    animation.CreateBlendShapesAttr(names)
    weights = animation.CreateBlendShapeWeightsAttr(p.Vt.FloatArray([0.0] * len(names)))
    frames = max(1, int(round(sweep_seconds * options["fps"])))
    for k in range(len(names)):
        for f in range(frames + 1):
            values = [0.0] * len(names)
            values[k] = f / frames
            weights.Set(p.Vt.FloatArray(values), float(k * frames + f))
    p.UsdSkel.BindingAPI.Apply(skeleton.GetPrim()).CreateAnimationSourceRel().SetTargets(
        [animation.GetPath()])
    stage.SetStartTimeCode(0.0)
    stage.SetEndTimeCode(float(len(names) * frames))
    _export(stage, path)
    return names


def keep_figures(path, figures):
    """Keep `figures` (a dict of numbers, strings and lists) in the custom layer data of the
    USD file `path`, under "springblend"."""
    p = pxr()

    def typed(value):  # USD keeps typed arrays, not Python lists
        if isinstance(value, dict):
            return {str(k): typed(v) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            if all(isinstance(v, str) for v in value):
                return p.Vt.StringArray(list(value))
            return p.Vt.DoubleArray([float(v) for v in value])
        return value
    layer = p.Sdf.Layer.FindOrOpen(str(path))
    data = dict(layer.customLayerData)
    data["springblend"] = typed(figures)
    layer.customLayerData = data
    if not layer.Save():
        raise SpringBlendError(f"{path}: could not be written")


class Playback:
    """A rig's mesh played as a DCC's blend-shape deformer plays it, by UsdSkel's own
    UsdSkelBlendShapeQuery (in-betweens interpolated piecewise linearly)."""

    def __init__(self, path):
        self.p = pxr()
        self.stage = self.p.Usd.Stage.Open(str(path))
        if self.stage is None:
            raise SpringBlendError(f"{path}: cannot be opened as a USD stage")
        meshes = [prim for prim in self.stage.Traverse()
                  if prim.IsA(self.p.UsdGeom.Mesh) and prim.HasAPI(self.p.UsdSkel.BindingAPI)]
        if not meshes:
            raise SpringBlendError(f"{path}: no mesh bound to blend shapes")
        self.mesh = self.p.UsdGeom.Mesh(meshes[0])
        self.query = self.p.UsdSkel.BlendShapeQuery(self.p.UsdSkel.BindingAPI(meshes[0]))
        self.names = list(self.p.UsdSkel.BindingAPI(meshes[0]).GetBlendShapesAttr().Get())
        self.rest = numpy.array(self.mesh.GetPointsAttr().Get(), dtype=numpy.float32)
        self.point_indices = self.query.ComputeBlendShapePointIndices()
        self.offsets = self.query.ComputeSubShapePointOffsets()

    def points(self, weights):
        """The deformed points at one weight per blend shape (in the rig's order)."""
        Vt = self.p.Vt
        sub_weights, shapes, sub_shapes = self.query.ComputeSubShapeWeights(
            Vt.FloatArray([float(w) for w in weights]))
        points = Vt.Vec3fArray.FromNumpy(self.rest.copy())
        self.query.ComputeDeformedPoints(sub_weights, shapes, sub_shapes, self.point_indices,
                                         self.offsets, points)
        return numpy.array(points, dtype=float)
