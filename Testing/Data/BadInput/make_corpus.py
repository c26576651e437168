#!/usr/bin/env python3
"""Writes the corpus of bad and awkward meshes of Testing/Data/BadInput.

Each case is an OFF file plus an entry in cases.json saying what the reader,
the filters and `meshseg segment` must do with it: "ok" (a result that
covers every face) or "error" with a piece of the message that names the
problem. The files are committed; rerun this script after changing it:

  python3 Testing/Data/BadInput/make_corpus.py
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def fmt(x):
    if isinstance(x, float) and math.isnan(x):
        return "nan"
    if isinstance(x, float) and math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return repr(float(x))


def off(points, faces, header="OFF"):
    lines = [header, "%d %d 0" % (len(points), len(faces))]
    lines += [" ".join(fmt(c) for c in p) for p in points]
    lines += [" ".join(str(i) for i in [len(f)] + list(f)) for f in faces]
    return "\n".join(lines) + "\n"


def uv_sphere(r=1.0, nu=12, nv=8, centre=(0.0, 0.0, 0.0)):
    """A closed sphere of triangles: poles plus (nv - 1) rings of nu points."""
    cx, cy, cz = centre
    pts = [(cx, cy, cz + r)]
    for j in range(1, nv):
        t = math.pi * j / nv
        for i in range(nu):
            p = 2 * math.pi * i / nu
            pts.append((cx + r * math.sin(t) * math.cos(p), cy + r * math.sin(t) * math.sin(p),
                        cz + r * math.cos(t)))
    pts.append((cx, cy, cz - r))
    south = len(pts) - 1

    def ring(j, i):
        return 1 + (j - 1) * nu + (i % nu)

    faces = [(0, ring(1, i), ring(1, i + 1)) for i in range(nu)]
    for j in range(1, nv - 1):
        for i in range(nu):
            a, b = ring(j, i), ring(j, i + 1)
            c, d = ring(j + 1, i), ring(j + 1, i + 1)
            faces += [(a, c, d), (a, d, b)]
    faces += [(ring(nv - 1, i), south, ring(nv - 1, i + 1)) for i in range(nu)]
    return pts, faces


def shift(faces, k):
    return [tuple(i + k for i in f) for f in faces]


def cone(apex, base_z, r=0.5, n=10):
    """A closed cone (apex, rim of n points at height base_z, base centre)."""
    ax, ay, az = apex
    pts = [apex] + [(ax + r * math.cos(2 * math.pi * i / n), ay + r * math.sin(2 * math.pi * i / n),
                     base_z) for i in range(n)] + [(ax, ay, base_z)]
    centre = n + 1
    up = base_z < az
    faces = []
    for i in range(n):
        a, b = 1 + i, 1 + (i + 1) % n
        faces.append((0, a, b) if up else (0, b, a))
        faces.append((centre, b, a) if up else (centre, a, b))
    return pts, faces


def grid(n=6, size=1.0):
    pts = [(size * i / n, size * j / n, 0.0) for j in range(n + 1) for i in range(n + 1)]
    faces = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            faces += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    return pts, faces


def main():
    cases = {}
    files = {}

    def add(name, text, reader, filters=None, message=None, note="", raw=None):
        """reader/filters: "ok" or "error"; message: part of the error
        (the reader's when it refuses the file, else the filters'). raw: part
        of the filters' error when the file's data is given to them without
        the reader (as a vtkPolyData made by the test)."""
        files[name + ".off"] = text
        cases[name] = {"file": name + ".off", "reader": reader,
                       "filters": filters if filters is not None else reader,
                       "message": message, "note": note, "raw_message": raw}

    sp, sf = uv_sphere()
    # Files the reader must refuse.
    add("empty", "", "error", message="empty", note="empty file")
    add("header_only", "OFF\n", "error", message="counts", note="header, no counts")
    full = off(sp, sf)
    cut = full[: len(full) // 2]
    add("truncated", cut[: cut.rindex("\n") + 1], "error", message="truncated",
        note="the second half of the vertex lines and the faces missing")
    add("truncated_mid_line", cut, "error", message="3 expected", note="cut in the middle of a line")
    add("counts_too_large", "OFF\n2000000000 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "error",
        message="too large", note="counts far above the data (must not allocate them)")
    add("index_out_of_range", off(sp, sf[:-1] + [(0, 1, len(sp) + 5)]), "error", message="out of range",
        raw="out of range",
        note="a face uses vertex #V + 5")
    add("negative_index", off(sp, sf[:-1] + [(0, -1, 2)]), "error", message="out of range",
        raw="out of range")
    nan_pts = list(sp)
    nan_pts[3] = (float("nan"), 0.0, 0.0)
    add("nan_coordinates", off(nan_pts, sf), "error", message="non-finite",
        raw="NaN or infinite")
    inf_pts = list(sp)
    inf_pts[4] = (0.0, float("inf"), 0.0)
    add("inf_coordinates", off(inf_pts, sf), "error", message="non-finite",
        raw="NaN or infinite")
    add("lines_only", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n2 1 2\n", "error",
        message="a face needs at least 3", note="OFF faces of two vertices (lines)",
        raw="no triangles")

    add("vertices_only", "OFF\n3 3 0\n0 0 0\n1 0 0\n0 1 0\n1 0\n1 1\n1 2\n", "error",
        message="a face needs at least 3", note="OFF faces of one vertex (vertex cells)",
        raw="no triangles")

    # Files the reader reads, that the filters must refuse.
    add("point_cloud", off(sp, []), "ok", "error", message="no triangles", note="vertices, no faces")
    add("all_same_point", off([(1.0, 2.0, 3.0)] * 6, [(0, 1, 2), (2, 3, 4), (3, 4, 5), (0, 2, 5)]),
        "ok", "error", message="degenerate", note="every vertex at the same place")

    # Files that must give a result covering every face.
    add("one_triangle", off([(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 1, 2)]), "ok")
    gp, gf = grid()
    # Zero-area (collinear, repeated-vertex) faces and needles: a flat grid
    # with a sliver row of needle triangles 1e-6 high.
    needle_pts = list(gp) + [(0.5, 1.0 + 1e-6, 0.0), (0.25, 1.0, 0.0)]
    n = len(gp)
    top = [(6 * 7 + i) for i in range(7)]  # the grid's top row, x = 0 .. 1
    needle_faces = list(gf) + [(top[0], top[6], n)]           # a needle (height 1e-6)
    needle_faces += [(top[0], top[3], top[6])]                # collinear: zero area
    needle_faces += [(top[1], top[1], top[2])]                # uses a vertex twice
    needle_faces += [(top[0], n + 1, top[2])]                 # collinear, n + 1 on the top edge
    add("zero_area_and_needles", off(needle_pts, needle_faces), "ok")
    # Duplicated vertices: a triangle soup of the sphere (STL-like).
    soup_pts, soup_faces = [], []
    for f in sf:
        soup_faces.append(tuple(len(soup_pts) + k for k in range(3)))
        soup_pts += [sp[i] for i in f]
    add("duplicated_vertices", off(soup_pts, soup_faces), "ok", note="every face has its own vertices")
    add("sphere", off(sp, sf), "ok", note="the clean mesh the soup and the flipped sphere come from")
    add("duplicated_faces", off(sp, sf + [sf[5], tuple(reversed(sf[9])), sf[0]]), "ok",
        note="faces 5, 9 (reversed) and 0 repeated at the end")
    # A non-manifold edge: three quads (as triangles) sharing the edge x = 0.
    fin_pts = [(0, 0, 0), (0, 0, 1)]
    fin_faces = []
    for k in range(3):
        a = 2 * math.pi * k / 3
        fin_pts += [(math.cos(a), math.sin(a), 0), (math.cos(a), math.sin(a), 1)]
        p, q = 2 + 2 * k, 3 + 2 * k
        fin_faces += [(0, p, q), (0, q, 1)]
    far = len(sp)
    add("stray_degenerate_faces", off(list(sp) + [(5.0, 0, 0), (6.0, 0, 0), (7.0, 0, 0)],
                                      sf + [(far, far + 1, far + 2), (far + 1, far + 1, far)]), "ok",
        note="the sphere and, away from it, a collinear face and a face using a point twice")
    add("nonmanifold_edge", off(fin_pts, fin_faces), "ok", note="three fins share one edge")
    # A non-manifold vertex: two cones touching at their apex.
    c1p, c1f = cone((0, 0, 0), 1.0)
    c2p, c2f = cone((0, 0, 0), -1.0)
    pts = c1p + c2p[1:]
    remap = [0] + list(range(len(c1p), len(c1p) + len(c2p) - 1))
    faces = c1f + [tuple(remap[i] for i in f) for f in c2f]
    add("nonmanifold_vertex", off(pts, faces), "ok", note="two cones touching at a tip")
    flipped = [tuple(reversed(f)) if i % 3 == 0 else f for i, f in enumerate(sf)]
    add("inconsistent_orientation", off(sp, flipped), "ok", note="every third face of the sphere reversed")
    holes = [f for i, f in enumerate(sf) if i not in (20, 21, 50, 51, 52)]
    add("open_boundary", off(sp, holes), "ok", note="the sphere with two holes")
    # Several components: two spheres, a lone triangle and isolated vertices.
    s2p, s2f = uv_sphere(0.5, centre=(3.0, 0.0, 0.0))
    pts = list(sp) + list(s2p) + [(0, 5, 0), (1, 5, 0), (0, 6, 0)] + [(9, 9, 9), (-9, 9, 9)]
    faces = list(sf) + shift(s2f, len(sp)) + [(len(sp) + len(s2p), len(sp) + len(s2p) + 1,
                                                 len(sp) + len(s2p) + 2)]
    add("components", off(pts, faces), "ok", note="two spheres, a lone triangle, two isolated vertices")
    # Quads and polygons: a cube of quads with one face split into a pentagon
    # and a triangle, plus a hexagonal cap on a prism.
    cube = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1),
            (0.5, 0, 1)]
    quads = [(0, 3, 2, 1), (0, 1, 5, 8, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7), (4, 8, 5, 6, 7)]
    add("quads_and_polygons", off(cube, quads), "ok", note="quads and pentagons")

    os.makedirs(HERE, exist_ok=True)
    for name, text in files.items():
        with open(os.path.join(HERE, name), "w") as f:
            f.write(text)
    with open(os.path.join(HERE, "cases.json"), "w") as f:
        json.dump(cases, f, indent=1, sort_keys=True)
        f.write("\n")
    print("wrote %d cases to %s" % (len(cases), HERE))


if __name__ == "__main__":
    main()
