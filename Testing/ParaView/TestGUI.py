"""Drives the ParaView GUI under X and compares its render view with a baseline.

usage: TestGUI.py script|apply PARAVIEW PLUGIN DATA_DIR BASELINE OUTPUT_DIR

script: `paraview --dr --script=GUISegmentAnimal.py --exit` segments
  Data/animal.off with paraview.simple inside the GUI, reports what the
  displays are (checked here) and saves a 400x300 picture of the view.
apply: ParaView's own test player replays GUIApplySegmentAnimal.xml, the clicks
  of a user: Apply (the reader of --data animal.off), the camera toolbar's +Y
  view, Filters > Alphabetical > Point Guided Segmentation, Apply. ParaView
  then saves its 300x300 test image of the view: it is given a baseline path
  that does not exist, which makes it write the image there (its own
  comparison, vtkTesting's, lets a whole segment change colour unnoticed).

The picture is compared with the baseline by vtkImageDifference with a
per-pixel threshold of 16 (see compare()).
"""
import json
import os
import subprocess
import sys
import time

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter

mode, paraview, plugin, data, baseline, out = sys.argv[1:7]
here = os.path.dirname(os.path.abspath(__file__))
out = os.path.join(out, mode)
os.makedirs(out, exist_ok=True)
picture = os.path.join(out, "GUISegmentAnimal.png")
report_file = os.path.join(out, "GUISegmentAnimal.json")
for stale in (picture, report_file):
    if os.path.exists(stale):
        os.remove(stale)


def run_paraview(arguments):
    env = dict(os.environ, MESHSEG_PLUGIN=plugin, MESHSEG_DATA_DIR=data, MESHSEG_GUI_OUTPUT=out)
    start = time.time()
    # --dr: no user settings or saved layout, so no dialogs and the same
    # defaults on every machine.
    run = subprocess.run([paraview, "--dr"] + arguments + ["--exit"], env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=240)
    print("paraview ran %.1f s, exit status %d" % (time.time() - start, run.returncode))
    return run.returncode, run.stdout.decode(errors="replace")


if mode == "script":
    status, log = run_paraview(["--script=" + os.path.join(here, "GUISegmentAnimal.py")])
    if status != 0 or not os.path.exists(report_file):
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
    assert report["seeds"][0] == "Points" and report["seeds"][1] >= 8, report
elif mode == "apply":
    status, log = run_paraview([
        "--plugin-search-paths=" + os.path.dirname(plugin), "--plugins=MeshSeg",
        "--data=" + os.path.join(data, "animal.off"),
        "--test-script=" + os.path.join(here, "GUIApplySegmentAnimal.xml"),
        "--test-baseline=" + picture, "--test-directory=" + out])
    # The player must have played every event; the comparison with the
    # missing baseline fails by design (status 1) after writing the picture.
    if "is finished. Success =  true" not in log or "ImageNotFound" not in log or not os.path.exists(picture):
        print(log)
        sys.exit("the GUI did not play the events or saved no picture")
else:
    sys.exit("unknown mode " + mode)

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
