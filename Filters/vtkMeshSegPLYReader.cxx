// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegPLYReader.h"

#include "vtkMeshSegPLYHeader.h"
#include "vtkMeshSegPLYMesh.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVersion.h"

#include <fstream>
#include <iterator>
#include <string>

vtkStandardNewMacro(vtkMeshSegPLYReader);

//------------------------------------------------------------------------------
vtkMeshSegPLYReader::vtkMeshSegPLYReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkMeshSegPLYReader::~vtkMeshSegPLYReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkMeshSegPLYReader::SetInputString(const std::string& bytes)
{
  if (bytes != this->InputString)
  {
    this->InputString = bytes;
    this->Modified();
  }
}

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
int vtkMeshSegPLYReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Piece 0 reads the whole file, other pieces are empty.
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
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
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1;
  }

  // The whole file in memory: its size bounds everything allocated after.
  std::string fileBytes;
  const std::string* bytes = &this->InputString;
  std::string source = "input string";
  if (!this->ReadFromInputString)
  {
    if (!this->FileName || !*this->FileName)
    {
      vtkErrorMacro("No FileName was set.");
      this->SetErrorCode(vtkErrorCode::NoFileNameError);
      return 0;
    }
    std::ifstream in(this->FileName, std::ios::binary);
    if (!in)
    {
      vtkErrorMacro("Cannot open PLY file '" << this->FileName << "'.");
      this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
      return 0;
    }
    fileBytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad())
    {
      vtkErrorMacro("Cannot read PLY file '" << this->FileName << "'.");
      this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
      return 0;
    }
    bytes = &fileBytes;
    source = std::string("file '") + this->FileName + "'";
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
        [this](double fraction) {
          this->UpdateProgress(fraction);
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
          return !this->CheckAbort();
#else
          return !this->GetAbortExecute();
#endif
        },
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
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ReadFromInputString: " << (this->ReadFromInputString ? "On" : "Off") << "\n";
  os << indent << "InputString: " << this->InputString.size() << " bytes\n";
}
