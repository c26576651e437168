// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegOFFReader.h"

#include "meshseg/OFFFile.h"

#include "vtkCellArray.h"
#include "vtkErrorCode.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMeshSegOFFReader);

//------------------------------------------------------------------------------
vtkMeshSegOFFReader::vtkMeshSegOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkMeshSegOFFReader::~vtkMeshSegOFFReader()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkMeshSegOFFReader::SetInputString(const std::string& text)
{
  if (text != this->InputString)
  {
    this->InputString = text;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkMeshSegOFFReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return 0;
  }
  std::ifstream in(fileName);
  if (!in)
  {
    return 0;
  }
  return meshseg::IsOFFHeader(in) ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkMeshSegOFFReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Piece 0 reads the whole file, other pieces are empty: under MPI the mesh
  // is read once, not once per rank.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshSegOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  this->SetErrorCode(vtkErrorCode::NoError);

  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1;
  }

  // The source: the input string or the file.
  std::istringstream text;
  std::ifstream file;
  std::istream* in = nullptr;
  std::string source;
  if (this->ReadFromInputString)
  {
    text.str(this->InputString);
    in = &text;
    source = "input string";
  }
  else
  {
    if (!this->FileName || !*this->FileName)
    {
      vtkErrorMacro("No FileName was set.");
      this->SetErrorCode(vtkErrorCode::NoFileNameError);
      return 0;
    }
    file.open(this->FileName);
    if (!file)
    {
      vtkErrorMacro("Cannot open OFF file '" << this->FileName << "'.");
      this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
      return 0;
    }
    in = &file;
    source = std::string("file '") + this->FileName + "'";
  }

  meshseg::OFFMesh mesh;
  meshseg::ParseOFF(*in, mesh, [this](double fraction) {
    this->UpdateProgress(fraction);
    return !this->GetAbortExecute();
  });
  if (!mesh.Error.empty())
  {
    if (mesh.Error == "aborted")
    {
      return 1; // aborted by the user: empty output, no error
    }
    vtkErrorMacro("Malformed OFF " << source << ": " << mesh.Error);
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return 0;
  }
  if (!mesh.Warning.empty())
  {
    vtkWarningMacro("OFF " << source << ": " << mesh.Warning);
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType nv = static_cast<vtkIdType>(mesh.Points.size() / 3);
  points->SetNumberOfPoints(nv);
  std::copy(mesh.Points.begin(), mesh.Points.end(),
    static_cast<double*>(points->GetData()->GetVoidPointer(0)));
  output->SetPoints(points);

  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(mesh.Offsets.size()));
  std::copy(mesh.Offsets.begin(), mesh.Offsets.end(), offsets->GetPointer(0));
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(mesh.Connectivity.size()));
  std::copy(mesh.Connectivity.begin(), mesh.Connectivity.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ReadFromInputString: " << (this->ReadFromInputString ? "On" : "Off") << "\n";
  os << indent << "InputString: " << this->InputString.size() << " bytes\n";
}
