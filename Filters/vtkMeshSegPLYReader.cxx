// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegPLYReader.h"

#include "vtkMeshSegPLYHeader.h"
#include "vtkMeshSegPLYMesh.h"
#include "vtkMeshSegProgress.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <fstream>
#include <iterator>
#include <memory>
#include <string>

vtkStandardNewMacro(vtkMeshSegPLYReader);

//------------------------------------------------------------------------------
vtkMeshSegPLYReader::vtkMeshSegPLYReader() = default;

//------------------------------------------------------------------------------
vtkMeshSegPLYReader::~vtkMeshSegPLYReader() = default;

//------------------------------------------------------------------------------
int vtkMeshSegPLYReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return 0;
  }
  std::ifstream in(fileName, std::ios::binary);
  std::string line;
  if (!std::getline(in, line))
  {
    return 0;
  }
  if (!line.empty() && line.back() == '\r')
  {
    line.pop_back();
  }
  return line == "ply" ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkMeshSegPLYReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  this->SetErrorCode(vtkErrorCode::NoError);
  this->ElementSummary.clear();
  if (!IsReadingPiece(outInfo))
  {
    return 1;
  }

  // The whole file in memory: its size bounds everything allocated after.
  std::string fileBytes;
  const std::string* bytes = &this->InputString;
  const std::string source = this->SourceName();
  if (!this->ReadFromInputString)
  {
    std::unique_ptr<std::ifstream> in = this->OpenFile("PLY");
    if (!in)
    {
      return 0;
    }
    fileBytes.assign(std::istreambuf_iterator<char>(*in), std::istreambuf_iterator<char>());
    if (in->bad())
    {
      vtkErrorMacro("Cannot read PLY file '" << this->FileName << "'.");
      this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
      return 0;
    }
    bytes = &fileBytes;
  }

  vtkMeshSegPLY::Header header;
  std::string error, warning;
  bool aborted = false;
  bool ok = vtkMeshSegPLY::ParseHeader(bytes->data(), bytes->size(), header, error);
  if (ok)
  {
    this->ElementSummary = header.Describe();
    ok = vtkMeshSegPLY::CheckCountsFit(header, bytes->size() - header.DataOffset, error) &&
      vtkMeshSegPLY::ReadData(bytes->data(), bytes->size(), header, output,
        vtkMeshSegInternal::MakeProgress(this),
        aborted, error, warning);
  }
  if (!ok)
  {
    output->Initialize();
    if (aborted)
    {
      return 1; // aborted by the user: empty output, no error
    }
    vtkErrorMacro("Malformed PLY " << source << ": " << error);
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro("PLY " << source << ": " << warning);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegPLYReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ElementSummary: " << this->ElementSummary << "\n";
}
