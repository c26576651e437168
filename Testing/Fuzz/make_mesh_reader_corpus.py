#!/usr/bin/env python3
"""Writes the seed corpus of FuzzMeshReader (corpus/FuzzMeshReader/) and its
regression inputs (regressions/FuzzMeshReader/). An input is one byte that
chooses the extension (its value modulo 6 indexes off ply obj stl vtp vtk, as
FuzzMeshReader.cxx decodes it) followed by the file. The corpus holds a
valid tetrahedron in every format (both encodings where a format has two;
.vtp also appended, raw or base64, and zlib-compressed; legacy .vtk also in
version 5.1 and with attributes and metadata) and a few broken files; the
regressions written here are the two PLY files that crashed VTK's
vtkPLYReader, the tool's PLY reader before vtkMeshSegPLYReader, and .vtp and
legacy .vtk files for which VTK 9.2's readers crashed, hung, or allocated
for an announced size the file does not hold (the other files there are the
target's own findings, copied in as found and left alone here). The files are committed; rerun after a change:

  python3 Testing/Fuzz/make_mesh_reader_corpus.py
"""
import base64
import os
import struct
import zlib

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


def vtp(connectivity, offsets, binary=False, points=4):
    def array(kind, name, components, values, fmt):
        attributes = 'type="%s"%s NumberOfComponents="%d"' % (kind, ' Name="%s"' % name if name else "", components)
        if not binary:
            return '<DataArray %s format="ascii">%s</DataArray>\n' % (attributes, numbers(values))
        raw = struct.pack("<%d%s" % (len(values), fmt), *values)
        return '<DataArray %s format="binary">%s</DataArray>\n' % (
            attributes, base64.b64encode(struct.pack("<I", len(raw)) + raw).decode())
    return ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian" '
            'header_type="UInt32">\n<PolyData>\n<Piece NumberOfPoints="%d" NumberOfPolys="%d">\n<Points>\n'
            % (points, len(offsets))
            + array("Float32", None, 3, [c for p in POINTS for c in p], "f")
            + "</Points>\n<Polys>\n" + array("Int32", "connectivity", 1, connectivity, "i")
            + array("Int32", "offsets", 1, offsets, "i")
            + "</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n").encode()


def vtp_appended(encoding, compressed=False, points_header=None):
    """The tetrahedron with its arrays in the appended data (encoding "raw" or
    "base64"), zlib-compressed or not, as vtkXMLPolyDataWriter writes it; for
    compressed data, points_header replaces words of the Points array's
    compression header (0: block count, 1: block size, 2: last block's size)."""
    arrays = [("Float32", None, 3, [c for p in POINTS for c in p], "f"),
              ("Int32", "connectivity", 1, connectivity, "i"), ("Int32", "offsets", 1, [3, 6, 9, 12], "i")]
    elements, blob = [], b""
    for kind, name, components, values, fmt in arrays:
        raw = struct.pack("<%d%s" % (len(values), fmt), *values)
        if compressed:
            words = [1, 32768, len(raw), 0]
            body = zlib.compress(raw)
            words[3] = len(body)
            for index, value in (points_header or {}).items() if name is None else ():
                words[index] = value
            header = struct.pack("<4I", *words)
            data = base64.b64encode(header) + base64.b64encode(body) if encoding == "base64" else header + body
        else:
            data = struct.pack("<I", len(raw)) + raw
            data = base64.b64encode(data) if encoding == "base64" else data
        elements.append('<DataArray type="%s"%s NumberOfComponents="%d" format="appended" offset="%d"/>\n'
                        % (kind, ' Name="%s"' % name if name else "", components, len(blob)))
        blob += data
    return ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian" '
            'header_type="UInt32"%s>\n<PolyData>\n<Piece NumberOfPoints="4" NumberOfPolys="4">\n<Points>\n'
            % (' compressor="vtkZLibDataCompressor"' if compressed else "")
            + elements[0] + "</Points>\n<Polys>\n" + elements[1] + elements[2]
            + '</Polys>\n</Piece>\n</PolyData>\n<AppendedData encoding="%s">\n_' % encoding).encode() + blob + (
            b"\n</AppendedData>\n</VTKFile>\n")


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


def legacy_attributes():
    """The ascii tetrahedron with dataset field data, point scalars and a
    lookup table, vectors with metadata, and cell colour scalars."""
    return legacy() + ("CELL_DATA 4\nCOLOR_SCALARS rgb 3\n" + "1 0 0\n" * 4
                       + "POINT_DATA 4\nSCALARS t float 1\nLOOKUP_TABLE lut\n0 1 2 3\nLOOKUP_TABLE lut 2\n"
                       "0 0 0 1 1 1 1 1\nVECTORS v double\n" + "1 0 0\n" * 4
                       + "\nMETADATA\nCOMPONENT_NAMES\nvx\nvy\nvz\nINFORMATION 2\n"
                       "NAME L2_NORM_RANGE LOCATION vtkDataArray\nDATA 2 1 1\n"
                       "NAME UNITS_LABEL LOCATION vtkDataArray\nDATA m\n\n"
                       "FIELD FieldData 2\nnames 1 4 string\nfirst\nsecond%20name\nthird\n\nflags 1 4 bit\n0 1 1 0\n").encode()


def legacy_51_binary():
    """The binary tetrahedron in file version 5.1 (offsets and connectivity)."""
    offsets = [0, 3, 6, 9, 12]
    return (b"# vtk DataFile Version 5.1\ntetrahedron\nBINARY\nDATASET POLYDATA\nPOINTS 4 float\n"
            + struct.pack(">12f", *(c for p in POINTS for c in p))
            + b"\nPOLYGONS 5 12\nOFFSETS vtktypeint64\n" + struct.pack(">5q", *offsets)
            + b"\nCONNECTIVITY vtktypeint64\n" + struct.pack(">12q", *connectivity) + b"\n")


def legacy_broken(body, binary=False):
    head = "# vtk DataFile Version 3.0\nt\n%s\nDATASET POLYDATA\n" % ("BINARY" if binary else "ASCII")
    return head.encode() + body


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
    "tetra_vtp_appended_raw": ("vtp", vtp_appended("raw")),
    "tetra_vtp_appended_raw_zlib": ("vtp", vtp_appended("raw", compressed=True)),
    "tetra_vtp_appended_base64_zlib": ("vtp", vtp_appended("base64", compressed=True)),
    "tetra_vtk_ascii": ("vtk", legacy()),
    "tetra_vtk_binary": ("vtk", legacy(binary=True)),
    "tetra_vtk_attributes_ascii": ("vtk", legacy_attributes()),
    "tetra_vtk_51_binary": ("vtk", legacy_51_binary()),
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
# VTK 9.2: a block size of 0 divides by zero (SIGFPE); a block count past the
# file's end, or blocks announcing more than their bytes can expand to, and
# counts past the data are allocated unchecked. Legacy: sizes past the end
# of the file are allocated unchecked; blanks after an array loop forever; a
# dataset field it cannot read is deleted (SIGSEGV).
POINTS_TEXT = b"POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n"
POLYGON_TEXT = b"POLYGONS 1 4\n3 0 1 2\n"
regressions = {
    "vtk_points_count_past_end_of_file": ("vtk", legacy_broken(b"POINTS 400000000 float\n0 0 0\n")),
    "vtk_binary_polygons_size_past_end_of_file": ("vtk", legacy_broken(
        b"POINTS 4 float\n" + struct.pack(">12f", *(c for p in POINTS for c in p)) + b"\nPOLYGONS 1 800000000\n"
        + struct.pack(">4i", 3, 0, 1, 2) + b"\n", binary=True)),
    "vtk_field_components_past_end_of_file": ("vtk", legacy_broken(
        POINTS_TEXT + POLYGON_TEXT + b"POINT_DATA 4\nFIELD f 1\na 100000000 4 float\n1 2 3 4\n")),
    "vtk_lookup_table_size_past_end_of_file": ("vtk", legacy_broken(
        POINTS_TEXT + POLYGON_TEXT + b"POINT_DATA 4\nSCALARS s float\nLOOKUP_TABLE t\n1 2 3 4\n"
        b"LOOKUP_TABLE t 1000000000\n1 1 1 1\n")),
    "vtk_information_length_past_end_of_file": ("vtk", legacy_broken(
        POINTS_TEXT + POLYGON_TEXT + b"POINT_DATA 4\nVECTORS v float\n1 2 3 4 5 6 7 8 9 10 11 12\nMETADATA\n"
        b"INFORMATION 1\nNAME L2_NORM_RANGE LOCATION vtkDataArray\nDATA 2000000000 1 2\n\n")),
    "vtk_blanks_after_points_hang": ("vtk", legacy_broken(
        b"POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1" + b" " * 300 + b"\n" + POLYGON_TEXT)),
    "vtk_dataset_field_unread_crash": ("vtk", legacy_broken(b"FIELD f 1\na 1 1 no_such_type\n1\n" + POINTS_TEXT
                                                           + POLYGON_TEXT)),
    "vtp_zlib_block_size_zero": ("vtp", vtp_appended("raw", True, {1: 0})),
    "vtp_zlib_block_count_past_end_of_file": ("vtp", vtp_appended("raw", True, {0: 0x3fffffff})),
    "vtp_zlib_block_size_past_expansion": ("vtp", vtp_appended("raw", True, {1: 0x7fffffff, 2: 0})),
    "vtp_number_of_points_past_data": ("vtp", vtp(connectivity, [3, 6, 9, 12], points=1000000000)),
}
for name, (ext, data) in sorted({**valid, **broken}.items()):
    write(CORPUS, name, ext, data)
for name, (ext, data) in sorted(regressions.items()):
    write(REGRESSIONS, name, ext, data)
for name in ("vtkplyreader_crash_cut_in_vertices.ply", "vtkplyreader_crash_face_index_past_vertices.ply"):
    with open(os.path.join(FUZZ, "regressions", "FuzzPLYReader", name), "rb") as f:
        write(REGRESSIONS, os.path.splitext(name)[0], "ply", f.read())
# The target's .vtp finding with its cut Points data made whole, so that its
# offsets are what is refused.
with open(os.path.join(REGRESSIONS, "vtp_offsets_unchecked_connectivity_size"), "rb") as f:
    found = f.read()
whole_points = base64.b64encode(struct.pack("<I", 48) + struct.pack("<12f", *(c for p in POINTS for c in p)))
with open(os.path.join(REGRESSIONS, "vtp_offsets_unchecked_connectivity_size_whole_points"), "wb") as f:
    f.write(found.replace(b"MAAAAPw=", whole_points))
