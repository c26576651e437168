"""What a user sees after Apply, without touching the display settings.

The filters are shown through paraview.simple's Show, which goes through
vtkSMParaViewPipelineControllerWithRendering as the GUI's Apply does: the
segments must be coloured by the cell array SegmentId with a categorical
colour map that has one annotation per segment, and the seeds (output port 1)
must be drawn as large points coloured by their role.
"""
import os
from paraview.simple import *  # noqa: F401,F403

LoadPlugin(os.environ["MESHSEG_PLUGIN"], remote=False, ns=globals())
data = os.environ["MESHSEG_DATA_DIR"]


def number_of_segments(proxy):
    info = proxy.GetDataInformation().DataInformation.GetFieldDataInformation()
    array = info.GetArrayInformation("NumberOfSegments")
    assert array is not None
    return int(array.GetComponentRange(0)[0])


def check_segments(proxy, view):
    display = Show(proxy, view)  # noqa: F405
    assert list(display.ColorArrayName) == ["CELLS", "SegmentId"], display.ColorArrayName
    lut = display.LookupTable
    assert lut is not None
    assert lut.InterpretValuesAsCategories == 1
    k = number_of_segments(proxy)
    assert k >= 2, k
    lo, hi = proxy.CellData["SegmentId"].GetRange()
    assert (lo, hi) == (0, k - 1), (lo, hi, k)
    expected = [s for i in range(k) for s in (str(i), str(i))]
    assert list(lut.Annotations) == expected, (list(lut.Annotations), expected)
    assert len(lut.IndexedColors) >= 3 * min(k, 9), len(lut.IndexedColors)  # a qualitative preset
    return display, k


def check_seeds(proxy, view, k):
    display = Show(OutputPort(proxy, 1), view)  # noqa: F405
    assert display.Representation == "Points", display.Representation
    assert display.RenderPointsAsSpheres == 0  # spheres hide seeds facing the camera
    assert display.PointSize >= 8, display.PointSize
    assert list(display.ColorArrayName) == ["POINTS", "SeedRole"], display.ColorArrayName
    lut = display.LookupTable
    assert lut.InterpretValuesAsCategories == 1
    assert list(lut.Annotations) == ["0", "centre", "1", "basic", "2", "lucky", "3", "user", "4", "sample"], list(lut.Annotations)
    assert OutputPort(proxy, 1).GetDataInformation().GetNumberOfPoints() >= k  # noqa: F405
    return display


view = CreateRenderView()  # noqa: F405
reader = MeshSegOFFReader(FileName=os.path.join(data, "animal.off"))  # noqa: F405
Show(reader, view)  # noqa: F405

# The one-shot filter.
pgs = PointGuidedSegmentation(Input=reader)  # noqa: F405
display, k = check_segments(pgs, view)
check_seeds(pgs, view, k)
print("Point Guided Segmentation:", k, "segments, categorical, seeds as large points")

# The step-by-step chain ends in Seed Guided Segmentation; Seed Selection's
# port 1 holds the seeds.
curv = CurvaturesTwoRing(Input=reader)  # noqa: F405
features = FeaturePoints(Input=curv)  # noqa: F405
seeds = SeedSelection(Input=features)  # noqa: F405
check_seeds(seeds, view, 2)
sgs = SeedGuidedSegmentation(Input=seeds)  # noqa: F405
_, k2 = check_segments(sgs, view)
print("Seed Guided Segmentation:", k2, "segments")

# A polygon mesh (the filter triangulates internally and labels the quads).
quads = MeshSegOFFReader(FileName=os.path.join(data, "quadcube.off"))  # noqa: F405
quadseg = PointGuidedSegmentation(Input=quads, SeedPointIds=[0, 7])  # noqa: F405
d = Show(quadseg, view)  # noqa: F405
assert list(d.ColorArrayName) == ["CELLS", "SegmentId"], d.ColorArrayName

# A user's choice is kept: a representation coloured otherwise by hand stays so.
ColorBy(display, ("POINTS", "SegmentCost"))  # noqa: F405
assert list(display.ColorArrayName) == ["POINTS", "SegmentCost"]
assert display.LookupTable.InterpretValuesAsCategories == 0
print("display defaults as expected")
