#!/usr/bin/env python3
"""Writes the seed corpus of FuzzMeshReader (corpus/FuzzMeshReader/) and its
regression inputs (regressions/FuzzMeshReader/). An input is one byte that
chooses the extension (its value modulo 6 indexes off ply obj stl vtp vtk, as
FuzzMeshReader.cxx decodes it) followed by the file. The corpus holds a
valid tetrahedron in every format (both encodings where a format has two)
and a few broken files; the regressions are the two PLY files that crashed
VTK's vtkPLYReader, the tool's PLY reader before vtkMeshSegPLYReader (the
other files there are the target's own findings, copied in as found and
left alone here). The files are committed; rerun after a change:

  python3 Testing/Fuzz/make_mesh_reader_corpus.py
"""
import base64
import os
import struct

FUZZ = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(FUZZ, "corpus", "FuzzMeshReader")
REGRESSIONS = os.path.join(FUZZ, "regressions", "FuzzMeshReader")
EXTENSIONS = ["off", "ply", "obj", "stl", "vtp", "vtk"]
POINTS = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def numbers(values):
    return " ".join(str(v) for v in values)


def off(faces=FACES):
    return ("OFF\n%d %d 0\n" % (len(POINTS), len(faces)) + "".join(numbers(p) + "\n" for p in POINTS)
            + "".join("3 " + numbers(f) + "\n" for f in faces)).encode()


def ply_ascii():
    return ("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
            + "".join(numbers(p) + "\n" for p in POINTS) + "".join("3 " + numbers(f) + "\n" for f in FACES)).encode()


def ply_binary():
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
              "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n").encode()
    return (header + b"".join(struct.pack("<3f", *p) for p in POINTS)
            + b"".join(struct.pack("<B3i", 3, *f) for f in FACES))


def ply_cloud():
    return ("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
            "end_header\n0 0 0\n1 1 1\n").encode()


def obj(faces=FACES):
    return ("".join("v " + numbers(p) + "\n" for p in POINTS)
            + "".join("f " + numbers(i + 1 for i in f) + "\n" for f in faces)).encode()


def normal(f):
    a, b, c = (POINTS[i] for i in f)
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def stl_ascii(corner=None):
    text = "solid tetrahedron\n"
    for f in FACES:
        text += "facet normal %s\nouter loop\n" % numbers(normal(f))
        for i in f:
            text += "vertex %s\n" % (corner if corner and i == 1 else numbers(POINTS[i]))
        text += "endloop\nendfacet\n"
    return (text + "endsolid tetrahedron\n").encode()


def stl_binary():
    out = b"tetrahedron".ljust(80, b" ") + struct.pack("<I", len(FACES))
    for f in FACES:
        out += struct.pack("<3f", *normal(f))
        out += b"".join(struct.pack("<3f", *POINTS[i]) for i in f) + struct.pack("<H", 0)
    return out


def vtp(connectivity, offsets, binary=False):
    def array(kind, name, components, values, fmt):
        attributes = 'type="%s"%s NumberOfComponents="%d"' % (kind, ' Name="%s"' % name if name else "", components)
        if not binary:
            return '<DataArray %s format="ascii">%s</DataArray>\n' % (attributes, numbers(values))
        raw = struct.pack("<%d%s" % (len(values), fmt), *values)
        return '<DataArray %s format="binary">%s</DataArray>\n' % (
            attributes, base64.b64encode(struct.pack("<I", len(raw)) + raw).decode())
    return ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian" '
            'header_type="UInt32">\n<PolyData>\n<Piece NumberOfPoints="4" NumberOfPolys="%d">\n<Points>\n'
            % len(offsets)
            + array("Float32", None, 3, [c for p in POINTS for c in p], "f")
            + "</Points>\n<Polys>\n" + array("Int32", "connectivity", 1, connectivity, "i")
            + array("Int32", "offsets", 1, offsets, "i")
            + "</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n").encode()


def legacy(faces=FACES, binary=False):
    head = "# vtk DataFile Version 3.0\ntetrahedron\n%s\nDATASET POLYDATA\nPOINTS 4 float\n" % (
        "BINARY" if binary else "ASCII")
    polygons = "POLYGONS %d %d\n" % (len(faces), 4 * len(faces))
    if not binary:
        return (head + numbers(c for p in POINTS for c in p) + "\n" + polygons
                + "".join("3 " + numbers(f) + "\n" for f in faces)).encode()
    # Legacy binary data is big endian.
    return (head.encode() + struct.pack(">12f", *(c for p in POINTS for c in p)) + b"\n" + polygons.encode()
            + b"".join(struct.pack(">4i", 3, *f) for f in faces) + b"\n")


def write(folder, name, ext, data):
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(bytes([EXTENSIONS.index(ext)]) + data)


connectivity = [i for f in FACES for i in f]
valid = {
    "tetra_off": ("off", off()),
    "tetra_ply_ascii": ("ply", ply_ascii()),
    "tetra_ply_binary_le": ("ply", ply_binary()),
    "tetra_obj": ("obj", obj()),
    "tetra_stl_ascii": ("stl", stl_ascii()),
    "tetra_stl_binary": ("stl", stl_binary()),
    "tetra_vtp_ascii": ("vtp", vtp(connectivity, [3, 6, 9, 12])),
    "tetra_vtp_binary": ("vtp", vtp(connectivity, [3, 6, 9, 12], binary=True)),
    "tetra_vtk_ascii": ("vtk", legacy()),
    "tetra_vtk_binary": ("vtk", legacy(binary=True)),
}
broken = {
    "broken_off_index": ("off", off(FACES[:3] + [(1, 2, 9)])),
    "broken_ply_no_faces": ("ply", ply_cloud()),
    "broken_obj_index": ("obj", obj(FACES[:3] + [(1, 2, 9)])),
    "broken_stl_nan": ("stl", stl_ascii(corner="1 nan 0")),
    "broken_vtp_offsets": ("vtp", vtp(connectivity, [3, 6, 9, 40])),
    "broken_vtk_index": ("vtk", legacy(FACES[:3] + [(1, 2, 7)])),
    "broken_vtk_not_polydata": ("vtk", b"# vtk DataFile Version 3.0\nimage\nASCII\nDATASET STRUCTURED_POINTS\n"
                                       b"DIMENSIONS 2 1 1\nSPACING 1 1 1\nORIGIN 0 0 0\n"),
}
for name, (ext, data) in sorted({**valid, **broken}.items()):
    write(CORPUS, name, ext, data)
for name in ("vtkplyreader_crash_cut_in_vertices.ply", "vtkplyreader_crash_face_index_past_vertices.ply"):
    with open(os.path.join(FUZZ, "regressions", "FuzzPLYReader", name), "rb") as f:
        write(REGRESSIONS, os.path.splitext(name)[0], "ply", f.read())
