# SPDX-License-Identifier: BSD-3-Clause
"""The examples a user copies really run."""
import os
import subprocess

from conftest import BINARY_DIR, FINGER, SOURCE_DIR


def test_python_pipeline_example(env, tmp_path):
    out = tmp_path / "blend.vtu"
    result = subprocess.run(
        ["/usr/bin/python3", os.path.join(SOURCE_DIR, "examples", "python", "blend_pipeline.py"),
         str(out)], env=env, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert "converged: True" in result.stdout
    assert out.stat().st_size > 0


def test_cpp_pipeline_example(tmp_path):
    out = tmp_path / "blend.vtu"
    result = subprocess.run(
        [os.path.join(BINARY_DIR, "bin", "springblend_example_pipeline"),
         os.path.join(FINGER, "finger0.ply"), os.path.join(FINGER, "finger1.ply"), str(out)],
        capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert "converged: 1" in result.stdout
    assert out.stat().st_size > 0
