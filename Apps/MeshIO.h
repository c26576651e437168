// SPDX-License-Identifier: BSD-3-Clause
// Reading and writing meshes by file extension, for the meshseg tool.
#ifndef meshseg_apps_MeshIO_h
#define meshseg_apps_MeshIO_h

#include "vtkSmartPointer.h"

#include <string>

class vtkAlgorithm;
class vtkPolyData;
class vtkPolyDataAlgorithm;

namespace meshsegapp
{
/// Lower-case extension of a path without the dot ("off", "vtp" ...).
std::string Extension(const std::string& path);

/**
 * Reads .off, .ply, .obj, .stl, .vtp or .vtk (legacy, polydata only) by
 * extension and checks it: vtkMeshSegMeshReader. On failure returns nullptr
 * and sets `error` to the reader's message, which names the file.
 */
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path, std::string& error);

/**
 * Updates `algorithm`, collecting its error events (and its executive's): on
 * failure returns false with `error` holding the first VTK error message.
 */
bool RunAlgorithm(vtkAlgorithm* algorithm, std::string& error);

/**
 * Runs a point-data filter on `mesh`. When the mesh has polygons that are
 * not triangles, or strips, the filter runs on a triangulated copy (the
 * points are the same) and its new point arrays are copied onto `mesh`, so
 * that the result keeps the input's cells. Returns the result or nullptr.
 */
vtkSmartPointer<vtkPolyData> RunPointFilter(vtkPolyDataAlgorithm* filter, vtkPolyData* mesh, std::string& error);

/// Whether ReadMesh reads and WriteMesh writes files of extension `ext`
/// (vtp vtk ply stl obj off).
bool IsMeshFormat(const std::string& ext);

/**
 * Writes .vtp, .vtk, .ply, .stl, .obj or .off by extension, complete or not
 * at all (a failed write leaves no file). .ply, .stl, .obj and .off hold
 * faces only: a mesh with vertex or line cells is refused there. False and `error`
 * on failure.
 */
bool WriteMesh(vtkPolyData* mesh, const std::string& path, std::string& error);
}

#endif
