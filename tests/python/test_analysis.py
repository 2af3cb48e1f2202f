# SPDX-License-Identifier: BSD-3-Clause
"""Distortion analysis: vtkBlendDistortionFilter from Python and `springblend analyze`."""
import csv
import subprocess

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import springblend
from springblend import analysis


def signed_volume(points, triangles):
    """Independent of the C++ metric: the divergence theorem with numpy."""
    a, b, c = (points[triangles[:, i]] for i in range(3))
    return np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0


def test_linear_blend_volume_error_agrees_with_an_independent_computation(fingers):
    spring = springblend.vtkSpringBlendFilter()
    spring.SetSourceData(fingers[0])
    spring.SetTargetData(fingers[1])
    spring.SetAlpha(0.5)
    spring.Update()
    blend = analysis.linear_blend(spring.GetSurfaceOutput())
    f = springblend.vtkBlendDistortionFilter()
    f.SetBlendData(blend)
    for shape in fingers:
        f.AddReferenceData(shape)
    f.SetAlpha(0.5)
    f.Update()
    measured = f.GetMetricsOutput().GetValueByName(0, "VolumeError").ToDouble()
    triangles = vtk_to_numpy(fingers[0].GetPolys().GetConnectivityArray()).reshape(-1, 3)
    p0, p1 = (analysis.points_of(s) for s in fingers)
    expected = signed_volume(0.5 * (p0 + p1), triangles) / (
        0.5 * signed_volume(p0, triangles) + 0.5 * signed_volume(p1, triangles)) - 1.0
    assert abs(measured - expected) < 1e-6
    assert expected < -0.05  # the linear blend of the bending finger loses volume
    # The spring filter measured the same linear blend for its own field data.
    linear = spring.GetSurfaceOutput().GetFieldData().GetArray("LinearVolumeError").GetValue(0)
    assert abs(measured - linear) < 1e-12


def test_analyze_writes_csv_plot_and_map(finger_paths, env, tmp_path):
    result = subprocess.run(["/usr/bin/python3", "-m", "springblend", "analyze", *finger_paths,
                             "--steps", "4", "-o", str(tmp_path)], env=env, capture_output=True,
                            text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    rows = list(csv.DictReader(open(tmp_path / "distortion.csv")))
    assert list(rows[0].keys()) == analysis.COLUMNS
    assert {r["method"] for r in rows} == {"spring", "linear"}
    assert len(rows) == 10
    worst = {m: max(abs(float(r["volume_error"])) for r in rows if r["method"] == m)
             for m in ("spring", "linear")}
    assert worst["spring"] < worst["linear"] / 5
    for name in ("distortion.png", "distortion-map.png"):
        data = (tmp_path / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000
    assert "max |volume|" in result.stdout
