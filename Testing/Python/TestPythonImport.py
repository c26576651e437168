"""The meshseg package imports and its OFF reader runs, from plain Python."""
import os
import sys

import meshseg
from meshseg import vtkMeshSegOFFReader
from vtkmodules.util import numpy_support

data = os.environ["MESHSEG_DATA_DIR"]
reader = vtkMeshSegOFFReader()
reader.SetFileName(os.path.join(data, "quadcube.off"))
reader.Update()
mesh = reader.GetOutput()
assert mesh.GetNumberOfPoints() == 8, mesh.GetNumberOfPoints()
assert mesh.GetNumberOfCells() == 6, mesh.GetNumberOfCells()
pts = numpy_support.vtk_to_numpy(mesh.GetPoints().GetData())
assert pts.shape == (8, 3) and pts.min() == 0.0 and pts.max() == 1.0
offsets = numpy_support.vtk_to_numpy(mesh.GetPolys().GetOffsetsArray())
assert list(offsets) == [0, 4, 8, 12, 16, 20, 24], offsets

# A malformed file gives an error event and an empty output.
tmp = os.environ.get("MESHSEG_TEMP_DIR", ".")
bad = os.path.join(tmp, "python-bad.off")
with open(bad, "w") as f:
    f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
errors = []
reader.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
reader.GetExecutive().AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
reader.SetFileName(bad)
reader.Update()
assert errors, "no error event for an out-of-range index"
assert reader.GetOutput().GetNumberOfPoints() == 0

# One enumeration per method choice, shared by the filters (inherited from
# vtkMeshSegMeshAlgorithm), and SetXToY helpers for each such property.
for cls in (meshseg.vtkMeshSegGeodesicDistance, meshseg.vtkMeshSegFeaturePoints,
            meshseg.vtkMeshSegSeedSelection, meshseg.vtkMeshSegPointGuidedSegmentation):
    assert (cls.EXACT, cls.HEAT, cls.DIJKSTRA) == (0, 1, 2), cls
helpers = {
    meshseg.vtkMeshSegFeaturePoints: [("GeodesicMethod", "Exact", 0), ("GeodesicMethod", "Dijkstra", 2),
                                      ("Mode", "All", 0), ("Mode", "Sampled", 1)],
    meshseg.vtkMeshSegSeedSelection: [("GeodesicMethod", "Heat", 1), ("FeaturePointMode", "All", 0)],
    meshseg.vtkMeshSegSegmentation: [("PathMode", "ShortestPathThenCost", 0), ("LengthTerm", "Printed", 0),
                                     ("ConvexityTest", "ShapeIndex", 1)],
    meshseg.vtkMeshSegPointGuidedSegmentation: [
        ("GeodesicMethod", "Dijkstra", 2), ("FeaturePointMode", "All", 0),
        ("PathMode", "ShortestPathThenCost", 0), ("PathMode", "CostAsEdgeWeight", 1),
        ("LengthTerm", "Printed", 0), ("LengthTerm", "ScaledEdgeLength", 1),
        ("ConvexityTest", "MeanCurvature", 0), ("ConvexityTest", "DihedralAngle", 2)],
}
for cls, calls in helpers.items():
    obj = cls()
    for prop, choice, value in calls:
        getattr(obj, "Set%sTo%s" % (prop, choice))()
        assert getattr(obj, "Get" + prop)() == value, (cls, prop, choice)
assert meshseg.vtkMeshSegSegmentation.GetConvexityTestName(meshseg.vtkMeshSegSegmentation.SHAPE_INDEX) == "ShapeIndex"

print("meshseg", meshseg.__version__, "from", os.path.dirname(meshseg.__file__), "python", sys.version.split()[0])
