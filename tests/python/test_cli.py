# SPDX-License-Identifier: BSD-3-Clause
"""The command-line tool: `python3 -m springblend blend|demo`."""
import csv
import os
import subprocess

PYTHON = "/usr/bin/python3"


def run(args, env, cwd=None):
    return subprocess.run([PYTHON, "-m", "springblend"] + args, env=env, cwd=cwd,
                          capture_output=True, text=True, timeout=600)


def test_blend_writes_the_animation_surfaces_and_report(finger_paths, env, tmp_path):
    out = tmp_path / "out"
    result = run(["blend", *finger_paths, "--steps", "2", "-o", str(out)], env)
    assert result.returncode == 0, result.stderr
    names = sorted(os.listdir(out))
    assert names == ["blend.pvd", "blend_000.vtu", "blend_001.vtu", "blend_002.vtu",
                     "report.csv", "surface_000.ply", "surface_001.ply", "surface_002.ply"]
    assert "[  3/3]" in result.stderr  # the progress line
    rows = list(csv.DictReader(open(out / "report.csv")))
    assert [r["method"] for r in rows] == ["spring", "linear"] * 3
    middle = {r["method"]: r for r in rows if r["alpha"] == "0.5"}
    assert abs(float(middle["spring"]["volume_error"])) < 0.005
    assert abs(float(middle["linear"]["volume_error"])) > 0.05
    assert all(r["converged"] == "1" for r in rows)
    pvd = (out / "blend.pvd").read_text()
    assert 'timestep="0.5"' in pvd and 'file="blend_001.vtu"' in pvd
    # The animation frames read back (with their field data) in this VTK, binary inline and
    # LZ4-compressed (meshio.xml_writer).
    header = (out / "blend_001.vtu").read_bytes()[:400].decode("ascii", "replace")
    assert 'compressor="vtkLZ4DataCompressor"' in header and "appended" not in header
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(out / "blend_001.vtu"))
    reader.Update()
    assert reader.GetOutput().GetNumberOfPoints() > 2046
    assert reader.GetOutput().GetFieldData().GetArray("VolumeError") is not None
    # The blended surface keeps the source's points and cells.
    from springblend import meshio
    surface = meshio.read_surface(str(out / "surface_001.ply"))
    source = meshio.read_surface(finger_paths[0])
    assert surface.GetNumberOfPoints() == source.GetNumberOfPoints()
    assert surface.GetNumberOfPolys() == source.GetNumberOfPolys()


def test_one_alpha(ball_pair, env, tmp_path):
    result = run(["blend", *ball_pair, "--alpha", "0.3", "-o", str(tmp_path / "out")], env)
    assert result.returncode == 0, result.stderr
    rows = list(csv.DictReader(open(tmp_path / "out" / "report.csv")))
    assert {r["alpha"] for r in rows} == {"0.3"}
    assert {r["weights"] for r in rows} == {"0.7 0.3"}


def test_demo_runs_on_the_bundled_pair(env, tmp_path):
    result = run(["demo", "--steps", "1", "-o", str(tmp_path / "demo")], env)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "demo" / "blend.pvd").exists()
    assert "largest |volume error|" in result.stdout


def test_bad_input_is_a_clear_error_and_exit_code(finger_paths, env, tmp_path):
    stl = tmp_path / "shape.stl"
    stl.write_text("solid x\nendsolid x\n")
    result = run(["blend", finger_paths[0], str(stl), "-o", str(tmp_path / "o")], env)
    assert result.returncode == 1
    assert "STL files cannot carry a vertex correspondence" in result.stderr
    result = run(["blend", finger_paths[0], str(tmp_path / "missing.ply"), "-o", str(tmp_path)], env)
    assert result.returncode == 1 and "no such file" in result.stderr


def test_mismatched_shapes_report_the_filter_error(finger_paths, env, tmp_path):
    other = os.path.join(os.path.dirname(__file__), "data", "tetra.obj")
    result = run(["blend", finger_paths[0], other, "-o", str(tmp_path / "out")], env)
    assert result.returncode == 1
    # The filter's "target 1" and "the source" are the files the user typed.
    assert result.stderr == (f"springblend: error: {other}: has 4 points, the source "
                             f"{finger_paths[0]} has 2046\n")
    assert not (tmp_path / "out").exists()


def test_launcher_in_the_build_tree(env, tmp_path):
    launcher = os.path.join(os.environ["SPRINGBLEND_BINARY_DIR"], "bin", "springblend")
    result = subprocess.run([launcher, "--help"], capture_output=True, text=True, env=env)
    assert result.returncode == 0 and "blend" in result.stdout


def test_obstacle_and_anchors_from_the_command_line(finger_paths, env, tmp_path):
    """A ball in the path of the finger tip: the blend presses against it, not into it."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from springblend import meshio
    p0, p1 = (vtk_to_numpy(meshio.read_surface(p).GetPoints().GetData()).astype(float)
              for p in finger_paths)
    tip = int(np.argmax(np.linalg.norm(p1 - p0, axis=1)))
    radius = 0.08 * np.linalg.norm(np.ptp(p0, axis=0))
    direction = (p1[tip] - p0[tip]) / np.linalg.norm(p1[tip] - p0[tip])
    center = p1[tip] + 0.5 * radius * direction
    # An icosphere-like ball as an OBJ (latitude-longitude, closed with two poles).
    ball = tmp_path / "ball.obj"
    rings, segments = 12, 24
    lines = [f"v {center[0]} {center[1]} {center[2] + radius}"]
    for i in range(1, rings):
        t = np.pi * i / rings
        for j in range(segments):
            f = 2 * np.pi * j / segments
            q = center + radius * np.array([np.sin(t) * np.cos(f), np.sin(t) * np.sin(f), np.cos(t)])
            lines.append(f"v {q[0]} {q[1]} {q[2]}")
    lines.append(f"v {center[0]} {center[1]} {center[2] - radius}")
    ring = lambda i, j: 2 + (i - 1) * segments + j % segments  # noqa: E731 (1-based ids)
    south = (rings - 1) * segments + 2
    for j in range(segments):
        lines.append(f"f 1 {ring(1, j)} {ring(1, j + 1)}")
        lines.append(f"f {south} {ring(rings - 1, j + 1)} {ring(rings - 1, j)}")
        for i in range(1, rings - 1):
            lines.append(f"f {ring(i, j)} {ring(i + 1, j)} {ring(i + 1, j + 1)} {ring(i, j + 1)}")
    ball.write_text("\n".join(lines) + "\n")
    anchors = tmp_path / "anchors.txt"
    root = np.argsort(np.linalg.norm(p1 - p0, axis=1))[:40]
    anchors.write_text("\n".join(str(i) for i in root))
    out = tmp_path / "out"
    result = run(["blend", *finger_paths, "--alpha", "1", "--obstacle", str(ball),
                  "--anchors", str(anchors), "-o", str(out)], env)
    assert result.returncode == 0, result.stderr
    row = next(csv.DictReader(open(out / "report.csv")))
    assert row["converged"] == "1"
    assert float(row["max_penetration"]) <= 1e-3
    assert int(row["contact_points"]) > 0
    result = run(["blend", *finger_paths, "--alpha", "1", "--anchors", "1,x", "-o", str(tmp_path / "o2")], env)
    assert result.returncode == 1 and "--anchors: expected point ids" in result.stderr


def test_several_targets_with_weights(ball_pair, env, tmp_path):
    source, target = ball_pair
    out = tmp_path / "out"
    result = run(["blend", source, target, target, "--weights", "0.2,0.5,0.3", "-o", str(out)], env)
    assert result.returncode == 0, result.stderr
    rows = list(csv.DictReader(open(out / "report.csv")))
    assert rows[0]["method"] == "spring" and rows[0]["converged"] == "1"
    result = run(["blend", source, target, target, "-o", str(out)], env)
    assert result.returncode == 2 and "give --weights" in result.stderr
    result = run(["blend", source, target, "--weights", "0.2,0.5", "-o", str(out)], env)
    assert result.returncode == 1 and "the weights sum to 0.7, not 1" in result.stderr


def test_self_collision_options(finger_paths, env, tmp_path):
    """The finger folded beyond its target: --no-self-collision passes through itself and
    says so; the default does not. A contact distance out of range is an error."""
    counts = {}
    for flag in ("--self-collision", "--no-self-collision"):
        out = tmp_path / flag.strip("-")
        result = run(["blend", *finger_paths, "--alpha", "1.3", flag, "-o", str(out)], env)
        assert result.returncode == 0, result.stderr
        row = next(r for r in csv.DictReader(open(out / "report.csv")) if r["method"] == "spring")
        counts[flag] = int(row["self_intersections"])
        assert ("intersects itself" in result.stderr) == (counts[flag] > 0)
    assert counts["--self-collision"] == 0
    assert counts["--no-self-collision"] > 0
    result = run(["blend", *finger_paths, "--self-contact-distance", "0", "-o", str(tmp_path / "x")],
                 env)
    assert result.returncode != 0
    assert "--self-contact-distance" in result.stderr


def test_the_volume_and_area_terms_from_the_command_line(finger_paths, env, tmp_path):
    """--volume-stiffness 0 --area-stiffness 0 is the paper's pure spring network: the finger's
    volume error and worst triangle grow against the defaults' (README's table). A stiffness
    below 0 is refused before anything runs."""
    figures = {}
    for name, flags in (("defaults", []), ("pure", ["--volume-stiffness", "0",
                                                     "--area-stiffness", "0"])):
        out = tmp_path / name
        result = run(["blend", *finger_paths, "--alpha", "0.5", *flags, "-o", str(out)], env)
        assert result.returncode == 0, result.stderr
        row = next(r for r in csv.DictReader(open(out / "report.csv")) if r["method"] == "spring")
        figures[name] = (abs(float(row["volume_error"])), float(row["tri_area_max"]))
    assert figures["pure"][0] > 2 * figures["defaults"][0], figures
    assert figures["pure"][1] > figures["defaults"][1], figures
    result = run(["blend", *finger_paths, "--area-stiffness", "-1", "-o", str(tmp_path / "x")],
                 env)
    assert result.returncode != 0
    assert "--area-stiffness" in result.stderr and not (tmp_path / "x").exists()
