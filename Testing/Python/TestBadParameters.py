"""Absurd parameters: every MeshSeg filter and `meshseg segment` either
clamps a value to its documented range and gives a result that covers every
face, or refuses it with an error naming the parameter and an empty output.
Never a crash, a hang (the test has a timeout) or labels missing.

  TestBadParameters.py MESHSEG_TOOL DATA_DIR TEMP_DIR
"""
import math
import os
import subprocess
import sys

from meshseg import (vtkMeshSegCurvatures, vtkMeshSegFeaturePoints, vtkMeshSegGeodesicDistance,
                     vtkMeshSegOFFReader, vtkMeshSegPointGuidedSegmentation, vtkMeshSegSeedSelection,
                     vtkMeshSegSegmentation)
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand

tool, data, temp = sys.argv[1:4]
os.makedirs(temp, exist_ok=True)
failures = []
NAN, INF = float("nan"), float("inf")


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED:", what)


class Errors:
    def __init__(self, algorithm):
        self.messages = []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self.on_error)

    @calldata_type(VTK_STRING)
    def on_error(self, obj, event, message):
        self.messages.append(message)


reader = vtkMeshSegOFFReader()
reader.SetFileName(os.path.join(data, "cup.off"))
reader.Update()
mesh = reader.GetOutput()
nfaces = mesh.GetNumberOfCells()


def seeded():
    s = vtkMeshSegSeedSelection()
    s.SetInputData(mesh)
    s.Update()
    return s.GetOutput()


def make(name):
    f = {"curvatures": vtkMeshSegCurvatures, "geodesic": vtkMeshSegGeodesicDistance,
         "features": vtkMeshSegFeaturePoints, "seeds": vtkMeshSegSeedSelection,
         "segmentation": vtkMeshSegSegmentation, "guided": vtkMeshSegPointGuidedSegmentation}[name]()
    f.SetInputData(seeded() if name == "segmentation" else mesh)
    if name == "geodesic":
        f.AddSourceId(0)
    return f


def labels_ok(out):
    a = out.GetCellData().GetArray("SegmentId")
    if a is None or a.GetNumberOfTuples() != nfaces:
        return False
    v = vtk_to_numpy(a)
    n = out.GetFieldData().GetArray("NumberOfSegments").GetValue(0)
    return v.min() >= 0 and v.max() < n


# (filter, setter, value, outcome): outcome "clamp:X" (the getter then gives
# X and the filter runs), or "error:TEXT" (refused, TEXT in the message).
cases = []
for name in ("seeds", "guided"):
    cases += [
        (name, "MaximumNumberOfSeeds", 0, "clamp:1"),
        (name, "MaximumNumberOfSeeds", -5, "clamp:1"),
        (name, "MaximumNumberOfSeeds", 10 ** 9, "clamp:1000"),
        (name, "Radius", -1.0, "clamp:0.0"),
        (name, "Radius", 0.0, "clamp:0.0"),
        (name, "Radius", 1e200, "clamp:1e200"),
        (name, "Radius", NAN, "error:Radius"),
        (name, "RadiusFactor", -0.5, "clamp:0.0"),
        (name, "RadiusFactor", 7.0, "clamp:1.0"),
        (name, "RadiusFactor", NAN, "error:RadiusFactor"),
        (name, "NumberOfSamples", 0, "clamp:1"),
        (name, "NumberOfSamples", 10 ** 9, "clamp:100000"),
    ]
for name in ("segmentation", "guided"):
    for w in ("ConvexLengthWeight", "ConvexAngleWeight", "ConcaveLengthWeight", "ConcaveAngleWeight",
              "CurvatureWeight"):
        cases += [(name, w, -3.0, "clamp:0.0"), (name, w, 1e9, "clamp:100.0"), (name, w, NAN, "error:" + w)]
    cases += [
        (name, "MinimumSegmentAreaFraction", NAN, "error:MinimumSegmentAreaFraction"),
        (name, "MinimumSegmentAreaFraction", 5.0, "clamp:0.5"),
        (name, "ConcaveCreaseFactor", NAN, "error:ConcaveCreaseFactor"),
        (name, "MergeConcavityThreshold", NAN, "error:MergeConcavityThreshold"),
        (name, "MergeNeckRatio", NAN, "error:MergeNeckRatio"),
        (name, "MergeNeckRatio", -1.0, "clamp:0.0"),
        (name, "MergeBendRadius", NAN, "error:MergeBendRadius"),
        (name, "MergeBendRadius", -1.0, "clamp:0.0"),
        (name, "MergeBendRadius", 5.0, "clamp:0.5"),
        (name, "MergeHollowConvexity", NAN, "error:MergeHollowConvexity"),
        (name, "MergeHollowConvexity", -1.0, "clamp:0.0"),
        (name, "MergeHollowConvexity", 1e9, "clamp:100.0"),
        (name, "MergeConvexWeight", NAN, "error:MergeConvexWeight"),
        (name, "MergeConvexWeight", -1.0, "clamp:0.0"),
        (name, "MergeConvexWeight", 2.0, "clamp:1.0"),
    ]
cases += [
    ("curvatures", "NumberOfRings", 0, "clamp:1"),
    ("curvatures", "NumberOfRings", 1000, "clamp:8"),
    ("geodesic", "MaximumDistance", -1.0, "clamp:0.0"),
    ("geodesic", "MaximumDistance", NAN, "error:MaximumDistance"),
    ("features", "NumberOfSamples", -1, "clamp:1"),
    ("features", "NumberOfThreads", -4, "clamp:0"),
    ("features", "NumberOfThreads", 10 ** 6, "clamp:64"),
    ("guided", "NumberOfThreads", -4, "clamp:0"),
    ("guided", "NumberOfRings", -2, "clamp:1"),
]

# All weights zero: every path costs nothing; still every face is labelled.
zero = make("guided")
for w in ("ConvexLengthWeight", "ConvexAngleWeight", "ConcaveLengthWeight", "ConcaveAngleWeight",
          "CurvatureWeight"):
    getattr(zero, "Set" + w)(0.0)
e = Errors(zero)
zero.Update()
check(not e.messages and labels_ok(zero.GetOutput()), "all weights zero: labels cover every face")

for name, prop, value, outcome in cases:
    f = make(name)
    getattr(f, "Set" + prop)(value)
    e = Errors(f)
    f.Update()
    out = f.GetOutput()
    what = "%s.Set%s(%r)" % (name, prop, value)
    kind, expected = outcome.split(":", 1)
    if kind == "clamp":
        got = getattr(f, "Get" + prop)()
        check(got == type(got)(float(expected)), "%s clamps to %s (got %r)" % (what, expected, got))
        check(not e.messages, "%s runs without error (got %r)" % (what, e.messages))
        check(out.GetNumberOfPoints() == mesh.GetNumberOfPoints(), "%s: output has every point" % what)
        if name in ("segmentation", "guided"):
            check(labels_ok(out), "%s: labels cover every face" % what)
    else:
        check(e.messages and any(expected in m for m in e.messages),
              "%s is refused naming %s (got %r)" % (what, expected, e.messages))
        check(out.GetNumberOfPoints() == 0, "%s: empty output after the error" % what)

# User seed ids out of range.
f = make("guided")
f.AddSeedId(mesh.GetNumberOfPoints())
e = Errors(f)
f.Update()
check(any("out of range" in m for m in e.messages) and f.GetOutput().GetNumberOfPoints() == 0,
      "a seed id out of range is an error with an empty output")
f = make("guided")
f.AddSeedId(-1)
e = Errors(f)
f.Update()
check(any("out of range" in m for m in e.messages), "a negative seed id is an error")

# The tool refuses what it cannot use, before reading the mesh.
cup = os.path.join(data, "cup.off")
out_seg = os.path.join(temp, "bad.seg")
for args, text in [
    (["--max-seeds", "0"], "--max-seeds"), (["--max-seeds", "-3"], "--max-seeds"),
    (["--max-seeds", "99999999999999999999"], "--max-seeds"), (["--max-seeds", "2.5"], "--max-seeds"),
    (["--radius", "-1"], "--radius"), (["--radius", "0"], "--radius"), (["--radius", "nan"], "--radius"),
    (["--radius", "inf"], "--radius"), (["--radius-factor", "nan"], "--radius-factor"),
    (["--radius-factor", "-0.1"], "--radius-factor"), (["--radius-factor", "2"], "--radius-factor"),
    (["--agd-sources", "0"], "--agd-sources"), (["--threads", "-1"], "--threads"),
    (["--threads", "100000"], "--threads"), (["--geodesic", "fast"], "--geodesic"),
    (["--seeds", "1,x"], "--seeds"), (["--seeds", str(10 ** 7)], "out of range"),
    (["--seeds", "-4"], "out of range"),
]:
    if os.path.exists(out_seg):
        os.remove(out_seg)
    p = subprocess.run([tool, "segment", cup, "--labels", out_seg] + args, capture_output=True, text=True,
                       timeout=120)
    check(p.returncode != 0 and text in p.stderr and not os.path.exists(out_seg),
          "tool %s: refused naming %s, no file (rc %d, %r)" % (" ".join(args), text, p.returncode, p.stderr))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all %d parameter cases passed" % (len(cases) + 1))
