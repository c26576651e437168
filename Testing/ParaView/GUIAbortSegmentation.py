"""Runs inside the ParaView GUI (paraview --script=this --exit; see
TestGUIAbort.py): segments a Loop-subdivided Data/animal.off while the test
plugin MeshSegTestAbortClicker presses the abort button, then applies again
after a parameter change, and writes what happened to a JSON report."""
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
    animal = OpenDataFile(os.path.join(os.environ["MESHSEG_DATA_DIR"], "animal.off"))  # noqa: F405
    mesh = LoopSubdivision(Input=animal, NumberofSubdivisions=int(os.environ["MESHSEG_SUBDIVISIONS"]))  # noqa: F405
    UpdatePipeline(proxy=mesh)  # noqa: F405
    report["faces"] = mesh.GetDataInformation().GetNumberOfCells()
    segments = PointGuidedSegmentation(Input=mesh)  # noqa: F405

    # First run: the clicker presses the abort button at its percentage.
    start = time.time()
    UpdatePipeline(proxy=segments)  # noqa: F405
    report["aborted_seconds"] = time.time() - start
    report["aborted_cells"] = segments.GetDataInformation().GetNumberOfCells()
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
