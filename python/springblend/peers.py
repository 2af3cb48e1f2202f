# SPDX-License-Identifier: BSD-3-Clause
"""A peer to compare the spring blend against: as-rigid-as-possible interpolation.

What a user could run instead of SpringBlend in a tenth of a second: the interpolation of
per-triangle deformation gradients (Alexa, Cohen-Or and Levin 2000; Xu, Zhang, Wang and Bao,
"Poisson shape interpolation", 2005). Per triangle, the deformation gradient J_k from the
source to shape k (the triangle's two edges and its scaled normal, so that J_k is 3 x 3) is
split by its polar decomposition J_k = R_k S_k; the blend's gradient at weights w is

    J(w) = exp(sum_k w_k log R_k) (sum_k w_k S_k)        (the source's R_0 = S_0 = I)

and the blended surface is the least-squares fit of those gradients, one sparse Poisson solve
(the cotangent Laplacian of the source) per coordinate, placed with the linear blend's
area-weighted centroid on each connected part. It keeps rotations (no collapse, unlike the
linear blend) but knows no volume, no contact and no self-intersection.

`springblend analyze --peers` measures it with the same metrics as the spring blend; the method
is SpringBlend's own implementation for that comparison, not a product feature.
"""
import numpy as np


def fan_triangles(surface):
    """The polygons of a vtkPolyData as triangles (fans from each polygon's first corner, as
    the metrics split them), #T by 3."""
    from . import meshio
    return meshio.fan_triangles(*meshio.polygons(surface))


def _frames(points, triangles):
    """Per triangle the 3 x 3 frame [e1, e2, n / sqrt|n|] (columns) and its area."""
    a, b, c = (points[triangles[:, i]] for i in range(3))
    e1, e2 = b - a, c - a
    normal = np.cross(e1, e2)
    length = np.linalg.norm(normal, axis=1)
    scaled = normal / np.sqrt(np.maximum(length, 1e-300))[:, None]
    return np.stack([e1, e2, scaled], axis=2), 0.5 * length


def _polar(gradients):
    """Rotations R and symmetric stretches S with J = R S (det R = +1), per 3 x 3 matrix."""
    u, sigma, vt = np.linalg.svd(gradients)
    flip = np.linalg.det(u @ vt) < 0
    u[flip, :, 2] *= -1
    sigma[flip, 2] *= -1
    rotations = u @ vt
    stretches = np.einsum("fji,fj,fjk->fik", vt, sigma, vt)
    return rotations, stretches


def _gradient_operator(points, triangles):
    """The sparse 3T x N gradient of piecewise-linear functions on the triangles, and the
    triangle areas."""
    from scipy.sparse import csr_matrix
    a, b, c = (points[triangles[:, i]] for i in range(3))
    normal = np.cross(b - a, c - a)
    double_area = np.linalg.norm(normal, axis=1)
    unit = normal / np.maximum(double_area, 1e-300)[:, None]
    rows, cols, values = [], [], []
    corners = (a, b, c)
    for i in range(3):
        opposite = corners[(i + 2) % 3] - corners[(i + 1) % 3]
        grad = np.cross(unit, opposite) / np.maximum(double_area, 1e-300)[:, None]
        for d in range(3):
            rows.append(3 * np.arange(len(triangles)) + d)
            cols.append(triangles[:, i])
            values.append(grad[:, d])
    n = len(points)
    g = csr_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))),
                   shape=(3 * len(triangles), n))
    return g, 0.5 * double_area


def arap_blend(shapes, triangles, weights):
    """The as-rigid-as-possible interpolation of `shapes` (a list of #P by 3 arrays, the source
    first, all with `triangles`) at `weights` (one per shape, source first)."""
    from scipy.sparse import diags
    from scipy.sparse.csgraph import connected_components
    from scipy.sparse.linalg import splu
    from scipy.spatial.transform import Rotation
    source = np.asarray(shapes[0], float)
    frames, _ = _frames(source, triangles)
    inverse = np.linalg.inv(frames)
    log_rotation = np.zeros((len(triangles), 3))
    stretch = weights[0] * np.broadcast_to(np.eye(3), (len(triangles), 3, 3)).copy()
    for shape, w in zip(shapes[1:], weights[1:]):
        target_frames, _ = _frames(np.asarray(shape, float), triangles)
        rotations, stretches = _polar(target_frames @ inverse)
        log_rotation += w * Rotation.from_matrix(rotations).as_rotvec()
        stretch += w * stretches
    gradients = Rotation.from_rotvec(log_rotation).as_matrix() @ stretch
    g, areas = _gradient_operator(source, triangles)
    mass = diags(np.repeat(areas, 3))
    laplacian = (g.T @ mass @ g).tocsc()
    # Row d of a triangle's J is the gradient of coordinate d: G's row 3 f + e holds component
    # e of a gradient, so column d of the right-hand side is J[f, d, e] over (f, e).
    rhs = g.T @ mass @ np.transpose(gradients, (0, 2, 1)).reshape(-1, 3)
    linear = sum(w * np.asarray(s, float) for s, w in zip(shapes, weights))
    used = np.unique(triangles)
    adjacency = g.T @ g
    _, part = connected_components(adjacency, directed=False)
    pinned = np.array([used[part[used] == p][0] for p in np.unique(part[used])])
    free = np.setdiff1d(used, pinned)
    x = linear.copy()
    system = laplacian[free][:, free]
    coupling = laplacian[free][:, pinned]
    x[free] = splu(system).solve(rhs[free] - coupling @ linear[pinned])
    # Each part where the linear blend has it (area-weighted centroids).
    point_area = np.zeros(len(source))
    for i in range(3):
        np.add.at(point_area, triangles[:, i], areas / 3)
    for p in np.unique(part[used]):
        members = used[part[used] == p]
        weight = point_area[members] / point_area[members].sum()
        x[members] += weight @ linear[members] - weight @ x[members]
    return x
