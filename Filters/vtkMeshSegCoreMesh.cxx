// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegCoreMesh.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkTriangleFilter.h"

#include <limits>
#include <sstream>
#include <unordered_set>

namespace
{
/// False (with a message) when a cell of `cells` refers to a point id
/// outside [0, np): such ids would make the triangulation and the core read
/// outside the points.
bool CheckPointIds(
  vtkCellArray* cells, vtkIdType np, vtkIdType firstCell, const char* kind, std::string& error)
{
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType c = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (ids[k] < 0 || ids[k] >= np)
      {
        std::ostringstream os;
        os << kind << " " << c << " (cell " << firstCell + c << ") refers to point " << ids[k]
           << ", out of range [0, " << np << ")";
        error = os.str();
        return false;
      }
    }
  }
  return true;
}
} // namespace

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
  if (!CheckPointIds(polys, np, input->GetNumberOfVerts() + input->GetNumberOfLines(), "triangle",
        error))
  {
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
  // vtkTriangleFilter reads the points of every cell without a check.
  const vtkIdType np = input->GetNumberOfPoints();
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  if (!CheckPointIds(input->GetPolys(), np, firstPoly, "polygon", error) ||
    !CheckPointIds(
      input->GetStrips(), np, firstPoly + input->GetNumberOfPolys(), "triangle strip", error))
  {
    return false;
  }
  // Triangulate a copy holding only the surface cells, tagged with their
  // input cell ids (polys come after verts and lines, strips last).
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(input->GetPoints());
  surface->SetPolys(input->GetPolys());
  surface->SetStrips(input->GetStrips());
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("vtkMeshSegCellId");
  const vtkIdType count = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  ids->SetNumberOfTuples(count);
  for (vtkIdType c = 0; c < count; ++c)
  {
    ids->SetValue(c, firstPoly + c);
  }
  surface->GetCellData()->AddArray(ids);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surface);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* tri = triangulate->GetOutput();
  auto* map = vtkIdTypeArray::SafeDownCast(tri->GetCellData()->GetArray("vtkMeshSegCellId"));
  if (!map || map->GetNumberOfTuples() != tri->GetNumberOfCells())
  {
    error = "triangulating the input failed";
    return false;
  }
  // vtkTriangleFilter drops the polygons its ear cutting fails on (some
  // warped or self-overlapping quads, polygons with repeated points): they
  // would lose their faces and get no label. Add them as triangle fans.
  std::vector<char> covered(static_cast<std::size_t>(input->GetNumberOfCells()), 0);
  for (vtkIdType t = 0; t < map->GetNumberOfTuples(); ++t)
  {
    covered[static_cast<std::size_t>(map->GetValue(t))] = 1;
  }
  auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  vtkIdType c = firstPoly;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* cell = nullptr;
    it->GetCurrentCell(n, cell);
    if (covered[static_cast<std::size_t>(c)])
    {
      continue;
    }
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      const vtkIdType fan[3] = { cell[0], cell[k], cell[k + 1] };
      tri->GetPolys()->InsertNextCell(3, fan);
      map->InsertNextValue(c);
    }
  }
  if (!ToCoreMesh(tri, V, F, error))
  {
    return false;
  }
  triangleCell.assign(map->GetPointer(0), map->GetPointer(0) + map->GetNumberOfTuples());
  return true;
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

bool GivenMeshPoints(const vtkMeshSegPreparedMesh& prepared, const std::vector<vtkIdType>& ids,
  vtkPolyData* mesh, vtkDataSet* points, std::vector<meshseg::Index>& out, std::string& error)
{
  out.clear();
  for (vtkIdType id : ids)
  {
    const vtkIdType meshId = prepared.ToMeshPoint(id);
    if (meshId < 0)
    {
      std::ostringstream os;
      os << "point id " << id << " is out of range [0, " << prepared.NumberOfInputPoints << ")";
      error = os.str();
      return false;
    }
    out.push_back(static_cast<meshseg::Index>(meshId));
  }
  std::vector<meshseg::Index> nearest;
  NearestVertices(mesh, points, nearest);
  out.insert(out.end(), nearest.begin(), nearest.end());
  return true;
}
}
