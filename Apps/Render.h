// SPDX-License-Identifier: BSD-3-Clause
// Off-screen rendering of a mesh to a PNG, for the meshseg tool.
#ifndef meshseg_apps_Render_h
#define meshseg_apps_Render_h

#include "vtkSmartPointer.h"

#include <string>

class vtkImageData;
class vtkPolyData;

namespace meshsegapp
{
struct RenderOptions
{
  int Width = 800;
  int Height = 600;
  /// Array to colour by ("" = plain surface). Cell data is searched first.
  std::string ArrayName;
  /// Colour integer labels with a categorical palette instead of a ramp.
  bool Categorical = false;
  /// Camera rotation in degrees about the view-up axis and elevation.
  double Azimuth = 30.0;
  double Elevation = 20.0;
  /// Draw the mesh edges.
  bool Edges = false;
  /// Text drawn in the top left corner ("" = none).
  std::string Caption;
};

/// Renders `mesh` off screen into an RGB image, through the X display of
/// EnsureDisplay (Display.h): null with `error` when there is none.
vtkSmartPointer<vtkImageData> RenderToImage(vtkPolyData* mesh, const RenderOptions& options, std::string& error);

/// Writes an image as a PNG; false and `error` on failure.
bool WritePNG(vtkImageData* image, const std::string& path, std::string& error);

/// Renders `mesh` off screen and writes a PNG (see RenderToImage).
bool RenderToPNG(vtkPolyData* mesh, const std::string& path, const RenderOptions& options,
  std::string& error);
}

#endif
