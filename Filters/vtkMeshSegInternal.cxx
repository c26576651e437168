// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegInternal.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVersion.h"


#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_set>

namespace vtkMeshSegInternal
{
bool ToCoreMesh(vtkPolyData* input, meshseg::Points& V, meshseg::Triangles& F, std::string& error,
  std::vector<vtkIdType>* faceCells)
{
  const vtkIdType np = input->GetNumberOfPoints();
  if (np > std::numeric_limits<meshseg::Index>::max())
  {
    error = "the mesh has too many points for MeshSeg (limit 2^31 - 1)";
    return false;
  }
  if (input->GetNumberOfStrips() > 0)
  {
    std::ostringstream os;
    os << "the input has " << input->GetNumberOfStrips()
       << " triangle strips; MeshSeg needs triangles: apply vtkTriangleFilter (ParaView: "
          "Filters > Triangulate) first";
    error = os.str();
    return false;
  }
  vtkCellArray* polys = input->GetPolys();
  vtkIdType nonTriangles = 0;
  vtkIdType firstBad = -1;
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    if (polys->GetCellSize(c) != 3)
    {
      if (firstBad < 0)
      {
        firstBad = c;
      }
      ++nonTriangles;
    }
  }
  if (nonTriangles > 0)
  {
    std::ostringstream os;
    os << "the input has " << nonTriangles << " polygons that are not triangles (the first is polygon "
       << firstBad << ", with " << polys->GetCellSize(firstBad)
       << " vertices); MeshSeg needs triangles: apply vtkTriangleFilter (ParaView: Filters > "
          "Triangulate) first";
    error = os.str();
    return false;
  }
  if (polys->GetNumberOfCells() == 0)
  {
    error = "the input has no triangles";
    return false;
  }
  if (polys->GetNumberOfCells() > std::numeric_limits<meshseg::Index>::max())
  {
    error = "the mesh has too many triangles for MeshSeg (limit 2^31 - 1)";
    return false;
  }

  V.resize(np, 3);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    input->GetPoints()->GetPoint(i, p);
    V(i, 0) = p[0];
    V(i, 1) = p[1];
    V(i, 2) = p[2];
  }
  F.resize(polys->GetNumberOfCells(), 3);
  const vtkIdType firstPolyCell = input->GetNumberOfVerts() + input->GetNumberOfLines();
  if (faceCells)
  {
    faceCells->resize(static_cast<std::size_t>(polys->GetNumberOfCells()));
  }
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType f = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++f)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(n, ids);
    for (int k = 0; k < 3; ++k)
    {
      F(f, k) = static_cast<meshseg::Index>(ids[k]);
    }
    if (faceCells)
    {
      (*faceCells)[static_cast<std::size_t>(f)] = firstPolyCell + f;
    }
  }
  return true;
}

bool IsTriangleMesh(vtkPolyData* input)
{
  if (input->GetNumberOfStrips() > 0)
  {
    return false;
  }
  vtkCellArray* polys = input->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    if (polys->GetCellSize(c) != 3)
    {
      return false;
    }
  }
  return true;
}

bool ToCoreMeshTriangulating(vtkPolyData* input, meshseg::Points& V, meshseg::Triangles& F,
  std::vector<vtkIdType>& triangleCell, std::string& error)
{
  if (IsTriangleMesh(input))
  {
    return ToCoreMesh(input, V, F, error, &triangleCell);
  }
  // Triangulate a copy holding only the surface cells, tagged with their
  // input cell ids (polys come after verts and lines, strips last).
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(input->GetPoints());
  surface->SetPolys(input->GetPolys());
  surface->SetStrips(input->GetStrips());
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("vtkMeshSegCellId");
  const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType count = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  ids->SetNumberOfTuples(count);
  for (vtkIdType c = 0; c < count; ++c)
  {
    ids->SetValue(c, first + c);
  }
  surface->GetCellData()->AddArray(ids);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surface);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* tri = triangulate->GetOutput();
  if (!ToCoreMesh(tri, V, F, error))
  {
    return false;
  }
  auto* map = vtkIdTypeArray::SafeDownCast(tri->GetCellData()->GetArray("vtkMeshSegCellId"));
  if (!map || map->GetNumberOfTuples() != F.rows())
  {
    error = "triangulating the input failed";
    return false;
  }
  triangleCell.assign(map->GetPointer(0), map->GetPointer(0) + map->GetNumberOfTuples());
  return true;
}

void CellLabels(vtkPolyData* input, const meshseg::Points& V, const meshseg::Triangles& F,
  const std::vector<vtkIdType>& triangleCell, const std::vector<meshseg::Index>& faceLabels,
  std::vector<int>& cellLabels)
{
  cellLabels.assign(static_cast<std::size_t>(input->GetNumberOfCells()), -1);
  // Most cells are single triangles: take their label directly; for cells
  // made of several triangles, sum the areas per label.
  std::vector<std::vector<std::pair<int, double>>> votes;
  std::vector<int> count(cellLabels.size(), 0);
  for (std::size_t t = 0; t < triangleCell.size(); ++t)
  {
    ++count[static_cast<std::size_t>(triangleCell[t])];
  }
  for (std::size_t t = 0; t < triangleCell.size(); ++t)
  {
    const auto c = static_cast<std::size_t>(triangleCell[t]);
    const int label = static_cast<int>(faceLabels[t]);
    if (count[c] == 1)
    {
      cellLabels[c] = label;
      continue;
    }
    const Eigen::RowVector3d a = V.row(F(t, 0)), b = V.row(F(t, 1)), d = V.row(F(t, 2));
    const double area = 0.5 * (b - a).cross(d - a).norm();
    if (cellLabels[c] == -1)
    {
      cellLabels[c] = -2 - static_cast<int>(votes.size()); // index into votes
      votes.emplace_back();
    }
    auto& v = votes[static_cast<std::size_t>(-2 - cellLabels[c])];
    auto it = std::find_if(v.begin(), v.end(), [label](const std::pair<int, double>& p) { return p.first == label; });
    if (it == v.end())
    {
      v.emplace_back(label, area);
    }
    else
    {
      it->second += area;
    }
  }
  for (int& label : cellLabels)
  {
    if (label <= -2)
    {
      const auto& v = votes[static_cast<std::size_t>(-2 - label)];
      std::pair<int, double> best = v.front();
      for (const auto& p : v)
      {
        if (p.second > best.second || (p.second == best.second && p.first < best.first))
        {
          best = p;
        }
      }
      label = best.first;
    }
  }
}

void AddSegmentArrays(vtkPolyData* output, const meshseg::Points& V, const meshseg::Triangles& F,
  const std::vector<vtkIdType>& triangleCell, const std::vector<meshseg::Index>& vertexLabels,
  const std::vector<meshseg::Index>& faceLabels, meshseg::Index numberOfSegments,
  const std::vector<double>* cost)
{
  vtkNew<vtkIntArray> pointLabels;
  pointLabels->SetName("SegmentId");
  pointLabels->SetNumberOfTuples(output->GetNumberOfPoints());
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    pointLabels->SetValue(i, static_cast<int>(vertexLabels[static_cast<std::size_t>(i)]));
  }
  output->GetPointData()->AddArray(pointLabels);
  if (cost)
  {
    vtkNew<vtkDoubleArray> c;
    c->SetName("SegmentCost");
    c->SetNumberOfTuples(output->GetNumberOfPoints());
    for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
    {
      const double v = (*cost)[static_cast<std::size_t>(i)];
      c->SetValue(i, std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN());
    }
    output->GetPointData()->AddArray(c);
  }
  std::vector<int> cells;
  CellLabels(output, V, F, triangleCell, faceLabels, cells);
  vtkNew<vtkIntArray> cellLabels;
  cellLabels->SetName("SegmentId");
  cellLabels->SetNumberOfTuples(static_cast<vtkIdType>(cells.size()));
  std::copy(cells.begin(), cells.end(), cellLabels->GetPointer(0));
  output->GetCellData()->AddArray(cellLabels);
  output->GetCellData()->SetActiveScalars("SegmentId");
  output->GetPointData()->SetActiveScalars(nullptr); // colour by the cell labels
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfSegments");
  count->InsertNextValue(static_cast<int>(numberOfSegments));
  output->GetFieldData()->AddArray(count);
}

int FillMeshAndPointsPorts(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

InputStatus PrepareInput(vtkAlgorithm* self, vtkPolyData* input, vtkPolyData* output,
  meshseg::Points& V, meshseg::Triangles& F, std::string& error)
{
  output->Initialize(); // an error leaves the output empty
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkWarningWithObjectMacro(self, "Empty input: nothing to compute.");
    if (input)
    {
      output->ShallowCopy(input);
    }
    return InputStatus::Empty;
  }
  return ToCoreMesh(input, V, F, error) ? InputStatus::Ready : InputStatus::Error;
}

meshseg::ProgressCallback MakeProgress(vtkAlgorithm* algorithm, double begin, double end)
{
  return [algorithm, begin, end](double fraction) {
    algorithm->UpdateProgress(begin + (end - begin) * std::min(1.0, std::max(0.0, fraction)));
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
    return !algorithm->CheckAbort();
#else
    return !algorithm->GetAbortExecute();
#endif
  };
}

meshseg::GeodesicMethod ToCoreMethod(int method)
{
  return method == 1 ? meshseg::GeodesicMethod::Heat
                     : (method == 2 ? meshseg::GeodesicMethod::Dijkstra : meshseg::GeodesicMethod::Exact);
}

int ToVTKMethod(meshseg::GeodesicMethod method)
{
  return method == meshseg::GeodesicMethod::Heat ? 1 : (method == meshseg::GeodesicMethod::Dijkstra ? 2 : 0);
}

void NearestVertices(vtkPolyData* mesh, vtkDataSet* points, std::vector<meshseg::Index>& ids)
{
  ids.clear();
  if (!points || points->GetNumberOfPoints() == 0 || mesh->GetNumberOfPoints() == 0)
  {
    return;
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  std::unordered_set<meshseg::Index> seen;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const auto id = static_cast<meshseg::Index>(locator->FindClosestPoint(p));
    if (id >= 0 && seen.insert(id).second)
    {
      ids.push_back(id);
    }
  }
}
}
