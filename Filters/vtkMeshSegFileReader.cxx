// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegFileReader.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

//------------------------------------------------------------------------------
vtkMeshSegFileReader::vtkMeshSegFileReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkMeshSegFileReader::~vtkMeshSegFileReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkMeshSegFileReader::SetInputString(const std::string& bytes)
{
  if (bytes != this->InputString)
  {
    this->InputString = bytes;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkMeshSegFileReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Under MPI the mesh is read once, not once per rank.
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMeshSegFileReader::IsReadingPiece(vtkInformation* outInfo)
{
  return !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) ||
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) == 0;
}

//------------------------------------------------------------------------------
std::unique_ptr<std::ifstream> vtkMeshSegFileReader::OpenFile(const char* format)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return nullptr;
  }
  auto file = std::make_unique<std::ifstream>(this->FileName, std::ios::binary);
  if (!*file)
  {
    vtkErrorMacro("Cannot open " << format << " file '" << this->FileName << "'.");
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return nullptr;
  }
  return file;
}

//------------------------------------------------------------------------------
std::string vtkMeshSegFileReader::SourceName() const
{
  return this->ReadFromInputString ? std::string("input string")
                                   : std::string("file '") + (this->FileName ? this->FileName : "") + "'";
}

//------------------------------------------------------------------------------
void vtkMeshSegFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ReadFromInputString: " << (this->ReadFromInputString ? "On" : "Off") << "\n";
  os << indent << "InputString: " << this->InputString.size() << " bytes\n";
}
