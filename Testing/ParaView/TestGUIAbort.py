"""Abort from the ParaView GUI: an aborted MeshSeg filter ends with an empty
output, the GUI stays usable, and the next Apply runs it whole.

usage: TestGUIAbort.py script|apply|click PARAVIEW PLUGIN CLICKER_PLUGIN DATA_DIR OUTPUT_DIR

Every mode loads the test plugin MeshSegTestAbortClicker, which logs when
the abort button is enabled and disabled, so when each MeshSeg algorithm
runs (pqMeshSegTestAbortClicker.h).

script and apply abort deterministically, through the test hook of
vtkMeshSegProgress.h: MESHSEG_TEST_ABORT_AT=0.3 with
MESHSEG_TEST_ABORT_CLASS=vtkMeshSegPointGuidedSegmentation sets the
segmentation's AbortExecute flag, as the button does, the first time its
progress reaches 0.3; what follows is the GUI's own reaction
(Plugin/pqMeshSegAbortBehavior.h). The mesh: Data/animal.off.

script: `paraview --script=GUIAbortSegmentation.py`: the aborted run has an
  empty output, stopped at a progress in [0.3, 1), and the GUI cleared its
  flag; the run after it (a parameter changed, paraview.simple) segments the
  whole mesh.
apply: ParaView's test player replays GUIAbortApply.xml: Apply (the reader
  of the mesh), Filters > Alphabetical > Point Guided Segmentation, Apply
  (aborted), Apply again with no change (the button is highlighted after an
  abort): a whole run, and no other run (a render must not restart the
  aborted filter); the picture of the view then shows the segments in
  colour.
click: the real button. As script, but the clicker posts a mouse click on the
  abort button once the segmentation reports 5 percent; the click only
  stops the filter if the plugin's GUI part enabled the button, let Qt
  deliver the click during the execution and set the algorithm's flag. The
  mesh: Data/animal.off Loop-subdivided twice (96k faces), so that the run
  lasts long after the click; nothing is timed.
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

# The hook's and the clicker's settings of this mode only.
env = {k: v for k, v in os.environ.items() if not k.startswith("MESHSEG_TEST_")}
env.update(MESHSEG_PLUGIN=plugin, MESHSEG_CLICKER_PLUGIN=clicker, MESHSEG_DATA_DIR=data,
           MESHSEG_GUI_OUTPUT=out, MESHSEG_TEST_CLICK_TEXT="MeshSegPointGuidedSegmentation",
           MESHSEG_TEST_CLICK_LOG=log_file)
if mode == "click":
    env.update(MESHSEG_SUBDIVISIONS="2", MESHSEG_TEST_CLICK_AT="5")
else:
    env.update(MESHSEG_SUBDIVISIONS="0", MESHSEG_TEST_ABORT_AT="0.3",
               MESHSEG_TEST_ABORT_CLASS="vtkMeshSegPointGuidedSegmentation")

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


if mode in ("script", "click"):
    status, log = run_paraview(["--script=" + os.path.join(here, "GUIAbortSegmentation.py")])
    events = clicker_log()
    if status != 0 or not os.path.exists(report_file):
        print(log)
        sys.exit("paraview failed or wrote no report")
    with open(report_file) as f:
        report = json.load(f)
    print(report)
    assert report.get("stage") == "done", report
    # The reader, the aborted run (clicked while the button was enabled, in
    # mode click), the whole run; the button disabled after each.
    executions = runs(events)
    assert [r[2] for r in executions] == [False, mode == "click", False], events
    assert all(r[1] is not None for r in executions), events
    faces = report["faces"]
    assert faces > (90000 if mode == "click" else 1000), report
    assert report["aborted_cells"] == 0, report
    # The filter's progress stopped on its way (only the pipeline's own end,
    # 1.0, follows): in mode script at its first value of 0.3 or more.
    progress = report["aborted_progress"]
    ran = [p for p in progress if p < 1.0]
    assert ran and progress[len(ran):] == [1.0] * (len(progress) - len(ran)), progress
    if mode == "script":
        assert ran[-1] >= 0.3 and all(p < 0.3 for p in ran[:-1]), progress
    # The GUI cleared the abort flag after the run.
    assert report["abort_flag_after"] == 0, report
    assert report["full_cells"] == faces and report["segments"] >= 2, report
    print("aborted at progress %.3f after %.2f s, whole run %.2f s (%d faces)"
          % (ran[-1], report["aborted_seconds"], report["full_seconds"], faces))
elif mode == "apply":
    # The mesh as a file for --data (the reader is applied by the first click).
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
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
    mesh_file = os.path.join(out, "animal.vtk")
    writer = vtkPolyDataWriter()
    writer.SetInputData(mesh)
    writer.SetFileName(mesh_file)
    writer.SetFileTypeToBinary()
    writer.Write()
    faces = mesh.GetNumberOfCells()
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
    # The aborted run and the whole run after Apply, nothing else: without
    # the abort, the last Apply (no property changed) would run nothing.
    assert [r[2] for r in executions] == [False, False], events
    assert all(r[1] is not None for r in executions), events
    aborted = (executions[0][1] - executions[0][0]) / 1000.0
    full = (executions[1][1] - executions[1][0]) / 1000.0
    print("aborted after %.2f s, whole run after Apply %.2f s (%d faces)" % (aborted, full, faces))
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
