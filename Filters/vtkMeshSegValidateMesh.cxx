// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegValidateMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkMeshSegValidateMesh);

namespace
{
/// The first problem of one cell array, or an empty string.
template <typename OffsetArray, typename IdArray>
std::string CheckCells(OffsetArray* offsetArray, IdArray* idArray, const char* kind, vtkIdType minimumSize,
  vtkIdType points)
{
  const auto offsets = vtk::DataArrayValueRange<1>(offsetArray);
  const auto ids = vtk::DataArrayValueRange<1>(idArray);
  std::ostringstream os;
  const vtkIdType cells = static_cast<vtkIdType>(offsets.size()) - 1;
  if (offsets.size() == 0 || offsets[0] != 0 || offsets[cells] != static_cast<vtkIdType>(ids.size()))
  {
    os << "the " << kind << " cell array is inconsistent (its offsets do not span its "
       << ids.size() << " point ids)";
    return os.str();
  }
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const vtkIdType begin = offsets[c], end = offsets[c + 1];
    if (end < begin || end > static_cast<vtkIdType>(ids.size()))
    {
      os << kind << " " << c << ": inconsistent offsets (" << begin << ", " << end << ")";
      return os.str();
    }
    if (end - begin < minimumSize)
    {
      os << kind << " " << c << " has " << end - begin << " points; a " << kind << " needs at least "
         << minimumSize;
      return os.str();
    }
    for (vtkIdType k = begin; k < end; ++k)
    {
      const vtkIdType id = static_cast<vtkIdType>(ids[k]);
      if (id < 0 || id >= points)
      {
        os << kind << " " << c << ": point id " << id
           << (points > 0 ? " is outside 0.." + std::to_string(points - 1) : std::string(" but there are no points"));
        return os.str();
      }
    }
  }
  return std::string();
}

std::string CheckCells(vtkCellArray* cells, const char* kind, vtkIdType minimumSize, vtkIdType points)
{
  if (!cells)
  {
    return std::string();
  }
  return cells->IsStorage64Bit()
    ? CheckCells(cells->GetOffsetsArray64(), cells->GetConnectivityArray64(), kind, minimumSize, points)
    : CheckCells(cells->GetOffsetsArray32(), cells->GetConnectivityArray32(), kind, minimumSize, points);
}

std::string CheckPoints(vtkPoints* points)
{
  if (!points)
  {
    return std::string();
  }
  vtkDataArray* data = points->GetData();
  if (data->GetNumberOfComponents() != 3)
  {
    return "the points have " + std::to_string(data->GetNumberOfComponents()) + " components, not 3";
  }
  const auto coordinates = vtk::DataArrayTupleRange<3>(data);
  vtkIdType id = 0;
  for (const auto point : coordinates)
  {
    for (int a = 0; a < 3; ++a)
    {
      if (!std::isfinite(static_cast<double>(point[a])))
      {
        std::ostringstream os;
        os << "point " << id << ": coordinate " << "xyz"[a] << " is " << static_cast<double>(point[a])
           << ", not a finite number";
        return os.str();
      }
    }
    ++id;
  }
  return std::string();
}

std::string CheckAttributes(vtkFieldData* data, const char* kind, vtkIdType expected)
{
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = data->GetAbstractArray(a);
    if (array && array->GetNumberOfTuples() != expected)
    {
      std::ostringstream os;
      os << "the " << kind << " array '" << (array->GetName() ? array->GetName() : "(unnamed)") << "' has "
         << array->GetNumberOfTuples() << " tuples for " << expected << " " << kind << "s";
      return os.str();
    }
  }
  return std::string();
}
}

//------------------------------------------------------------------------------
int vtkMeshSegValidateMesh::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (!input)
  {
    vtkErrorMacro("No input polydata.");
    return 0;
  }
  const vtkIdType points = input->GetNumberOfPoints();
  std::string problem = CheckPoints(input->GetPoints());
  const struct
  {
    vtkCellArray* Cells;
    const char* Kind;
    vtkIdType MinimumSize;
  } kinds[] = { { input->GetVerts(), "vertex", 1 }, { input->GetLines(), "line", 2 },
    { input->GetPolys(), "polygon", 3 }, { input->GetStrips(), "strip", 3 } };
  for (const auto& kind : kinds)
  {
    if (problem.empty())
    {
      problem = CheckCells(kind.Cells, kind.Kind, kind.MinimumSize, points);
    }
  }
  if (problem.empty())
  {
    problem = CheckAttributes(input->GetPointData(), "point", points);
  }
  if (problem.empty())
  {
    problem = CheckAttributes(input->GetCellData(), "cell", input->GetNumberOfCells());
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Invalid mesh: " << problem);
    return 0;
  }
  output->ShallowCopy(input);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegValidateMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
