"""The MeshSeg plugin in client-server mode (pvpython client, pvserver on loopback).

Run by RunWithServer.py, which starts the server (MESHSEG_SERVER_RANKS
processes under MPI) and gives its port in MESHSEG_SERVER_PORT. The plugin is
loaded on both sides, the OFF reader and Point Guided Segmentation run on the
server, and the labels fetched to the client must equal those of the same
filter run here in the client (the `meshseg` Python package). With several
server processes the mesh is first spread over them (D3 + Extract Surface).
"""
import os

import numpy as np
from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy

import meshseg

port = int(os.environ["MESHSEG_SERVER_PORT"])
ranks = int(os.environ.get("MESHSEG_SERVER_RANKS", "1"))
plugin = os.environ["MESHSEG_PLUGIN"]
mesh = os.path.join(os.environ["MESHSEG_DATA_DIR"], "animal.off")

Connect("localhost", port, timeout=30)  # noqa: F405
assert sm.ActiveConnection is not None and sm.ActiveConnection.IsRemote(), "not connected"
servers = sm.ActiveConnection.GetNumberOfDataPartitions()
assert servers == ranks, (servers, ranks)
print("connected to pvserver on port %d (%d process(es))" % (port, servers))

LoadPlugin(plugin, remote=True, ns=globals())  # noqa: F405
LoadPlugin(plugin, remote=False, ns=globals())  # noqa: F405
plugins = sm.vtkSMProxyManager.GetProxyManager().GetPluginManager()
for side, info in (("server", plugins.GetRemoteInformation(sm.ActiveConnection.Session)), ("client", plugins.GetLocalInformation())):
    found = [i for i in range(info.GetNumberOfPlugins()) if info.GetPluginName(i) == "MeshSeg"]
    assert found, "MeshSeg is not listed on the %s" % side
    i = found[0]
    assert info.GetPluginLoaded(i), "MeshSeg is not loaded on the %s" % side
    assert info.GetRequiredOnServer(i) and info.GetRequiredOnClient(i), \
        "MeshSeg should be marked as required on both sides"
print("plugin loaded on the server and the client, required on both")

reader = MeshSegOFFReader(FileName=mesh)  # noqa: F405
reader.UpdatePipeline()
cells = reader.GetDataInformation().GetNumberOfCells()
assert cells == 6000, cells  # read once, also with several server processes
source = reader
if ranks > 1:
    source = ExtractSurface(Input=D3(Input=GenerateGlobalIds(Input=reader)))  # noqa: F405
    owners = vtk_to_numpy(sm.Fetch(ProcessIdScalars(Input=source)).GetPointData().GetArray("ProcessId"))  # noqa: F405
    counts = np.bincount(owners, minlength=ranks)
    assert len(counts) == ranks and counts.min() > 0, counts
    print("mesh spread over the server processes: %s points" % counts.tolist())
result = sm.Fetch(PointGuidedSegmentation(Input=source))  # noqa: F405
labels = vtk_to_numpy(result.GetCellData().GetArray("SegmentId"))

local_reader = meshseg.vtkMeshSegOFFReader()
local_reader.SetFileName(mesh)
local = meshseg.vtkMeshSegPointGuidedSegmentation()
local.SetInputConnection(local_reader.GetOutputPort())
local.Update()
expected = vtk_to_numpy(local.GetOutput().GetCellData().GetArray("SegmentId"))
if ranks > 1:
    expected = expected[vtk_to_numpy(result.GetCellData().GetArray("GlobalCellIds"))]
assert len(labels) == len(expected) and len(labels) >= 6000, (len(labels), len(expected))
wrong = np.count_nonzero(labels != expected)
assert wrong == 0, "%d of %d cells differ from the client-side labels" % (wrong, len(labels))
print("server labels equal the client-side labels on all %d cells (%d segments)"
      % (len(labels), len(set(labels.tolist()))))
Disconnect()  # noqa: F405
