#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Writes the seed corpus of FuzzSegmentation (corpus/FuzzSegmentation/):
small meshes encoded as FuzzSegmentation.cxx decodes its bytes (see the
comment at the top of that file). Run from any folder; overwrites the files."""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus", "FuzzSegmentation")

EXACT, HEAT, DIJKSTRA = 0, 1, 2  # vtkMeshSegFeaturePoints::GeodesicMethods
PAPER, RAW, QUADS, OTHER_CELLS, SEED_IDS, SAMPLED = 4, 8, 16, 32, 64, 128


def grid(x):
    """Byte of a grid coordinate (multiples of 1/4 in [-2, 1.75])."""
    b = int(round((x + 2.0) * 4))
    assert 0 <= b < 16 and abs(b / 4.0 - 2.0 - x) < 1e-12, x
    return b


def encode(flags, max_seeds, radius_byte, verts, faces, seeds=(), raw_special=None):
    out = bytearray([flags, max_seeds - 1, radius_byte, len(verts), len(faces)])
    for v in verts:
        for x in v:
            if flags & RAW:
                if raw_special is not None and isinstance(x, str):
                    out += bytes([7, raw_special.index(x)])
                else:
                    out += bytes([6]) + struct.pack("<d", x)
            else:
                out.append(grid(x))
    for f in faces:
        if flags & QUADS:
            out.append(1 if len(f) == 4 else 0)
        else:
            assert len(f) == 3
        out += bytes(f)
    if flags & SEED_IDS:
        out.append(len(seeds) - 1)
        out += bytes(s + 1 for s in seeds)
    return bytes(out)


TET_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
OCT_V = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
OCT_F = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
CUBE_V = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]
CUBE_F = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]


def icosahedron():
    t = (1 + math.sqrt(5)) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
         (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
         (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
         (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    return v, f


def elongated():
    """A 3 x 0.5 x 0.5 box, 4 quads long, split into triangles."""
    xs, ys = [-1.5, -0.75, 0, 0.75, 1.5], [-0.25, 0.25]
    verts, faces = [], []
    for z in (-0.25, 0.25):
        for y in ys:
            for x in xs:
                verts.append((x, y, z))
    n = len(xs)
    idx = lambda i, j, k: k * 2 * n + j * n + i
    quads = []
    for i in range(n - 1):
        quads += [(idx(i, 0, 0), idx(i, 1, 0), idx(i + 1, 1, 0), idx(i + 1, 0, 0)),
                  (idx(i, 0, 1), idx(i + 1, 0, 1), idx(i + 1, 1, 1), idx(i, 1, 1)),
                  (idx(i, 0, 0), idx(i + 1, 0, 0), idx(i + 1, 0, 1), idx(i, 0, 1)),
                  (idx(i, 1, 0), idx(i, 1, 1), idx(i + 1, 1, 1), idx(i + 1, 1, 0))]
    quads += [(idx(0, 0, 0), idx(0, 0, 1), idx(0, 1, 1), idx(0, 1, 0)),
              (idx(n - 1, 0, 0), idx(n - 1, 1, 0), idx(n - 1, 1, 1), idx(n - 1, 0, 1))]
    for a, b, c, d in quads:
        faces += [(a, b, c), (a, c, d)]
    return verts, faces


def main():
    os.makedirs(OUT, exist_ok=True)
    ico_v, ico_f = icosahedron()
    box_v, box_f = elongated()
    two_v = TET_V + [(x - 2, y, z) for x, y, z in TET_V]
    two_f = TET_F + [tuple(i + 4 for i in f) for f in TET_F]
    special = ["nan", "inf", "-inf", "1e300", "-1e300", "1e-300", "-0", "0"]
    cases = {
        "tetrahedron_exact": encode(EXACT, 4, 128, TET_V, TET_F),
        "tetrahedron_heat": encode(HEAT, 4, 128, TET_V, TET_F),
        "octahedron_dijkstra": encode(DIJKSTRA, 6, 60, OCT_V, OCT_F),
        "octahedron_paper_sampled": encode(EXACT | PAPER | SAMPLED, 3, 200, OCT_V, OCT_F),
        "cube_quads": encode(HEAT | QUADS, 4, 100, CUBE_V, CUBE_F),
        "two_components": encode(EXACT, 8, 40, two_v, two_f),
        "icosahedron_raw": encode(EXACT | RAW, 5, 90, ico_v, ico_f),
        "box_triangles": encode(HEAT, 8, 30, box_v, box_f),
        "box_seed_ids_cells": encode(DIJKSTRA | SEED_IDS | OTHER_CELLS, 2, 128, box_v, box_f,
                                     seeds=[0, 19]),
        "tetrahedron_nan": encode(EXACT | RAW, 4, 128,
                                  [(0.0, 0.0, 0.0), (1.0, "nan", 0.0), (0.0, 1.0, 0.0),
                                   (0.0, 0.0, "inf")], TET_F, raw_special=special),
        "tetrahedron_bad_ids": encode(EXACT, 4, 128, TET_V, [(0, 2, 1), (0, 241, 3), (0, 240, 2)]),
        "repeated_ids": encode(HEAT, 4, 128, TET_V, [(0, 0, 1), (1, 2, 3), (1, 2, 3)]),
    }
    for name, data in cases.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
