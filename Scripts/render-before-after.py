"""Renders one mesh segmented twice, side by side: with the merge's bend
measured next to each boundary (MergeBendRadius 0.01, no convex offset: the
defaults before the bend was read at the shape's scale) and with the
defaults. The README's before-and-after picture.

usage: PYTHONPATH=build/lib/python3/dist-packages \
       xvfb-run -a /usr/bin/python3 Scripts/render-before-after.py MESH OUT.png [AZIMUTH [ELEVATION]]
(Debian's Python, the one of ParaView's VTK; xvfb-run without a display)
"""
import sys

from meshseg import vtkMeshSegMeshReader, vtkMeshSegPointGuidedSegmentation, vtkMeshSegSegmentColors
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

mesh, out = sys.argv[1], sys.argv[2]
azimuth = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0
elevation = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0

reader = vtkMeshSegMeshReader()
reader.SetFileName(mesh)
reader.Update()
if reader.GetErrorCode():
    sys.exit("render-before-after.py: cannot read " + mesh)

window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(1200, 600)
camera = None
for side, (bend_radius, convex_weight) in enumerate(((0.01, 0.0), (None, None))):
    segmentation = vtkMeshSegPointGuidedSegmentation()
    segmentation.SetInputConnection(reader.GetOutputPort())
    if bend_radius is not None:
        segmentation.SetMergeBendRadius(bend_radius)
        segmentation.SetMergeConvexWeight(convex_weight)
    segmentation.Update()
    segments = segmentation.GetOutput()
    count = int(segments.GetFieldData().GetArray("NumberOfSegments").GetValue(0))
    print("%s: %d segments" % ("before" if side == 0 else "defaults", count))
    lut = vtkLookupTable()
    vtkMeshSegSegmentColors.BuildLookupTable(segments, segments.GetCellData().GetArray("SegmentId"), lut)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(segments)
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray("SegmentId")
    mapper.SetLookupTable(lut)
    mapper.UseLookupTableScalarRangeOn()
    actor = vtkActor()
    actor.SetMapper(mapper)
    renderer = vtkRenderer()
    renderer.SetViewport(0.5 * side, 0.0, 0.5 * side + 0.5, 1.0)
    renderer.SetBackground(1.0, 1.0, 1.0)
    renderer.AddActor(actor)
    if camera is None:
        renderer.ResetCamera()
        camera = renderer.GetActiveCamera()
        camera.Azimuth(azimuth)
        camera.Elevation(elevation)
        camera.OrthogonalizeViewUp()
        renderer.ResetCamera()
    else:
        renderer.SetActiveCamera(camera)  # both halves from the same view
    window.AddRenderer(renderer)
window.Render()
grab = vtkWindowToImageFilter()
grab.SetInput(window)
writer = vtkPNGWriter()
writer.SetFileName(out)
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
