"""Runs inside the ParaView GUI (paraview --script=this --exit; see
TestGUIAbort.py): segments Data/animal.off (Loop-subdivided
MESHSEG_SUBDIVISIONS times, none for 0) while it is aborted (by the test
plugin MeshSegTestAbortClicker pressing the abort button, or by the test hook
MESHSEG_TEST_ABORT_AT), then applies again after a parameter change, and
writes what happened to a JSON report."""
import json
import os
import time

from paraview.simple import *  # noqa: F401,F403

out = os.environ["MESHSEG_GUI_OUTPUT"]
report = {"stage": "start"}
try:
    LoadPlugin(os.environ["MESHSEG_PLUGIN"], remote=False, ns=globals())
    LoadPlugin(os.environ["MESHSEG_CLICKER_PLUGIN"], remote=False)
    report["stage"] = "plugins loaded"
    mesh = OpenDataFile(os.path.join(os.environ["MESHSEG_DATA_DIR"], "animal.off"))  # noqa: F405
    subdivisions = int(os.environ["MESHSEG_SUBDIVISIONS"])
    if subdivisions > 0:
        mesh = LoopSubdivision(Input=mesh, NumberofSubdivisions=subdivisions)  # noqa: F405
    UpdatePipeline(proxy=mesh)  # noqa: F405
    report["faces"] = mesh.GetDataInformation().GetNumberOfCells()
    segments = PointGuidedSegmentation(Input=mesh)  # noqa: F405
    algorithm = segments.GetClientSideObject()
    progress = []
    tag = algorithm.AddObserver("ProgressEvent", lambda caller, event: progress.append(caller.GetProgress()))

    # First run: aborted (the button, or the hook).
    start = time.time()
    UpdatePipeline(proxy=segments)  # noqa: F405
    report["aborted_seconds"] = time.time() - start
    report["aborted_cells"] = segments.GetDataInformation().GetNumberOfCells()
    # The filter's progress values, and whether the GUI cleared the flag.
    algorithm.RemoveObserver(tag)
    report["aborted_progress"] = progress
    report["abort_flag_after"] = algorithm.GetAbortExecute()
    report["stage"] = "aborted"

    # The user changes a parameter and applies again: a whole run.
    segments.MaximumNumberOfSeeds = 8
    start = time.time()
    UpdatePipeline(proxy=segments)  # noqa: F405
    report["full_seconds"] = time.time() - start
    info = segments.GetDataInformation()
    report["full_cells"] = info.GetNumberOfCells()
    fields = info.DataInformation.GetFieldDataInformation()
    report["segments"] = int(fields.GetArrayInformation("NumberOfSegments").GetComponentRange(0)[0])
    view = GetActiveViewOrCreate("RenderView")  # noqa: F405
    Show(segments, view)  # noqa: F405
    Render(view)  # noqa: F405
    report["stage"] = "done"
except Exception as error:  # reported to the test driver, which fails
    report["error"] = repr(error)
with open(os.path.join(out, "GUIAbortSegmentation.json"), "w") as f:
    json.dump(report, f)
