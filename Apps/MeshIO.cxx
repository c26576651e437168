// SPDX-License-Identifier: BSD-3-Clause
#include "MeshIO.h"

#include "Commands.h"

#include "vtkMeshSegErrorObserver.h"
#include "vtkMeshSegMeshReader.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkDataObject.h"
#include "vtkPointData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkTriangleFilter.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLWriter.h"
#include "vtkTriangleStrip.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <functional>

namespace meshsegapp
{
bool RunQuietly(const std::function<bool()>& call, vtkObject* object, std::string& error)
{
  vtkMeshSegErrorObserver observer(object);
  if (!call() || observer.HasError())
  {
    error = observer.HasError() ? observer.GetFirstMessage() : "unknown error";
    return false;
  }
  return true;
}

bool RunAlgorithm(vtkAlgorithm* algorithm, std::string& error)
{
  vtkMeshSegErrorObserver observer(algorithm);
  algorithm->Update();
  if (observer.HasError())
  {
    error = observer.GetFirstMessage();
    return false;
  }
  return true;
}

vtkSmartPointer<vtkPolyData> RunPointFilter(vtkPolyDataAlgorithm* filter, vtkPolyData* mesh, std::string& error)
{
  bool triangles = mesh->GetNumberOfStrips() == 0;
  for (vtkIdType c = 0; triangles && c < mesh->GetNumberOfPolys(); ++c)
  {
    triangles = mesh->GetPolys()->GetCellSize(c) == 3;
  }
  vtkNew<vtkTriangleFilter> triangulate;
  if (triangles)
  {
    filter->SetInputData(mesh);
  }
  else
  {
    triangulate->SetInputData(mesh);
    triangulate->PassVertsOff();
    triangulate->PassLinesOff();
    filter->SetInputConnection(triangulate->GetOutputPort());
  }
  if (!RunAlgorithm(filter, error))
  {
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> result = vtkSmartPointer<vtkPolyData>::New();
  if (triangles)
  {
    result->ShallowCopy(filter->GetOutput());
    return result;
  }
  // Same points, other cells: carry the new point arrays over to the input.
  result->ShallowCopy(mesh);
  vtkPointData* computed = filter->GetOutput()->GetPointData();
  for (int a = 0; a < computed->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = computed->GetAbstractArray(a);
    if (array && array->GetName() && !mesh->GetPointData()->HasArray(array->GetName()))
    {
      result->GetPointData()->AddArray(array);
    }
  }
  if (computed->GetScalars() && computed->GetScalars()->GetName())
  {
    result->GetPointData()->SetActiveScalars(computed->GetScalars()->GetName());
  }
  return result;
}

std::string Extension(const std::string& path)
{
  return vtkMeshSegMeshReader::GetFileExtension(path);
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path, std::string& error)
{
  vtkNew<vtkMeshSegMeshReader> reader;
  reader->SetFileName(path.c_str());
  if (!RunAlgorithm(reader, error))
  {
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(reader->GetOutput());
  return mesh;
}

bool IsMeshFormat(const std::string& ext)
{
  for (const char* known : { "vtp", "vtk", "ply", "stl", "obj", "off" })
  {
    if (ext == known)
    {
      return true;
    }
  }
  return false;
}

namespace
{
/// Writes polygons and strips (as triangles) in the OFF format; false when
/// the file cannot be written.
bool WriteOFF(vtkPolyData* mesh, const std::string& path)
{
  std::ofstream os(path);
  if (!os)
  {
    return false;
  }
  os.precision(17);
  // The strips' triangles, every other one turned to keep the orientation.
  vtkNew<vtkCellArray> stripTriangles;
  vtkCellArray* strips = mesh->GetStrips();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (strips->InitTraversal(); strips->GetNextCell(npts, pts);)
  {
    vtkTriangleStrip::DecomposeStrip(static_cast<int>(npts), pts, stripTriangles);
  }
  vtkCellArray* polys = mesh->GetPolys();
  os << "OFF\n"
     << mesh->GetNumberOfPoints() << " " << polys->GetNumberOfCells() + stripTriangles->GetNumberOfCells()
     << " 0\n";
  double p[3];
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, p);
    os << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  for (vtkCellArray* faces : { polys, stripTriangles.GetPointer() })
  {
    for (faces->InitTraversal(); faces->GetNextCell(npts, pts);)
    {
      os << npts;
      for (vtkIdType j = 0; j < npts; ++j)
      {
        os << " " << pts[j];
      }
      os << "\n";
    }
  }
  return static_cast<bool>(os.flush());
}
}

bool WriteMesh(vtkPolyData* mesh, const std::string& path, std::string& error)
{
  const std::string ext = Extension(path);
  if ((ext == "ply" || ext == "stl" || ext == "obj" || ext == "off") && (mesh->GetNumberOfVerts() > 0 || mesh->GetNumberOfLines() > 0))
  {
    error = "cannot write '" + path + "': ." + ext + " holds faces only and the mesh has " +
      std::to_string(mesh->GetNumberOfVerts()) + " vertex and " + std::to_string(mesh->GetNumberOfLines()) +
      " line cells (write .vtp or .vtk)";
    return false;
  }
  // Written under another name and renamed when complete, so that a failed
  // write leaves no partial file behind.
  // (The PLY writer adds ".ply" to names without it: keep the extension.)
  const std::string partial =
    path.substr(0, path.size() - ext.size()) + "partial." + ext;
  int ok = 0;
  if (ext == "vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(partial.c_str());
    // Binary (inline, base64) with zlib: the appended mode of ParaView 5.11's
    // VTK 9.2 on Debian 12 writes files that it cannot read back.
    w->SetDataModeToBinary();
    w->SetCompressorTypeToZLib();
    ok = w->Write();
  }
  else if (ext == "vtk")
  {
    vtkNew<vtkPolyDataWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(partial.c_str());
    w->SetFileTypeToBinary();
    ok = w->Write();
  }
  else if (ext == "ply")
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(partial.c_str());
    ok = w->Write();
  }
  else if (ext == "stl")
  {
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(partial.c_str());
    ok = w->Write();
  }
  else if (ext == "obj")
  {
    vtkNew<vtkOBJWriter> w;
    w->SetInputData(mesh);
    w->SetFileName(partial.c_str());
    ok = w->Write();
  }
  else if (ext == "off")
  {
    ok = WriteOFF(mesh, partial);
  }
  else
  {
    error = "unknown output format '." + ext + "' of '" + path + "' (known: .vtp .vtk .ply .stl .obj .off)";
    return false;
  }
  if (!ok || std::rename(partial.c_str(), path.c_str()) != 0)
  {
    std::remove(partial.c_str());
    error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}
}
