// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegMeshAlgorithm.h"

#include "vtkMeshSegInternal.h"

#include "meshseg/Clean.h"
#include "meshseg/Topology.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// The arrays of `result` that are not those of `mesh` (the subclass'
/// output is a shallow copy of `mesh` plus its own arrays).
std::vector<vtkAbstractArray*> AddedArrays(vtkFieldData* mesh, vtkFieldData* result)
{
  std::set<vtkAbstractArray*> own;
  for (int a = 0; a < mesh->GetNumberOfArrays(); ++a)
  {
    own.insert(mesh->GetAbstractArray(a));
  }
  std::vector<vtkAbstractArray*> added;
  for (int a = 0; a < result->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = result->GetAbstractArray(a);
    if (array && array->GetName() && !own.count(array))
    {
      added.push_back(array);
    }
  }
  return added;
}

/// A tuple meaning "no value": -1 in integer arrays, NaN in real ones,
/// empty in others.
void SetMissing(vtkAbstractArray* array, vtkIdType i)
{
  if (auto* data = vtkDataArray::SafeDownCast(array))
  {
    const bool integer = data->GetDataType() != VTK_FLOAT && data->GetDataType() != VTK_DOUBLE;
    for (int c = 0; c < data->GetNumberOfComponents(); ++c)
    {
      data->SetComponent(i, c, integer ? -1.0 : std::numeric_limits<double>::quiet_NaN());
    }
  }
  else
  {
    array->InsertTuple(i, 0, array); // unused; keeps the size (first value)
  }
}

bool IsLabelArray(vtkAbstractArray* array)
{
  auto* data = vtkDataArray::SafeDownCast(array);
  return data && data->GetNumberOfComponents() == 1 && data->GetDataType() != VTK_FLOAT &&
    data->GetDataType() != VTK_DOUBLE;
}

/// Makes the active scalars of `to` the array of the same name as the
/// active scalars of `from` (none when `from` has none).
void CopyActiveScalars(vtkDataSetAttributes* from, vtkDataSetAttributes* to)
{
  vtkDataArray* scalars = from->GetScalars();
  to->SetActiveScalars(scalars && scalars->GetName() ? scalars->GetName() : nullptr);
}
}

//------------------------------------------------------------------------------
vtkMeshSegMeshAlgorithm::vtkMeshSegMeshAlgorithm()
  : Prepared(new vtkMeshSegPreparedMesh)
{
}

//------------------------------------------------------------------------------
vtkMeshSegMeshAlgorithm::~vtkMeshSegMeshAlgorithm()
{
  delete this->Prepared;
}

//------------------------------------------------------------------------------
int vtkMeshSegMeshAlgorithm::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int status = 1;
  if (vtkMeshSegInternal::RunOnGatheredMesh(this, request, inputVector, outputVector, status))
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

  // The surface as triangles, each with the input cell it comes from.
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
  meshseg::CleanOptions options;
  options.MergeDuplicatePoints = this->MergeDuplicatePoints;
  options.RemoveDegenerateFaces = this->RemoveDegenerateFaces;
  meshseg::CleanMeshResult clean;
  try
  {
    clean = meshseg::CleanMesh(V, F, options);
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

  vtkMeshSegPreparedMesh& prepared = *this->Prepared;
  prepared = vtkMeshSegPreparedMesh();
  prepared.NumberOfInputPoints = input->GetNumberOfPoints();
  const bool identity = triangles && input->GetNumberOfVerts() == 0 &&
    input->GetNumberOfLines() == 0 && !clean.Changed();
  int result = 1;
  vtkSmartPointer<vtkPolyData> mesh = input;
  if (identity)
  {
    prepared.V = std::move(V);
    prepared.F = std::move(F);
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

    // The clean mesh, with the input's arrays.
    mesh = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> meshPoints;
    meshPoints->SetDataType(input->GetPoints()->GetDataType());
    meshPoints->SetNumberOfPoints(static_cast<vtkIdType>(clean.V.rows()));
    vtkPointData* inPD = input->GetPointData();
    mesh->GetPointData()->CopyAllOn();
    mesh->GetPointData()->CopyAllocate(inPD, static_cast<vtkIdType>(clean.V.rows()));
    for (vtkIdType c = 0; c < clean.V.rows(); ++c)
    {
      const vtkIdType from = clean.CleanToPoint[static_cast<std::size_t>(c)];
      meshPoints->SetPoint(c, input->GetPoint(from));
      mesh->GetPointData()->CopyData(inPD, from, c);
    }
    mesh->SetPoints(meshPoints);
    vtkNew<vtkCellArray> polys;
    polys->AllocateExact(clean.F.rows(), 3 * clean.F.rows());
    vtkCellData* inCD = input->GetCellData();
    mesh->GetCellData()->CopyAllOn();
    mesh->GetCellData()->CopyAllocate(inCD, static_cast<vtkIdType>(clean.F.rows()));
    for (vtkIdType c = 0; c < clean.F.rows(); ++c)
    {
      const vtkIdType ids[3] = { clean.F(c, 0), clean.F(c, 1), clean.F(c, 2) };
      polys->InsertNextCell(3, ids);
      mesh->GetCellData()->CopyData(
        inCD, triangleCell[static_cast<std::size_t>(clean.CleanToFace[static_cast<std::size_t>(c)])], c);
    }
    mesh->SetPolys(polys);
    mesh->GetFieldData()->ShallowCopy(input->GetFieldData());

    vtkNew<vtkPolyData> meshOutput;
    vtkNew<vtkPolyData> meshSecond;
    result = this->ExecuteMesh(mesh, points, meshOutput, secondOutput ? meshSecond.Get() : nullptr);
    if (result == 0 || meshOutput->GetNumberOfPoints() == 0)
    {
      return result; // error or abort: empty outputs
    }

    // Back to the input's points and cells.
    output->ShallowCopy(input);
    const vtkIdType np = input->GetNumberOfPoints();
    for (vtkAbstractArray* array : AddedArrays(mesh->GetPointData(), meshOutput->GetPointData()))
    {
      vtkSmartPointer<vtkAbstractArray> mapped = vtk::TakeSmartPointer(array->NewInstance());
      mapped->SetName(array->GetName());
      mapped->SetNumberOfComponents(array->GetNumberOfComponents());
      mapped->SetNumberOfTuples(np);
      for (vtkIdType p = 0; p < np; ++p)
      {
        mapped->SetTuple(p, clean.PointToClean[static_cast<std::size_t>(p)], array);
      }
      output->GetPointData()->AddArray(mapped);
    }
    CopyActiveScalars(meshOutput->GetPointData(), output->GetPointData());

    // Triangles of each input cell and their areas, for the area majority.
    const vtkIdType nc = input->GetNumberOfCells();
    std::vector<vtkIdType> firstTriangle(static_cast<std::size_t>(nc), -1);
    std::vector<int> triangleCount(static_cast<std::size_t>(nc), 0);
    for (std::size_t t = 0; t < triangleCell.size(); ++t)
    {
      const auto c = static_cast<std::size_t>(triangleCell[t]);
      if (firstTriangle[c] < 0)
      {
        firstTriangle[c] = static_cast<vtkIdType>(t);
      }
      ++triangleCount[c];
    }
    std::vector<std::vector<std::size_t>> cellTriangles; // only for split cells
    std::vector<vtkIdType> splitIndex(static_cast<std::size_t>(nc), -1);
    for (std::size_t t = 0; t < triangleCell.size(); ++t)
    {
      const auto c = static_cast<std::size_t>(triangleCell[t]);
      if (triangleCount[c] > 1)
      {
        if (splitIndex[c] < 0)
        {
          splitIndex[c] = static_cast<vtkIdType>(cellTriangles.size());
          cellTriangles.emplace_back();
        }
        cellTriangles[static_cast<std::size_t>(splitIndex[c])].push_back(t);
      }
    }
    auto area = [&V, &F](std::size_t t) {
      const Eigen::RowVector3d a = V.row(F(t, 0)), b = V.row(F(t, 1)), d = V.row(F(t, 2));
      return 0.5 * (b - a).cross(d - a).norm();
    };
    for (vtkAbstractArray* array : AddedArrays(mesh->GetCellData(), meshOutput->GetCellData()))
    {
      vtkSmartPointer<vtkAbstractArray> mapped = vtk::TakeSmartPointer(array->NewInstance());
      mapped->SetName(array->GetName());
      mapped->SetNumberOfComponents(array->GetNumberOfComponents());
      mapped->SetNumberOfTuples(nc);
      const bool label = IsLabelArray(array);
      auto* labels = vtkDataArray::SafeDownCast(array);
      for (vtkIdType c = 0; c < nc; ++c)
      {
        const vtkIdType t = firstTriangle[static_cast<std::size_t>(c)];
        const meshseg::Index source =
          t < 0 ? -1 : clean.FaceToClean[static_cast<std::size_t>(t)];
        if (source < 0)
        {
          SetMissing(mapped, c);
          continue;
        }
        if (label && splitIndex[static_cast<std::size_t>(c)] >= 0)
        {
          // The label covering most of the cell's area (ties: the smaller).
          std::map<double, double> votes;
          for (std::size_t s : cellTriangles[static_cast<std::size_t>(splitIndex[static_cast<std::size_t>(c)])])
          {
            const meshseg::Index face = clean.FaceToClean[s];
            if (face >= 0)
            {
              votes[labels->GetTuple1(face)] += area(s);
            }
          }
          double best = labels->GetTuple1(source), bestArea = -1.0;
          for (const auto& v : votes)
          {
            if (v.second > bestArea)
            {
              best = v.first;
              bestArea = v.second;
            }
          }
          vtkDataArray::SafeDownCast(mapped)->SetTuple1(c, best);
          continue;
        }
        mapped->SetTuple(c, source, array);
      }
      output->GetCellData()->AddArray(mapped);
    }
    CopyActiveScalars(meshOutput->GetCellData(), output->GetCellData());

    for (vtkAbstractArray* array : AddedArrays(mesh->GetFieldData(), meshOutput->GetFieldData()))
    {
      auto* ids = vtkIdTypeArray::SafeDownCast(array);
      if (ids && std::string(array->GetName()) == "SeedPointIds")
      {
        vtkNew<vtkIdTypeArray> mapped;
        mapped->DeepCopy(ids);
        for (vtkIdType i = 0; i < mapped->GetNumberOfValues(); ++i)
        {
          mapped->SetValue(i, prepared.ToInputPoint(mapped->GetValue(i)));
        }
        output->GetFieldData()->AddArray(mapped);
        continue;
      }
      output->GetFieldData()->AddArray(array);
    }
    if (secondOutput)
    {
      secondOutput->ShallowCopy(meshSecond);
      if (auto* ids = vtkIdTypeArray::SafeDownCast(
            meshSecond->GetPointData()->GetArray("vtkOriginalPointIds")))
      {
        vtkNew<vtkIdTypeArray> mapped;
        mapped->DeepCopy(ids);
        for (vtkIdType i = 0; i < mapped->GetNumberOfValues(); ++i)
        {
          mapped->SetValue(i, prepared.ToInputPoint(mapped->GetValue(i)));
        }
        secondOutput->GetPointData()->AddArray(mapped);
      }
    }
  }
  if (result == 0 || output->GetNumberOfPoints() == 0 || !this->OrientFaces)
  {
    return result;
  }

  // OrientFaces: reverse the input cells whose triangles the computation
  // flipped (a triangulated cell follows its first triangle).
  try
  {
    const meshseg::TriMeshTopology topology(prepared.V, prepared.F);
    vtkNew<vtkCellArray> polys;
    polys->DeepCopy(input->GetPolys());
    const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
    std::vector<vtkIdType> first(static_cast<std::size_t>(polys->GetNumberOfCells()), -1);
    for (std::size_t t = 0; t < triangleCell.size(); ++t)
    {
      const vtkIdType c = triangleCell[t] - firstPoly;
      if (c >= 0 && c < polys->GetNumberOfCells() && first[static_cast<std::size_t>(c)] < 0)
      {
        first[static_cast<std::size_t>(c)] = static_cast<vtkIdType>(t);
      }
    }
    vtkNew<vtkIdList> cell;
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      const vtkIdType t = first[static_cast<std::size_t>(c)];
      if (t < 0)
      {
        continue;
      }
      const meshseg::Index face =
        identity ? static_cast<meshseg::Index>(t) : clean.FaceToClean[static_cast<std::size_t>(t)];
      const bool kept = identity || clean.Fates[static_cast<std::size_t>(t)] == meshseg::FaceFate::Kept;
      if (face >= 0 && kept && topology.IsFaceFlipped(face))
      {
        polys->GetCellAtId(c, cell);
        std::vector<vtkIdType> reversed(cell->begin(), cell->end());
        std::reverse(reversed.begin(), reversed.end());
        polys->ReplaceCellAtId(c, static_cast<vtkIdType>(reversed.size()), reversed.data());
      }
    }
    output->SetPolys(polys);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot orient the faces: " << e.what());
    output->Initialize();
    return 0;
  }
  return result;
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
