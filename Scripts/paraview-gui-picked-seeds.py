"""The ParaView guide's steps (Documentation/ParaView.md), scripted in the ParaView GUI (for its picture).

Run inside the GUI from the repository's root, leaving it open:
    MESHSEG_PLUGIN=build/lib/paraview-plugins/MeshSeg/MeshSeg.so \
      paraview --dr --script=Scripts/paraview-gui-picked-seeds.py
(the GUI runs the script without __file__: Data/ is looked up from the
current folder, or MESHSEG_DATA_DIR).
It does what the clicks do: opens Data/animal.off, selects seven points (the
ids a click on each foot, the head, the tail tip and the back picks), extracts
them with Extract Selection and applies Point Guided Segmentation with the
extracted points as its Seed Points input. Under Xvfb, `import -window root`
then takes the picture of the whole window.
"""
import os

from paraview.simple import *  # noqa: F401,F403

data = os.environ.get("MESHSEG_DATA_DIR", os.path.join(os.getcwd(), "Data"))
LoadPlugin(os.environ["MESHSEG_PLUGIN"], remote=False, ns=globals())
mesh = OpenDataFile(os.path.join(data, "animal.off"))  # noqa: F405
RenameSource("animal.off", mesh)  # noqa: F405
view = GetActiveViewOrCreate("RenderView")  # noqa: F405
Show(mesh, view)  # noqa: F405
SetActiveSource(mesh)  # noqa: F405
# Vertices nearest to the picks of Examples/Python/picked_seeds.py.
SelectIDs(IDs=[0, 1, 0, 22, 0, 7, 0, 28, 0, 2587, 0, 2987, 0, 2651], FieldType="POINT", Source=mesh)  # noqa: F405
picked = ExtractSelection(Input=mesh)  # noqa: F405
Show(picked, view)  # noqa: F405
segments = PointGuidedSegmentation(Input=mesh, SeedPoints=picked)  # noqa: F405
display = Show(segments, view)  # noqa: F405
Show(OutputPort(segments, 1), view)  # noqa: F405
Hide(mesh, view)  # noqa: F405
Hide(picked, view)  # noqa: F405
display.SetScalarBarVisibility(view, True)
view.CameraPosition = [1.0, -2.4, -0.5]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
ResetCamera(view)  # noqa: F405
SetActiveSource(segments)  # noqa: F405
Render(view)  # noqa: F405
