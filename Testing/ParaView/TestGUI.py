"""Drives the ParaView GUI under X: `paraview --dr --script=GUISegmentAnimal.py
--exit` segments Data/animal.off with the plugin; this script checks the
displays it reports and compares its picture of the render view with the
baseline (VTK's vtkImageDifference, as VTK's image tests do).

usage: TestGUI.py PARAVIEW PLUGIN DATA_DIR BASELINE OUTPUT_DIR
"""
import json
import os
import subprocess
import sys
import time

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

paraview, plugin, data, baseline, out = sys.argv[1:6]
here = os.path.dirname(os.path.abspath(__file__))
os.makedirs(out, exist_ok=True)
picture = os.path.join(out, "GUISegmentAnimal.png")
report_file = os.path.join(out, "GUISegmentAnimal.json")
for stale in (picture, report_file):
    if os.path.exists(stale):
        os.remove(stale)

env = dict(os.environ, MESHSEG_PLUGIN=plugin, MESHSEG_DATA_DIR=data, MESHSEG_GUI_OUTPUT=out)
start = time.time()
# --dr: no user settings or saved layout, so no dialogs and the same defaults
# on every machine.
run = subprocess.run([paraview, "--dr", "--script=" + os.path.join(here, "GUISegmentAnimal.py"), "--exit"],
                     env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=240)
print("paraview ran %.1f s, exit status %d" % (time.time() - start, run.returncode))
log = run.stdout.decode(errors="replace")
if run.returncode != 0 or not os.path.exists(report_file):
    print(log)
    sys.exit("paraview failed or wrote no report")

with open(report_file) as f:
    report = json.load(f)
print(report)
assert report.get("stage") == "done", report
assert report["reader"] == "MeshSegOFFReader", report
assert report["color"] == ["CELLS", "SegmentId"], report
assert report["categorical"] == 1, report
k = report["segments"]
assert k >= 2 and report["annotations"] == [s for i in range(k) for s in (str(i), str(i))], report
assert report["seeds"][0] == "Points" and report["seeds"][1] == 1 and report["seeds"][2] >= 8, report

test_image = vtkPNGReader()
test_image.SetFileName(picture)
test_image.Update()
valid = vtkPNGReader()
valid.SetFileName(baseline)
valid.Update()
dims = test_image.GetOutput().GetDimensions()
assert dims == valid.GetOutput().GetDimensions(), (dims, valid.GetOutput().GetDimensions())
diff = vtkImageDifference()
diff.SetInputConnection(test_image.GetOutputPort())
diff.SetImageConnection(valid.GetOutputPort())
# A per-pixel threshold of 16 (sum over RGB) instead of the default 105, which
# lets a whole segment turn from green to grey unnoticed; shifts of one pixel
# are still forgiven (AllowShift).
diff.SetThreshold(16)
diff.Update()
error = diff.GetThresholdedError()
print("image difference (thresholded error): %.3f" % error)
# Measured: 0 for a rerun, 233 for the picture shifted by 3 pixels, 1087
# with one segment recoloured.
if error > 10.0:
    writer = vtkPNGWriter()
    writer.SetFileName(os.path.join(out, "GUISegmentAnimal.diff.png"))
    writer.SetInputConnection(diff.GetOutputPort())
    writer.Write()
    sys.exit("the GUI's picture differs from %s (see %s)" % (baseline, out))
print("GUI segmentation as expected")
