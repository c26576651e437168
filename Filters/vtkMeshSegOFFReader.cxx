// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegOFFReader.h"

#include "vtkMeshSegPolygonCells.h"
#include "vtkMeshSegProgress.h"

#include "meshseg/OFFFile.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMeshSegOFFReader);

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
int vtkMeshSegOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  this->SetErrorCode(vtkErrorCode::NoError);

  if (!IsReadingPiece(outInfo))
  {
    return 1;
  }

  // The source: the input string or the file.
  std::istringstream text;
  std::unique_ptr<std::ifstream> file;
  std::istream* in = &text;
  const std::string source = this->SourceName();
  if (this->ReadFromInputString)
  {
    text.str(this->InputString);
  }
  else
  {
    file = this->OpenFile("OFF");
    if (!file)
    {
      return 0;
    }
    in = file.get();
  }

  meshseg::OFFMesh mesh;
  meshseg::ParseOFF(*in, mesh, vtkMeshSegInternal::MakeProgress(this));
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

  output->SetPolys(vtkMeshSegInternal::PolygonCells(mesh.Offsets, mesh.Connectivity));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
