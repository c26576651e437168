"""Runs inside the ParaView GUI (paraview --script=this --exit; see
TestGUI.py): loads the plugin, opens a mesh through the reader factory,
segments it, and saves the render view and what the displays are."""
import json
import os

from paraview.simple import *  # noqa: F401,F403

out = os.environ["MESHSEG_GUI_OUTPUT"]
report = {"stage": "start"}
try:
    LoadPlugin(os.environ["MESHSEG_PLUGIN"], remote=False, ns=globals())
    report["stage"] = "plugin loaded"
    mesh = OpenDataFile(os.path.join(os.environ["MESHSEG_DATA_DIR"], "animal.off"))  # noqa: F405
    report["reader"] = mesh.GetXMLName()
    view = GetActiveViewOrCreate("RenderView")  # noqa: F405
    Show(mesh, view)  # noqa: F405
    segments = PointGuidedSegmentation(Input=mesh)  # noqa: F405
    display = Show(segments, view)  # noqa: F405
    seeds = Show(OutputPort(segments, 1), view)  # noqa: F405
    Hide(mesh, view)  # noqa: F405
    report["stage"] = "segmented"
    report["color"] = list(display.ColorArrayName)
    report["categorical"] = int(display.LookupTable.InterpretValuesAsCategories)
    report["annotations"] = list(display.LookupTable.Annotations)
    report["seeds"] = ["Points" if seeds.Representation == "Points" else "other", float(seeds.PointSize)]
    info = segments.GetDataInformation().DataInformation.GetFieldDataInformation()
    report["segments"] = int(info.GetArrayInformation("NumberOfSegments").GetComponentRange(0)[0])

    # A fixed picture: no axes, a fixed camera from the side, a little below, so
    # that the legs and their seeds show.
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.CameraPosition = [1.0, -2.4, -0.5]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelProjection = 0
    view.CameraViewAngle = 30.0
    ResetCamera(view)  # noqa: F405
    Render(view)  # noqa: F405
    SaveScreenshot(os.path.join(out, "GUISegmentAnimal.png"), view, ImageResolution=[400, 300])  # noqa: F405
    report["stage"] = "done"
except Exception as error:  # reported to the test driver, which fails
    report["error"] = repr(error)
with open(os.path.join(out, "GUISegmentAnimal.json"), "w") as f:
    json.dump(report, f)
