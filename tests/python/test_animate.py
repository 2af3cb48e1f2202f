# SPDX-License-Identifier: BSD-3-Clause
"""springblend animate (channels -> one blend per frame), its MPI split, and the rig options
(--weight-map, --inbetween) on the command line."""
import csv
import os
import shutil
import subprocess

import numpy
import pytest

from conftest import FINGER, mpi_launcher

PYTHON = "/usr/bin/python3"
SHAPES = [os.path.join(FINGER, f) for f in ("finger0.ply", "finger1.ply", "finger_var.ply")]
# 8 frames, two targets (finger1, finger_var): a bend with the variation mixed in.
CHANNELS = "frame,bend,variation\n" + "".join(
    f"{f},{b},{v}\n" for f, b, v in [(1, 0.0, 0.0), (2, 0.15, 0.05), (3, 0.3, 0.1),
                                      (4, 0.45, 0.1), (5, 0.6, 0.1), (6, 0.75, 0.05),
                                      (7, 0.9, 0.0), (8, 1.0, 0.0)])


def springblend(args, env, cwd=None, launcher=()):
    return subprocess.run(list(launcher) + [PYTHON, "-m", "springblend"] + args, env=env,
                          cwd=cwd, capture_output=True, text=True, timeout=300)


def points_of(path):
    from springblend import meshio
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(meshio.read_surface(path).GetPoints().GetData()).astype(float)


def diagonal(points):
    return float(numpy.linalg.norm(points.max(axis=0) - points.min(axis=0)))


def rigid_deviation(a, b):
    """Largest distance between rows after the best rigid alignment of a onto b (Kabsch)."""
    ca, cb = a - a.mean(axis=0), b - b.mean(axis=0)
    u, _, vt = numpy.linalg.svd(ca.T @ cb)
    d = numpy.sign(numpy.linalg.det(u @ vt))
    rotation = u @ numpy.diag([1.0, 1.0, d]) @ vt
    return float(numpy.linalg.norm(ca @ rotation - cb, axis=1).max())


@pytest.fixture(scope="module")
def serial_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("animate")
    (folder / "channels.csv").write_text(CHANNELS)
    env = dict(os.environ)
    result = springblend(["animate", *SHAPES, "--channels", "channels.csv", "-o", "out"], env,
                         cwd=folder)
    assert result.returncode == 0, result.stderr
    return folder, result


def test_animate_writes_one_surface_per_frame_and_the_pvd(serial_run):
    folder, result = serial_run
    out = folder / "out"
    surfaces = sorted(p for p in os.listdir(out) if p.startswith("surface_"))
    assert surfaces == [f"surface_{f:04d}.ply" for f in range(1, 9)]
    assert "frame 8" in result.stderr and "8 frames" in result.stderr
    with open(out / "report.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["method"] == "spring"]
    assert [r["frame"] for r in rows] == [str(f) for f in range(1, 9)]
    assert all(r["converged"] == "1" for r in rows)
    assert [float(r["weight_1"]) for r in rows][3] == pytest.approx(0.45)
    assert float(rows[3]["weight_0"]) == pytest.approx(0.45)  # 1 - 0.45 - 0.1
    # The last frame is finger1 itself (weights 0, 1, 0), up to rigid motion.
    last = points_of(str(out / "surface_0008.ply"))
    target = points_of(SHAPES[1])
    assert rigid_deviation(last, target) < 1e-4 * diagonal(target)


@pytest.mark.skipif(not shutil.which("pvpython"), reason="pvpython is not installed")
def test_paraview_opens_the_animation(serial_run, tmp_path):
    folder, _ = serial_run
    script = tmp_path / "open.py"
    script.write_text(
        "import sys\nfrom paraview.simple import PVDReader, servermanager\n"
        f"r = PVDReader(FileName={str(folder / 'out' / 'blend.pvd')!r})\n"
        "r.UpdatePipelineInformation()\n"
        "times = list(r.TimestepValues)\n"
        "assert times == [float(f) for f in range(1, 9)], times\n"
        "r.UpdatePipeline(5.0)\n"
        "data = servermanager.Fetch(r)\n"
        "assert data.GetNumberOfPoints() == 2046, data.GetNumberOfPoints()\n"
        "assert data.GetPointData().GetArray('Strain') is not None\n"
        "print('opened', len(times))\n")
    result = subprocess.run(["pvpython", "--force-offscreen-rendering", str(script)],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0 and "opened 8" in result.stdout, result.stdout + result.stderr


def test_two_ranks_write_the_serial_files(serial_run, tmp_path):
    launcher, env = mpi_launcher()
    folder, _ = serial_run
    result = springblend(["animate", *SHAPES, "--channels", str(folder / "channels.csv"), "-o",
                          str(tmp_path / "mpi")], env, launcher=launcher)
    assert result.returncode == 0, result.stderr
    assert "on 2 ranks" in result.stderr
    scale = diagonal(points_of(SHAPES[0]))
    worst = 0.0
    for f in range(1, 9):
        serial = points_of(str(folder / "out" / f"surface_{f:04d}.ply"))
        ranks = points_of(str(tmp_path / "mpi" / f"surface_{f:04d}.ply"))
        worst = max(worst, float(numpy.linalg.norm(serial - ranks, axis=1).max()) / scale)
    print(f"2 ranks against serial: largest difference {worst:.2e} of the diagonal")
    assert worst < 1e-5
    assert (tmp_path / "mpi" / "blend.pvd").read_text() == \
        (folder / "out" / "blend.pvd").read_text()


# The filter's own check of its channels input, the one ParaView runs, with the file named.
@pytest.mark.parametrize("text, fault", [
    ("bend,variation\n0.1,0.2\n", "bad.csv: has no 'frame' column (its columns: 'bend', 'variation')"),
    ("frame,bend\n1,0.5\n", "bad.csv: has 1 weight column(s) ('bend') for 2 target(s)"),
    ("frame,bend,variation\n1,0.1,0.2\n2,lots,0.1\n",
     "bad.csv: row 1 (CSV row 3): column 'bend': 'lots' is not a number"),
    ("frame,bend,variation\n2,0.1,0.2\n1,0.1,0.2\n",
     "bad.csv: row 1 (CSV row 3): frame 1 does not follow frame 2"),
    ("frame,bend,variation\n", "bad.csv: has no rows after the header"),
    ("", "bad.csv: has no columns"),
    ("frame,bend,variation\n1,0.1\n", "bad.csv: row 0 (CSV row 2): column 'variation': no value"),
])
def test_bad_channel_files_are_one_line_and_write_nothing(text, fault, tmp_path):
    (tmp_path / "bad.csv").write_text(text)
    result = springblend(["animate", *SHAPES, "--channels", "bad.csv", "-o", "out"],
                         dict(os.environ), cwd=tmp_path)
    assert result.returncode == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("springblend: error: bad.csv: "), lines
    assert fault in lines[0]
    assert not (tmp_path / "out").exists()


def test_inbetween_on_the_command_line(tmp_path):
    result = springblend(["blend", SHAPES[0], SHAPES[1], "--inbetween", f"1:0.5:{SHAPES[2]}",
                          "--alpha", "0.5", "-o", "out"], dict(os.environ), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    blend, var = points_of(str(tmp_path / "out" / "surface_000.ply")), points_of(SHAPES[2])
    assert rigid_deviation(blend, var) < 1e-4 * diagonal(var)
    bad = springblend(["blend", SHAPES[0], SHAPES[1], "--inbetween", f"2:0.5:{SHAPES[2]}",
                       "--alpha", "0.5", "-o", "bad"], dict(os.environ), cwd=tmp_path)
    assert bad.returncode == 1 and "there are 1 targets" in bad.stderr
    assert not (tmp_path / "bad").exists()


def test_weight_map_from_a_ply_vertex_property(tmp_path):
    """A map 0 everywhere, as a PLY vertex property of the target: the blend at alpha 1 stays
    the source (up to rigid motion)."""
    lines = open(SHAPES[1]).read().split("\n")
    end = lines.index("end_header")
    count = next(int(line.split()[2]) for line in lines if line.startswith("element vertex"))
    header = lines[:end]
    header.insert(header.index("property float z") + 1, "property float smile")
    body = [line + " 0" for line in lines[end + 1:end + 1 + count]]
    (tmp_path / "mapped.ply").write_text("\n".join(header + ["end_header"] + body
                                                   + lines[end + 1 + count:]))
    result = springblend(["blend", SHAPES[0], "mapped.ply", "--weight-map", "smile", "--alpha",
                          "1", "-o", "out"], dict(os.environ), cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    blend, source = points_of(str(tmp_path / "out" / "surface_000.ply")), points_of(SHAPES[0])
    assert rigid_deviation(blend, source) < 1e-4 * diagonal(source)
    missing = springblend(["blend", SHAPES[0], SHAPES[1], "--weight-map", "smile", "--alpha",
                           "1", "-o", "none"], dict(os.environ), cwd=tmp_path)
    assert missing.returncode == 1 and "no target has a point array 'smile'" in missing.stderr
