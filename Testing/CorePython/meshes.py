# SPDX-License-Identifier: BSD-3-Clause
"""Meshes for the tests of meshseg_core, made with numpy alone: an OFF
reader (triangles), a subdivided icosahedron on a sphere and a flat grid."""
import numpy


def read_off(path):
    """(points, faces) of a triangle OFF file (comments and blank lines allowed)."""
    with open(path) as off:
        words = [line.split("#", 1)[0].split() for line in off]
    words = [w for w in words if w]
    if words[0][0] != "OFF":
        raise ValueError("%s: not an OFF file" % path)
    header = words[0][1:] or words[1]
    start = 1 if words[0][1:] else 2
    n, m = int(header[0]), int(header[1])
    points = numpy.array([[float(x) for x in w[:3]] for w in words[start:start + n]])
    rows = words[start + n:start + n + m]
    if any(int(w[0]) != 3 for w in rows):
        raise ValueError("%s: not a triangle mesh" % path)
    faces = numpy.array([[int(x) for x in w[1:4]] for w in rows], dtype=numpy.int64)
    return points, faces


def icosphere(subdivisions, radius=1.0):
    """A sphere of `radius`: an icosahedron split `subdivisions` times, outward faces."""
    t = (1.0 + 5.0 ** 0.5) / 2.0
    points = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
              [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]]
    faces = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2],
             [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11],
             [6, 2, 10], [8, 6, 7], [9, 8, 1]]
    points = [numpy.array(p, dtype=float) / numpy.linalg.norm(p) for p in points]
    for _ in range(subdivisions):
        middle = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                p = points[a] + points[b]
                points.append(p / numpy.linalg.norm(p))
                middle[key] = len(points) - 1
            return middle[key]

        split = []
        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            split += [[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]
        faces = split
    return radius * numpy.array(points), numpy.array(faces, dtype=numpy.int64)


def grid(n, size=1.0):
    """A flat n-by-n square grid of side `size` in the plane z = 0, two triangles per cell."""
    xs = numpy.linspace(0.0, size, n + 1)
    x, y = numpy.meshgrid(xs, xs, indexing="ij")
    points = numpy.column_stack([x.ravel(), y.ravel(), numpy.zeros(x.size)])
    faces = []
    for i in range(n):
        for j in range(n):
            a, b, c, d = i * (n + 1) + j, (i + 1) * (n + 1) + j, (i + 1) * (n + 1) + j + 1, i * (n + 1) + j + 1
            faces += [[a, b, c], [a, c, d]]
    return points, numpy.array(faces, dtype=numpy.int64)
