"""Segmentation from seeds given as coordinates, as when the user picks points.

usage: picked_seeds.py OUTPUT_DIR

The seed points (a numpy array, one row per pick; they need not lie exactly
on the surface) go to the filter's second input port as a vtkPolyData; the
filter takes the nearest vertex of each. The labels come back as numpy
arrays. Writes OUTPUT_DIR/animal_picked.seg.
"""
import os
import sys

import numpy as np
from meshseg import vtkMeshSegOFFReader, vtkMeshSegPointGuidedSegmentation
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

out = sys.argv[1]
os.makedirs(out, exist_ok=True)
mesh_file = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "animal.off")

# One pick per part of the toy animal (Data/make_meshes.py builds it): the
# four feet, the head, the tail tip and the back.
picks = np.array([
    [-0.94, -0.52, -1.62], [-0.94, 0.52, -1.62], [0.94, -0.52, -1.62], [0.94, 0.52, -1.62],
    [2.20, 0.00, 0.60],  # head
    [-2.06, 0.00, 0.97],  # tail tip
    [0.00, 0.00, 0.60],  # back
])
points = vtkPoints()
points.SetData(numpy_to_vtk(picks, deep=True))
picked = vtkPolyData()
picked.SetPoints(points)

reader = vtkMeshSegOFFReader()
reader.SetFileName(mesh_file)
segmentation = vtkMeshSegPointGuidedSegmentation()
segmentation.SetInputConnection(reader.GetOutputPort())
segmentation.SetInputData(1, picked)  # in a GUI: the output of Extract Selection
segmentation.Update()

segments = segmentation.GetOutput()
labels = vtk_to_numpy(segments.GetCellData().GetArray("SegmentId"))
seed_ids = vtk_to_numpy(segmentation.GetSeedsOutput().GetPointData().GetArray("vtkOriginalPointIds"))
vertex_labels = vtk_to_numpy(segments.GetPointData().GetArray("SegmentId"))
vertices = vtk_to_numpy(segments.GetPoints().GetData())
print("seed vertices:", seed_ids.tolist())
print("distance pick -> seed vertex:", np.round(np.linalg.norm(vertices[seed_ids] - picks, axis=1), 3).tolist())
print("segment of each seed:", vertex_labels[seed_ids].tolist())
print("%d segments, faces per segment: %s" % (labels.max() + 1, np.bincount(labels).tolist()))

# Each pick became a seed, and each seed its own segment.
assert len(seed_ids) == len(picks)
assert len(set(vertex_labels[seed_ids].tolist())) == len(picks)
np.savetxt(os.path.join(out, "animal_picked.seg"), labels, fmt="%d")
print("wrote", os.path.join(out, "animal_picked.seg"))
