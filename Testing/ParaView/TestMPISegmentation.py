"""The MeshSeg plugin in pvbatch under MPI (run with `mpiexec -n 2 pvbatch --mpi`).

The OFF reader must read the mesh once (rank 0), and the filters on a mesh
spread over the ranks must give what they give on the whole mesh in one
process: they gather the pieces to rank 0, compute there and send each rank
its labels back. The reference is the same filter run here without ParaView's
pipeline (the `meshseg` Python package: one piece, no gathering).

The mesh is spread with D3 followed by Extract Surface. RedistributeDataSet
would do too, but on Debian 12 it loses the pieces it exchanges (its XML
reader fails on them: "not well-formed (invalid token)", Debian's expat
security update changed how expat parses the raw appended data).
"""
import os

import numpy as np
from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy

import meshseg

plugin = os.environ["MESHSEG_PLUGIN"]
mesh = os.path.join(os.environ["MESHSEG_DATA_DIR"], "animal.off")
LoadPlugin(plugin, remote=False, ns=globals())

ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
assert ranks == 2, "run with mpiexec -n 2 pvbatch --mpi (%d process(es))" % ranks


def array(data, name, cells=True):
    attributes = data.GetCellData() if cells else data.GetPointData()
    values = attributes.GetArray(name)
    assert values is not None, "no %s array %s" % ("cell" if cells else "point", name)
    return vtk_to_numpy(values)


# The reference: one process, one piece.
ref_reader = meshseg.vtkMeshSegOFFReader()
ref_reader.SetFileName(mesh)
ref_seg = meshseg.vtkMeshSegPointGuidedSegmentation()
ref_seg.SetInputConnection(ref_reader.GetOutputPort())
ref_seg.Update()
ref_cells = array(ref_seg.GetOutput(), "SegmentId")
ref_points = array(ref_seg.GetOutput(), "SegmentId", cells=False)
ref_count = ref_seg.GetOutput().GetFieldData().GetArray("NumberOfSegments").GetValue(0)
ref_curv = meshseg.vtkMeshSegCurvatures()
ref_curv.SetInputConnection(ref_reader.GetOutputPort())
ref_curv.Update()
ref_mean = array(ref_curv.GetOutput(), "MeanCurvature", cells=False)
ref_geo = meshseg.vtkMeshSegGeodesicDistance()
ref_geo.SetInputConnection(ref_reader.GetOutputPort())
ref_geo.AddSourceId(0)
ref_geo.AddSourceId(2000)
ref_geo.SetMethodToExact()
ref_geo.Update()
ref_distance = array(ref_geo.GetOutput(), "GeodesicDistance", cells=False)
assert len(ref_cells) == 6000 and ref_count >= 2, (len(ref_cells), ref_count)

# The reader reads once: 6000 cells in all (12000 if both ranks read), all
# of them on rank 0.
reader = MeshSegOFFReader(FileName=mesh)  # noqa: F405
reader.UpdatePipeline()
assert reader.GetDataInformation().GetNumberOfCells() == 6000, reader.GetDataInformation().GetNumberOfCells()
owners = array(sm.Fetch(ProcessIdScalars(Input=reader)), "ProcessId", cells=False)  # noqa: F405
assert len(owners) == 3002 and (owners == 0).all(), np.bincount(owners)
print("the reader read the mesh once, on rank 0")

# The whole mesh on rank 0 and an empty piece on rank 1.
result = sm.Fetch(PointGuidedSegmentation(Input=reader))  # noqa: F405
assert np.array_equal(array(result, "SegmentId"), ref_cells)
print("on the reader's output (all on rank 0): the one-process labels")


def spread(source):
    """Spreads `source` over the ranks; checks both have a part."""
    surface = ExtractSurface(Input=D3(Input=source))  # noqa: F405
    owners = array(sm.Fetch(ProcessIdScalars(Input=surface)), "ProcessId", cells=False)  # noqa: F405
    counts = np.bincount(owners, minlength=2)
    assert len(counts) == 2 and counts.min() > 500, counts
    print("spread over the ranks: %s points (boundary points on both)" % counts.tolist())
    return surface


# With global ids (vtkGenerateGlobalIds) the gathered mesh is the file's, in
# the same order: the same labels, cell by cell and point by point.
surface = spread(GenerateGlobalIds(Input=reader))  # noqa: F405
segmented = PointGuidedSegmentation(Input=surface)  # noqa: F405
result = sm.Fetch(segmented)
cell_ids = array(result, "GlobalCellIds")
labels = array(result, "SegmentId")
assert len(labels) > 6000, len(labels)  # the cells on both ranks (ghosts) twice
assert set(cell_ids.tolist()) == set(range(6000))
wrong = np.count_nonzero(labels != ref_cells[cell_ids])
assert wrong == 0, "%d cells differ from the one-process labels" % wrong
point_ids = array(result, "GlobalPointIds", cells=False)
point_labels = array(result, "SegmentId", cells=False)
assert np.array_equal(point_labels, ref_points[point_ids])
count = result.GetFieldData().GetArray("NumberOfSegments").GetValue(0)
assert count == ref_count, (count, ref_count)
print("with global ids: the labels of all %d cells equal the one-process labels (%d segments)"
      % (len(labels), count))

# Segments as blocks: each rank splits its own piece (rank 0 once, not also
# the gathered mesh), so the blocks hold every cell of every rank.
with_blocks = PointGuidedSegmentation(Input=surface, SegmentsAsBlocks=1)  # noqa: F405
with_blocks.UpdatePipeline()
blocks = with_blocks.GetDataInformation(2)
assert blocks.GetNumberOfCells() == len(labels) and blocks.GetNumberOfDataSets() >= count, (
    blocks.GetNumberOfCells(), len(labels), blocks.GetNumberOfDataSets(), count)
print("segments as blocks: %d pieces of segments holding the %d cells of both ranks"
      % (blocks.GetNumberOfDataSets(), blocks.GetNumberOfCells()))

curvatures = sm.Fetch(CurvaturesTwoRing(Input=surface))  # noqa: F405
mean = array(curvatures, "MeanCurvature", cells=False)
assert np.array_equal(mean, ref_mean[array(curvatures, "GlobalPointIds", cells=False)])
print("with global ids: the curvatures equal the one-process ones at every point")

# Source point ids are ids of the gathered mesh: with global ids, the file's.
geodesic = sm.Fetch(GeodesicDistance(Input=surface, SourcePointIds=[0, 2000], Method="Exact"))  # noqa: F405
distance = array(geodesic, "GeodesicDistance", cells=False)
assert np.array_equal(distance, ref_distance[array(geodesic, "GlobalPointIds", cells=False)])
print("with global ids: the geodesic distances from points 0 and 2000 equal the one-process ones")

# The steps as separate filters: each gathers the arrays the previous one
# added (exactly: they travel in binary) and the seeds go to rank 0 only.
features = FeaturePoints(Input=CurvaturesTwoRing(Input=surface))  # noqa: F405
seeds = SeedSelection(Input=features)  # noqa: F405
steps = sm.Fetch(SeedGuidedSegmentation(Input=seeds))  # noqa: F405
wrong = np.count_nonzero(array(steps, "SegmentId") != ref_cells[array(steps, "GlobalCellIds")])
assert wrong == 0, "%d cells differ (the steps as separate filters)" % wrong
seeds.UpdatePipeline()
seed_points = seeds.GetDataInformation(1).GetNumberOfPoints()
ref_seeds = ref_seg.GetSeedsOutput().GetNumberOfPoints()
assert seed_points == ref_seeds > 0, (seed_points, ref_seeds)  # once, not once per rank
print("the steps as separate filters give the same labels (%d seeds)" % seed_points)

# Without global ids the points are merged by position and the cells come in
# rank order: the mesh is the same, only numbered differently, so the
# partition must be the same (each label maps to exactly one reference label).
surface = spread(GenerateIds(Input=reader))  # noqa: F405
result = sm.Fetch(PointGuidedSegmentation(Input=surface))  # noqa: F405
cell_ids = array(result, "CellIds")
labels = array(result, "SegmentId")
assert set(cell_ids.tolist()) == set(range(6000))
pairs = set(zip(labels.tolist(), ref_cells[cell_ids].tolist()))
assert len(pairs) == len(set(labels.tolist())) == len(set(ref_cells.tolist())), sorted(pairs)
print("without global ids: the same partition as in one process (labels %s)"
      % ("identical" if all(a == b for a, b in pairs) else "renumbered"))
