"""A mesh of a million faces with a single seed requested: one segment that
covers every face, in bounded time (the test's timeout) and memory."""
import sys

from meshseg import vtkMeshSegPointGuidedSegmentation
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersSources import vtkSphereSource

sphere = vtkSphereSource()
sphere.SetThetaResolution(1000)
sphere.SetPhiResolution(502)
sphere.Update()
mesh = sphere.GetOutput()
print("faces", mesh.GetNumberOfCells(), "points", mesh.GetNumberOfPoints())
assert mesh.GetNumberOfCells() >= 1000000

f = vtkMeshSegPointGuidedSegmentation()
f.SetInputData(mesh)
f.AddSeedId(mesh.GetNumberOfPoints() // 2)
f.Update()
out = f.GetOutput()
cells = vtk_to_numpy(out.GetCellData().GetArray("SegmentId"))
points = vtk_to_numpy(out.GetPointData().GetArray("SegmentId"))
stages = out.GetFieldData().GetArray("StageSeconds")
names = out.GetFieldData().GetAbstractArray("StageNames")
print({names.GetValue(i): round(stages.GetValue(i), 2) for i in range(stages.GetNumberOfTuples())})
ok = (len(cells) == mesh.GetNumberOfCells() and cells.min() == 0 and cells.max() == 0 and
      len(points) == mesh.GetNumberOfPoints() and points.min() == 0 and points.max() == 0 and
      out.GetFieldData().GetArray("NumberOfSegments").GetValue(0) == 1)
print("one segment over every face and point:", ok)
sys.exit(0 if ok else 1)
