#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Subdivide corresponding shapes once, the same way for every shape, for larger benchmarks.

    bench/subdivide-shapes.py [--sqrt3] SOURCE OUT_SOURCE [TARGET OUT_TARGET ...]

OBJ or OFF in, the same format out (only the points and the faces are read and written). By
default every polygon of n corners becomes n quads through its edge midpoints and its centre.
With --sqrt3 (closed triangle surfaces) every triangle gets a point at its centroid and every
old edge is flipped, so each edge's two triangles become two across the new points: 3 times
the triangles, points + triangles points. The new points move with each shape's surface, so the
outputs still correspond point for point, and nothing is smoothed. The ICT face of
../shared/data (11,248 points) becomes 44,786 points, the production-size open face of
bench/README.md's tenth round; the centaur with --sqrt3 47,300 points, the self-intersecting
shape of the twenty-first round.
"""
import sys


def read(path):
    if path.lower().endswith(".off"):
        return read_off(path)
    if not path.lower().endswith(".obj"):
        sys.exit(f"{path}: OBJ or OFF only")
    points, faces = [], []
    with open(path) as obj:
        for line in obj:
            if line.startswith("v "):
                points.append(tuple(float(x) for x in line.split()[1:4]))
            elif line.startswith("f "):
                faces.append([int(c.split("/")[0]) - 1 for c in line.split()[1:]])
    return points, faces


def read_off(path):
    words = open(path).read().split()
    if words[0] != "OFF":
        sys.exit(f"{path}: not an OFF file")
    count, face_count = int(words[1]), int(words[2])
    at = 4
    points = [tuple(float(x) for x in words[at + 3 * i:at + 3 * i + 3]) for i in range(count)]
    at += 3 * count
    faces = []
    for _ in range(face_count):
        corners = int(words[at])
        faces.append([int(x) for x in words[at + 1:at + 1 + corners]])
        at += 1 + corners
    return points, faces


def write(path, points, faces):
    with open(path, "w") as out:
        if path.lower().endswith(".off"):
            out.write(f"OFF\n{len(points)} {len(faces)} 0\n")
            out.writelines("%.9g %.9g %.9g\n" % p for p in points)
            out.writelines(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces)
        else:
            out.writelines("v %.9g %.9g %.9g\n" % p for p in points)
            out.writelines("f " + " ".join(str(i + 1) for i in f) + "\n" for f in faces)


def sqrt3(points, faces):
    """A point at each triangle's centroid, each old edge flipped between the two new points."""
    if any(len(f) != 3 for f in faces):
        sys.exit("--sqrt3 takes triangles only")
    out = list(points) + [tuple(sum(points[i][c] for i in f) / 3 for c in range(3)) for f in faces]
    side = {}
    for k, f in enumerate(faces):
        for i in range(3):
            side[(f[i], f[(i + 1) % 3])] = len(points) + k
    triangles = []
    for (a, b), here in side.items():
        if a < b:
            if (b, a) not in side:
                sys.exit("--sqrt3 takes closed surfaces only")
            there = side[(b, a)]
            triangles += [(a, there, here), (b, here, there)]
    return out, triangles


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
    centroids = argv[:1] == ["--sqrt3"]
    argv = argv[1:] if centroids else argv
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
        out, new_faces = sqrt3(points, faces) if centroids else subdivide(points, faces, edges)
        write(target, out, new_faces)
        print(f"{target}: {len(out)} points, {len(new_faces)} faces")


if __name__ == "__main__":
    main(sys.argv[1:])
