"""One case of the bad-input corpus (Testing/Data/BadInput/cases.json)
through the OFF reader, each MeshSeg filter and `meshseg segment`.

  TestBadInput.py CASE MESHSEG_TOOL CORPUS_DIR TEMP_DIR

Each gets either a result that covers every face or a VTK error whose
message names the problem, with an empty output (the tool: a message on
standard error, a non-zero exit status and no output file left).
"""
import json
import math
import os
import subprocess
import sys

import numpy as np
from meshseg import (vtkMeshSegCurvatures, vtkMeshSegFeaturePoints, vtkMeshSegGeodesicDistance,
                     vtkMeshSegOFFReader, vtkMeshSegPointGuidedSegmentation, vtkMeshSegSeedSelection,
                     vtkMeshSegSegmentation, vtkMeshSegSegmentationMetrics)
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

case_name, tool, corpus, temp = sys.argv[1:5]
temp = os.path.join(temp, case_name)  # the cases run in parallel
cases = json.load(open(os.path.join(corpus, "cases.json")))
case = cases[case_name]
path = os.path.join(corpus, case["file"])
os.makedirs(temp, exist_ok=True)
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAILED:", what)


class Messages:
    """Collects the ErrorEvent and WarningEvent messages of an algorithm."""

    def __init__(self, algorithm):
        self.errors, self.warnings = [], []
        algorithm.AddObserver(vtkCommand.ErrorEvent, self.on_error)
        algorithm.AddObserver(vtkCommand.WarningEvent, self.on_warning)

    @calldata_type(VTK_STRING)
    def on_error(self, obj, event, message):
        self.errors.append(message)

    @calldata_type(VTK_STRING)
    def on_warning(self, obj, event, message):
        self.warnings.append(message)


def run(algorithm):
    messages = Messages(algorithm)
    algorithm.Update()
    return messages


def raw_polydata(text):
    """The file's data as a vtkPolyData, without the reader's checks: faces
    of one point become vertex cells, of two points lines, ids are taken as
    they are."""
    tokens = []
    for line in text.splitlines():
        line = line.split("#")[0].split()
        if line:
            tokens.append(line)
    if tokens and tokens[0][0].endswith("OFF"):
        tokens = tokens[1:]
    nv, nf = int(tokens[0][0]), int(tokens[0][1])
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for row in tokens[1:1 + nv]:
        points.InsertNextPoint(*[float(x) for x in row[:3]])
    polys, lines, verts = vtkCellArray(), vtkCellArray(), vtkCellArray()
    for row in tokens[1 + nv:1 + nv + nf]:
        ids = [int(x) for x in row[1:1 + int(row[0])]]
        target = verts if len(ids) == 1 else (lines if len(ids) == 2 else polys)
        target.InsertNextCell(len(ids))
        for i in ids:
            target.InsertCellPoint(i)
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(polys)
    mesh.SetLines(lines)
    mesh.SetVerts(verts)
    return mesh


def filters():
    """(name, algorithm, needs) for every filter; needs: 'seeds' for the
    segmentation (it takes Seed Selection's output)."""
    geodesic = vtkMeshSegGeodesicDistance()
    return [("curvatures", vtkMeshSegCurvatures()), ("geodesic", geodesic),
            ("feature points", vtkMeshSegFeaturePoints()), ("seeds", vtkMeshSegSeedSelection()),
            ("segmentation", vtkMeshSegSegmentation()),
            ("point guided", vtkMeshSegPointGuidedSegmentation())]


def first_face_point(mesh):
    polys = mesh.GetPolys()
    if polys.GetNumberOfCells() == 0:
        return 0
    return int(vtk_to_numpy(polys.GetConnectivityArray())[0])


def run_filters(mesh, expect, message):
    """Runs every filter on `mesh`; returns the point-guided output."""
    result = None
    for name, algorithm in filters():
        if name == "segmentation":
            seeds = vtkMeshSegSeedSelection()
            seeds.SetInputData(mesh)
            run(seeds)
            if expect == "ok":
                algorithm.SetInputConnection(seeds.GetOutputPort(0))
            else:
                algorithm.SetInputData(mesh)  # no SeedId: the mesh's own error comes first
        else:
            algorithm.SetInputData(mesh)
        if name == "geodesic":
            algorithm.AddSourceId(first_face_point(mesh))
        m = run(algorithm)
        out = algorithm.GetOutput()
        if expect == "error":
            check(m.errors, "%s: an error" % name)
            if name != "segmentation" and m.errors:
                check(any(message in e for e in m.errors),
                      "%s: the error names the problem (%r in %r)" % (name, message, m.errors))
            check(out.GetNumberOfPoints() == 0 and out.GetNumberOfCells() == 0,
                  "%s: empty output after an error" % name)
            continue
        check(not m.errors, "%s: no error (got %r)" % (name, m.errors))
        check(out.GetNumberOfPoints() == mesh.GetNumberOfPoints(), "%s: every input point" % name)
        check(out.GetNumberOfCells() == mesh.GetNumberOfCells(), "%s: every input cell" % name)
        arrays = {"curvatures": "MeanCurvature", "geodesic": "GeodesicDistance",
                  "feature points": "AverageGeodesicDistance", "seeds": "SeedId",
                  "segmentation": "SegmentId", "point guided": "SegmentId"}
        a = out.GetPointData().GetArray(arrays[name])
        check(a is not None and a.GetNumberOfTuples() == mesh.GetNumberOfPoints(),
              "%s: %s for every point" % (name, arrays[name]))
        if name in ("segmentation", "point guided"):
            check_labels(name, mesh, out)
        if name == "point guided":
            result = out
    return result


def check_labels(name, mesh, out):
    labels = out.GetCellData().GetArray("SegmentId")
    check(labels is not None and labels.GetNumberOfTuples() == mesh.GetNumberOfCells(),
          "%s: a cell SegmentId per input cell" % name)
    if labels is None:
        return
    n = out.GetFieldData().GetArray("NumberOfSegments").GetValue(0)
    first_poly = mesh.GetNumberOfVerts() + mesh.GetNumberOfLines()
    values = vtk_to_numpy(labels)[first_poly:first_poly + mesh.GetNumberOfPolys()]
    check(values.size == 0 or (values.min() >= 0 and values.max() < n),
          "%s: every face has a label in [0, %d) (got %s..%s)" % (
              name, n, values.min() if values.size else None, values.max() if values.size else None))


def face_labels(out, mesh):
    first = mesh.GetNumberOfVerts() + mesh.GetNumberOfLines()
    return vtk_to_numpy(out.GetCellData().GetArray("SegmentId"))[first:first + mesh.GetNumberOfPolys()]


def read(file):
    reader = vtkMeshSegOFFReader()
    reader.SetFileName(file)
    m = run(reader)
    return reader.GetOutput(), m


def segment(file):
    mesh, _ = read(file)
    f = vtkMeshSegPointGuidedSegmentation()
    f.SetInputData(mesh)
    run(f)
    return mesh, face_labels(f.GetOutput(), mesh)


def rand_error(mesh, a, b):
    metrics = vtkMeshSegSegmentationMetrics()
    assert metrics.SetMesh(mesh)
    assert metrics.Compare(numpy_to_vtk(np.asarray(a, np.int32), deep=True),
                           numpy_to_vtk(np.asarray(b, np.int32), deep=True))
    return metrics.GetRandIndexComplement()


print("case %s: %s" % (case_name, case["note"] or case["file"]))

# 1. The reader.
mesh, m = read(path)
if case["reader"] == "error":
    check(m.errors, "reader: an error")
    check(any(case["message"] in e for e in m.errors),
          "reader: the error names the problem (%r in %r)" % (case["message"], m.errors))
    check(mesh.GetNumberOfPoints() == 0 and mesh.GetNumberOfCells() == 0, "reader: empty output")
else:
    check(not m.errors, "reader: no error (got %r)" % m.errors)

# 2. The filters: on the reader's output, or on the file's data as it is
# when the reader refuses it (what a buggy upstream filter could produce).
result = None
if case["reader"] == "ok":
    result = run_filters(mesh, case["filters"], case["message"])
elif case["raw_message"]:
    raw = raw_polydata(open(path).read())
    run_filters(raw, "error", case["raw_message"])

# 3. The tool.
out_vtp = os.path.join(temp, case_name + ".vtp")
out_seg = os.path.join(temp, case_name + ".seg")
for f in (out_vtp, out_seg):
    if os.path.exists(f):
        os.remove(f)
p = subprocess.run([tool, "segment", path, "-o", out_vtp, "--labels", out_seg],
                   capture_output=True, text=True, timeout=300)
check(not [f for f in os.listdir(temp) if "partial" in f], "tool: no partial file left")
tool_expect = "error" if "error" in (case["reader"], case["filters"]) else "ok"
if tool_expect == "error":
    check(p.returncode != 0, "tool: non-zero exit status")
    check(case["message"] in p.stderr, "tool: the message on standard error (%r in %r)" % (
        case["message"], p.stderr))
    check(not os.path.exists(out_vtp) and not os.path.exists(out_seg), "tool: no output file left")
else:
    check(p.returncode == 0, "tool: exit status 0 (got %d: %s)" % (p.returncode, p.stderr))
    if p.returncode == 0:
        labels = [int(x) for x in open(out_seg).read().split()]
        check(len(labels) == mesh.GetNumberOfPolys(), "tool: one label per face (%d for %d)" % (
            len(labels), mesh.GetNumberOfPolys()))
        check(min(labels) >= 0, "tool: every face has a label")
        check(result is None or list(face_labels(result, mesh)) == labels,
              "tool: the labels of the filter")

# 4. What this case must give beyond covering every face.
sphere_path = os.path.join(corpus, "sphere.off")
if case_name == "duplicated_vertices" and result is not None:
    sphere, reference = segment(sphere_path)
    labels = face_labels(result, mesh)
    error = rand_error(sphere, reference, labels)
    print("soup vs sphere: 1 - RI %.4g" % error)
    check(error < 0.02, "the soup segments like the sphere it was made of")
    check(len(set(labels)) == len(set(reference)), "the soup has the sphere's number of segments")
if case_name == "inconsistent_orientation" and result is not None:
    _, reference = segment(sphere_path)
    check(list(face_labels(result, mesh)) == list(reference),
          "flipped faces change nothing: the sphere's labels exactly")
    # OrientFaces writes consistent faces: each edge is used once each way.
    f = vtkMeshSegCurvatures()
    f.SetInputData(mesh)
    f.OrientFacesOn()
    run(f)
    conn = vtk_to_numpy(f.GetOutput().GetPolys().GetConnectivityArray()).reshape(-1, 3)
    directed = {(int(t[k]), int(t[(k + 1) % 3])) for t in conn for k in range(3)}
    check(len(directed) == 3 * len(conn) and all((b, a) in directed for a, b in directed),
          "OrientFaces: every edge used once in each direction")
    check(f.GetOutput().GetNumberOfCells() == mesh.GetNumberOfCells(), "OrientFaces keeps the cells")
if case_name == "duplicated_faces" and result is not None:
    labels = face_labels(result, mesh)
    n = len(labels)
    check(labels[n - 3] == labels[5] and labels[n - 2] == labels[9] and labels[n - 1] == labels[0],
          "a repeated face gets the label of the face it repeats")
if case_name == "components" and result is not None:
    labels = face_labels(result, mesh)
    sphere, _ = read(sphere_path)
    n1 = sphere.GetNumberOfPolys()
    n2 = (len(labels) - 1 - n1)
    parts = [set(labels[:n1]), set(labels[n1:n1 + n2]), set(labels[-1:])]
    check(all(not (parts[i] & parts[j]) for i in range(3) for j in range(i + 1, 3)),
          "no segment spans two components (%r)" % parts)
    isolated = vtk_to_numpy(result.GetPointData().GetArray("SegmentId"))[-2:]
    print("isolated vertices' point SegmentId:", list(isolated))
if case_name == "one_triangle" and result is not None:
    check(result.GetFieldData().GetArray("NumberOfSegments").GetValue(0) == 1, "one triangle: one segment")
if case_name == "zero_area_and_needles" and result is not None:
    d = vtkMeshSegGeodesicDistance()
    d.SetInputData(mesh)
    d.AddSourceId(0)
    run(d)
    g = vtk_to_numpy(d.GetOutput().GetPointData().GetArray("GeodesicDistance"))
    pts = vtk_to_numpy(mesh.GetPoints().GetData())
    euclid = np.linalg.norm(pts - pts[0], axis=1)
    # The last point is only in a zero-area face: once that is removed it
    # belongs to no face and has no distance.
    print("distance of the point only in a zero-area face:", g[-1])
    g, euclid = g[:-1], euclid[:-1]
    # The needle's apex is reached through the needle from its end at (0, 1),
    # the grid's corner above point 0: 1 + |corner - apex|.
    corner = np.array([0.0, 1.0, 0.0])
    euclid[-1] = 1.0 + np.linalg.norm(pts[-2] - corner)
    check(np.all(np.isfinite(g)), "needles: finite distances")
    check(np.max(np.abs(g - euclid)) < 1e-6 * max(1.0, euclid.max()),
          "needles: exact geodesics on the flat grid are Euclidean (max error %g)" % np.max(np.abs(g - euclid)))

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("case %s: all checks passed" % case_name)
