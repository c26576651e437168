"""Abort from the ParaView GUI: the status bar's abort button stops a MeshSeg
filter.

usage: TestGUIAbort.py PARAVIEW PLUGIN CLICKER_PLUGIN DATA_DIR OUTPUT_DIR

Runs `paraview --dr --script=GUIAbortSegmentation.py --exit` with the test
plugin MeshSegTestAbortClicker loaded, which posts a mouse click on the abort
button to the main window once Point Guided Segmentation reports
MESHSEG_TEST_ABORT_AT percent (pqMeshSegTestAbortClicker.h). The click only
stops the filter if the plugin's GUI part enabled the button, let Qt deliver
the click during the execution and set the algorithm's AbortExecute flag
(Plugin/pqMeshSegAbortBehavior.h). Checked: the button was enabled during the
run and disabled after it, the aborted run ended early with an empty output,
and the run after it (a parameter changed) segmented the whole mesh.
"""
import json
import os
import subprocess
import sys
import time

paraview, plugin, clicker, data, out = sys.argv[1:6]
out = os.path.join(out, "abort")
os.makedirs(out, exist_ok=True)
here = os.path.dirname(os.path.abspath(__file__))
report_file = os.path.join(out, "GUIAbortSegmentation.json")
log_file = os.path.join(out, "clicker.log")
for stale in (report_file, log_file):
    if os.path.exists(stale):
        os.remove(stale)

env = dict(os.environ, MESHSEG_PLUGIN=plugin, MESHSEG_CLICKER_PLUGIN=clicker, MESHSEG_DATA_DIR=data,
           MESHSEG_GUI_OUTPUT=out, MESHSEG_SUBDIVISIONS="2",
           MESHSEG_TEST_ABORT_AT="5", MESHSEG_TEST_ABORT_LOG=log_file)
start = time.time()
run = subprocess.run([paraview, "--dr", "--script=" + os.path.join(here, "GUIAbortSegmentation.py"), "--exit"],
                     env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=240)
log = run.stdout.decode(errors="replace")
print("paraview ran %.1f s, exit status %d" % (time.time() - start, run.returncode))
clicks = open(log_file).read().split("\n") if os.path.exists(log_file) else []
print("clicker:", clicks)
if run.returncode != 0 or not os.path.exists(report_file):
    print(log)
    sys.exit("paraview failed or wrote no report")
with open(report_file) as f:
    report = json.load(f)
print(report)
assert report.get("stage") == "done", report
# The button: enabled when the filter started, clicked while enabled during
# the first run, disabled again at its end (the second run enables it again).
click = [i for i, line in enumerate(clicks) if line.startswith("click MeshSegPointGuidedSegmentation ")]
assert len(click) == 1 and clicks[click[0]].endswith("enabled=1"), clicks
assert "enable-abort 1" in clicks[:click[0]], clicks
assert "enable-abort 0" in clicks[click[0]:], clicks
# The aborted run: empty output, over well before the whole run.
faces = report["faces"]
assert faces > 90000, report
assert report["aborted_cells"] == 0, report
assert report["full_cells"] == faces and report["segments"] >= 2, report
assert report["aborted_seconds"] < 0.5 * report["full_seconds"], report
print("aborted after %.2f s, whole run %.2f s (%d faces)" % (report["aborted_seconds"], report["full_seconds"], faces))
