"""Loads the MeshSeg plugin in pvbatch, opens a cut binary PLY file through
its PLY reader (an error and an empty output, and ParaView goes on), then a
good one; the reader is offered for .ply files beside ParaView's own."""
import os
import struct

from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

plugin = os.environ["MESHSEG_PLUGIN"]
temp = os.environ["MESHSEG_TEMP_DIR"]
LoadPlugin(plugin, remote=False, ns=globals())

# An octahedron, binary little endian, with a vertex property.
points = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
faces = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
          "property float z\nproperty float quality\nelement face %d\nproperty list uchar int vertex_indices\n"
          "end_header\n" % (len(points), len(faces))).encode()
body = b"".join(struct.pack("<4f", *p, i) for i, p in enumerate(points))
body += b"".join(struct.pack("<B3i", 3, *f) for f in faces)
good = os.path.join(temp, "TestPLYReader-good.ply")
cut = os.path.join(temp, "TestPLYReader-cut.ply")
with open(good, "wb") as f:
    f.write(header + body)
with open(cut, "wb") as f:
    f.write(header + body[:-7])

bad_reader = MeshSegPLYReader(FileName=cut)  # noqa: F405
bad_reader.UpdatePipeline()
info = bad_reader.GetDataInformation()
assert info.GetNumberOfPoints() == 0 and info.GetNumberOfCells() == 0, (info.GetNumberOfPoints(), info.GetNumberOfCells())
print("the cut file gave an empty output")

reader = MeshSegPLYReader(FileName=good)  # noqa: F405
reader.UpdatePipeline()
info = reader.GetDataInformation()
assert info.GetNumberOfPoints() == 6 and info.GetNumberOfCells() == 8, (info.GetNumberOfPoints(), info.GetNumberOfCells())
assert reader.PointData["quality"].GetRange() == (0.0, 5.0), reader.PointData["quality"].GetRange()

# Registered for .ply in the reader factory, beside ParaView's PLY reader.
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
possible = factory.GetReaders(good, servermanager.ActiveConnection.Session)
names = [possible.GetString(i) for i in range(possible.GetNumberOfStrings())]
assert "MeshSegPLYReader" in names and "PLYReader" in names, names
print("MeshSeg PLY Reader offered for .ply beside:", [n for n in names if n.endswith("Reader")])
