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


def test_the_map_looks_at_the_side_the_distorted_triangles_face():
    # A shallow box (a mask) spread over x and y; the viewer goes where `facing` points, on
    # either side, and the shape stays upright.
    rng = np.random.default_rng(5)
    points = rng.uniform(-0.5, 0.5, size=(3000, 3)) * [6, 3, 1]
    for toward in (-1.0, 1.0):
        axes = analysis.view_axes(points, facing=[0.1, 0.2, toward])
        assert np.linalg.det(axes) > 0 and np.allclose(axes @ axes.T, np.eye(3), atol=1e-9)
        assert axes[2] @ [0, 0, toward] > 0.99
        assert axes[1] @ [0, 1, 0] > 0.99
    # Two triangles facing +z, one distorted: it decides; left-out (NaN) ones count nothing.
    tri_points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 1, 1], [1, 0, 1.0]])
    triangles = np.array([[0, 1, 2], [3, 4, 5]])  # +z and -z facing
    assert analysis.distorted_facing(tri_points, triangles, np.array([0.5, np.nan]))[2] > 0
    assert analysis.distorted_facing(tri_points, triangles, np.array([0.0, 0.3]))[2] < 0


def test_a_head_stands_upright():
    # Taller (y) than wide (x) by 1.3, shallow in z: y stays vertical instead of lying across.
    rng = np.random.default_rng(7)
    points = rng.uniform(-0.5, 0.5, size=(3000, 3)) * [2.5, 3.25, 1]
    axes = analysis.view_axes(points)
    assert axes[1] @ [0, 1, 0] > 0.99 and abs(axes[0] @ [1, 0, 0]) > 0.99


def test_the_colour_scale_is_logarithmic_and_says_so():
    values = np.concatenate([np.full(990, 1e-4), np.linspace(0.01, 0.5, 10), [np.nan]])
    norm, label = analysis.colour_scale(values)
    assert "log scale" in label and "percentile" in label
    assert norm(0.01) < norm(1.0) < norm(10.0)  # a decade apart is a step apart
    assert norm.vmax / norm.vmin <= 1000 + 1e-9


def test_arap_reproduces_the_shapes_and_keeps_a_turn_rigid(fingers):
    from springblend import peers
    source, target = (analysis.points_of(f) for f in fingers)
    triangles = peers.fan_triangles(fingers[0])
    scale = np.ptp(source, axis=0).max()
    assert np.abs(peers.arap_blend([source, target], triangles, (1.0, 0.0)) - source).max() \
        < 1e-9 * scale
    at_target = peers.arap_blend([source, target], triangles, (0.0, 1.0))
    assert np.abs(at_target - target).max() < 1e-6 * scale
    # The source turned by 90 degrees about z: halfway is the source turned by 45 degrees,
    # where the linear blend shrinks it by cos 45.
    def turn(degrees):
        c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
        return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    turned = source @ turn(90).T
    half = peers.arap_blend([source, turned], triangles, (0.5, 0.5))
    expected = source @ turn(45).T
    expected += half.mean(axis=0) - expected.mean(axis=0)
    assert np.abs(half - expected).max() < 1e-6 * scale


def test_analyze_peers_sets_the_spring_blend_beside_arap(finger_paths, env, tmp_path):
    """At weight 1.3 (extrapolating) the spring blend keeps the surface free of crossings where
    ARAP and the linear blend cross it, stays below linear on every figure, and leaves out the
    triangle whose reference area is negative there instead of reporting thousands of %."""
    result = subprocess.run(["/usr/bin/python3", "-m", "springblend", "analyze", *finger_paths,
                             "--alpha", "1.3", "--peers", "-o", str(tmp_path)], env=env,
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    rows = {r["method"]: r for r in csv.DictReader(open(tmp_path / "distortion.csv"))}
    assert set(rows) == {"spring", "linear", "arap"}
    spring, linear, arap = rows["spring"], rows["linear"], rows["arap"]
    assert int(spring["self_intersecting"]) == 0
    assert int(arap["self_intersecting"]) > 0 and int(linear["self_intersecting"]) > 0
    for key in ("volume_error", "tri_area_mean", "tri_area_max"):
        assert abs(float(spring[key])) < abs(float(linear[key])), key
    assert int(spring["tri_left_out"]) >= 1 and spring["tri_left_out"] == linear["tri_left_out"]
    assert float(spring["tri_area_max"]) < 10  # 119 % (643 % without the area term), not 2036 %
    assert "| ARAP interpolation |" in result.stdout and "| spring blend |" in result.stdout
    assert "left out" in result.stdout
