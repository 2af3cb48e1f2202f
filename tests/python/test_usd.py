# SPDX-License-Identifier: BSD-3-Clause
"""OpenUSD output: the point cache of `animate` and `blend` (-o x.usd/.usda/.usdc), the baked
blend-shape rig of `bake`, springblend.usd from Python, and the one-line refusal without the
package. Everything written is read back with pxr (usd-core, installed by ./run build)."""
import os
import subprocess

import numpy
import pytest

from conftest import FINGER, mpi_launcher

PYTHON = "/usr/bin/python3"
SHARED = os.environ.get("SPRINGBLEND_SHARED_DATA",
                        os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))
SOURCE, TARGET = (os.path.join(FINGER, f) for f in ("finger0.ply", "finger1.ply"))
# 16 frames: the bend played from 0 to 1, a pause, and back.
BENDS = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.0, 0.8, 0.6, 0.4, 0.2]
CHANNELS = "frame,bend\n" + "".join(f"{f + 1},{b}\n" for f, b in enumerate(BENDS))


def shared(*parts):
    """A file of ../shared/data (the real shapes beside the repository), or a skip where that
    folder is absent, as the realdata tests skip (the shapes are not in the repository; the
    ball's UVs and the finger's rig cover the same code with shapes that are)."""
    path = os.path.join(SHARED, *parts)
    if not os.path.isfile(path):
        pytest.skip(f"{path} is not here (the shared real shapes)")
    return path


def springblend(args, cwd, env=None, prelude=""):
    code = (prelude + "import sys; from springblend.cli import main; "
            "sys.exit(main(sys.argv[1:]))")
    return subprocess.run([PYTHON, "-c", code] + args, cwd=cwd, capture_output=True, text=True,
                          timeout=600, env=env)


def surface_points(path):
    from springblend import meshio
    return meshio.points_of(meshio.read_surface(str(path)))


def diagonal(points):
    return float(numpy.linalg.norm(points.max(axis=0) - points.min(axis=0)))


def polygons(path):
    """Face vertex counts and indices of a surface file, as the source's cells."""
    from springblend import meshio, usd
    topology = usd.Topology(meshio.read_surface(str(path)))
    return topology.counts, topology.indices


def open_mesh(path):
    from springblend import usd
    p = usd.pxr()
    stage = p.Usd.Stage.Open(str(path))
    assert stage is not None, path
    meshes = [m for m in stage.Traverse() if m.IsA(p.UsdGeom.Mesh)]
    return p, stage, p.UsdGeom.Mesh(meshes[0])


@pytest.fixture(scope="module")
def finger_animation(tmp_path_factory):
    """The finger animation of 16 frames as .usdc, as .usda and as the .pvd folder."""
    folder = tmp_path_factory.mktemp("usd")
    (folder / "channels.csv").write_text(CHANNELS)
    for output, extra in (("anim.usdc", []), ("anim.usda", ["--fps", "30", "--up-axis", "z",
                                                           "--meters-per-unit", "1"]),
                          ("out", [])):
        result = springblend(["animate", SOURCE, TARGET, "--channels", "channels.csv",
                              "-o", output] + extra, folder)
        assert result.returncode == 0, result.stderr
    return folder


@pytest.mark.parametrize("name", ["anim.usdc", "anim.usda"])
def test_every_frame_of_the_point_cache_is_the_pvd_frame(finger_animation, name):
    p, stage, mesh = open_mesh(finger_animation / name)
    points = mesh.GetPointsAttr()
    times = points.GetTimeSamples()
    assert times == [float(f) for f in range(1, 17)]
    assert stage.GetStartTimeCode() == 1 and stage.GetEndTimeCode() == 16
    scale = diagonal(surface_points(SOURCE))
    worst = 0.0
    for frame in range(1, 17):
        expected = surface_points(finger_animation / "out" / f"blend_{frame:04d}.vtp")
        cached = numpy.array(points.Get(frame), dtype=float)
        worst = max(worst, float(numpy.linalg.norm(cached - expected, axis=1).max()) / scale)
    print(f"{name}: largest difference from the .pvd frames {worst:.2e} of the diagonal")
    assert worst < 1e-6
    # A bend that moves: the frames are not all the source.
    assert float(numpy.linalg.norm(numpy.array(points.Get(11)) - numpy.array(points.Get(1)),
                                   axis=1).max()) > 0.1 * scale
    counts, indices = polygons(SOURCE)
    assert list(mesh.GetFaceVertexCountsAttr().Get()) == list(counts)
    assert list(mesh.GetFaceVertexIndicesAttr().Get()) == list(indices)
    assert mesh.GetSubdivisionSchemeAttr().Get() == "none"
    assert mesh.GetExtentAttr().GetTimeSamples() == times


def test_the_stage_says_its_time_codes_up_axis_and_units(finger_animation):
    from springblend import usd
    p, stage, _ = open_mesh(finger_animation / "anim.usdc")
    assert stage.GetTimeCodesPerSecond() == usd.STAGE_DEFAULTS["fps"]
    assert p.UsdGeom.GetStageUpAxis(stage) == p.UsdGeom.Tokens.y
    assert p.UsdGeom.GetStageMetersPerUnit(stage) == usd.STAGE_DEFAULTS["meters_per_unit"]
    p, stage, _ = open_mesh(finger_animation / "anim.usda")
    assert stage.GetTimeCodesPerSecond() == 30
    assert p.UsdGeom.GetStageUpAxis(stage) == p.UsdGeom.Tokens.z
    assert p.UsdGeom.GetStageMetersPerUnit(stage) == 1
    assert (finger_animation / "anim.usda").read_text().startswith("#usda")
    assert (finger_animation / "anim.usdc").read_bytes().startswith(b"PXR-USDC")


def obj_corners(path):
    """The `vt` list and each face corner's vt index of an OBJ file, read here on its own."""
    uv, corners = [], []
    with open(path) as stream:
        for line in stream:
            if line.startswith("vt "):
                uv.append([float(x) for x in line.split()[1:3]])
            elif line.startswith("f "):
                corners += [int(c.split("/")[1]) - 1 for c in line.split()[1:]]
    return numpy.array(uv), numpy.array(corners)


def test_the_cow_keeps_its_faces_and_texture_coordinates(tmp_path):
    cow = shared("cow", "cow.obj")
    result = springblend(["blend", cow, shared("cow", "cow-3.obj"), "--alpha", "0.5", "-o",
                          "cow.usdc"], tmp_path)
    assert result.returncode == 0, result.stderr
    p, _, mesh = open_mesh(tmp_path / "cow.usdc")
    counts, indices = polygons(cow)
    assert list(mesh.GetFaceVertexCountsAttr().Get()) == list(counts)
    assert list(mesh.GetFaceVertexIndicesAttr().Get()) == list(indices)
    st = p.UsdGeom.PrimvarsAPI(mesh).GetPrimvar("st")
    assert st.GetInterpolation() == "faceVarying"
    uv, corners = obj_corners(cow)
    assert numpy.allclose(numpy.array(st.Get(), dtype=float), uv, atol=1e-6)
    assert list(st.GetIndices()) == list(corners)
    assert mesh.GetNormalsInterpolation() == "faceVarying"
    assert len(mesh.GetNormalsAttr().Get(0)) == len(corners)
    assert mesh.GetPointsAttr().GetTimeSamples() == [0.0]


def test_quads_stay_quads_and_normals_follow_the_surface(tmp_path, ball_pair):
    """A quad cube blends into a stretched one: the cache has its six quads; the textured
    ball's normals are the source's at frame 0 and unit normals of the blended surface after."""
    from springblend import meshio, usd
    quads = os.path.join(os.path.dirname(__file__), "data", "quads.obj")
    stretched = tmp_path / "quads1.obj"
    lines = []
    for line in open(quads):
        if line.startswith("v "):
            x, y, z = (float(c) for c in line.split()[1:4])
            line = f"v {1.5 * x} {y} {z}\n"
        lines.append(line)
    stretched.write_text("".join(lines))
    result = springblend(["blend", quads, str(stretched), "--steps", "2", "-o", "cube.usda"],
                         tmp_path)
    assert result.returncode == 0, result.stderr
    _, _, mesh = open_mesh(tmp_path / "cube.usda")
    assert list(mesh.GetFaceVertexCountsAttr().Get()) == [4] * 6
    result = springblend(["blend", *ball_pair, "--steps", "2", "-o", "ball.usda"], tmp_path)
    assert result.returncode == 0, result.stderr
    _, _, mesh = open_mesh(tmp_path / "ball.usda")
    normals = mesh.GetNormalsAttr()
    source_normals = numpy.array([[float(x) for x in line.split()[1:]]
                                  for line in open(ball_pair[0]) if line.startswith("vn ")])
    corner_vn = numpy.array([int(c.split("/")[2]) - 1 for line in open(ball_pair[0])
                             if line.startswith("f ") for c in line.split()[1:]])
    first = numpy.array(normals.Get(0), dtype=float)
    expected = source_normals[corner_vn]
    expected /= numpy.linalg.norm(expected, axis=1, keepdims=True)
    assert numpy.abs(first - expected).max() < 1e-5
    last = numpy.array(normals.Get(2), dtype=float)
    points = numpy.array(mesh.GetPointsAttr().Get(2), dtype=float)
    counts = numpy.array(mesh.GetFaceVertexCountsAttr().Get())
    indices = numpy.array(mesh.GetFaceVertexIndicesAttr().Get())
    smooth = usd.vertex_normals(points, meshio.fan_triangles(counts, indices))[indices]
    assert numpy.allclose(numpy.linalg.norm(last, axis=1), 1.0, atol=1e-5)
    # The ball's normals are smooth: turned with the surface, they are its vertex normals.
    assert numpy.einsum("ij,ij->i", last, smooth).min() > 0.99
    assert numpy.einsum("ij,ij->i", last, first).min() < 0.99  # they did turn


def spring_blends(source, targets, weight_rows):
    """The filter's own blends at each row of target weights, as surface points."""
    import springblend
    from springblend import meshio
    blend = springblend.vtkSpringBlendFilter()
    blend.SetInputData(0, meshio.read_surface(source))
    for t in targets:
        blend.AddTargetData(meshio.read_surface(t))
    out = []
    for weights in weight_rows:
        blend.SetWeights([1.0 - sum(weights)] + list(weights))
        blend.Update()
        out.append(meshio.points_of(blend.GetSurfaceOutput()))
    return out


def check_rig(path, source, targets, inbetweens):
    """The rig read back: a blend shape per target, offsets the target's, in-betweens at the
    weights; UsdSkel's playback at every baked weight is the spring blend within 1e-6 of the
    diagonal, and at weight 1 the target."""
    from springblend import usd
    p = usd.pxr()
    playback = usd.Playback(path)
    stage = playback.stage
    assert stage.GetDefaultPrim().IsA(p.UsdSkel.Root)
    assert len(playback.names) == len(targets)
    rest = surface_points(source)
    scale = diagonal(rest)
    cases, expected = [], []
    for k, target in enumerate(targets):
        shape = p.UsdSkel.BlendShape(stage.GetPrimAtPath(
            playback.mesh.GetPath().AppendChild(playback.names[k])))
        assert sorted(i.GetWeight() for i in shape.GetInbetweens()) == inbetweens
        offsets = numpy.array(shape.GetOffsetsAttr().Get(), dtype=float)
        assert numpy.abs(offsets - (surface_points(target) - rest)).max() < 1e-6 * scale
        one = [0.0] * len(targets)
        one[k] = 1.0
        assert numpy.abs(playback.points(one) - surface_points(target)).max() < 1e-6 * scale
        for w in inbetweens:
            weights = [0.0] * len(targets)
            weights[k] = w
            cases.append(weights)
    expected = spring_blends(source, targets, cases)
    worst = max(float(numpy.linalg.norm(playback.points(w) - e, axis=1).max()) / scale
                for w, e in zip(cases, expected))
    print(f"{os.path.basename(str(path))}: playback at the baked weights {worst:.2e} of the "
          "diagonal")
    assert worst < 1e-6
    # Between the baked weights the playback is linear, the spring blend is not: they differ.
    half = [0.0] * len(targets)
    half[0] = (inbetweens[0] + inbetweens[1]) / 2
    between = float(numpy.linalg.norm(playback.points(half) - spring_blends(source, targets, [half])[0],
                                      axis=1).max()) / scale
    assert between > worst
    return playback


def test_the_finger_rig_plays_the_spring_blend_at_its_inbetweens(tmp_path):
    result = springblend(["bake", SOURCE, TARGET, "--inbetweens", "0.75,0.25,0.5",
                          "-o", "rig.usda"], tmp_path)
    assert result.returncode == 0, result.stderr
    playback = check_rig(tmp_path / "rig.usda", SOURCE, [TARGET], [0.25, 0.5, 0.75])
    # The figures the command printed are the ones kept in the file.
    figures = playback.stage.GetRootLayer().customLayerData["springblend"]
    distance = figures["playbackDistance"]
    assert "finger1: 20 weights in (0, 1]" in distance
    assert f"{distance['finger1: 20 weights in (0, 1]']:.2e}" in result.stdout
    assert distance["at the baked weights"] < 1e-6 < distance["finger1: 20 weights in (0, 1]"]
    # The skeleton's animation sweeps the target from 0 to 1.
    p = playback.p
    animation = p.UsdSkel.Animation(playback.stage.GetPrimAtPath("/SpringBlend/Skeleton/Animation"))
    samples = animation.GetBlendShapeWeightsAttr().GetTimeSamples()
    assert [animation.GetBlendShapeWeightsAttr().Get(t)[0] for t in (samples[0], samples[-1])] \
        == [0.0, 1.0]


def test_a_three_shape_cactus_rig(tmp_path):
    source, *targets = (shared("cactus", f"cactus{k}.ply") for k in (0, 13, 15))
    result = springblend(["bake", source, *targets, "--sweep", "8", "--mix-grid", "2", "-o",
                          "cactus.usdc"], tmp_path)
    assert result.returncode == 0, result.stderr
    print(result.stdout)
    check_rig(tmp_path / "cactus.usdc", source, targets, [0.25, 0.5, 0.75])
    # The grid {0.5, 1} x {0.5, 1}: one mix inside the source's weight range, three beyond.
    assert "cactus13 + cactus15: 1 mix, sum <= 1" in result.stdout
    assert "cactus13 + cactus15: 3 mixes, sum > 1" in result.stdout


def test_write_animation_plays_a_filters_time_steps(tmp_path):
    """springblend.usd from Python: a filter with a channels table written as a cache."""
    import springblend
    from springblend import meshio, usd
    from springblend.animate import read_channels
    (tmp_path / "channels.csv").write_text("frame,bend\n10,0\n20,0.5\n30,1\n")
    blend = springblend.vtkSpringBlendFilter()
    blend.SetSourceData(meshio.read_surface(SOURCE))
    blend.SetTargetData(meshio.read_surface(TARGET))
    blend.SetChannelsData(read_channels(str(tmp_path / "channels.csv")))
    assert usd.write_animation(blend, str(tmp_path / "anim.usd"), name="finger") == [10, 20, 30]
    _, _, mesh = open_mesh(tmp_path / "anim.usd")
    assert mesh.GetPath().name == "finger"
    expected = spring_blends(SOURCE, [TARGET], [[0.5]])[0]
    assert numpy.abs(numpy.array(mesh.GetPointsAttr().Get(20)) - expected).max() \
        < 1e-6 * diagonal(expected)
    still = springblend.vtkSpringBlendFilter()
    still.SetSourceData(meshio.read_surface(SOURCE))
    still.SetTargetData(meshio.read_surface(TARGET))
    with pytest.raises(springblend.messages.SpringBlendError, match="has no time steps"):
        usd.write_animation(still, str(tmp_path / "none.usd"))
    assert not (tmp_path / "none.usd").exists()


def test_without_the_package_the_refusal_is_one_line_and_nothing_is_written(tmp_path):
    hide = "import sys; sys.modules['pxr'] = None; "  # as if usd-core were not installed
    for args in (["blend", SOURCE, TARGET, "--steps", "2", "-o", "b.usd"],
                 ["bake", SOURCE, TARGET, "-o", "rig.usd"]):
        result = springblend(args, tmp_path, prelude=hide)
        assert result.returncode == 1
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("springblend: error: USD output needs")
        assert "usd-core" in lines[0]
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("args, fault", [
    (["bake", SOURCE, TARGET, "-o", "rig.obj"], "rig.obj: a rig is written as USD"),
    (["bake", SOURCE, TARGET, "-o", "missing/rig.usd"], "the folder"),
    (["blend", SOURCE, TARGET, "--steps", "2", "-o", "missing/b.usda"], "the folder"),
    (["blend", SOURCE, TARGET, "--steps", "2", "-o", "b.usda", "--fps", "0"], "--fps: expected"),
])
def test_bad_usd_outputs_are_refused_before_any_solve(args, fault, tmp_path):
    result = springblend(args, tmp_path)
    assert result.returncode == 1, result.stderr
    assert fault in result.stderr
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("weights", ["0,0.5", "0.5,1", "0.5,0.5", "a"])
def test_inbetween_weights_strictly_inside_the_target(weights, tmp_path):
    result = springblend(["bake", SOURCE, TARGET, "--inbetweens", weights, "-o", "rig.usd"],
                         tmp_path)
    assert result.returncode == 2
    assert "--inbetweens" in result.stderr


def test_two_ranks_write_the_serial_cache(finger_animation, tmp_path):
    """Under mpirun every rank solves its chunk of frames and rank 0 writes the one file."""
    launcher, env = mpi_launcher()
    result = subprocess.run(launcher + [PYTHON, "-m", "springblend", "animate", SOURCE, TARGET, "--channels",
                                        str(finger_animation / "channels.csv"), "-o",
                                        str(tmp_path / "mpi.usdc")],
                            env=env, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    assert "on 2 ranks" in result.stderr
    _, serial_stage, serial = open_mesh(finger_animation / "anim.usdc")
    _, ranks_stage, ranks = open_mesh(tmp_path / "mpi.usdc")  # (a stage lives while its prims)
    assert ranks.GetPointsAttr().GetTimeSamples() == serial.GetPointsAttr().GetTimeSamples()
    scale = diagonal(surface_points(SOURCE))
    worst = max(float(numpy.linalg.norm(numpy.array(ranks.GetPointsAttr().Get(t)) -
                                        numpy.array(serial.GetPointsAttr().Get(t)), axis=1).max())
                for t in serial.GetPointsAttr().GetTimeSamples()) / scale
    print(f"2 ranks against serial: largest difference {worst:.2e} of the diagonal")
    assert worst < 1e-5
    assert os.listdir(tmp_path) == ["mpi.usdc"]


def ply_with_uv(path, points, triangles):
    """An ASCII PLY with per-vertex texture coordinates u, v (VTK's PLY reader keeps them)."""
    uv = (points[:, :2] - points[:, :2].min(axis=0)) / numpy.ptp(points[:, :2], axis=0)
    lines = ["ply", "format ascii 1.0", f"element vertex {len(points)}", "property float x",
             "property float y", "property float z", "property float u", "property float v",
             f"element face {len(triangles)}", "property list uchar int vertex_indices",
             "end_header"]
    lines += [f"{p[0]} {p[1]} {p[2]} {t[0]} {t[1]}" for p, t in zip(points, uv)]
    lines += ["3 " + " ".join(str(i) for i in f) for f in triangles]
    path.write_text("\n".join(lines) + "\n")
    return uv



def test_a_ply_sources_texture_coordinates_and_the_obstacles(tmp_path, ball_pair):
    """A PLY source's per-vertex texture coordinates become vertex-interpolated `st`; an
    obstacle is a static mesh of its own beside the blend."""
    from springblend import meshio, peers
    source, target = (meshio.read_surface(p) for p in ball_pair)
    triangles = peers.fan_triangles(source)
    uv = ply_with_uv(tmp_path / "ball0.ply", surface_points(ball_pair[0]), triangles)
    ply_with_uv(tmp_path / "ball1.ply", surface_points(ball_pair[1]), triangles)
    obstacle = os.path.join(FINGER, "ball.off")
    result = springblend(["blend", "ball0.ply", "ball1.ply", "--steps", "1", "-o", "ball.usda"],
                         tmp_path)
    assert result.returncode == 0, result.stderr
    p, stage, mesh = open_mesh(tmp_path / "ball.usda")
    st = p.UsdGeom.PrimvarsAPI(mesh).GetPrimvar("st")
    assert st.GetInterpolation() == "vertex"
    assert numpy.abs(numpy.array(st.Get(), dtype=float) - uv).max() < 1e-5
    # The finger against its ball obstacle: the obstacle is in the stage, unmoved.
    result = springblend(["blend", SOURCE, TARGET, "--steps", "1", "--obstacle", obstacle,
                          "-o", "contact.usdc"], tmp_path)
    assert result.returncode == 0, result.stderr
    p, stage, _ = open_mesh(tmp_path / "contact.usdc")
    ball = p.UsdGeom.Mesh(stage.GetPrimAtPath("/SpringBlend/Obstacles/ball"))
    assert ball and not ball.GetPointsAttr().GetTimeSamples()
    assert numpy.abs(numpy.array(ball.GetPointsAttr().Get(), dtype=float)
                     - surface_points(obstacle)).max() < 1e-5
