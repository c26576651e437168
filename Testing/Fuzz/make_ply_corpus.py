#!/usr/bin/env python3
"""Writes the seed corpus of FuzzPLYReader (corpus/FuzzPLYReader/): small
valid PLY files in every format, value type and element kind the reader
takes, and broken ones. The files are committed; rerun after a change:

  python3 Testing/Fuzz/make_ply_corpus.py
"""
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "FuzzPLYReader")
PACK = {"char": "b", "uchar": "B", "short": "h", "ushort": "H", "int": "i", "uint": "I", "float": "f",
        "double": "d", "int8": "b", "uint8": "B", "int16": "h", "uint16": "H", "int32": "i", "uint32": "I",
        "float32": "f", "float64": "d"}
POINTS = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def ply(fmt, vertex_props, face_props, vertex_rows, face_rows, extra_elements=""):
    """vertex_props/face_props: [(type or (count, type), name)]; rows of values
    (lists as Python lists)."""
    def header_lines(props):
        return "".join("property list %s %s %s\n" % (t[0], t[1], n) if isinstance(t, tuple)
                       else "property %s %s\n" % (t, n) for t, n in props)
    text = "ply\nformat %s 1.0\nelement vertex %d\n%s" % (fmt, len(vertex_rows), header_lines(vertex_props))
    if face_props:
        text += "element %s %d\n%s" % (face_props[0], len(face_rows), header_lines(face_props[1]))
    text += extra_elements + "end_header\n"
    out = text.encode()
    order = "<" if fmt == "binary_little_endian" else ">"
    for props, rows in ((vertex_props, vertex_rows), (face_props[1] if face_props else [], face_rows)):
        for row in rows:
            for (t, _), v in zip(props, row):
                if fmt == "ascii":
                    out += (" ".join(str(x) for x in [len(v)] + list(v)) if isinstance(t, tuple) else str(v)).encode() + b" "
                elif isinstance(t, tuple):
                    out += struct.pack(order + PACK[t[0]], len(v)) + struct.pack(order + PACK[t[1]] * len(v), *v)
                else:
                    out += struct.pack(order + PACK[t], v)
            if fmt == "ascii":
                out += b"\n"
    return out


def tetra(fmt, coord="float", count="uchar", index="int", extra="float"):
    vprops = [(coord, "x"), (coord, "y"), (coord, "z"), (extra, "quality")]
    fprops = ("face", [((count, index), "vertex_indices"), (extra, "label")])
    return ply(fmt, vprops, fprops, [p + (i,) for i, p in enumerate(POINTS)],
               [(list(f), k) for k, f in enumerate(FACES)])


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


os.makedirs(HERE, exist_ok=True)
for fmt, short in (("ascii", "ascii"), ("binary_little_endian", "le"), ("binary_big_endian", "be")):
    write("tetra_%s.ply" % short, tetra(fmt))
    write("tetra_%s_double_uint.ply" % short, tetra(fmt, "double", "uint", "uint", "uchar"))
    write("tetra_%s_int16_short_list.ply" % short, tetra(fmt, "int16", "ushort", "int32", "int8"))
colour = [("float", "x"), ("float", "y"), ("float", "z"), ("float", "nx"), ("float", "ny"), ("float", "nz"),
          ("uchar", "red"), ("uchar", "green"), ("uchar", "blue"), ("uchar", "alpha")]
write("colours_normals_le.ply", ply("binary_little_endian", colour,
                                    ("face", [(("uchar", "int"), "vertex_indices")]),
                                    [p + (0, 0, 1, 255, 0, 0, 255) for p in POINTS], [(list(f),) for f in FACES]))
strip = [0, 1, 2, 3, -1, 3, 3, 0, 1]
write("strips_ascii.ply", ply("ascii", [("double", "x"), ("double", "y"), ("double", "z")],
                              ("tristrips", [(("int", "int"), "vertex_indices")]), POINTS, [(strip,)]))
write("strips_be.ply", ply("binary_big_endian", [("float", "x"), ("float", "y"), ("float", "z")],
                           ("tristrips", [(("uint", "int"), "vertex_indices")]), POINTS, [(strip,)]))
write("edges_skipped.ply", ply("ascii", [("float", "x"), ("float", "y"), ("float", "z")],
                               ("face", [(("uchar", "int"), "vertex_index")]), POINTS, [(list(f),) for f in FACES],
                               "element edge 0\nproperty int vertex1\nproperty int vertex2\n"))
write("point_cloud.ply", ply("ascii", [("float", "x"), ("float", "y"), ("float", "z")], None, POINTS, []))
good = tetra("binary_little_endian")
write("broken_truncated.ply", good[:-9])
write("broken_index.ply", good.replace(struct.pack("<B3i", 3, 1, 2, 3), struct.pack("<B3i", 3, 1, 2, 40012)))
write("broken_negative.ply", good.replace(struct.pack("<B3i", 3, 1, 2, 3), struct.pack("<B3i", 3, 1, -2, 3)))
write("broken_nan.ply", tetra("ascii").replace(b"\n1 0 0", b"\nnan 0 0"))
write("broken_huge_count.ply", good.replace(b"element face 4", b"element face 4000000000"))
write("broken_header.ply", good.replace(b"format binary_little_endian", b"format binary_little_endia"))
write("broken_no_end_header.ply", good.split(b"end_header")[0])
