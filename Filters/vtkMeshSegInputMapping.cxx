// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegInputMapping.h"

#include "meshseg/Topology.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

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

/// A copy of `ids` (point ids of the clean mesh) as input point ids.
vtkSmartPointer<vtkIdTypeArray> ToInputPointIds(
  vtkIdTypeArray* ids, const vtkMeshSegPreparedMesh& prepared)
{
  auto mapped = vtkSmartPointer<vtkIdTypeArray>::New();
  mapped->DeepCopy(ids);
  for (vtkIdType i = 0; i < mapped->GetNumberOfValues(); ++i)
  {
    mapped->SetValue(i, prepared.ToInputPoint(mapped->GetValue(i)));
  }
  return mapped;
}

/// The triangles of each input cell that was split into several: the cells
/// of one triangle take its values directly, the others vote by area.
struct SplitCells
{
  std::vector<vtkIdType> FirstTriangle;          ///< per input cell, -1: none
  std::vector<vtkIdType> Index;                  ///< per input cell, into Triangles; -1: not split
  std::vector<std::vector<std::size_t>> Triangles; ///< per split cell
};

SplitCells FindSplitCells(vtkIdType numberOfCells, const std::vector<vtkIdType>& triangleCell)
{
  SplitCells s;
  const auto nc = static_cast<std::size_t>(numberOfCells);
  s.FirstTriangle.assign(nc, -1);
  s.Index.assign(nc, -1);
  std::vector<int> count(nc, 0);
  for (std::size_t t = 0; t < triangleCell.size(); ++t)
  {
    const auto c = static_cast<std::size_t>(triangleCell[t]);
    if (s.FirstTriangle[c] < 0)
    {
      s.FirstTriangle[c] = static_cast<vtkIdType>(t);
    }
    ++count[c];
  }
  for (std::size_t t = 0; t < triangleCell.size(); ++t)
  {
    const auto c = static_cast<std::size_t>(triangleCell[t]);
    if (count[c] > 1)
    {
      if (s.Index[c] < 0)
      {
        s.Index[c] = static_cast<vtkIdType>(s.Triangles.size());
        s.Triangles.emplace_back();
      }
      s.Triangles[static_cast<std::size_t>(s.Index[c])].push_back(t);
    }
  }
  return s;
}

/// The cell array `array` of the clean mesh for every input cell.
vtkSmartPointer<vtkAbstractArray> MapCellArray(vtkAbstractArray* array, vtkIdType nc,
  const SplitCells& split, const meshseg::CleanMeshResult& clean, const meshseg::Points& V,
  const meshseg::Triangles& F)
{
  auto area = [&V, &F](std::size_t t) {
    const Eigen::RowVector3d a = V.row(F(t, 0)), b = V.row(F(t, 1)), d = V.row(F(t, 2));
    return 0.5 * (b - a).cross(d - a).norm();
  };
  vtkSmartPointer<vtkAbstractArray> mapped = vtk::TakeSmartPointer(array->NewInstance());
  mapped->SetName(array->GetName());
  mapped->SetNumberOfComponents(array->GetNumberOfComponents());
  mapped->SetNumberOfTuples(nc);
  const bool label = IsLabelArray(array);
  auto* labels = vtkDataArray::SafeDownCast(array);
  for (vtkIdType c = 0; c < nc; ++c)
  {
    const vtkIdType t = split.FirstTriangle[static_cast<std::size_t>(c)];
    const meshseg::Index source = t < 0 ? -1 : clean.FaceToClean[static_cast<std::size_t>(t)];
    if (source < 0)
    {
      SetMissing(mapped, c);
      continue;
    }
    const vtkIdType splitIndex = split.Index[static_cast<std::size_t>(c)];
    if (label && splitIndex >= 0)
    {
      // The label covering most of the cell's area (ties: the smaller).
      std::map<double, double> votes;
      for (std::size_t s : split.Triangles[static_cast<std::size_t>(splitIndex)])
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
  return mapped;
}
}

namespace vtkMeshSegInternal
{
vtkSmartPointer<vtkPolyData> CleanMeshData(vtkPolyData* input,
  const meshseg::CleanMeshResult& clean, const std::vector<vtkIdType>& triangleCell)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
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
    mesh->GetCellData()->CopyData(inCD,
      triangleCell[static_cast<std::size_t>(clean.CleanToFace[static_cast<std::size_t>(c)])], c);
  }
  mesh->SetPolys(polys);
  mesh->GetFieldData()->ShallowCopy(input->GetFieldData());
  return mesh;
}

void MapToInput(vtkPolyData* input, vtkPolyData* mesh, vtkPolyData* result,
  const meshseg::CleanMeshResult& clean, const vtkMeshSegPreparedMesh& prepared,
  const meshseg::Points& V, const meshseg::Triangles& F,
  const std::vector<vtkIdType>& triangleCell, vtkPolyData* output)
{
  output->ShallowCopy(input);
  const vtkIdType np = input->GetNumberOfPoints();
  for (vtkAbstractArray* array : AddedArrays(mesh->GetPointData(), result->GetPointData()))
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
  CopyActiveScalars(result->GetPointData(), output->GetPointData());

  const vtkIdType nc = input->GetNumberOfCells();
  const SplitCells split = FindSplitCells(nc, triangleCell);
  for (vtkAbstractArray* array : AddedArrays(mesh->GetCellData(), result->GetCellData()))
  {
    output->GetCellData()->AddArray(MapCellArray(array, nc, split, clean, V, F));
  }
  CopyActiveScalars(result->GetCellData(), output->GetCellData());

  for (vtkAbstractArray* array : AddedArrays(mesh->GetFieldData(), result->GetFieldData()))
  {
    auto* ids = vtkIdTypeArray::SafeDownCast(array);
    if (ids && std::string(array->GetName()) == "SeedPointIds")
    {
      output->GetFieldData()->AddArray(ToInputPointIds(ids, prepared));
      continue;
    }
    output->GetFieldData()->AddArray(array);
  }
}

void MapSecondOutputToInput(
  vtkPolyData* result, const vtkMeshSegPreparedMesh& prepared, vtkPolyData* output)
{
  output->ShallowCopy(result);
  if (auto* ids =
        vtkIdTypeArray::SafeDownCast(result->GetPointData()->GetArray("vtkOriginalPointIds")))
  {
    output->GetPointData()->AddArray(ToInputPointIds(ids, prepared));
  }
}

bool OrientInputFaces(vtkPolyData* input, const vtkMeshSegPreparedMesh& prepared,
  const meshseg::CleanMeshResult* clean, const std::vector<vtkIdType>& triangleCell,
  vtkPolyData* output, std::string& error)
{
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
        clean ? clean->FaceToClean[static_cast<std::size_t>(t)] : static_cast<meshseg::Index>(t);
      const bool kept = !clean || clean->Fates[static_cast<std::size_t>(t)] == meshseg::FaceFate::Kept;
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
    error = e.what();
    return false;
  }
  return true;
}
}
