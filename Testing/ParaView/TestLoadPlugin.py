"""Loads the MeshSeg plugin in pvbatch and opens a bundled mesh through its OFF reader."""
import os
from paraview.simple import *  # noqa: F401,F403

plugin = os.environ["MESHSEG_PLUGIN"]
data = os.environ["MESHSEG_DATA_DIR"]
LoadPlugin(plugin, remote=False, ns=globals())

reader = MeshSegOFFReader(FileName=os.path.join(data, "animal.off"))  # noqa: F405
reader.UpdatePipeline()
info = reader.GetDataInformation()
assert info.GetNumberOfPoints() == 3002, info.GetNumberOfPoints()
assert info.GetNumberOfCells() == 6000, info.GetNumberOfCells()

# The reader is also registered for File > Open of .off files.
opened = OpenDataFile(os.path.join(data, "quadcube.off"))  # noqa: F405
assert opened is not None and opened.GetXMLName() == "MeshSegOFFReader", opened
opened.UpdatePipeline()
assert opened.GetDataInformation().GetNumberOfCells() == 6

view = CreateRenderView()  # noqa: F405
Show(reader, view)  # noqa: F405
Render(view)  # noqa: F405
SaveScreenshot(os.path.join(os.environ["MESHSEG_TEMP_DIR"], "TestLoadPlugin.png"), view, ImageResolution=[320, 240])  # noqa: F405
print("plugin loaded and applied")

# The geometry filters, chained on the reader.
curv = CurvaturesTwoRing(Input=reader)  # noqa: F405
curv.UpdatePipeline()
pd = curv.GetDataInformation().GetPointDataInformation()
for name in ("MinimumCurvature", "MaximumCurvature", "MeanCurvature", "GaussCurvature",
             "AbsoluteCurvature", "ShapeIndex"):
    assert pd.GetArrayInformation(name) is not None, name
lo, hi = curv.PointData["ShapeIndex"].GetRange()
assert -1.0 <= lo < 0.0 < hi <= 1.0, (lo, hi)

geo = GeodesicDistance(Input=curv, SourcePointIds=[0, 10], Method="Heat")  # noqa: F405
geo.UpdatePipeline()
lo, hi = geo.PointData["GeodesicDistance"].GetRange()
assert lo == 0.0 and hi > 1.0, (lo, hi)
assert geo.PointData["MeanCurvature"] is not None  # passed through
print("geometry filters applied")

# Split Segments: one block per segment, named after it; Extract Block takes
# one of them out. (The segmentation is updated first, so that the panel's
# array list, made from its data, holds SegmentId.)
seg = PointGuidedSegmentation(Input=reader)  # noqa: F405
seg.UpdatePipeline()
split = SplitSegments(Input=seg)  # noqa: F405
assert list(split.SegmentArray) == ["CELLS", "SegmentId"], split.SegmentArray
split.UpdatePipeline()
count = int(seg.FieldData["NumberOfSegments"].GetRange()[0])
info = split.GetDataInformation()
assert info.GetDataSetTypeAsString() == "vtkPartitionedDataSetCollection", info.GetDataSetTypeAsString()
assert info.GetNumberOfDataSets() == count and info.GetNumberOfCells() == 6000, (info.GetNumberOfDataSets(), count)
labels = servermanager.Fetch(seg).GetCellData().GetArray("SegmentId")  # noqa: F405
for label in (0, count - 1):
    one = ExtractBlock(Input=split, Selectors=["/Root/Segment%d" % label])  # noqa: F405
    one.UpdatePipeline()
    expected = sum(1 for c in range(6000) if labels.GetTuple1(c) == label)
    got = one.GetDataInformation().GetNumberOfCells()
    assert got == expected, ("Segment%d" % label, got, expected)
view2 = CreateRenderView()  # noqa: F405
display = Show(split, view2)  # noqa: F405
ColorBy(display, ("FIELD", "vtkBlockColors"))  # noqa: F405
view2.ResetCamera()
Render(view2)  # noqa: F405
SaveScreenshot(os.path.join(os.environ["MESHSEG_TEMP_DIR"], "TestLoadPluginSplit.png"), view2,  # noqa: F405
               ImageResolution=[480, 360])
print("segments split into %d blocks" % count)

# The one-shot filter's third output, Segment Blocks: the same blocks.
seg.SegmentsAsBlocks = 1  # GenerateSegmentBlocks
seg.UpdatePipeline()
blocks = seg.GetDataInformation(2)
assert blocks.GetDataSetTypeAsString() == "vtkPartitionedDataSetCollection", blocks.GetDataSetTypeAsString()
assert blocks.GetNumberOfDataSets() == count and blocks.GetNumberOfCells() == 6000, blocks.GetNumberOfDataSets()
print("segment blocks on output port 2")
