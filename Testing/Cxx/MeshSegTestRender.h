// SPDX-License-Identifier: BSD-3-Clause
// Shared set-up of the image regression tests: read a bundled mesh, render a
// filter's output coloured by a point array with a fixed camera, compare with
// the baseline.
#ifndef MeshSegTestRender_h
#define MeshSegTestRender_h

#include "vtkMeshSegOFFReader.h"
#include "vtkMeshSegSegmentColors.h"

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkGlyph3D.h"
#include "vtkSphereSource.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace MeshSegTestRender
{
/// Data/<name>; empty when MESHSEG_DATA_DIR is not set.
inline std::string DataFile(const char* name)
{
  const char* data = std::getenv("MESHSEG_DATA_DIR");
  return data ? std::string(data) + "/" + name : std::string();
}

/// Data/<name> read as a mesh (an OFF file).
inline vtkSmartPointer<vtkPolyData> ReadDataMesh(const char* name)
{
  vtkNew<vtkMeshSegOFFReader> reader;
  reader->SetFileName(DataFile(name).c_str());
  reader->Update();
  return reader->GetOutput();
}

/// Adds small spheres at the points of `seeds` (for instance a seed output).
inline void AddGlyphs(vtkRenderer* renderer, vtkAlgorithmOutput* seeds, double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(12);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputConnection(seeds);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->ScalingOff();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.1, 0.1, 0.1);
  renderer->AddActor(actor);
}

/// Renders `filter`'s output coloured by point array `array` over [lo, hi]
/// (or, when `array` is null, plain with its edges) and compares with the
/// baseline. Returns the test's exit code.
inline int RenderAndCompare(int argc, char* argv[], vtkAlgorithm* filter, const char* array,
  double lo = 0.0, double hi = 1.0, vtkAlgorithmOutput* seeds = nullptr, bool categorical = false)
{
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);
  lut->SetTableRange(lo, hi);
  lut->SetNanColor(0.3, 0.3, 0.3, 1.0);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(filter->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  if (categorical)
  {
    // Cell labels, in the colours users see (meshseg render, the plugin).
    filter->Update();
    vtkPolyData* out = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0));
    vtkMeshSegSegmentColors::BuildLookupTable(out, out->GetCellData()->GetArray(array), lut);
    mapper->SetScalarModeToUseCellFieldData();
  }
  if (array)
  {
    mapper->SelectColorArray(array);
  }
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(lo, hi);
  mapper->SetUseLookupTableScalarRange(categorical);
  mapper->SetScalarVisibility(array != nullptr);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  if (!array)
  {
    actor->GetProperty()->SetColor(0.9, 0.75, 0.5);
    actor->GetProperty()->EdgeVisibilityOn();
    actor->GetProperty()->SetEdgeColor(0.3, 0.2, 0.1);
  }

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  if (seeds)
  {
    AddGlyphs(renderer, seeds, 0.06);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(2.0, -6.0, 3.0);
  camera->SetFocalPoint(0.2, 0.0, -0.1);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(400, 300);
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
}

#endif
