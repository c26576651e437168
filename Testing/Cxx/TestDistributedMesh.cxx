// SPDX-License-Identifier: BSD-3-Clause
// Tests the merge of a distributed mesh's pieces and the return of the
// results to each piece (vtkMeshSegDistributedMesh::MergePieces, PieceArrays
// and AddPieceArrays, the steps of its Execute, which the filters run under
// MPI), without MPI: a sphere is
// split into two pieces that share their boundary points, are numbered in
// another order and carry ghost copies of some of the other piece's cells.
#include "vtkMeshSegCurvatures.h"
#include "vtkMeshSegDistributedMesh.h"

#include "MeshSegTestCheck.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <unordered_map>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> s;
  s->SetThetaResolution(24);
  s->SetPhiResolution(24);
  s->Update();
  return s->GetOutput();
}

/**
 * A piece of `mesh`: its cells `owned`, then `ghosts` flagged DUPLICATECELL,
 * listed ghosts first. Points are numbered in reverse order of first use.
 * Point array Value (original id + 0.25); with `ids`, global point and cell
 * ids; `extra` adds a point array only this piece has.
 */
vtkSmartPointer<vtkPolyData> MakePiece(vtkPolyData* mesh, const std::vector<vtkIdType>& owned,
  const std::vector<vtkIdType>& ghosts, bool ids, bool extra)
{
  std::vector<vtkIdType> cells(ghosts);
  cells.insert(cells.end(), owned.begin(), owned.end());
  std::vector<vtkIdType> used;
  std::unordered_map<vtkIdType, vtkIdType> local;
  for (vtkIdType c : cells)
  {
    const vtkIdType* pts;
    vtkIdType n;
    mesh->GetCellPoints(c, n, pts);
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (local.emplace(pts[k], 0).second)
      {
        used.push_back(pts[k]);
      }
    }
  }
  std::reverse(used.begin(), used.end());
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(mesh->GetPoints()->GetDataType());
  vtkNew<vtkDoubleArray> value;
  value->SetName("Value");
  vtkNew<vtkIdTypeArray> pointIds;
  pointIds->SetName("GlobalPointIds");
  for (std::size_t i = 0; i < used.size(); ++i)
  {
    local[used[i]] = static_cast<vtkIdType>(i);
    points->InsertNextPoint(mesh->GetPoint(used[i]));
    value->InsertNextValue(static_cast<double>(used[i]) + 0.25);
    pointIds->InsertNextValue(used[i]);
  }
  piece->SetPoints(points);
  piece->GetPointData()->AddArray(value);
  if (extra)
  {
    vtkNew<vtkIntArray> only;
    only->SetName("OnlyHere");
    only->SetNumberOfTuples(points->GetNumberOfPoints());
    only->FillValue(1);
    piece->GetPointData()->AddArray(only);
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName("GlobalCellIds");
  vtkNew<vtkUnsignedCharArray> ghost;
  ghost->SetName(vtkDataSetAttributes::GhostArrayName());
  for (std::size_t k = 0; k < cells.size(); ++k)
  {
    const vtkIdType* pts;
    vtkIdType n;
    mesh->GetCellPoints(cells[k], n, pts);
    std::vector<vtkIdType> ids2(pts, pts + n);
    for (vtkIdType& id : ids2)
    {
      id = local[id];
    }
    polys->InsertNextCell(n, ids2.data());
    cellIds->InsertNextValue(cells[k]);
    ghost->InsertNextValue(k < ghosts.size() ? vtkDataSetAttributes::DUPLICATECELL : 0);
  }
  piece->SetPolys(polys);
  piece->GetCellData()->AddArray(ghost);
  if (ids)
  {
    piece->GetPointData()->SetGlobalIds(pointIds);
    piece->GetCellData()->SetGlobalIds(cellIds);
  }
  return piece;
}

/// Two pieces of `mesh`: cells by the sign of their first point's z, each
/// with ghost copies of the other's cells touching its own points.
std::vector<vtkSmartPointer<vtkPolyData>> Split(vtkPolyData* mesh, bool ids)
{
  std::vector<vtkIdType> owned[2];
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const vtkIdType* pts;
    vtkIdType n;
    mesh->GetCellPoints(c, n, pts);
    owned[mesh->GetPoint(pts[0])[2] < 0.0 ? 0 : 1].push_back(c);
  }
  std::vector<vtkIdType> ghosts[2];
  for (int r = 0; r < 2; ++r)
  {
    std::vector<char> mine(static_cast<std::size_t>(mesh->GetNumberOfPoints()), 0);
    for (vtkIdType c : owned[r])
    {
      const vtkIdType* pts;
      vtkIdType n;
      mesh->GetCellPoints(c, n, pts);
      for (vtkIdType k = 0; k < n; ++k)
      {
        mine[static_cast<std::size_t>(pts[k])] = 1;
      }
    }
    for (vtkIdType c : owned[1 - r])
    {
      const vtkIdType* pts;
      vtkIdType n;
      mesh->GetCellPoints(c, n, pts);
      if (mine[static_cast<std::size_t>(pts[0])] || mine[static_cast<std::size_t>(pts[1])] ||
        mine[static_cast<std::size_t>(pts[2])])
      {
        ghosts[r].push_back(c);
      }
    }
  }
  return { MakePiece(mesh, owned[0], ghosts[0], ids, true),
    MakePiece(mesh, owned[1], ghosts[1], ids, false) };
}

bool SamePoint(const double* a, const double* b)
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/// With global ids the merged mesh is `mesh` itself, in the same order.
void TestWithIds(vtkPolyData* mesh)
{
  const auto pieces = Split(mesh, true);
  CHECK(pieces[0]->GetNumberOfPoints() + pieces[1]->GetNumberOfPoints() > mesh->GetNumberOfPoints(),
    "the pieces share their boundary points");
  CHECK(pieces[0]->GetNumberOfCells() + pieces[1]->GetNumberOfCells() > mesh->GetNumberOfCells(),
    "the pieces have ghost cells");
  // Null and empty pieces (ranks without data) are allowed anywhere.
  vtkNew<vtkPolyData> empty;
  std::vector<vtkMeshSegDistributedMesh::PieceMap> maps;
  vtkSmartPointer<vtkPolyData> merged =
    vtkMeshSegDistributedMesh::MergePieces({ nullptr, pieces[1], empty, pieces[0] }, maps);
  CHECK(maps.size() == 4 && maps[0].Points.empty() && maps[2].Points.empty(), "maps per piece");
  CHECK(merged->GetNumberOfPoints() == mesh->GetNumberOfPoints(), "points merged by global id");
  CHECK(merged->GetNumberOfCells() == mesh->GetNumberOfCells(), "ghost cells left out");
  CHECK(merged->GetNumberOfPolys() == mesh->GetNumberOfPolys(), "polygons stay polygons");
  int wrongPoints = 0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints() && i < merged->GetNumberOfPoints(); ++i)
  {
    wrongPoints += !SamePoint(mesh->GetPoint(i), merged->GetPoint(i));
  }
  CHECK(wrongPoints == 0, wrongPoints << " points not in the global id order");
  int wrongCells = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells() && c < merged->GetNumberOfCells(); ++c)
  {
    const vtkIdType *a, *b;
    vtkIdType na, nb;
    mesh->GetCellPoints(c, na, a);
    merged->GetCellPoints(c, nb, b);
    wrongCells += na != nb || !std::equal(a, a + na, b);
  }
  CHECK(wrongCells == 0, wrongCells << " cells differ from the mesh's, in the global id order");
  for (int r : { 1, 3 })
  {
    vtkPolyData* piece = pieces[r == 3 ? 0 : 1];
    auto* gp = piece->GetPointData()->GetGlobalIds();
    auto* gc = piece->GetCellData()->GetGlobalIds();
    int wrong = 0;
    for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
    {
      wrong += maps[r].Points[static_cast<std::size_t>(i)] !=
        static_cast<vtkIdType>(gp->GetTuple1(i));
    }
    for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
    {
      wrong += maps[r].Cells[static_cast<std::size_t>(c)] !=
        static_cast<vtkIdType>(gc->GetTuple1(c));
    }
    CHECK(wrong == 0,
      wrong << " points or cells (ghosts included) of piece " << r << " mapped wrongly");
  }
  auto* value = vtkDoubleArray::SafeDownCast(merged->GetPointData()->GetArray("Value"));
  CHECK(value && value->GetValue(17) == 17.25, "point arrays of all pieces are merged");
  CHECK(merged->GetPointData()->GetGlobalIds() != nullptr, "global ids stay an attribute");
  CHECK(!merged->GetPointData()->GetArray("OnlyHere"), "an array of one piece only is left out");
  CHECK(!merged->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()) &&
      !merged->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()),
    "the merged mesh has no ghosts");

  // Results back to the pieces: the curvature of each piece's points.
  vtkNew<vtkMeshSegCurvatures> curvatures;
  curvatures->SetInputData(merged);
  curvatures->Update();
  vtkPolyData* result = curvatures->GetOutput();
  vtkDataArray* mean = result->GetPointData()->GetArray("MeanCurvature");
  for (int r : { 1, 3 })
  {
    vtkPolyData* piece = pieces[r == 3 ? 0 : 1];
    vtkNew<vtkPolyData> carrier;
    vtkMeshSegDistributedMesh::PieceArrays(merged, result, maps[r], carrier);
    CHECK(!carrier->GetFieldData()->GetAbstractArray("PValue"),
      "passed-through arrays are not sent");
    vtkNew<vtkPolyData> out;
    vtkMeshSegDistributedMesh::AddPieceArrays(carrier, piece, out);
    CHECK(out->GetNumberOfPoints() == piece->GetNumberOfPoints() &&
        out->GetNumberOfCells() == piece->GetNumberOfCells(),
      "the output is the piece");
    CHECK(out->GetPointData()->GetArray("Value") == piece->GetPointData()->GetArray("Value"),
      "the piece's own arrays are kept (not copied)");
    vtkDataArray* got = out->GetPointData()->GetArray("MeanCurvature");
    CHECK(got && out->GetPointData()->GetScalars() == got, "MeanCurvature added, active");
    int wrong = 0;
    for (vtkIdType i = 0; got && i < piece->GetNumberOfPoints(); ++i)
    {
      wrong += got->GetTuple1(i) != mean->GetTuple1(maps[r].Points[static_cast<std::size_t>(i)]);
    }
    CHECK(wrong == 0, wrong << " curvature values of piece " << r << " are not the merged mesh's");
  }

  // Cell and field arrays; a cell mapped nowhere gets -1 (integers) or NaN.
  vtkNew<vtkPolyData> labelled;
  labelled->ShallowCopy(merged);
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  vtkNew<vtkDoubleArray> real;
  real->SetName("Real");
  for (vtkIdType c = 0; c < merged->GetNumberOfCells(); ++c)
  {
    label->InsertNextValue(static_cast<int>(c % 5));
    real->InsertNextValue(0.5 * static_cast<double>(c));
  }
  labelled->GetCellData()->AddArray(label);
  labelled->GetCellData()->AddArray(real);
  labelled->GetCellData()->SetActiveScalars("Label");
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfSegments");
  count->InsertNextValue(5);
  labelled->GetFieldData()->AddArray(count);
  vtkMeshSegDistributedMesh::PieceMap map = maps[1];
  map.Cells[0] = -1;
  vtkNew<vtkPolyData> carrier;
  vtkMeshSegDistributedMesh::PieceArrays(merged, labelled, map, carrier);
  vtkNew<vtkPolyData> out;
  vtkMeshSegDistributedMesh::AddPieceArrays(carrier, pieces[1], out);
  auto* gotLabel = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("Label"));
  auto* gotReal = vtkDoubleArray::SafeDownCast(out->GetCellData()->GetArray("Real"));
  CHECK(gotLabel && gotReal && out->GetCellData()->GetScalars() == gotLabel, "cell arrays added");
  if (gotLabel && gotReal)
  {
    CHECK(gotLabel->GetValue(0) == -1 && std::isnan(gotReal->GetValue(0)),
      "missing cell: -1 / NaN");
    const vtkIdType c = map.Cells[5];
    CHECK(gotLabel->GetValue(5) == c % 5 && gotReal->GetValue(5) == 0.5 * static_cast<double>(c),
      "cell values follow the map");
  }
  auto* gotCount = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("NumberOfSegments"));
  CHECK(gotCount && gotCount->GetValue(0) == 5, "field data reaches every piece");
}

/// Without ids, points merge by position and ghosts by their points.
void TestWithoutIds(vtkPolyData* mesh)
{
  const auto pieces = Split(mesh, false);
  std::vector<vtkMeshSegDistributedMesh::PieceMap> maps;
  vtkSmartPointer<vtkPolyData> merged =
    vtkMeshSegDistributedMesh::MergePieces({ pieces[0], pieces[1] }, maps);
  CHECK(merged->GetNumberOfPoints() == mesh->GetNumberOfPoints(), "points merged by position");
  CHECK(merged->GetNumberOfCells() == mesh->GetNumberOfCells(), "ghost cells left out");
  int wrong = 0;
  for (int r = 0; r < 2; ++r)
  {
    vtkPolyData* piece = pieces[r];
    for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
    {
      const vtkIdType m = maps[r].Cells[static_cast<std::size_t>(c)];
      if (m < 0 || m >= merged->GetNumberOfCells())
      {
        ++wrong;
        continue;
      }
      const vtkIdType *a, *b;
      vtkIdType na, nb;
      piece->GetCellPoints(c, na, a);
      merged->GetCellPoints(m, nb, b);
      for (vtkIdType k = 0; k < na && na == nb; ++k)
      {
        wrong += !SamePoint(piece->GetPoint(a[k]), merged->GetPoint(b[k]));
      }
      wrong += na != nb;
    }
  }
  CHECK(wrong == 0, wrong << " cells (ghosts included) mapped to a cell at other points");
}
}

int TestDistributedMesh(int, char*[])
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere();
  TestWithIds(mesh);
  TestWithoutIds(mesh);
  if (MeshSegTestCheck::Failures())
  {
    std::cerr << MeshSegTestCheck::Failures() << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
