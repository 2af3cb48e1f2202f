# SPDX-License-Identifier: BSD-3-Clause
"""Distortion analysis: the spring blend and the linear blend measured side by side.

`analyze()` sweeps Alpha over [0, 1], measures both blends with vtkBlendDistortionFilter (the
metrics of docs/method.md, computed by the same C++ functions as the spring-blend filter's field
data), and writes `distortion.csv`, `distortion.png` (errors over Alpha) and
`distortion-map.png` (both blends at Alpha 0.5 coloured by per-triangle area distortion on one
shared scale), rendered offscreen with matplotlib.
"""
import csv
import os
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

from .SpringBlendFilters import vtkBlendDistortionFilter

# tri_area_bound: the mean triangle area distortion a blend with exactly the interpolated edge
# lengths would have (the same for both methods: the bound of any length-interpolating blend).
COLUMNS = ["alpha", "method", "volume_error", "area_error", "tri_area_mean", "tri_area_max",
           "edge_strain_max", "tri_area_bound", "iterations", "seconds"]


def points_of(data):
    return vtk_to_numpy(data.GetPoints().GetData()).astype(float)


def linear_blend(spring_surface):
    """The linear blend sum_k w_k x_k of the weights `spring_surface` was blended with, as
    vtkPolyData with the source's cells.

    `spring_surface` is vtkSpringBlendFilter's surface output (GetSurfaceOutput()); its point
    data `Displacement` is the position minus the filter's linear blend (docs/method.md,
    section 8), so the linear blend is taken from the filter rather than computed a second way.
    """
    displacement = spring_surface.GetPointData().GetArray("Displacement")
    if displacement is None or spring_surface.GetNumberOfPoints() == 0:
        raise RuntimeError("the spring blend has no Displacement to take the linear blend from")
    coordinates = points_of(spring_surface) - vtk_to_numpy(displacement)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(coordinates), deep=True))
    blend = vtkPolyData()
    blend.SetPoints(points)
    blend.SetPolys(spring_surface.GetPolys())
    return blend


def measure(blend, shapes, weights):
    """The metrics table of vtkBlendDistortionFilter as a dict, and its coloured surface."""
    f = vtkBlendDistortionFilter()
    f.SetBlendData(blend)
    for shape in shapes:
        f.AddReferenceData(shape)
    f.SetWeights(list(weights))
    f.Update()
    table = f.GetMetricsOutput()
    if table.GetNumberOfColumns() == 0:
        raise RuntimeError("the distortion could not be measured")
    values = {table.GetColumnName(c): table.GetValue(0, c).ToDouble()
              for c in range(table.GetNumberOfColumns())}
    surface = vtkPolyData()
    surface.ShallowCopy(f.GetSurfaceOutput())
    return values, surface


def _row(alpha, method, m, iterations, seconds):
    return dict(alpha=f"{alpha:.6g}", method=method, volume_error=f"{m['VolumeError']:.6e}",
                area_error=f"{m['AreaError']:.6e}",
                tri_area_mean=f"{m['TriangleAreaDistortionMean']:.6e}",
                tri_area_max=f"{m['TriangleAreaDistortionMax']:.6e}",
                edge_strain_max=f"{m['EdgeStrainMax']:.6e}",
                tri_area_bound=f"{m['InterpolatedLengthTriangleAreaDistortionMean']:.6e}",
                iterations=iterations,
                seconds=f"{seconds:.4f}")


def _status_line(text):
    sys.stderr.write("\r" + text)
    sys.stderr.flush()


def analyze(blend_filter, shapes, alphas, out_dir, status=None):
    """Sweep `blend_filter` (a configured vtkSpringBlendFilter) over `alphas`; returns the rows.

    The maps show Alpha 0.5, or the one alpha when `alphas` holds one. `status(text)` shows the
    progress line of each step (default: redrawn on stderr)."""
    status = status or _status_line
    os.makedirs(out_dir, exist_ok=True)
    map_alpha = alphas[0] if len(alphas) == 1 else 0.5
    rows, maps = [], {}
    start = time.perf_counter()
    for i, alpha in enumerate(alphas):
        spring, linear, pair = _measure_both(blend_filter, shapes, alpha)
        fd = blend_filter.GetMeshOutput().GetFieldData()
        rows.append(_row(alpha, "spring", spring, int(fd.GetArray("Iterations").GetValue(0)),
                         fd.GetArray("SolveSeconds").GetValue(0)))
        rows.append(_row(alpha, "linear", linear, 0, pair["linear_seconds"]))
        if abs(alpha - map_alpha) < 1e-9:
            maps = pair
        status(f"[{i + 1:3d}/{len(alphas)}] alpha {alpha:6.3f}  volume error: spring "
               f"{100 * spring['VolumeError']:+7.3f} %  linear {100 * linear['VolumeError']:+7.3f} %")
    status(f"{len(alphas)} blends in {time.perf_counter() - start:.2f} s")
    with open(os.path.join(out_dir, "distortion.csv"), "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    plot_errors(rows, os.path.join(out_dir, "distortion.png"))
    if not maps:
        _, _, maps = _measure_both(blend_filter, shapes, map_alpha)
    plot_maps(maps, os.path.join(out_dir, "distortion-map.png"), map_alpha)
    return rows


def _measure_both(blend_filter, shapes, alpha):
    """The spring blend at `alpha` and its linear blend, measured: both metric dicts, and the
    coloured surfaces {"spring", "linear"} (with "linear_seconds")."""
    weights = (1.0 - alpha, alpha)
    blend_filter.SetAlpha(alpha)
    blend_filter.Update()
    if blend_filter.GetMeshOutput().GetNumberOfPoints() == 0:
        raise RuntimeError(f"the spring blend failed at alpha {alpha}")
    spring, spring_map = measure(blend_filter.GetSurfaceOutput(), shapes, weights)
    t0 = time.perf_counter()
    linear_surface = linear_blend(blend_filter.GetSurfaceOutput())
    linear_seconds = time.perf_counter() - t0
    linear, linear_map = measure(linear_surface, shapes, weights)
    return spring, linear, {"spring": spring_map, "linear": linear_map,
                            "linear_seconds": linear_seconds}


def summary(rows):
    """A small terminal table: the largest errors over alpha of each method."""
    lines = [f"{'method':8s} {'max |volume|':>13s} {'max |area|':>11s} {'max tri mean':>13s} "
             f"{'max tri max':>12s} {'max edge':>9s}"]
    for method in ("spring", "linear"):
        r = [x for x in rows if x["method"] == method]
        worst = lambda key: max(abs(float(x[key])) for x in r)  # noqa: E731
        lines.append(f"{method:8s} {100 * worst('volume_error'):12.3f}% {100 * worst('area_error'):10.3f}% "
                     f"{100 * worst('tri_area_mean'):12.3f}% {100 * worst('tri_area_max'):11.2f}% "
                     f"{100 * worst('edge_strain_max'):8.2f}%")
    return "\n".join(lines)


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")  # offscreen: no display needed
    import matplotlib.pyplot as plt
    return plt


def plot_errors(rows, path):
    plt = _pyplot()
    panels = [("volume_error", "|volume error| (%)"), ("area_error", "|area error| (%)"),
              ("tri_area_mean", "mean triangle area distortion (%)"),
              ("edge_strain_max", "largest edge strain (%)")]
    fig, axes = plt.subplots(2, 2, figsize=(9, 6.5), sharex=True)
    for ax, (key, label) in zip(axes.flat, panels):
        for method, style in (("linear", "o--"), ("spring", "s-")):
            r = [x for x in rows if x["method"] == method]
            ax.plot([float(x["alpha"]) for x in r], [100 * abs(float(x[key])) for x in r], style,
                    label=f"{method} blend", markersize=4)
        if key == "tri_area_mean":
            r = [x for x in rows if x["method"] == "spring"]
            ax.plot([float(x["alpha"]) for x in r], [100 * float(x["tri_area_bound"]) for x in r],
                    ":", color="gray", label="interpolated edge lengths")
            ax.legend(fontsize=8)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("Alpha")
    axes[0, 0].legend()
    fig.suptitle("Distortion of the spring blend and the linear blend")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _triangles(surface):
    cells = vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return cells


def view_axes(points):
    """The rows of a rotation that shows `points` (#P by 3) upright: row 0 (horizontal) along
    the principal axis of the largest extent, row 1 (vertical) along the second, row 2 toward
    the viewer (right-handed). Each in-plane axis points the way of the world axis it follows
    most (a model with +Y up stays upright when its height is its second extent)."""
    centered = points - points.mean(axis=0)
    _, _, axes = np.linalg.svd(centered, full_matrices=False)
    extents = np.ptp(centered @ axes.T, axis=0)
    axes = axes[np.argsort(-extents, kind="stable")]
    for row in range(2):
        dominant = int(np.argmax(np.abs(axes[row])))
        if axes[row, dominant] < 0:
            axes[row] = -axes[row]
    axes[2] = np.cross(axes[0], axes[1])
    return axes


def map_figure(maps, alpha=0.5):
    """The figure of plot_maps: both blends, one colour scale, the bar beside the panels."""
    plt = _pyplot()
    from matplotlib.collections import PolyCollection
    spring_points = points_of(maps["spring"])
    center = spring_points.mean(axis=0)
    axes = view_axes(spring_points)
    values = [vtk_to_numpy(maps[m].GetCellData().GetArray("AreaDistortion")) for m in ("spring", "linear")]
    vmax = max(float(np.percentile(np.concatenate(values), 99)), 1e-6)
    # Constrained layout keeps the colour bar beside the panels, clear of the titles.
    fig, panels = plt.subplots(2, 1, figsize=(9, 7.5), layout="constrained")
    collection = None
    for ax, method, value in zip(panels, ("spring", "linear"), values):
        p = (points_of(maps[method]) - center) @ axes.T
        tris = _triangles(maps[method])
        depth = p[tris, 2].mean(axis=1)
        order = np.argsort(depth)  # far to near: the viewer is on +row 2
        polygons = p[tris[order]][:, :, :2]
        collection = PolyCollection(polygons, array=100 * value[order], cmap="viridis",
                                    edgecolors="none")
        collection.set_clim(0, 100 * vmax)
        ax.add_collection(collection)
        ax.autoscale_view()
        ax.set_aspect("equal")
        ax.set_axis_off()
        ax.set_title(f"{method} blend at Alpha {alpha:g}: triangle area distortion mean "
                     f"{100 * value.mean():.2f} %, max {100 * value.max():.1f} %")
    fig.colorbar(collection, ax=list(panels), shrink=0.8, location="right",
                 label="triangle area distortion (%)")
    return fig


def plot_maps(maps, path, alpha=0.5):
    """Both blends side by side, coloured by per-triangle area distortion on one scale."""
    plt = _pyplot()
    fig = map_figure(maps, alpha)
    fig.savefig(path, dpi=110)
    plt.close(fig)
