#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Subdivide corresponding OBJ shapes once, the same way for every shape, for larger benchmarks.

    bench/subdivide-shapes.py SOURCE.obj OUT_SOURCE.obj [TARGET.obj OUT_TARGET.obj ...]

Every polygon of n corners becomes n quads through its edge midpoints and its centre (the new
points move with each shape's surface), so the outputs still correspond point for point. Only
the `v` and `f` lines are read and written. The ICT face of ../shared/data (11,248 points)
becomes 44,786 points: the production-size open face of bench/README.md's tenth round.
"""
import sys


def read(path):
    points, faces = [], []
    with open(path) as obj:
        for line in obj:
            if line.startswith("v "):
                points.append(tuple(float(x) for x in line.split()[1:4]))
            elif line.startswith("f "):
                faces.append([int(c.split("/")[0]) - 1 for c in line.split()[1:]])
    return points, faces


def edge_points(points, faces):
    """The new point of every edge, numbered after the shape's points, in first-seen order."""
    edges = {}
    for face in faces:
        for i, a in enumerate(face):
            edge = tuple(sorted((a, face[(i + 1) % len(face)])))
            edges.setdefault(edge, len(points) + len(edges))
    return edges


def subdivide(points, faces, edges):
    out = list(points) + [None] * len(edges)
    for (a, b), k in edges.items():
        out[k] = tuple((points[a][c] + points[b][c]) / 2 for c in range(3))
    quads = []
    for face in faces:
        centre = len(out)
        out.append(tuple(sum(points[i][c] for i in face) / len(face) for c in range(3)))
        for i, a in enumerate(face):
            before = edges[tuple(sorted((face[i - 1], a)))]
            after = edges[tuple(sorted((a, face[(i + 1) % len(face)])))]
            quads.append((a, after, centre, before))
    return out, quads


def main(argv):
    if len(argv) < 2 or len(argv) % 2:
        sys.exit(__doc__)
    edges = None
    source_faces = None
    for source, target in zip(argv[0::2], argv[1::2]):
        points, faces = read(source)
        if source_faces is None:
            source_faces, edges = faces, edge_points(points, faces)
        elif faces != source_faces:
            sys.exit(f"{source}: its faces are not the first shape's")
        out, quads = subdivide(points, faces, edges)
        with open(target, "w") as obj:
            obj.writelines("v %.9g %.9g %.9g\n" % p for p in out)
            obj.writelines("f %d %d %d %d\n" % tuple(i + 1 for i in q) for q in quads)
        print(f"{target}: {len(out)} points, {len(quads)} quads")


if __name__ == "__main__":
    main(sys.argv[1:])
