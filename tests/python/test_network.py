# SPDX-License-Identifier: BSD-3-Clause
"""springblend network: a network built once, saved, and blended from its file in other
processes (blend, animate, animate under mpirun) exactly as from the shapes; bad network
files are refused in one line."""
import os
import shutil
import subprocess

import numpy
import pytest

from conftest import FINGER

PYTHON = "/usr/bin/python3"
SHAPES = [os.path.join(FINGER, f) for f in ("finger0.ply", "finger1.ply", "finger_var.ply")]


def springblend(args, cwd, launcher=(), env=None):
    return subprocess.run(list(launcher) + [PYTHON, "-m", "springblend"] + args,
                          env=env or dict(os.environ), cwd=cwd, capture_output=True, text=True,
                          timeout=300)


def mesh_points(path):
    """The points of a blend_NNN.vtu (doubles, as the filter computed them)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPoints().GetData()).astype(float)


def diagonal(points):
    return float(numpy.linalg.norm(points.max(axis=0) - points.min(axis=0)))


@pytest.fixture(scope="module")
def network(tmp_path_factory):
    folder = tmp_path_factory.mktemp("network")
    result = springblend(["network", *SHAPES, "-o", "net.vtu"], folder)
    assert result.returncode == 0, result.stderr
    assert "3 shapes" in result.stderr and "wrote net.vtu" in result.stderr
    return folder


def test_a_saved_network_blends_in_another_process_as_the_shapes_do(network):
    weights = ["--weights", "0.5,0.3,0.2"]
    from_file = springblend(["blend", "net.vtu", *weights, "-o", "from-file"], network)
    assert from_file.returncode == 0, from_file.stderr
    from_shapes = springblend(["blend", *SHAPES, *weights, "-o", "from-shapes"], network)
    assert from_shapes.returncode == 0, from_shapes.stderr
    a = mesh_points(network / "from-file" / "blend_000.vtu")
    b = mesh_points(network / "from-shapes" / "blend_000.vtu")
    worst = float(numpy.abs(a - b).max()) / diagonal(b)
    print(f"network file against shapes: largest difference {worst:.2e} of the diagonal")
    assert worst <= 1e-12
    assert (network / "from-file" / "surface_000.vtp").is_file()  # no source format: VTP


def test_animate_reads_the_network_on_every_rank(network):
    mpirun = shutil.which("mpirun")
    try:
        import mpi4py  # noqa: F401
    except ImportError:
        mpi4py = None
    (network / "channels.csv").write_text("frame,bend,variation\n" + "".join(
        f"{f},{f / 8:.3f},0.05\n" for f in range(1, 9)))
    serial = springblend(["animate", "net.vtu", "--channels", "channels.csv", "-o", "serial"],
                         network)
    assert serial.returncode == 0, serial.stderr
    assert len(list((network / "serial").glob("surface_*.vtp"))) == 8
    if not mpirun or mpi4py is None:
        pytest.skip("mpirun or mpi4py (python3-mpi4py) is missing: the MPI split is not tested")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    launcher = [mpirun, "-np", "2"] + (["--allow-run-as-root"] if os.getuid() == 0 else []) + \
        ["-x", "PYTHONPATH"]
    ranks = springblend(["animate", "net.vtu", "--channels", "channels.csv", "-o", "ranks"],
                        network, launcher=launcher, env=env)
    assert ranks.returncode == 0, ranks.stderr
    assert "on 2 ranks" in ranks.stderr
    from springblend import meshio
    from vtkmodules.util.numpy_support import vtk_to_numpy
    worst = 0.0
    for f in range(1, 9):
        a, b = (vtk_to_numpy(meshio.read_surface(str(network / run / f"surface_{f:04d}.vtp"))
                             .GetPoints().GetData()) for run in ("serial", "ranks"))
        worst = max(worst, float(numpy.abs(a - b).max()) / diagonal(a))
    print(f"2 ranks on the network file against serial: largest difference {worst:.2e}")
    assert worst < 1e-5


def edited(network, name, edit):
    """A copy of net.vtu with `edit` applied to the grid, written as `name`."""
    from springblend import meshio
    grid = meshio.read_network(str(network / "net.vtu"))
    edit(grid)
    meshio.write_network(str(network / name), grid)
    return name


def without_the_last_point(grid):
    """The grid with one point fewer, every point array with it (its cells still use it)."""
    count = grid.GetNumberOfPoints() - 1
    grid.GetPoints().SetNumberOfPoints(count)
    for i in range(grid.GetPointData().GetNumberOfArrays()):
        grid.GetPointData().GetArray(i).SetNumberOfTuples(count)


def truncated(network, name):
    """The first half of net.vtu, as `name`."""
    data = (network / "net.vtu").read_bytes()
    (network / name).write_bytes(data[:len(data) // 2])
    return name


@pytest.mark.parametrize("make, fault", [
    (lambda n: truncated(n, "cut.vtu"), "cut.vtu: cannot be read as a VTK XML unstructured grid"),
    (lambda n: edited(n, "v2.vtu", lambda g: g.GetFieldData().GetArray("SpringNetworkVersion")
                      .SetValue(0, 2)),
     "v2.vtu: is format version 2; this SpringBlend reads version 1"),
    (lambda n: edited(n, "short.vtu", lambda g: g.GetPointData().GetArray("Shape1")
                      .SetNumberOfTuples(g.GetNumberOfPoints() - 1)),
     "short.vtu: cannot be read as a VTK XML unstructured grid"),
    (lambda n: edited(n, "fewer.vtu", without_the_last_point),
     "fewer.vtu: does not fit together: a tet corner is not a network point"),
    (lambda n: edited(n, "plain.vtu", lambda g: g.GetFieldData()
                      .RemoveArray("SpringNetworkVersion")),
     "plain.vtu: not a spring network"),
])
def test_bad_network_files_are_one_line(network, make, fault):
    name = make(network)
    result = springblend(["blend", name, "--weights", "0.5,0.3,0.2", "-o", "bad"], network)
    assert result.returncode == 1
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("springblend: error: "), lines
    assert fault in lines[0], lines[0]
    assert not (network / "bad").exists()


def test_a_network_takes_no_targets_and_no_network_options(network):
    result = springblend(["blend", "net.vtu", SHAPES[1], "--alpha", "0.5", "-o", "bad"], network)
    assert result.returncode == 1 and "a network carries its shapes" in result.stderr
    result = springblend(["blend", "net.vtu", "--bending-stiffness", "0.2", "--weights",
                          "0.5,0.3,0.2", "-o", "bad"], network)
    assert result.returncode == 1 and "--bending-stiffness: net.vtu is a network" in result.stderr
    result = springblend(["network", SHAPES[0], SHAPES[1], "-o", "net.txt"], network)
    assert result.returncode == 1 and "net.txt: a network is written as .vtu" in result.stderr
    assert not (network / "bad").exists()
