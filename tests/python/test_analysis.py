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


def rotation(seed):
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))


def test_map_view_puts_the_largest_extent_across_and_keeps_the_shape_upright():
    # A box 6 long (x), 3 high (y), 1 deep (z), with a bump on top (+y) to tell up from down.
    rng = np.random.default_rng(3)
    box = rng.uniform(-0.5, 0.5, size=(4000, 3)) * [6, 3, 1]
    bump = rng.uniform(-0.5, 0.5, size=(400, 3)) * [1, 0.4, 1] + [2.0, 1.7, 0]
    points = np.vstack([box, bump])
    axes = analysis.view_axes(points)
    assert np.allclose(axes @ axes.T, np.eye(3), atol=1e-9)
    assert np.linalg.det(axes) > 0  # right-handed: the viewer looks from +row 2
    extents = np.ptp((points - points.mean(axis=0)) @ axes.T, axis=0)
    assert extents[0] > extents[1] > extents[2]
    assert abs(axes[0] @ [1, 0, 0]) > 0.99 and axes[1] @ [0, 1, 0] > 0.99  # +y stays up
    # Whatever the rotation of the shape's world, its up stays up relative to that world.
    for seed in range(5):
        r = rotation(seed)
        turned = analysis.view_axes(points @ r.T)
        assert abs(turned[0] @ r[:, 0]) > 0.99 and abs(turned[1] @ r[:, 1]) > 0.99


def test_map_colour_bar_is_clear_of_the_titles(fingers):
    spring = springblend.vtkSpringBlendFilter()
    spring.SetSourceData(fingers[0])
    spring.SetTargetData(fingers[1])
    spring.SetAlpha(0.0)  # the source itself: no solve
    spring.Update()
    _, _, maps = analysis._measure_both(spring, list(fingers), 0.0)
    fig = analysis.map_figure(maps, 0.0)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    bar = next(ax for ax in fig.axes if ax.get_label() == "<colorbar>")
    bar_box = bar.get_tightbbox(renderer)
    titles = [ax.title for ax in fig.axes if ax is not bar and ax.get_title()]
    assert len(titles) == 2
    for title in titles:
        box = title.get_window_extent(renderer)
        overlap = min(box.x1, bar_box.x1) - max(box.x0, bar_box.x0) > 0 and \
            min(box.y1, bar_box.y1) - max(box.y0, bar_box.y0) > 0
        assert not overlap, (title.get_text(), box, bar_box)
        assert box.x0 >= 0 and box.x1 <= fig.bbox.x1  # inside the figure
    import matplotlib.pyplot as plt
    plt.close(fig)
