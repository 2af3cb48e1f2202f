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
    # The animation frames read back (with their field data) in this VTK.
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


def test_one_alpha(finger_paths, env, tmp_path):
    result = run(["blend", *finger_paths, "--alpha", "0.3", "-o", str(tmp_path)], env)
    assert result.returncode == 0, result.stderr
    rows = list(csv.DictReader(open(tmp_path / "report.csv")))
    assert {r["alpha"] for r in rows} == {"0.3"}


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
    result = run(["blend", finger_paths[0], other, "-o", str(tmp_path)], env)
    assert result.returncode == 1
    assert "target 1 has 4 points, the source has 2046" in result.stderr


def test_launcher_in_the_build_tree(env, tmp_path):
    launcher = os.path.join(os.environ["SPRINGBLEND_BINARY_DIR"], "bin", "springblend")
    result = subprocess.run([launcher, "--help"], capture_output=True, text=True, env=env)
    assert result.returncode == 0 and "blend" in result.stdout
