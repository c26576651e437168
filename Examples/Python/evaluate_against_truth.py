"""Scores segmentations against a ground truth with the benchmark's metrics.

usage: evaluate_against_truth.py OUTPUT_DIR

The truth is known by construction: Data/make_meshes.py builds the toy
animal as the union of seven parts (body, neck and head, four legs, tail),
so a face belongs to the part whose implicit surface is nearest to its
centre. The script writes that labelling as OUTPUT_DIR/animal_truth.seg
(the Princeton benchmark's format: one label per line, line i for face i),
reads it back, and scores the automatic segmentation and the one from one
picked seed per part with vtkMeshSegSegmentationMetrics.
"""
import json
import os
import sys

import numpy as np
from meshseg import vtkMeshSegOFFReader, vtkMeshSegPointGuidedSegmentation, vtkMeshSegSegmentationMetrics
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData

out = sys.argv[1]
os.makedirs(out, exist_ok=True)
mesh_file = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "animal.off")


def capsule(p, a, b, r):
    a, b = np.asarray(a, float), np.asarray(b, float)
    t = np.clip(((p - a) @ (b - a)) / ((b - a) @ (b - a)), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[:, None] * (b - a)), axis=1) - r


def ellipsoid(p, c, radii):
    return (np.linalg.norm((p - np.asarray(c, float)) / np.asarray(radii, float), axis=1) - 1.0) * min(radii)


def animal_parts(p):
    """Distance of the points p to each part (the shapes of make_meshes.py)."""
    legs = [capsule(p, (sx, sy, -0.2), (sx * 1.1, sy * 1.3, -1.45), 0.17)
            for sx in (-0.85, 0.85) for sy in (-0.4, 0.4)]
    head = np.minimum(capsule(p, (1.1, 0, 0.2), (1.5, 0, 0.5), 0.22), ellipsoid(p, (1.75, 0, 0.6), (0.45, 0.38, 0.36)))
    tail = capsule(p, (-1.2, 0, 0.1), (-2.0, 0, 0.9), 0.1)
    body = ellipsoid(p, (0, 0, 0), (1.4, 0.7, 0.6))
    return np.stack([body, head, tail] + legs, axis=1)


reader = vtkMeshSegOFFReader()
reader.SetFileName(mesh_file)
reader.Update()
mesh = reader.GetOutput()
vertices = vtk_to_numpy(mesh.GetPoints().GetData())
faces = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
centres = vertices[faces].mean(axis=1)
truth = np.abs(animal_parts(centres)).argmin(axis=1).astype(np.int32)
truth_file = os.path.join(out, "animal_truth.seg")
np.savetxt(truth_file, truth, fmt="%d")
print("truth: %d parts, faces per part %s" % (truth.max() + 1, np.bincount(truth).tolist()))
truth = np.loadtxt(truth_file, dtype=np.int32)  # as one would read a benchmark .seg file


def segment(picks=None):
    segmentation = vtkMeshSegPointGuidedSegmentation()
    segmentation.SetInputData(mesh)
    if picks is not None:
        points = vtkPoints()
        points.SetData(numpy_to_vtk(np.asarray(picks, float), deep=True))
        picked = vtkPolyData()
        picked.SetPoints(points)
        segmentation.SetInputData(1, picked)
    segmentation.Update()
    return vtk_to_numpy(segmentation.GetOutput().GetCellData().GetArray("SegmentId")).astype(np.int32)


metrics = vtkMeshSegSegmentationMetrics()
assert metrics.SetMesh(mesh)


def score(labels):
    assert metrics.Compare(numpy_to_vtk(labels, deep=True), numpy_to_vtk(truth, deep=True))
    return {"segments": int(labels.max() + 1), "CD": metrics.GetCutDiscrepancy(),
            "HD": metrics.GetHammingDistance(), "RI": metrics.GetRandIndexComplement(),
            "GCE": metrics.GetGlobalConsistencyError(), "LCE": metrics.GetLocalConsistencyError()}


picks = [[-0.94, -0.52, -1.62], [-0.94, 0.52, -1.62], [0.94, -0.52, -1.62], [0.94, 0.52, -1.62],
         [2.20, 0.0, 0.60], [-2.06, 0.0, 0.97], [0.0, 0.0, 0.60]]
results = {"automatic seeds": score(segment()), "one picked seed per part": score(segment(picks)),
           "truth itself": score(truth)}
for name, r in results.items():
    print("%-26s %d segments  CD %.3f  HD %.3f  1-RI %.3f  GCE %.3f  LCE %.3f"
          % (name, r["segments"], r["CD"], r["HD"], r["RI"], r["GCE"], r["LCE"]))
with open(os.path.join(out, "animal_scores.json"), "w") as f:
    json.dump(results, f, indent=1)

# Sanity: the truth scores 0 against itself, and a seed on every part does
# better than the automatic seeds, which miss the body (see the README, Status).
assert all(abs(v) < 1e-12 for k, v in results["truth itself"].items() if k != "segments")
assert results["one picked seed per part"]["RI"] < results["automatic seeds"]["RI"]
print("wrote", truth_file, "and", os.path.join(out, "animal_scores.json"))
