# SPDX-License-Identifier: BSD-3-Clause
"""Shared fixtures: where the sources, the build and the bundled shapes are."""
import os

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
