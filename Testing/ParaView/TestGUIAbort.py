"""Abort from the ParaView GUI: the status bar's abort button stops a MeshSeg
filter.

usage: TestGUIAbort.py script|apply PARAVIEW PLUGIN CLICKER_PLUGIN DATA_DIR OUTPUT_DIR

Both modes load the test plugin MeshSegTestAbortClicker, which posts a mouse
click on the abort button to the main window once Point Guided Segmentation
(not the reader) reports MESHSEG_TEST_ABORT_AT percent, and logs when the button is enabled
and disabled (pqMeshSegTestAbortClicker.h). The click only stops the filter
if the plugin's GUI part enabled the button, let Qt deliver the click during
the execution and set the algorithm's AbortExecute flag
(Plugin/pqMeshSegAbortBehavior.h). The mesh: Data/animal.off Loop-subdivided
twice (96k faces).

script: `paraview --script=GUIAbortSegmentation.py`: the aborted run has an
  empty output and ends well before the run after it (a parameter changed,
  paraview.simple), which segments the whole mesh.
apply: ParaView's test player replays GUIAbortApply.xml: Apply (the reader of
  the mesh), Filters > Alphabetical > Point Guided Segmentation, Apply (the
  clicker aborts it), Apply again with no change (the button is highlighted
  after an abort): a whole run, and no other run (a render must not restart
  the aborted filter); the picture of the view then shows the segments in
  colour. The run times come from the clicker's log.
"""
import json
import os
import re
import subprocess
import sys
import time

mode, paraview, plugin, clicker, data, out = sys.argv[1:7]
out = os.path.join(out, "abort-" + mode)
os.makedirs(out, exist_ok=True)
here = os.path.dirname(os.path.abspath(__file__))
report_file = os.path.join(out, "GUIAbortSegmentation.json")
log_file = os.path.join(out, "clicker.log")
picture = os.path.join(out, "GUIAbortApply.png")
for stale in (report_file, log_file, picture):
    if os.path.exists(stale):
        os.remove(stale)

env = dict(os.environ, MESHSEG_PLUGIN=plugin, MESHSEG_CLICKER_PLUGIN=clicker, MESHSEG_DATA_DIR=data,
           MESHSEG_GUI_OUTPUT=out, MESHSEG_SUBDIVISIONS="2",
           MESHSEG_TEST_ABORT_AT="5", MESHSEG_TEST_ABORT_TEXT="MeshSegPointGuidedSegmentation",
           MESHSEG_TEST_ABORT_LOG=log_file)


def run_paraview(arguments):
    start = time.time()
    run = subprocess.run([paraview, "--dr"] + arguments + ["--exit"], env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=240)
    print("paraview ran %.1f s, exit status %d" % (time.time() - start, run.returncode))
    return run.returncode, run.stdout.decode(errors="replace")


def clicker_log():
    lines = open(log_file).read().split("\n") if os.path.exists(log_file) else []
    print("clicker:", lines)
    events = []
    for line in lines:
        m = re.match(r"(.*) t=(\d+)$", line)
        if m:
            events.append((m.group(1), int(m.group(2))))
    return events


def runs(events):
    """(start ms, end ms, clicked) of each MeshSeg execution, from the
    button's enable/disable lines."""
    result = []
    for name, t in events:
        if name == "enable-abort 1":
            result.append([t, None, False])
        elif name == "enable-abort 0" and result:
            result[-1][1] = t
        elif name.startswith("click MeshSegPointGuidedSegmentation "):
            assert name.endswith("enabled=1") and result and result[-1][1] is None, events
            result[-1][2] = True
    return result


if mode == "script":
    status, log = run_paraview(["--script=" + os.path.join(here, "GUIAbortSegmentation.py")])
    events = clicker_log()
    if status != 0 or not os.path.exists(report_file):
        print(log)
        sys.exit("paraview failed or wrote no report")
    with open(report_file) as f:
        report = json.load(f)
    print(report)
    assert report.get("stage") == "done", report
    # The reader, the aborted run (clicked while the button was enabled), the
    # whole run; the button disabled after each.
    executions = runs(events)
    assert [r[2] for r in executions] == [False, True, False], events
    assert all(r[1] is not None for r in executions), events
    faces = report["faces"]
    assert faces > 90000, report
    assert report["aborted_cells"] == 0, report
    assert report["full_cells"] == faces and report["segments"] >= 2, report
    assert report["aborted_seconds"] < 0.5 * report["full_seconds"], report
    print("aborted after %.2f s, whole run %.2f s (%d faces)"
          % (report["aborted_seconds"], report["full_seconds"], faces))
elif mode == "apply":
    # The mesh as a file for --data (the reader is applied by the first click).
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkFiltersModeling import vtkLoopSubdivisionFilter
    from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
    words = [w for line in open(os.path.join(data, "animal.off"))
             for w in line.split("#")[0].split()]
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    values = words[4:]
    points = vtkPoints()
    for i in range(nv):
        points.InsertNextPoint(*(float(v) for v in values[3 * i:3 * i + 3]))
    polys = vtkCellArray()
    rest = values[3 * nv:]
    for f in range(nf):
        assert rest[4 * f] == "3"
        polys.InsertNextCell(3, [int(v) for v in rest[4 * f + 1:4 * f + 4]])
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(polys)
    subdivide = vtkLoopSubdivisionFilter()
    subdivide.SetInputData(mesh)
    subdivide.SetNumberOfSubdivisions(2)
    mesh_file = os.path.join(out, "animal-loop2.vtk")
    writer = vtkPolyDataWriter()
    writer.SetInputConnection(subdivide.GetOutputPort())
    writer.SetFileName(mesh_file)
    writer.SetFileTypeToBinary()
    writer.Write()
    faces = subdivide.GetOutput().GetNumberOfCells()
    # Both plugins loaded at startup, found through PV_PLUGIN_PATH.
    env["PV_PLUGIN_PATH"] = os.pathsep.join((os.path.dirname(plugin), os.path.dirname(clicker)))
    status, log = run_paraview([
        "--plugins=MeshSeg,MeshSegTestAbortClicker", "--data=" + mesh_file,
        "--test-script=" + os.path.join(here, "GUIAbortApply.xml"),
        "--test-baseline=" + picture, "--test-directory=" + out])
    events = clicker_log()
    # Every event played; the comparison with the missing baseline fails by
    # design after writing the picture (as in TestGUI.py).
    if "is finished. Success =  true" not in log or not os.path.exists(picture):
        print(log)
        sys.exit("the GUI did not play the events or saved no picture")
    executions = runs(events)
    # The aborted run and the whole run after Apply, nothing else.
    assert [r[2] for r in executions] == [True, False], events
    assert all(r[1] is not None for r in executions), events
    aborted = (executions[0][1] - executions[0][0]) / 1000.0
    full = (executions[1][1] - executions[1][0]) / 1000.0
    print("aborted after %.2f s, whole run after Apply %.2f s (%d faces)" % (aborted, full, faces))
    assert aborted < 0.5 * full, (aborted, full)
    # The picture shows the mesh (the segments' output), not an empty view.
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkPNGReader()
    reader.SetFileName(picture)
    reader.Update()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
    background = pixels[0]
    covered = (abs(pixels.astype(int) - background.astype(int)).sum(axis=1) > 30).mean()
    # Coloured by SegmentId (the displays were made on the aborted, empty
    # output): saturated pixels, where a solid colour would be grey.
    rgb = pixels.astype(int)
    coloured = ((rgb.max(axis=1) - rgb.min(axis=1)) > 60).mean()
    print("picture: %.1f%% of the pixels are not background, %.1f%% coloured"
          % (100 * covered, 100 * coloured))
    assert covered > 0.05 and coloured > 0.3 * covered, (covered, coloured)
else:
    sys.exit("unknown mode " + mode)
