// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegMeshAlgorithm.h"

#include "vtkMeshSegCoreMesh.h"
#include "vtkMeshSegDistributedMesh.h"
#include "vtkMeshSegInputMapping.h"
#include "vtkMeshSegProgress.h"

#include "meshseg/Clean.h"

#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

//------------------------------------------------------------------------------
vtkMeshSegMeshAlgorithm::vtkMeshSegMeshAlgorithm()
  : Prepared(std::make_shared<vtkMeshSegPreparedMesh>())
{
}

//------------------------------------------------------------------------------
vtkMeshSegMeshAlgorithm::~vtkMeshSegMeshAlgorithm() = default;

//------------------------------------------------------------------------------
int vtkMeshSegMeshAlgorithm::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int status = 1;
  if (vtkMeshSegDistributedMesh::Execute(this, request, inputVector, outputVector, status))
  {
    return status; // a distributed mesh, computed whole on rank 0
  }
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkDataSet* points =
    this->GetNumberOfInputPorts() > 1 ? vtkDataSet::GetData(inputVector[1]) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* secondOutput =
    this->GetNumberOfOutputPorts() > 1 ? vtkPolyData::GetData(outputVector, 1) : nullptr;
  output->Initialize(); // an error leaves the outputs empty
  if (secondOutput)
  {
    secondOutput->Initialize();
  }
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("Empty input: nothing to compute.");
    return 1;
  }

  // The surface as triangles, each with the input cell it comes from, then
  // cleaned.
  meshseg::Points V;
  meshseg::Triangles F;
  std::vector<vtkIdType> triangleCell;
  std::string error;
  const bool triangles = vtkMeshSegInternal::IsTriangleMesh(input);
  if (!triangles && !this->TriangulatePolygons)
  {
    vtkMeshSegInternal::ToCoreMesh(input, V, F, error); // says which cells
    vtkErrorMacro("Cannot " << this->GetActionDescription() << ": " << error
                            << " (or turn TriangulatePolygons on)");
    return 0;
  }
  if (!vtkMeshSegInternal::ToCoreMeshTriangulating(input, V, F, triangleCell, error))
  {
    vtkErrorMacro("Cannot " << this->GetActionDescription() << ": " << error);
    return 0;
  }
  // Preparing a mesh of millions of faces takes a second or more: an abort
  // is honoured between its passes too (an aborted run has empty outputs).
  // Its reports are all at 0: the core's stages come after it.
  const meshseg::ProgressCallback preparing = vtkMeshSegInternal::MakeProgress(this, 0.0, 0.0);
  if (!preparing(0.0))
  {
    return 1;
  }
  meshseg::CleanOptions options;
  options.MergeDuplicatePoints = this->MergeDuplicatePoints;
  options.RemoveDegenerateFaces = this->RemoveDegenerateFaces;
  meshseg::CleanMeshResult clean;
  try
  {
    clean = meshseg::CleanMesh(V, F, options, preparing); // its last report follows its last pass
  }
  catch (const meshseg::Aborted&)
  {
    return 1; // empty outputs
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot " << this->GetActionDescription() << ": " << e.what());
    return 0;
  }
  if (clean.F.rows() == 0)
  {
    vtkErrorMacro("Cannot " << this->GetActionDescription() << ": all " << F.rows()
                            << " faces of the input are degenerate (" << clean.Summary() << ")");
    return 0;
  }

  this->Prepared = std::make_shared<vtkMeshSegPreparedMesh>();
  vtkMeshSegPreparedMesh& prepared = *this->Prepared;
  prepared.NumberOfInputPoints = input->GetNumberOfPoints();
  const bool identity = triangles && input->GetNumberOfVerts() == 0 &&
    input->GetNumberOfLines() == 0 && !clean.Changed();
  int result = 1;
  if (identity)
  {
    // Computed on the input as it is; the clean copy and its maps are not
    // needed (on millions of faces they are hundreds of megabytes).
    prepared.V = std::move(V);
    prepared.F = std::move(F);
    clean = meshseg::CleanMeshResult();
    result = this->ExecuteMesh(input, points, output, secondOutput);
  }
  else
  {
    if (clean.Changed())
    {
      vtkDebugMacro("Input cleaning: " << clean.Summary());
    }
    prepared.V = clean.V;
    prepared.F = clean.F;
    prepared.PointToMesh = clean.PointToClean;
    prepared.MeshToPoint = clean.CleanToPoint;
    vtkSmartPointer<vtkPolyData> mesh = vtkMeshSegInternal::CleanMeshData(input, clean, triangleCell);
    vtkNew<vtkPolyData> meshOutput;
    vtkNew<vtkPolyData> meshSecond;
    result = this->ExecuteMesh(mesh, points, meshOutput, secondOutput ? meshSecond.Get() : nullptr);
    if (result == 0 || meshOutput->GetNumberOfPoints() == 0)
    {
      return result; // error or abort: empty outputs
    }
    vtkMeshSegInternal::MapToInput(
      input, mesh, meshOutput, clean, prepared, V, F, triangleCell, output);
    if (secondOutput)
    {
      vtkMeshSegInternal::MapSecondOutputToInput(meshSecond, prepared, secondOutput);
    }
  }
  if (result == 0 || output->GetNumberOfPoints() == 0 || !this->OrientFaces)
  {
    return result;
  }
  if (!vtkMeshSegInternal::OrientInputFaces(
        input, prepared, identity ? nullptr : &clean, triangleCell, output, error))
  {
    vtkErrorMacro("Cannot orient the faces: " << error);
    output->Initialize();
    return 0;
  }
  return result;
}

//------------------------------------------------------------------------------
const char* vtkMeshSegMeshAlgorithm::GetGeodesicMethodName(int method)
{
  switch (method)
  {
    case EXACT:
      return "Exact";
    case HEAT:
      return "Heat";
    case DIJKSTRA:
      return "Dijkstra";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
const char* vtkMeshSegMeshAlgorithm::GetFeaturePointModeName(int mode)
{
  return mode == ALL ? "All" : (mode == SAMPLED ? "Sampled" : "unknown");
}

//------------------------------------------------------------------------------
const char* vtkMeshSegMeshAlgorithm::GetPathModeName(int mode)
{
  return mode == SHORTEST_PATH_THEN_COST ? "ShortestPathThenCost"
                                         : (mode == COST_AS_EDGE_WEIGHT ? "CostAsEdgeWeight" : "unknown");
}

//------------------------------------------------------------------------------
const char* vtkMeshSegMeshAlgorithm::GetLengthTermName(int term)
{
  return term == PRINTED ? "Printed" : (term == SCALED_EDGE_LENGTH ? "ScaledEdgeLength" : "unknown");
}

//------------------------------------------------------------------------------
const char* vtkMeshSegMeshAlgorithm::GetConvexityTestName(int test)
{
  switch (test)
  {
    case MEAN_CURVATURE:
      return "MeanCurvature";
    case SHAPE_INDEX:
      return "ShapeIndex";
    case DIHEDRAL_ANGLE:
      return "DihedralAngle";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
void vtkMeshSegMeshAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergeDuplicatePoints: " << (this->MergeDuplicatePoints ? "On" : "Off") << "\n";
  os << indent << "RemoveDegenerateFaces: " << (this->RemoveDegenerateFaces ? "On" : "Off") << "\n";
  os << indent << "TriangulatePolygons: " << (this->TriangulatePolygons ? "On" : "Off") << "\n";
  os << indent << "OrientFaces: " << (this->OrientFaces ? "On" : "Off") << "\n";
}
