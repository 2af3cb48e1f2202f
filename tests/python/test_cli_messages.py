# SPDX-License-Identifier: BSD-3-Clause
"""What a new user meets first: refusals in one line, options checked at once, every common
format, weights that may be negative, progress while working, summaries that explain the
result (issue 17)."""
import csv
import os
import pty
import subprocess

import pytest

from conftest import FINGER
from test_cli import PYTHON, run

NOISE = ("vtkExecutive", "ERR|", "WARN|", "Traceback", "\x1b[", "0x")


def assert_refusal(result, *fragments):
    """Exit 1 with exactly one line `springblend: error: ...` that says every fragment."""
    assert result.returncode == 1, result.stderr
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("springblend: error: "), result.stderr
    for fragment in fragments:
        assert fragment in lines[0]
    for noise in NOISE:
        assert noise not in result.stderr


def test_refusals_are_one_line_and_leave_no_output_folder(ball_pair, env, tmp_path):
    source, target = ball_pair
    out = tmp_path / "out"
    tetra = os.path.join(os.path.dirname(__file__), "data", "tetra.obj")
    stl = tmp_path / "shape.stl"
    stl.write_text("solid x\nendsolid x\n")
    folder = tmp_path / "a-folder"
    folder.mkdir()
    cases = [
        (["blend", source, tetra], [tetra, "has 4 points", f"the source {source} has 86"]),
        (["blend", str(folder), target], [str(folder), "is a folder, not a surface file"]),
        (["blend", source, str(tmp_path / "missing.ply")], ["missing.ply: no such file"]),
        (["blend", source, str(stl)], ["shape.stl", "STL files cannot carry a vertex correspondence"]),
        (["blend", source, target, "--obstacle", str(tmp_path / "ball.off")], ["ball.off: no such file"]),
        (["analyze", source, tetra], [tetra, "has 4 points"]),
    ]
    for args, fragments in cases:
        assert_refusal(run(args + ["-o", str(out)], env), *fragments)
        assert not out.exists(), args


def test_output_naming_an_existing_file_is_refused(ball_pair, env, tmp_path):
    existing = tmp_path / "notes.txt"
    existing.write_text("keep me\n")
    assert_refusal(run(["blend", *ball_pair, "--alpha", "0.5", "-o", str(existing)], env),
                   str(existing), "exists and is not a folder")
    assert existing.read_text() == "keep me\n"


def test_a_refusal_into_an_existing_folder_leaves_it_as_it_was(ball_pair, env, tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "mine.txt").write_text("x")
    tetra = os.path.join(os.path.dirname(__file__), "data", "tetra.obj")
    assert_refusal(run(["blend", ball_pair[0], tetra, "-o", str(out)], env))
    assert sorted(os.listdir(out)) == ["mine.txt"]


@pytest.mark.parametrize("option, message", [
    (["--tolerance", "0"], "argument --tolerance: expected a number in [1e-12, 0.1], got '0'"),
    (["--tolerance", "abc"], "argument --tolerance: expected a number, got 'abc'"),
    (["--max-iterations", "0"], "argument --max-iterations: expected an integer in [1, 100000]"),
    (["--steps", "0"], "argument --steps: expected an integer in [1, 100000], got '0'"),
    (["--alpha", "nan"], "argument --alpha: expected a finite number, got 'nan'"),
    (["--bending-stiffness", "-1"], "argument --bending-stiffness: expected a number >= 0"),
    (["--weights", "0.5,x"], "argument --weights: expected numbers separated by commas"),
    (["--weights", "0.2,0.3,0.5"], "--weights: 3 weights for 2 shapes"),
])
def test_out_of_range_options_are_refused_before_any_work(ball_pair, env, tmp_path, option, message):
    result = run(["blend", *ball_pair, *option, "-o", str(tmp_path / "out")], env)
    assert result.returncode == 2
    assert message in result.stderr
    assert "Traceback" not in result.stderr and not (tmp_path / "out").exists()


def test_version_help_and_missing_arguments(env):
    result = run(["--version"], env)
    assert result.returncode == 0 and result.stdout.startswith("springblend 0.")
    result = run([], env)
    assert result.returncode == 2 and "blend" in result.stderr and "analyze" in result.stderr
    result = run(["blend"], env)
    assert result.returncode == 2
    assert "the following arguments are required: source, TARGET, -o/--output" in result.stderr


def test_negative_weights_are_a_value_and_the_report_records_the_weights(ball_pair, env, tmp_path):
    source, target = ball_pair
    out = tmp_path / "out"
    result = run(["blend", source, target, target, "--weights", "-0.2,0.7,0.5", "-o", str(out)], env)
    assert result.returncode == 0, result.stderr
    assert "weights -0.2, 0.7, 0.5" in result.stderr  # the progress line
    assert "alpha" not in result.stderr.split("weights")[0]
    rows = list(csv.DictReader(open(out / "report.csv")))
    assert [r["method"] for r in rows] == ["spring", "linear"]
    for row in rows:
        assert row["alpha"] == ""  # a weighted blend of several targets has no alpha
        assert row["weights"] == "-0.2 0.7 0.5"
        assert (row["weight_0"], row["weight_1"], row["weight_2"]) == ("-0.2", "0.7", "0.5")
    # With one target the weights give the alpha too.
    result = run(["blend", source, target, "--weights", "-0.5,1.5", "-o", str(tmp_path / "o2")], env)
    assert result.returncode == 0, result.stderr
    row = next(csv.DictReader(open(tmp_path / "o2" / "report.csv")))
    assert (row["alpha"], row["weight_0"], row["weight_1"]) == ("1.5", "-0.5", "1.5")


def test_textured_obj_comes_back_with_every_vt_vn_and_face_line(ball_pair, env, tmp_path):
    source, target = ball_pair
    out = tmp_path / "out"
    result = run(["blend", source, target, "--steps", "2", "-o", str(out)], env)
    assert result.returncode == 0, result.stderr
    original = open(source).read().splitlines()
    for step in range(3):
        blended = (out / f"surface_{step:03d}.obj").read_text().splitlines()
        assert len(blended) == len(original)
        # Only the coordinates of the `v` lines differ, line by line.
        assert [(i, line) for i, line in enumerate(blended) if not line.startswith("v ")] == \
            [(i, line) for i, line in enumerate(original) if not line.startswith("v ")]
        assert sum(line.startswith("vt ") for line in blended) == 117
        assert sum(line.startswith("vn ") for line in blended) == 86
    from springblend import meshio
    end, goal = meshio.read_surface(str(out / "surface_002.obj")), meshio.read_surface(target)
    assert max(abs(a - b) for i in range(86) for a, b in zip(end.GetPoint(i), goal.GetPoint(i))) < 1e-5


def test_off_and_upper_case_extensions_blend_in_their_own_format(ball_pair, env, tmp_path):
    from springblend import meshio
    shapes = [meshio.read_surface(p) for p in ball_pair]
    for ext in (".off", ".PLY", ".OBJ"):
        paths = [str(tmp_path / f"ball{k}{ext}") for k in range(2)]
        for path, shape in zip(paths, shapes):
            meshio.write_surface(path, shape)
        out = tmp_path / f"out{ext}"
        result = run(["blend", *paths, "--alpha", "0.5", "-o", str(out)], env)
        assert result.returncode == 0, result.stderr
        blended = meshio.read_surface(str(out / f"surface_000{ext}"))
        assert (blended.GetNumberOfPoints(), blended.GetNumberOfPolys()) == (86, 168)


def test_a_long_blend_shows_what_it_is_doing(ball_pair, env, tmp_path):
    """On a terminal the progress line names the phase (building the network, solving) before
    the step's result: a single --alpha blend is not silent until it ends."""
    main, tty = pty.openpty()
    process = subprocess.Popen([PYTHON, "-m", "springblend", "blend", *ball_pair, "--alpha", "0.5",
                                "-o", str(tmp_path / "out")], env=env, stdout=subprocess.PIPE,
                               stderr=tty, text=True)
    os.close(tty)
    chunks = []
    while True:
        try:
            chunk = os.read(main, 4096)
        except OSError:  # the other end closed
            break
        if not chunk:
            break
        chunks.append(chunk)
    stdout, _ = process.communicate(timeout=120)
    os.close(main)
    terminal = b"".join(chunks).decode()
    assert process.returncode == 0, terminal
    building = terminal.index("building the spring network")
    solving = terminal.index("solving the equilibrium")
    result = terminal.index(" it ")
    assert building < solving < result
    assert "\r" in terminal  # redrawn in place, not a line per update


def test_the_summary_shows_the_worst_triangle_and_the_inverted_tets(finger_paths, env, tmp_path):
    result = run(["blend", *finger_paths, "--steps", "1", "-o", str(tmp_path / "out")], env)
    assert result.returncode == 0, result.stderr
    spring, linear = result.stdout.splitlines()[:2]
    assert spring.startswith("spring blend: largest |volume error| ")
    assert linear.startswith("linear blend: largest |volume error| ")
    for line in (spring, linear):
        assert "worst triangle area distortion" in line
    rows = list(csv.DictReader(open(tmp_path / "out" / "report.csv")))
    worst = max(float(r["tri_area_max"]) for r in rows if r["method"] == "linear")
    assert f"worst triangle area distortion {100 * worst:.2f} %" in linear
    from springblend import meshio  # noqa: F401 (the package is importable: InvertedTets is in the field data)
    assert "inverted tets" in spring


def test_analyze_takes_one_alpha(ball_pair, env, tmp_path):
    out = tmp_path / "out"
    result = run(["analyze", *ball_pair, "--alpha", "0.3", "-o", str(out)], env)
    assert result.returncode == 0, result.stderr
    rows = list(csv.DictReader(open(out / "distortion.csv")))
    assert [(r["alpha"], r["method"]) for r in rows] == [("0.3", "spring"), ("0.3", "linear")]
    assert (out / "distortion-map.png").stat().st_size > 0


def test_the_output_window_names_inputs_by_their_files():
    from springblend.SpringBlendIO import vtkSpringBlendOutputWindow
    window = vtkSpringBlendOutputWindow()
    window.AddInputName("the source", "a.ply")
    window.AddInputName("target 1", "b.off")
    window.AddInputName("target 12", "l.off")
    vtk = "ERROR: In vtkSpringBlendFilter.cxx, line 506\nvtkSpringBlendFilter (0x27534f20): "
    assert window.Clean(vtk + "target 1 has 4 points, the source has 2046\n\n") == \
        "b.off: has 4 points, the source a.ply has 2046"
    assert window.Clean("Warning: In x.cxx, line 3\nvtkX (0x1): embedding the interior in "
                        "target 12 left 4 tets inverted\n\n") == \
        "embedding the interior in l.off left 4 tets inverted"
    assert window.Clean("ERROR: In vtkExecutive.cxx, line 741\nvtkCompositeDataPipeline (0x1): "
                        "Algorithm vtkSpringBlendFilter (0x2) returned failure for request: "
                        "vtkInformation (0x3)\n  Debug: Off\n") == ""
