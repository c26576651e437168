// SPDX-License-Identifier: BSD-3-Clause
// For the C++ tests of vtkMeshSegMeshReader: a tetrahedron as .vtp and as
// legacy .vtk, scratch files, and reading with the reader's errors caught: a
// good file gives 4 points and 4 faces without error, a bad one an error
// holding a given text, an error code and an empty output.
#ifndef MeshSegTestMeshReader_h
#define MeshSegTestMeshReader_h

#include "MeshSegTestCheck.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkMeshSegMeshReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace MeshSegTestMeshReader
{
const char* const VTP = "<?xml version=\"1.0\"?>\n"
                        "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n"
                        "<Piece NumberOfPoints=\"4\" NumberOfPolys=\"4\">\n<Points>\n"
                        "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
                        "0 0 0 1 0 0 0 1 0 0 0 1</DataArray>\n</Points>\n<Polys>\n"
                        "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">"
                        "0 2 1 0 1 3 0 3 2 1 2 3</DataArray>\n"
                        "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3 6 9 12</DataArray>\n"
                        "</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n";
const std::string Legacy = "# vtk DataFile Version 3.0\ntetrahedron\nASCII\nDATASET POLYDATA\n"
                           "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nPOLYGONS 4 16\n";
const std::string LegacyFaces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

/// The scratch folder of test `test` (made if missing).
inline std::string TestFolder(const std::string& test)
{
  const char* temp = std::getenv("MESHSEG_TEMP_DIR");
  const std::string folder = std::string(temp ? temp : ".") + "/" + test;
  std::filesystem::create_directories(folder);
  return folder;
}

/// `text` with its first `from` replaced by `to`.
inline std::string Replaced(std::string text, const std::string& from, const std::string& to)
{
  const auto at = text.find(from);
  CHECK(at != std::string::npos, "the file holds '" << from << "'");
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

/// Writes `bytes` to `path`; the path.
inline std::string WriteFile(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}


/// Errors of a reader and its executive: how many, and the first message.
struct Errors
{
  int Count = 0;
  std::string First;
  static void OnError(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<Errors*>(clientData);
    if (self->Count++ == 0 && callData)
    {
      self->First = static_cast<const char*>(callData);
    }
  }
};

/// Reads `path` (piece `piece` of `pieces`) with `reader`; the errors seen.
inline Errors Read(vtkMeshSegMeshReader* reader, const std::string& path, int piece = 0, int pieces = 1)
{
  Errors errors;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(&errors);
  callback->SetCallback(&Errors::OnError);
  const unsigned long a = reader->AddObserver(vtkCommand::ErrorEvent, callback);
  const unsigned long e = reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, callback);
  reader->SetFileName(path.c_str());
  reader->UpdatePiece(piece, pieces, 0);
  reader->RemoveObserver(a);
  reader->GetExecutive()->RemoveObserver(e);
  if (errors.Count > 0)
  {
    std::cout << "expected error seen: " << errors.First.substr(errors.First.find("): ") + 3);
  }
  return errors;
}

/// A good tetrahedron: 4 points, 4 triangles, no error.
inline void CheckTetrahedron(const std::string& path)
{
  vtkNew<vtkMeshSegMeshReader> reader;
  const Errors errors = Read(reader, path);
  vtkPolyData* mesh = reader->GetOutput();
  CHECK(errors.Count == 0 && reader->GetErrorCode() == vtkErrorCode::NoError, path << " reads");
  CHECK(mesh->GetNumberOfPoints() == 4 && mesh->GetNumberOfPolys() == 4 && mesh->GetNumberOfCells() == 4,
    path << ": 4 points and 4 faces, got " << mesh->GetNumberOfPoints() << " and " << mesh->GetNumberOfCells());
}

/// A bad file: one error whose message holds `text`, error code `code`, an
/// empty output.
inline void CheckRefused(const std::string& path, const std::string& text, unsigned long code)
{
  vtkNew<vtkMeshSegMeshReader> reader;
  const Errors errors = Read(reader, path);
  vtkPolyData* mesh = reader->GetOutput();
  CHECK(errors.Count > 0 && errors.First.find(text) != std::string::npos,
    path << ": the first error names '" << text << "', got: " << errors.First);
  CHECK(reader->GetErrorCode() == code,
    path << ": error code " << vtkErrorCode::GetStringFromErrorCode(code) << ", got "
         << vtkErrorCode::GetStringFromErrorCode(reader->GetErrorCode()));
  CHECK(mesh->GetNumberOfPoints() == 0 && mesh->GetNumberOfCells() == 0, path << ": empty output");
}
}

#endif
