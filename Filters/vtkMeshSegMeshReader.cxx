// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegMeshReader.h"

#include "vtkMeshSegErrorObserver.h"
#include "vtkMeshSegFileReader.h"
#include "vtkMeshSegLegacySizes.h"
#include "vtkMeshSegOFFReader.h"
#include "vtkMeshSegPLYReader.h"
#include "vtkMeshSegValidateMesh.h"
#include "vtkMeshSegXMLPolyDataReader.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

vtkStandardNewMacro(vtkMeshSegMeshReader);

namespace
{
/// Updates `algorithm` for the whole data (piece 0 of 1, also under MPI):
/// its first error, or an empty string.
std::string RunWhole(vtkAlgorithm* algorithm)
{
  vtkMeshSegErrorObserver error(algorithm);
  algorithm->UpdatePiece(0, 1, 0);
  return error.HasError() ? error.GetFirstMessage() : std::string();
}

/// Why VTK 9.2's vtkSTLReader must not read `path`, or an empty string.
/// It reads a file as binary STL unless vtksys calls it text (by its first
/// 256 bytes), and there allocates the points of the larger of the header's
/// triangle count and the count the file's size holds, unchecked: an 84-byte
/// file could announce 2^31 - 1 triangles (77 GB), and a file shorter than
/// the 84-byte header gave an arbitrary count. Such files are refused: a
/// binary STL file must hold the 80-byte header, the count, and at least as
/// many 50-byte triangles as the count announces.
std::string BinarySTLProblem(const std::string& path)
{
  if (vtksys::SystemTools::DetectFileType(path.c_str()) == vtksys::SystemTools::FileTypeText)
  {
    return std::string();
  }
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  unsigned char head[84];
  std::ifstream in(path, std::ios::binary);
  if (ec || !in.read(reinterpret_cast<char*>(head), sizeof(head)))
  {
    return "a binary STL file starts with an 80-byte header and a 4-byte triangle count, but the "
           "file has " +
      std::to_string(ec ? 0 : size) + " bytes";
  }
  const std::uint32_t count = static_cast<std::uint32_t>(head[80]) |
    (static_cast<std::uint32_t>(head[81]) << 8) | (static_cast<std::uint32_t>(head[82]) << 16) |
    (static_cast<std::uint32_t>(head[83]) << 24);
  const std::uintmax_t held = (size - sizeof(head)) / 50;
  if (count > held)
  {
    return "the binary STL header announces " + std::to_string(count) + " triangles, but the file's " +
      std::to_string(size) + " bytes hold " + std::to_string(held) +
      " (84 bytes of header and count, then 50 bytes a triangle)";
  }
  return std::string();
}

/// Why VTK 9.2's vtkOBJReader must not read `path`, or an empty string: it
/// crashes (SIGSEGV) on faces with texture coordinate indices ("f 1/1 ...",
/// even an empty one, "f 1/ ...") in a file without texture coordinates
/// ("vt").
std::string OBJTextureProblem(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::string command;
  long long number = 0;
  long long textured = 0; // the first face line with a texture index
  bool continued = false; // a line ending in '\' goes on on the next
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (std::getline(in, line))
  {
    ++number;
    std::size_t at = 0;
    auto word = [&]() {
      while (at < line.size() && blank(line[at]))
      {
        ++at;
      }
      const std::size_t start = at;
      while (at < line.size() && !blank(line[at]))
      {
        ++at;
      }
      return line.substr(start, at - start);
    };
    if (!continued)
    {
      command = word();
    }
    if (command == "vt")
    {
      return std::string();
    }
    for (std::string vertex = word(); command == "f" && textured == 0 && !vertex.empty();
         vertex = word())
    {
      // Its texture part: anything after a first '/' but a second '/'.
      const auto slash = vertex.find('/');
      if (slash != std::string::npos && (slash + 1 == vertex.size() || vertex[slash + 1] != '/'))
      {
        textured = number;
      }
    }
    const auto last = line.find_last_not_of(" \t\r");
    continued = last != std::string::npos && line[last] == '\\';
  }
  if (textured == 0)
  {
    return std::string();
  }
  return "the face at line " + std::to_string(textured) +
    " gives texture coordinate indices, but the file has no texture coordinates (vt), on which "
    "VTK 9.2's vtkOBJReader crashes";
}

template <class Reader>
vtkSmartPointer<vtkAlgorithm> NewReader(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

/// The reader of extension `ext` (lower case) on `path`, or nullptr.
vtkSmartPointer<vtkAlgorithm> ReaderFor(const std::string& ext, const std::string& path)
{
  if (ext == "off")
  {
    return NewReader<vtkMeshSegOFFReader>(path);
  }
  if (ext == "ply")
  {
    return NewReader<vtkMeshSegPLYReader>(path);
  }
  if (ext == "obj")
  {
    return NewReader<vtkOBJReader>(path);
  }
  if (ext == "stl")
  {
    return NewReader<vtkSTLReader>(path);
  }
  if (ext == "vtp")
  {
    return NewReader<vtkMeshSegXMLPolyDataReader>(path);
  }
  if (ext == "vtk")
  {
    return NewReader<vtkPolyDataReader>(path);
  }
  return nullptr;
}
} // namespace

//------------------------------------------------------------------------------
vtkMeshSegMeshReader::vtkMeshSegMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkMeshSegMeshReader::~vtkMeshSegMeshReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
std::string vtkMeshSegMeshReader::GetFileExtension(const std::string& path)
{
  const auto slash = path.find_last_of("/\\");
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string ext = path.substr(dot + 1);
  std::transform(
    ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

//------------------------------------------------------------------------------
const char* vtkMeshSegMeshReader::GetKnownExtensions()
{
  return ".off .ply .obj .stl .vtp .vtk";
}

//------------------------------------------------------------------------------
const char* vtkMeshSegMeshReader::GetErrorCodeName()
{
  return vtkErrorCode::GetStringFromErrorCode(this->GetErrorCode());
}

//------------------------------------------------------------------------------
int vtkMeshSegMeshReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshSegMeshReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!vtkMeshSegFileReader::IsReadingPiece(outInfo))
  {
    return 1;
  }
  auto refuse = [this](unsigned long code, const std::string& message) {
    vtkErrorMacro(<< message);
    this->SetErrorCode(code);
    return 0;
  };
  if (!this->FileName || !*this->FileName)
  {
    return refuse(vtkErrorCode::NoFileNameError, "No FileName was set.");
  }
  // The extension first: a name of another format is refused as such, also
  // when there is no such file.
  const std::string path = this->FileName;
  const std::string ext = GetFileExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader = ReaderFor(ext, path);
  if (!reader)
  {
    return refuse(vtkErrorCode::UnrecognizedFileTypeError,
      "unknown mesh format '." + ext + "' of '" + path + "' (known: " + GetKnownExtensions() + ")");
  }
  std::error_code ec;
  if (!std::ifstream(path) || std::filesystem::is_directory(path, ec))
  {
    return refuse(vtkErrorCode::CannotOpenFileError, "cannot open '" + path + "'");
  }
  if (ext == "stl" || ext == "obj")
  {
    const std::string problem = ext == "stl" ? BinarySTLProblem(path) : OBJTextureProblem(path);
    if (!problem.empty())
    {
      return refuse(vtkErrorCode::FileFormatError, "cannot read '" + path + "': " + problem);
    }
  }
  if (auto* legacy = vtkPolyDataReader::SafeDownCast(reader))
  {
    vtkMeshSegErrorObserver error(legacy);
    const bool polyData = legacy->IsFilePolyData() != 0;
    if (error.HasError())
    {
      return refuse(
        vtkErrorCode::FileFormatError, "cannot read '" + path + "': " + error.GetFirstMessage());
    }
    if (!polyData)
    {
      return refuse(vtkErrorCode::FileFormatError,
        "'" + path + "' is a legacy VTK file but not polydata; extract its surface first");
    }
    const std::string problem = vtkMeshSegLegacySizes::Problem(path);
    if (!problem.empty())
    {
      return refuse(vtkErrorCode::FileFormatError, "cannot read '" + path + "': " + problem);
    }
  }

  vtkNew<vtkMeshSegValidateMesh> validate;
  validate->SetInputConnection(reader->GetOutputPort());
  std::string problem = RunWhole(reader);
  if (problem.empty())
  {
    problem = RunWhole(validate);
  }
  if (!problem.empty())
  {
    return refuse(vtkErrorCode::FileFormatError, "cannot read '" + path + "': " + problem);
  }
  vtkPolyData* mesh = validate->GetOutput();
  auto* ply = vtkMeshSegPLYReader::SafeDownCast(reader);
  if (ply && mesh->GetNumberOfPolys() == 0 && mesh->GetNumberOfPoints() > 0)
  {
    return refuse(vtkErrorCode::FileFormatError,
      "'" + path + "' has no faces: its elements are " + ply->GetElementSummary() +
        "; faces are read from an element 'face' or 'tristrips'");
  }
  output->ShallowCopy(mesh);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
