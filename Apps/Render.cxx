// SPDX-License-Identifier: BSD-3-Clause
#include "Render.h"

#include "Display.h"

#include "vtkMeshSegSegmentColors.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkVariant.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>

namespace meshsegapp
{
vtkSmartPointer<vtkImageData> RenderToImage(vtkPolyData* mesh, const RenderOptions& options, std::string& error)
{
  if (!EnsureDisplay(error))
  {
    return nullptr; // VTK's X render window would abort the process
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();

  if (!options.ArrayName.empty())
  {
    vtkDataArray* array = mesh->GetCellData()->GetArray(options.ArrayName.c_str());
    bool cells = array != nullptr;
    if (!array)
    {
      array = mesh->GetPointData()->GetArray(options.ArrayName.c_str());
    }
    if (!array)
    {
      error = "no point or cell array named '" + options.ArrayName + "' to colour by";
      return nullptr;
    }
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUseCellFieldData();
    if (!cells)
    {
      mapper->SetScalarModeToUsePointFieldData();
    }
    mapper->SelectColorArray(options.ArrayName.c_str());
    vtkNew<vtkLookupTable> lut;
    if (options.Categorical)
    {
      // Distinct colours, never shared by neighbouring segments, grey only
      // for -1 (in no segment).
      vtkMeshSegSegmentColors::BuildLookupTable(mesh, array, lut);
    }
    else
    {
      double range[2];
      array->GetRange(range, 0);
      lut->SetHueRange(0.667, 0.0);
      lut->SetTableRange(range);
      lut->Build();
      mapper->SetScalarRange(range);
    }
    mapper->SetLookupTable(lut);
    mapper->UseLookupTableScalarRangeOn();
  }

  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.85, 0.80);
  actor->GetProperty()->SetInterpolationToFlat();
  if (options.Edges)
  {
    actor->GetProperty()->EdgeVisibilityOn();
    actor->GetProperty()->SetEdgeColor(0.2, 0.2, 0.2);
  }

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  // Z up, looking along +Y from the front, then turned by azimuth/elevation.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, -1.0, 0.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->Azimuth(options.Azimuth);
  camera->Elevation(options.Elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
  if (!options.Caption.empty())
  {
    vtkNew<vtkTextActor> caption;
    caption->SetInput(options.Caption.c_str());
    caption->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
    caption->GetTextProperty()->SetFontSize(std::max(10, options.Height / 12));
    caption->GetTextProperty()->SetVerticalJustificationToTop();
    caption->SetPosition(4.0, options.Height - 4.0);
    renderer->AddActor2D(caption);
  }

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  window->SetSize(options.Width, options.Height);
  window->SetMultiSamples(0);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkSmartPointer<vtkImageData> image = grab->GetOutput();
  return image;
}

bool WritePNG(vtkImageData* image, const std::string& path, std::string& error)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetCompressionLevel(9);
  writer->SetFileName(path.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

bool RenderToPNG(
  vtkPolyData* mesh, const std::string& path, const RenderOptions& options, std::string& error)
{
  vtkSmartPointer<vtkImageData> image = RenderToImage(mesh, options, error);
  return image && WritePNG(image, path, error);
}
}
