// SPDX-License-Identifier: BSD-3-Clause
// Meshes like those users bring, made here: a scan (holes, unreferenced
// points, noise), a character of many pieces, a CAD part (sharp edges, flat
// faces, fillets). Each segments without an error into a sane number of
// segments, with the invariants: every face labelled, each segment
// connected, the input's faces in their order (a cell array passes through),
// unreferenced points in no segment.
#include "MeshSegTestCheck.h"
#include "MeshSegTestLabels.h"
#include "MeshSegTestRender.h"

#include "vtkMeshSegPointGuidedSegmentation.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkSuperquadricSource.h"

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <random>
#include <string>
#include <vector>

namespace
{
using MeshSegTestCheck::RunExpectingError;

/// Appends the polygons and the triangle strips (as their triangles) of
/// `piece` to `mesh`, a point of `piece` that has exactly the coordinates of
/// an earlier point of either becoming that point (as an exporter that
/// shares vertices writes them; the points so replaced stay, unused).
void Append(vtkPolyData* mesh, vtkPolyData* piece)
{
  std::map<std::array<double, 3>, vtkIdType> existing;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> x;
    mesh->GetPoint(p, x.data());
    existing.emplace(x, p);
  }
  std::vector<vtkIdType> id(static_cast<std::size_t>(piece->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < piece->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> x;
    piece->GetPoint(p, x.data());
    const vtkIdType added = mesh->GetPoints()->InsertNextPoint(x.data());
    id[static_cast<std::size_t>(p)] = existing.emplace(x, added).first->second;
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
  {
    piece->GetCellPoints(c, ids);
    std::vector<vtkIdType> cell;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      cell.push_back(id[static_cast<std::size_t>(ids->GetId(k))]);
    }
    if (piece->GetCellType(c) != VTK_TRIANGLE_STRIP)
    {
      mesh->GetPolys()->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
      continue;
    }
    for (std::size_t k = 0; k + 2 < cell.size(); ++k)
    {
      vtkIdType t[3] = { cell[k], cell[k + 1], cell[k + 2] };
      if (k % 2 == 1)
      {
        std::swap(t[0], t[1]);
      }
      mesh->GetPolys()->InsertNextCell(3, t);
    }
  }
}

double MeanEdgeLength(vtkPolyData* mesh)
{
  double sum = 0.0;
  vtkIdType count = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double a[3], b[3];
      mesh->GetPoint(ids->GetId(k), a);
      mesh->GetPoint(ids->GetId((k + 1) % ids->GetNumberOfIds()), b);
      sum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

/// The toy animal as a scan: three holes, Gaussian noise of 0.1 mean edge
/// lengths, and 5% more points that no face uses.
vtkSmartPointer<vtkPolyData> ScanLike()
{
  vtkSmartPointer<vtkPolyData> animal = MeshSegTestRender::ReadDataMesh("animal.off");
  const double h = MeanEdgeLength(animal);
  std::mt19937 rng(17);
  std::normal_distribution<double> noise(0.0, 0.1 * h);
  vtkNew<vtkPoints> points;
  for (vtkIdType p = 0; p < animal->GetNumberOfPoints(); ++p)
  {
    double x[3];
    animal->GetPoint(p, x);
    points->InsertNextPoint(x[0] + noise(rng), x[1] + noise(rng), x[2] + noise(rng));
  }
  const vtkIdType unused = animal->GetNumberOfPoints() / 20;
  std::uniform_real_distribution<double> box(-2.0, 2.0);
  for (vtkIdType p = 0; p < unused; ++p)
  {
    points->InsertNextPoint(box(rng), box(rng), box(rng));
  }
  // Holes: faces near three points of the surface removed.
  const double centres[3][3] = { { 0.0, 0.0, 0.6 }, { -0.5, 0.7, 0.0 }, { 0.5, 0.0, -0.6 } };
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < animal->GetNumberOfCells(); ++c)
  {
    animal->GetCellPoints(c, ids);
    double centre[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double x[3];
      animal->GetPoint(ids->GetId(k), x);
      for (int d = 0; d < 3; ++d)
      {
        centre[d] += x[d] / ids->GetNumberOfIds();
      }
    }
    bool inHole = false;
    for (const auto& hole : centres)
    {
      inHole = inHole || vtkMath::Distance2BetweenPoints(centre, hole) < 0.15 * 0.15;
    }
    if (!inHole)
    {
      polys->InsertNextCell(ids);
    }
  }
  vtkNew<vtkPolyData> scan;
  scan->SetPoints(points);
  scan->SetPolys(polys);
  return scan;
}

/// The toy animal with 30 small separate spheres (eyes, buttons).
vtkSmartPointer<vtkPolyData> ManyPieces()
{
  vtkSmartPointer<vtkPolyData> character = MeshSegTestRender::ReadDataMesh("animal.off");
  for (int i = 0; i < 30; ++i)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(0.04 + 0.002 * i);
    sphere->SetThetaResolution(12);
    sphere->SetPhiResolution(8);
    const double t = 2.0 * vtkMath::Pi() * i / 30.0;
    sphere->SetCenter(1.9 * std::cos(t), 1.2 * std::sin(t), 1.6);
    sphere->Update();
    Append(character, sphere->GetOutput());
  }
  return character;
}

/// A CAD part: a box of flat faces meeting at sharp edges (each side a
/// 12 x 12 grid), and beside it a block with filleted edges (a
/// superquadric: triangle strips, and seams where its points are not
/// exactly shared, as in exported CAD meshes).
vtkSmartPointer<vtkPolyData> CadLike()
{
  vtkNew<vtkPolyData> part;
  part->SetPoints(vtkNew<vtkPoints>());
  part->SetPolys(vtkNew<vtkCellArray>());
  const int n = 12;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      vtkNew<vtkPolyData> face;
      vtkNew<vtkPoints> points;
      vtkNew<vtkCellArray> polys;
      for (int j = 0; j <= n; ++j)
      {
        for (int i = 0; i <= n; ++i)
        {
          double x[3];
          x[axis] = side;
          x[(axis + 1) % 3] = static_cast<double>(i) / n;
          x[(axis + 2) % 3] = static_cast<double>(j) / n;
          points->InsertNextPoint(x);
        }
      }
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
          // Outward: the (axis+1, axis+2) frame is right-handed for side 1.
          const vtkIdType t1[3] = { a, b, d }, t2[3] = { a, d, c };
          const vtkIdType r1[3] = { a, d, b }, r2[3] = { a, c, d };
          polys->InsertNextCell(3, side ? t1 : r1);
          polys->InsertNextCell(3, side ? t2 : r2);
        }
      }
      face->SetPoints(points);
      face->SetPolys(polys);
      Append(part, face);
    }
  }
  vtkNew<vtkSuperquadricSource> block;
  block->SetCenter(2.5, 0.5, 0.5);
  block->SetScale(1.0, 1.0, 0.5);
  block->SetPhiRoundness(0.2);
  block->SetThetaRoundness(0.2);
  block->SetThetaResolution(48);
  block->SetPhiResolution(48);
  block->ToroidalOff();
  block->Update();
  Append(part, block->GetOutput());
  return part;
}

/// Segments `mesh` with the defaults and checks the invariants; returns the
/// number of segments.
int SegmentAndCheck(vtkPolyData* mesh, const std::string& what)
{
  vtkNew<vtkIntArray> faceIndex;
  faceIndex->SetName("FaceIndex");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    faceIndex->InsertNextValue(static_cast<int>(c));
  }
  mesh->GetCellData()->AddArray(faceIndex);
  vtkNew<vtkMeshSegPointGuidedSegmentation> segmentation;
  segmentation->SetInputData(mesh);
  CHECK(!RunExpectingError(segmentation), what << ": segments without an error");
  vtkPolyData* out = segmentation->GetOutput();
  CHECK(out->GetNumberOfCells() == mesh->GetNumberOfCells(), what << ": every face kept");
  vtkDataArray* order = out->GetCellData()->GetArray("FaceIndex");
  bool inOrder = order != nullptr;
  for (vtkIdType c = 0; inOrder && c < out->GetNumberOfCells(); ++c)
  {
    inOrder = order->GetTuple1(c) == c;
  }
  CHECK(inOrder, what << ": the faces in the input's order, their arrays passed through");
  const int k = MeshSegTestLabels::CheckLabels(out, out->GetCellData()->GetArray("SegmentId"), what);
  vtkDataArray* count = out->GetFieldData()->GetArray("NumberOfSegments");
  CHECK(count && count->GetTuple1(0) == k, what << ": NumberOfSegments counts the faces' segments");
  // Points no face uses: -1, unless they are exact copies of a point that
  // one uses (the filter merges those, and gives them its label).
  std::set<std::array<double, 3>> onSurface;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      std::array<double, 3> x;
      mesh->GetPoint(ids->GetId(i), x.data());
      onSurface.insert(x);
    }
  }
  std::vector<char> used(static_cast<std::size_t>(mesh->GetNumberOfPoints()), 0);
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    std::array<double, 3> x;
    mesh->GetPoint(p, x.data());
    used[static_cast<std::size_t>(p)] = onSurface.count(x) > 0;
  }
  vtkDataArray* points = out->GetPointData()->GetArray("SegmentId");
  bool unusedOff = points != nullptr;
  for (vtkIdType p = 0; unusedOff && p < mesh->GetNumberOfPoints(); ++p)
  {
    unusedOff = (points->GetTuple1(p) < 0) == !used[static_cast<std::size_t>(p)];
  }
  CHECK(unusedOff, what << ": exactly the points no face uses are in no segment");
  std::cout << what << ": " << mesh->GetNumberOfCells() << " faces, " << k << " segments\n";
  return k;
}
}

int TestRealLikeMeshes(int, char*[])
{
  vtkSmartPointer<vtkPolyData> scan = ScanLike();
  const int scanSegments = SegmentAndCheck(scan, "scan-like animal");
  CHECK(scanSegments >= 4 && scanSegments <= 15, "scan-like animal: a sane count (" << scanSegments << ")");

  vtkSmartPointer<vtkPolyData> pieces = ManyPieces();
  const int pieceSegments = SegmentAndCheck(pieces, "animal of 31 pieces");
  // Each small piece one segment; the body its parts (7 alone).
  CHECK(pieceSegments >= 30 + 5 && pieceSegments <= 30 + 10, "animal of 31 pieces: a sane count (" << pieceSegments << ")");

  vtkSmartPointer<vtkPolyData> cad = CadLike();
  const int cadSegments = SegmentAndCheck(cad, "CAD-like part");
  CHECK(cadSegments >= 2 && cadSegments <= 20, "CAD-like part: a sane count (" << cadSegments << ")");

  if (MeshSegTestCheck::Failures())
  {
    std::cerr << MeshSegTestCheck::Failures() << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
