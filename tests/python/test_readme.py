# SPDX-License-Identifier: BSD-3-Clause
"""The README's examples, and those of the docs it points to, run as written.

Every ```sh and ```python block of README.md and of the documents in DOCUMENTS is run, each in
a fresh folder that holds a copy of examples/data (so `cd examples/data/finger` and
"examples/data/finger/finger0.ply" work as in the source folder, and nothing is written there),
with the build's `springblend` launcher first on PATH and the build's package on PYTHONPATH. A
block that a user cannot run as it stands (it installs packages, builds, opens a window, needs
pvpython) is marked by an HTML comment `<!-- not-a-test: why -->` on the line before it, and
skipped. A test's id is the document and the block's first line, e.g. `docs/animation.md:13`.
"""
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from conftest import BINARY_DIR, FINGER, SOURCE_DIR

README = "README.md"
# The documents whose blocks run, relative to the source folder: the README and the docs that
# examples moved to from it. A document that gets runnable blocks is added here.
DOCUMENTS = (README, "docs/animation.md", "docs/contact.md", "docs/usd.md")
BLOCK = re.compile(r"^```(sh|python)\n(.*?)^```$", re.S | re.M)


def document_blocks(document):
    """(language, code) of every block of `document` as pytest params, the skipped ones marked."""
    text = open(os.path.join(SOURCE_DIR, document), encoding="utf-8").read()
    blocks = []
    for match in BLOCK.finditer(text):
        line = text.count("\n", 0, match.start()) + 1
        before = text[:match.start()].rstrip("\n").rsplit("\n", 1)[-1]
        marks = [pytest.mark.skip(reason=before)] if before.startswith("<!-- not-a-test") else []
        blocks.append(pytest.param(match.group(1), match.group(2), id=f"{document}:{line}",
                                   marks=marks))
    return blocks


def readme_blocks():
    return document_blocks(README)


def all_blocks():
    return [block for document in DOCUMENTS for block in document_blocks(document)]


def test_the_readme_has_runnable_examples_of_each_kind():
    blocks = readme_blocks()
    runnable = [b.values[0] for b in blocks if not b.marks]
    assert runnable.count("sh") >= 3 and runnable.count("python") >= 2
    assert len(blocks) > len(runnable)  # and the marker is understood


@pytest.mark.parametrize("document", DOCUMENTS[1:])
def test_the_docs_with_examples_have_runnable_ones(document):
    """Each document listed beside the README still has a block that runs (else drop it)."""
    assert any(not b.marks for b in document_blocks(document))


@pytest.mark.parametrize("language, code", all_blocks())
def test_readme_example_runs(language, code, env, tmp_path):
    shutil.copytree(os.path.join(SOURCE_DIR, "examples", "data"), tmp_path / "examples" / "data")
    env = dict(env, PATH=os.path.join(BINARY_DIR, "bin") + os.pathsep + env.get("PATH", ""))
    command = ["bash", "-e", "-u", "-o", "pipefail", "-c", code] if language == "sh" \
        else ["/usr/bin/python3", "-c", code]
    result = subprocess.run(command, cwd=tmp_path, env=env, capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 0, f"{code}\n--- stdout\n{result.stdout}\n--- stderr\n{result.stderr}"
    assert "Traceback" not in result.stderr and "springblend: error" not in result.stderr


def test_the_readme_ball_touches_the_finger(fingers):
    """The obstacle example's ball (examples/data/finger/ball.off, and the vtkSphere of docs/contact.md's
    Python example) lies in the finger's path: the blend at Alpha 0.5 presses against it."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkSphere

    import springblend
    from springblend import meshio
    center, radius = np.array([1.08, 3.22, 3.44]), 0.4
    text = open(os.path.join(SOURCE_DIR, "docs", "contact.md"), encoding="utf-8").read()
    assert "ball.SetCenter(1.08, 3.22, 3.44); ball.SetRadius(0.4)" in text
    ball = vtk_to_numpy(meshio.read_surface(os.path.join(FINGER, "ball.off")).GetPoints().GetData())
    assert np.allclose(np.linalg.norm(ball - center, axis=1), radius, atol=1e-5)
    blend = springblend.vtkSpringBlendFilter()
    blend.SetSourceData(fingers[0])
    blend.SetTargetData(fingers[1])
    blend.SetAlpha(0.5)
    blend.Update()
    free = vtk_to_numpy(blend.GetSurfaceOutput().GetPoints().GetData())
    assert np.linalg.norm(free - center, axis=1).min() < radius - 0.05  # the free tip goes in
    sphere = vtkSphere()
    sphere.SetCenter(*center)
    sphere.SetRadius(radius)
    blend.SetObstacleFunction(sphere)
    blend.Update()
    assert blend.GetMeshOutput().GetFieldData().GetArray("ContactPoints").GetValue(0) > 0
