# SPDX-License-Identifier: BSD-3-Clause
"""Shared fixtures: where the sources, the build and the bundled shapes are."""
import os
import shutil

import pytest

SOURCE_DIR = os.environ.get("SPRINGBLEND_SOURCE_DIR",
                            os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BINARY_DIR = os.environ.get("SPRINGBLEND_BINARY_DIR", os.path.join(SOURCE_DIR, "build"))
FINGER = os.path.join(SOURCE_DIR, "examples", "data", "finger")


@pytest.fixture
def finger_paths():
    return os.path.join(FINGER, "finger0.ply"), os.path.join(FINGER, "finger1.ply")


@pytest.fixture
def fingers(finger_paths):
    from springblend import meshio
    return tuple(meshio.read_surface(p) for p in finger_paths)


@pytest.fixture
def env():
    """The environment a subprocess needs to import the package from the build tree."""
    e = dict(os.environ)
    e["PYTHONPATH"] = os.environ.get("PYTHONPATH", "")
    return e


def ball_obj_text(scale=(1.0, 1.0, 1.0), rings=8, segments=12):
    """A closed latitude-longitude ball as a textured OBJ: `vt` and `vn` lists of their own
    lengths, `f v/vt/vn` corners, a material, a group and comments (what an exported character
    carries). The `v` list and the faces are the same for every `scale`."""
    import math
    lines = ["# a textured ball", "mtllib ball.mtl", "o ball", "g body"]
    points = [(0.0, 0.0, 1.0)]
    for i in range(1, rings):
        t = math.pi * i / rings
        points += [(math.sin(t) * math.cos(2 * math.pi * j / segments),
                    math.sin(t) * math.sin(2 * math.pi * j / segments), math.cos(t))
                   for j in range(segments)]
    points.append((0.0, 0.0, -1.0))
    lines += ["v %.6f %.6f %.6f" % tuple(s * c for s, c in zip(scale, p)) for p in points]
    lines += ["vt %.4f %.4f" % (j / segments, i / rings)
              for i in range(rings + 1) for j in range(segments + 1)]
    lines += ["vn %.4f %.4f %.4f" % p for p in points]
    lines += ["usemtl skin", "s 1"]
    ring = lambda i, j: 2 + (i - 1) * segments + j % segments  # noqa: E731 (1-based)
    south = (rings - 1) * segments + 2
    corner = lambda v, i, j: f"{v}/{i * (segments + 1) + j % (segments + 1) + 1}/{v}"  # noqa: E731
    for j in range(segments):
        lines.append(f"f {corner(1, 0, j)} {corner(ring(1, j), 1, j)} {corner(ring(1, j + 1), 1, j + 1)}")
        lines.append(f"f {corner(south, rings, j)} {corner(ring(rings - 1, j + 1), rings - 1, j + 1)} "
                     f"{corner(ring(rings - 1, j), rings - 1, j)}")
        for i in range(1, rings - 1):
            a, b = ring(i, j), ring(i + 1, j)
            c, d = ring(i + 1, j + 1), ring(i, j + 1)
            lines.append(f"f {corner(a, i, j)} {corner(b, i + 1, j)} {corner(c, i + 1, j + 1)}")
            lines.append(f"f {corner(a, i, j)} {corner(c, i + 1, j + 1)} {corner(d, i, j + 1)}")
    return "\n".join(lines) + "\n"


@pytest.fixture
def ball_pair(tmp_path):
    """A small textured OBJ pair (86 points): a ball and the same ball stretched along x."""
    source, target = tmp_path / "ball0.obj", tmp_path / "ball1.obj"
    source.write_text(ball_obj_text())
    target.write_text(ball_obj_text(scale=(1.6, 1.0, 0.8)))
    return str(source), str(target)


def mpi_launcher(ranks=2):
    """`mpirun -np ranks` (as root where need be) and its environment for a subprocess, or a
    pytest skip where mpirun or mpi4py is missing."""
    mpirun = shutil.which("mpirun")
    try:
        import mpi4py  # noqa: F401
    except ImportError:
        mpi4py = None
    if not mpirun or mpi4py is None:
        pytest.skip("mpirun or mpi4py (python3-mpi4py) is missing: the MPI split is not tested")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    launcher = [mpirun, "-np", str(ranks)] + (["--allow-run-as-root"] if os.getuid() == 0 else []) \
        + ["-x", "PYTHONPATH"]
    return launcher, env
