"""meshseg.read_mesh and read_polydata (vtkMeshSegMeshReader): PLY through
vtkMeshSegPLYReader (faces, strips, properties), and every format checked by
vtkMeshSegValidateMesh: a bad file raises RuntimeError naming the problem, a
missing one FileNotFoundError, an unknown extension ValueError."""
import os
import struct
import tempfile

import meshseg
import numpy

tmp = tempfile.mkdtemp(dir=os.environ.get("MESHSEG_TEMP_DIR"))
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


def raises(path, message):
    try:
        meshseg.read_mesh(path)
    except RuntimeError as e:
        return message in str(e), str(e)
    return False, "no error"


def write(name, data):
    path = os.path.join(tmp, name)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())
    return path


check(hasattr(meshseg, "vtkMeshSegPLYReader") and hasattr(meshseg, "vtkMeshSegValidateMesh"),
      "the package exposes vtkMeshSegPLYReader and vtkMeshSegValidateMesh")

header = ("ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
          "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
          "element tristrips 1\nproperty list uchar int vertex_indices\nend_header\n").encode()
points = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)]
body = b"".join(struct.pack(">3f3B", *p, 10, 20, 30) for p in points) + struct.pack(">B4i", 4, 0, 1, 2, 3)
strips = write("strips.ply", header + body)
p, f = meshseg.read_mesh(strips)
check(p.shape == (4, 3) and f.tolist() == [[0, 1, 2], [2, 1, 3]], "a big-endian strip becomes two triangles: %s" % f.tolist())
mesh = meshseg.read_polydata(strips)
rgb = mesh.GetPointData().GetArray("RGB")
check(rgb is not None and rgb.GetTuple3(3) == (10.0, 20.0, 30.0), "vertex colours are the RGB array")

ok, message = raises(write("cut.ply", header + body[:-5]), "tristrips 0: the data ends inside this record")
check(ok, "a cut PLY raises: " + message)
bad_index = header + body[:-4] + struct.pack(">i", 9)
ok, message = raises(write("index.ply", bad_index), "tristrips 0: vertex index 9 is outside 0..3")
check(ok, "an index out of range raises: " + message)

legacy = ("# vtk DataFile Version 3.0\nbad\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
          "POLYGONS 1 4\n3 0 1 %d\n")
p, f = meshseg.read_mesh(write("good.vtk", legacy % 2))
check(f.tolist() == [[0, 1, 2]], "a good legacy file reads")
ok, message = raises(write("index.vtk", legacy % 7), "polygon 0: point id 7 is outside 0..2")
check(ok, "a legacy file with an id out of range raises: " + message)
# (VTK's OBJ reader reads "nan" as 0; its STL reader keeps it.)
stl = write("nan.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 nan 0\nvertex 0 1 0\n"
            "endloop\nendfacet\nendsolid x\n")
ok, message = raises(stl, "point 1: coordinate y is nan, not a finite number")
check(ok, "an STL file with a NaN coordinate raises: " + message)

check(hasattr(meshseg, "vtkMeshSegMeshReader"), "the package exposes vtkMeshSegMeshReader")
p, f = meshseg.read_mesh(write("UPPER.OFF", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"))
check(f.tolist() == [[0, 1, 2]], "an upper-case extension reads")


def raised(path):
    """The exception read_mesh raises on `path` (None if it reads)."""
    try:
        meshseg.read_mesh(path)
    except Exception as e:
        return e
    return None


e = raised(os.path.join(tmp, "missing.off"))
check(isinstance(e, FileNotFoundError), "a missing file raises FileNotFoundError: %r" % e)
e = raised(write("mesh.xyz", "OFF\n"))
check(isinstance(e, ValueError) and "unknown mesh format '.xyz'" in str(e), "an unknown extension raises ValueError: %r" % e)
e = raised(write("image.vtk", "# vtk DataFile Version 3.0\nimage\nASCII\nDATASET STRUCTURED_POINTS\n"
                 "DIMENSIONS 2 1 1\nSPACING 1 1 1\nORIGIN 0 0 0\n"))
check(isinstance(e, RuntimeError) and "not polydata" in str(e), "a legacy file of no polydata raises: %r" % e)
e = raised(write("cloud.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                 "property float z\nend_header\n0 0 0\n"))
check(isinstance(e, RuntimeError) and "has no faces: its elements are vertex (1)" in str(e),
      "a PLY file without faces raises, naming its elements: %r" % e)

if failures:
    raise SystemExit("%d check(s) failed" % len(failures))
