"""Segments Data/animal.off with the automatic seeds and saves a picture.

usage: segment_animal.py OUTPUT_DIR [MESH.off]

Writes OUTPUT_DIR/animal_segments.png (faces coloured by segment, seeds as
spheres) and OUTPUT_DIR/animal.seg (one label per line, line i for face i).
"""
import os
import sys

import numpy as np
from meshseg import vtkMeshSegOFFReader, vtkMeshSegPointGuidedSegmentation, vtkMeshSegSegmentColors
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)

out = sys.argv[1]
mesh_file = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "animal.off")
os.makedirs(out, exist_ok=True)

reader = vtkMeshSegOFFReader()
reader.SetFileName(mesh_file)
segmentation = vtkMeshSegPointGuidedSegmentation()
segmentation.SetInputConnection(reader.GetOutputPort())
segmentation.Update()
segments = segmentation.GetOutput()
labels = vtk_to_numpy(segments.GetCellData().GetArray("SegmentId"))
k = int(segments.GetFieldData().GetArray("NumberOfSegments").GetValue(0))
print("%d faces, %d segments, faces per segment: %s" % (len(labels), k, np.bincount(labels, minlength=k).tolist()))
with open(os.path.join(out, "animal.seg"), "w") as f:
    f.write("".join("%d\n" % label for label in labels))

# One colour per segment (an indexed lookup table, neighbours never alike).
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

seed_mapper = vtkPolyDataMapper()
seed_mapper.SetInputData(segmentation.GetSeedsOutput())
seed_mapper.ScalarVisibilityOff()
seeds = vtkActor()
seeds.SetMapper(seed_mapper)
seeds.GetProperty().SetColor(0.1, 0.1, 0.1)
seeds.GetProperty().SetPointSize(12)
seeds.GetProperty().RenderPointsAsSpheresOn()

renderer = vtkRenderer()
renderer.AddActor(actor)
renderer.AddActor(seeds)
renderer.SetBackground(1, 1, 1)
camera = renderer.GetActiveCamera()
camera.SetPosition(1.0, -2.4, -0.5)
camera.SetFocalPoint(0, 0, 0)
camera.SetViewUp(0, 0, 1)
renderer.ResetCamera()
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.SetSize(480, 360)
window.AddRenderer(renderer)
window.Render()
grab = vtkWindowToImageFilter()
grab.SetInput(window)
writer = vtkPNGWriter()
writer.SetFileName(os.path.join(out, "animal_segments.png"))
writer.SetInputConnection(grab.GetOutputPort())
writer.Write()
print("wrote", os.path.join(out, "animal_segments.png"), "and", os.path.join(out, "animal.seg"))
