"""meshseg.segment and meshseg.read_mesh (numpy in, numpy out): the toy
animal's labels equal those of `meshseg segment`; options, polygons and bad
input.

usage: TestNumpySegment.py MESHSEG_TOOL (with PYTHONPATH, MESHSEG_DATA_DIR and
MESHSEG_TEMP_DIR set as for the other Python tests)
"""
import os
import subprocess
import sys

import numpy

import meshseg

tool = sys.argv[1]
data = os.environ["MESHSEG_DATA_DIR"]
tmp = os.path.join(os.environ["MESHSEG_TEMP_DIR"], "numpy-" + os.path.basename(sys.executable))
os.makedirs(tmp, exist_ok=True)
failures = []


def check(cond, what):
    print(("ok: " if cond else "FAILED: ") + what)
    if not cond:
        failures.append(what)


animal = os.path.join(data, "animal.off")
points, faces = meshseg.read_mesh(animal)
check(points.shape == (3002, 3) and points.dtype == numpy.float64, "read_mesh: points (3002, 3)")
check(faces.shape == (6000, 3) and faces.dtype.kind == "i", "read_mesh: faces (6000, 3) integers")

result = meshseg.segment(points, faces)
labels_file = os.path.join(tmp, "animal.seg")
subprocess.run([tool, "segment", animal, "--labels", labels_file], check=True)
with open(labels_file) as f:
    tool_labels = numpy.array([int(v) for v in f.read().split()])
check(result.labels.shape == (6000,) and numpy.array_equal(result.labels, tool_labels),
      "meshseg.segment gives the labels of meshseg segment on the toy animal")
check(result.stats["segments"] == len(numpy.unique(result.labels)) == 7, "7 segments: %s" % result.stats)
check(result.seeds.size == result.stats["seeds"] > 0 and result.seeds.min() >= 0 and result.seeds.max() < 3002,
      "the seeds are vertex ids")
check(all(k in result.stats["seconds"] for k in ("curvature", "feature_points", "segmentation")),
      "stats has seconds per stage")

# Faces as nested lists; options in snake case; the paper preset.
listed = meshseg.segment(points.tolist(), faces.tolist(), number_of_segments=3)
check(len(numpy.unique(listed.labels)) == 3, "number_of_segments=3 gives 3 segments from lists")
# A re-cut of the kept stages gives the labels of a run at that count, and
# takes no time in the stages before the segmentation.
recut = result.recut(3)
check(numpy.array_equal(recut.labels, listed.labels) and recut.stats["segments"] == 3,
      "recut(3) gives the labels of number_of_segments=3")
check(recut.stats["seconds"]["feature_points"] == 0.0 and recut.stats["seconds"]["curvature"] == 0.0,
      "recut(3) computes no stage again: %s" % recut.stats["seconds"])
check(numpy.array_equal(result.recut(0).labels, result.labels), "recut(0) gives the automatic labels again")
check(numpy.array_equal(recut.recut(5).labels, meshseg.segment(points, faces, number_of_segments=5).labels),
      "a re-cut's recut(5) gives the labels of number_of_segments=5")
try:
    result.recut(-1)
    check(False, "recut(-1): no error")
except ValueError as e:
    check(True, "recut(-1): ValueError: %s" % e)
paper = meshseg.segment(points, faces, paper=True, geodesic_method="heat")
check(paper.labels.shape == (6000,) and paper.stats["segments"] >= 1, "paper=True runs")

# Polygons of mixed sizes keep one label per face.
square_points = numpy.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0.5, 1.5, 0.2]], dtype=float)
cube_points, cube_faces = meshseg.read_mesh(os.path.join(data, "quadcube.off"))
check(cube_faces.shape == (6, 4), "read_mesh: the quad cube's faces are (6, 4)")
cube = meshseg.segment(cube_points, cube_faces)
check(cube.labels.shape == (6,), "a quad mesh: one label per quad")
mixed = meshseg.segment(square_points, [[0, 1, 2, 3], [3, 2, 4]])
check(mixed.labels.shape == (2,), "mixed polygons: one label per face")

# Bad input: clear Python errors.
for what, call, error in (
        ("an unknown option", lambda: meshseg.segment(points, faces, frobnicate=1), TypeError),
        ("a bad geodesic method", lambda: meshseg.segment(points, faces, geodesic_method="fast"), ValueError),
        ("a vertex id out of range", lambda: meshseg.segment(points, [[0, 1, 5000]]), ValueError),
        ("points not (n, 3)", lambda: meshseg.segment(points[:, :2], faces), ValueError),
        ("a NaN coordinate", lambda: meshseg.segment(numpy.full((3, 3), numpy.nan), [[0, 1, 2]]), ValueError),
        ("all faces degenerate", lambda: meshseg.segment(numpy.zeros((3, 3)), [[0, 1, 2]]), RuntimeError),
        ("an unknown format", lambda: meshseg.read_mesh(os.path.join(tmp, "x.xyz")), ValueError),
        ("a missing file", lambda: meshseg.read_mesh(os.path.join(tmp, "missing.off")), FileNotFoundError)):
    try:
        call()
        check(False, what + ": no error")
    except error as e:
        check(True, "%s: %s: %s" % (what, type(e).__name__, e))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
