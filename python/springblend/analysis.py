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
from .meshio import points_of

# tri_area_bound: the mean triangle area distortion a blend with exactly the interpolated edge
# lengths would have (the same for both methods: the bound of any length-interpolating blend).
# tri_left_out: triangles left out of tri_area_mean and tri_area_max, their reference area not
# being positive (extrapolating weights; docs/method.md, section 9).
# self_intersecting: triangles that cross another one. Methods: spring, linear and, with
# peers, arap (springblend.peers).
COLUMNS = ["alpha", "method", "volume_error", "area_error", "tri_area_mean", "tri_area_max",
           "tri_left_out", "edge_strain_max", "tri_area_bound", "self_intersecting",
           "iterations", "seconds"]


def surface_with(points, cells_of):
    """vtkPolyData with `points` (#P by 3) and the polygons of `cells_of`."""
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=True))
    surface = vtkPolyData()
    surface.SetPoints(vtk_points)
    surface.SetPolys(cells_of.GetPolys())
    return surface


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
    return surface_with(points_of(spring_surface) - vtk_to_numpy(displacement), spring_surface)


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
                tri_left_out=int(m["TrianglesLeftOut"]),
                edge_strain_max=f"{m['EdgeStrainMax']:.6e}",
                tri_area_bound=f"{m['InterpolatedLengthTriangleAreaDistortionMean']:.6e}",
                self_intersecting=int(m["SelfIntersectingTriangles"]),
                iterations=iterations,
                seconds=f"{seconds:.4f}")


def _status_line(text):
    sys.stderr.write("\r" + text)
    sys.stderr.flush()


def map_alpha_of(alphas):
    """The alpha the maps (and the peers' table) show: 0.5, or the one alpha."""
    return alphas[0] if len(alphas) == 1 else 0.5


def analyze(blend_filter, shapes, alphas, out_dir, status=None, peers=False):
    """Sweep `blend_filter` (a configured vtkSpringBlendFilter) over `alphas`; returns the rows.

    The maps show Alpha 0.5, or the one alpha when `alphas` holds one. `status(text)` shows the
    progress line of each step (default: redrawn on stderr). With `peers`, the
    as-rigid-as-possible interpolation (springblend.peers) is measured too (method "arap")."""
    status = status or _status_line
    os.makedirs(out_dir, exist_ok=True)
    map_alpha = map_alpha_of(alphas)
    rows, maps = [], {}
    if peers:
        from . import peers as peer_methods
        shape_points = [points_of(s) for s in shapes]
        triangles = peer_methods.fan_triangles(shapes[0])
    start = time.perf_counter()
    for i, alpha in enumerate(alphas):
        spring, linear, pair = _measure_both(blend_filter, shapes, alpha)
        fd = blend_filter.GetMeshOutput().GetFieldData()
        rows.append(_row(alpha, "spring", spring, int(fd.GetArray("Iterations").GetValue(0)),
                         fd.GetArray("SolveSeconds").GetValue(0)))
        rows.append(_row(alpha, "linear", linear, 0, pair["linear_seconds"]))
        if peers:
            t0 = time.perf_counter()
            arap = peer_methods.arap_blend(shape_points, triangles, (1.0 - alpha, alpha))
            seconds = time.perf_counter() - t0
            measured, _ = measure(surface_with(arap, shapes[0]), shapes, (1.0 - alpha, alpha))
            rows.append(_row(alpha, "arap", measured, 0, seconds))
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
    for method in ("spring", "linear", "arap"):
        r = [x for x in rows if x["method"] == method]
        if not r:
            continue
        worst = lambda key: max(abs(float(x[key])) for x in r)  # noqa: E731
        lines.append(f"{method:8s} {100 * worst('volume_error'):12.3f}% {100 * worst('area_error'):10.3f}% "
                     f"{100 * worst('tri_area_mean'):12.3f}% {100 * worst('tri_area_max'):11.2f}% "
                     f"{100 * worst('edge_strain_max'):8.2f}%")
    left_out = max(int(x["tri_left_out"]) for x in rows)
    if left_out:
        lines.append(f"({left_out} triangles left out of the triangle figures where their "
                     "reference area is not positive: extrapolating weights)")
    return "\n".join(lines)


PEER_NAMES = {"linear": "linear blend", "arap": "ARAP interpolation",
              "spring": "spring blend"}


def peer_table(rows, alpha):
    """The methods side by side at `alpha`, as a Markdown table: volume error, mean and worst
    triangle area distortion, triangles that cross another one, seconds."""
    lines = [f"| at alpha {alpha:g} | volume error | mean triangle area distortion | worst "
             "triangle | self-intersecting triangles | seconds |", "|---|---|---|---|---|---|"]
    for method in ("linear", "arap", "spring"):
        row = next((x for x in rows if x["method"] == method
                    and abs(float(x["alpha"]) - alpha) < 1e-9), None)
        if row is None:
            continue
        lines.append(f"| {PEER_NAMES[method]} | {100 * float(row['volume_error']):+.3f} % | "
                     f"{100 * float(row['tri_area_mean']):.3f} % | "
                     f"{100 * float(row['tri_area_max']):.2f} % | {row['self_intersecting']} | "
                     f"{float(row['seconds']):.3f} |")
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

    def curve(r, key):
        """(alpha, |value| in %) off the shapes themselves: at alpha 0 and 1 a blend is its
        shape, and what is left there is rounding, which a log scale would stretch over decades."""
        points = [(float(x["alpha"]), 100 * abs(float(x[key]))) for x in r]
        return zip(*[(a, v) for a, v in points if min(abs(a), abs(a - 1.0)) > 1e-9 and v > 0]
                   or [(float("nan"), float("nan"))])
    for ax, (key, label) in zip(axes.flat, panels):
        for method, style in (("linear", "o--"), ("arap", "^-."), ("spring", "s-")):
            r = [x for x in rows if x["method"] == method]
            if not r:
                continue
            ax.plot(*curve(r, key), style, label=PEER_NAMES[method], markersize=4)
        if key == "tri_area_mean":
            r = [x for x in rows if x["method"] == "spring"]
            ax.plot(*curve(r, "tri_area_bound"), ":", color="gray",
                    label="interpolated edge lengths")
            ax.legend(fontsize=8)
        # Logarithmic: the blends differ by orders of magnitude.
        ax.set_yscale("log")
        ax.set_ylabel(label + ", log scale")
        ax.grid(True, which="both", alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("Alpha")
    axes[0, 0].legend()
    fig.suptitle("Distortion of the spring blend and its peers" if any(
        x["method"] == "arap" for x in rows) else
        "Distortion of the spring blend and the linear blend")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _triangles(surface):
    cells = vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return cells


def view_axes(points, facing=None):
    """The rows of a rotation that shows `points` (#P by 3) upright: row 0 (horizontal) along
    the principal axis of the largest extent, row 1 (vertical) along the second, row 2 toward
    the viewer (right-handed). Each in-plane axis points the way of the world axis it follows
    most (a model with +Y up stays upright when its height is its second extent); a shape whose
    largest extent is within 30 degrees of world +Y and at most 1.6 times its second (a head,
    a standing figure) stands upright instead of lying on its side. With `facing` (a vector),
    the viewer is on the side it points to: the map shows where its distorted triangles face
    (a face from the front where its expression moves it, not the back of its head)."""
    centered = points - points.mean(axis=0)
    _, _, axes = np.linalg.svd(centered, full_matrices=False)
    extents = np.ptp(centered @ axes.T, axis=0)
    order = np.argsort(-extents, kind="stable")
    axes, extents = axes[order], extents[order]
    if abs(axes[0, 1]) > np.cos(np.radians(30)) and extents[0] <= 1.6 * extents[1]:
        axes[[0, 1]] = axes[[1, 0]]
    for row in range(2):
        dominant = int(np.argmax(np.abs(axes[row])))
        if axes[row, dominant] < 0:
            axes[row] = -axes[row]
    axes[2] = np.cross(axes[0], axes[1])
    if facing is not None and np.dot(facing, axes[2]) < 0:
        axes[0], axes[2] = -axes[0], -axes[2]  # turned about the vertical: still upright
    return axes


def distorted_facing(points, triangles, distortion):
    """Where the distorted triangles face: the sum of their area-weighted normals, each
    weighted by its distortion (left-out triangles count nothing)."""
    a, b, c = (points[triangles[:, i]] for i in range(3))
    normals = np.cross(b - a, c - a)  # area-weighted
    return np.nan_to_num(distortion) @ normals


def colour_scale(values):
    """A logarithmic colour scale (in %) that separates the distortions: from the 2nd to the
    99.5th percentile of the finite values (at most 1000 to 1 wide), and its bar label."""
    from matplotlib.colors import LogNorm
    finite = 100 * values[np.isfinite(values)]
    positive = finite[finite > 0]
    high = max(float(np.percentile(positive, 99.5)) if len(positive) else 1.0, 1e-6)
    low = max(float(np.percentile(positive, 2)) if len(positive) else high / 1000, high / 1000)
    label = (f"triangle area distortion (%), log scale, clipped to {low:.2g}-{high:.2g} "
             "(2nd-99.5th percentile)")
    return LogNorm(vmin=low, vmax=max(high, low * 10), clip=True), label


def map_figure(maps, alpha=0.5):
    """The figure of plot_maps: both blends, one colour scale, the bar beside the panels."""
    plt = _pyplot()
    from matplotlib.collections import PolyCollection
    spring_points = points_of(maps["spring"])
    center = spring_points.mean(axis=0)
    triangles = _triangles(maps["spring"])
    values = [vtk_to_numpy(maps[m].GetCellData().GetArray("AreaDistortion")) for m in ("spring", "linear")]
    axes = view_axes(spring_points, distorted_facing(spring_points, triangles,
                                                     values[0] + values[1]))
    extent = np.ptp((spring_points - center) @ axes[:2].T, axis=0)
    tall = extent[1] > extent[0]  # panels side by side for a tall shape, stacked for a long one
    norm, label = colour_scale(np.concatenate(values))
    colours = plt.get_cmap("viridis").copy()
    colours.set_bad("lightgray")  # triangles left out: no reference area (extrapolation)
    # Constrained layout keeps the colour bar beside the panels, clear of the titles.
    fig, panels = plt.subplots(1, 2, figsize=(11, 6.5), layout="constrained") if tall else \
        plt.subplots(2, 1, figsize=(9, 7.5), layout="constrained")
    collection = None
    for ax, method, value in zip(panels, ("spring", "linear"), values):
        p = (points_of(maps[method]) - center) @ axes.T
        tris = _triangles(maps[method])
        depth = p[tris, 2].mean(axis=1)
        order = np.argsort(depth)  # far to near: the viewer is on +row 2
        polygons = p[tris[order]][:, :, :2]
        collection = PolyCollection(polygons, array=np.ma.masked_invalid(100 * value[order]),
                                    cmap=colours, norm=norm, edgecolors="none")
        ax.add_collection(collection)
        ax.autoscale_view()
        ax.set_aspect("equal")
        ax.set_axis_off()
        left_out = int(np.count_nonzero(~np.isfinite(value)))
        title = (f"{method} blend at Alpha {alpha:g}\ntriangle area distortion mean "
                 f"{100 * np.nanmean(value):.2f} %, max {100 * np.nanmax(value):.1f} %")
        if left_out:
            title += f"\n({left_out} left out, grey: no reference area)"
        ax.set_title(title)
    fig.colorbar(collection, ax=list(panels), shrink=0.8, location="right", label=label)
    return fig


def plot_maps(maps, path, alpha=0.5):
    """Both blends side by side, coloured by per-triangle area distortion on one scale."""
    plt = _pyplot()
    fig = map_figure(maps, alpha)
    fig.savefig(path, dpi=110)
    plt.close(fig)
