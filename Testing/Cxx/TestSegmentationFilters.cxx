// SPDX-License-Identifier: BSD-3-Clause
// Tests the feature-point, seed and segmentation filters and the one-shot
// filter as VTK filters: arrays and their invariants (every face labelled,
// labels contiguous, segments connected, seeds consistent across outputs),
// user seeds, polygon input keeping its cells, determinism, and errors.
#include "MeshSegTestCheck.h"
#include "MeshSegTestLabels.h"
#include "MeshSegTestRender.h"

#include "vtkMeshSegCurvatures.h"
#include "vtkMeshSegFeaturePoints.h"
#include "vtkMeshSegPointGuidedSegmentation.h"
#include "vtkMeshSegSeedSelection.h"
#include "vtkMeshSegSegmentation.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
using MeshSegTestCheck::RunExpectingError;
using MeshSegTestLabels::CheckLabels;

vtkSmartPointer<vtkPolyData> ReadMesh(const char* name)
{
  vtkSmartPointer<vtkPolyData> mesh = MeshSegTestRender::ReadDataMesh(name);
  // An array that must pass through.
  vtkNew<vtkIntArray> tag;
  tag->SetName("CellTag");
  tag->SetNumberOfTuples(mesh->GetNumberOfCells());
  tag->FillValue(3);
  mesh->GetCellData()->AddArray(tag);
  return mesh;
}

/// Both arrays exist and hold the same values (NaN equal to NaN).
bool SameValues(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      const double x = a->GetComponent(i, c), y = b->GetComponent(i, c);
      if (!(x == y || (std::isnan(x) && std::isnan(y))))
      {
        return false;
      }
    }
  }
  return true;
}


void TestSeedSelection()
{
  auto mesh = ReadMesh("animal.off");
  vtkNew<vtkMeshSegFeaturePoints> features;
  features->SetInputData(mesh);
  vtkNew<vtkMeshSegSeedSelection> seeds;
  seeds->SetInputConnection(features->GetOutputPort());
  seeds->Update();
  vtkPolyData* out = seeds->GetOutput();
  for (const char* name : { "AverageGeodesicDistance", "NormalizedAverageGeodesicDistance", "FeaturePoint", "SeedId" })
  {
    CHECK(out->GetPointData()->GetArray(name), "array " << name);
  }
  CHECK(out->GetCellData()->GetArray("CellTag"), "input arrays pass through");
  auto* seedId = vtkIntArray::SafeDownCast(out->GetPointData()->GetArray("SeedId"));
  auto* ids = out->GetFieldData()->GetArray("SeedPointIds");
  auto* roles = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("SeedRoles"));
  vtkPolyData* glyphs = seeds->GetSeedsOutput();
  CHECK(seedId && ids && roles, "seed arrays and field data");
  if (!seedId || !ids || !roles)
  {
    return;
  }
  const vtkIdType k = ids->GetNumberOfTuples();
  std::cout << "toy animal: " << k << " seeds\n";
  // The animal has 4 legs, a head and a tail: 6 tips.
  CHECK(k >= 6, "one seed per leg, the head and the tail at least");
  CHECK(roles->GetNumberOfTuples() == k && glyphs->GetNumberOfPoints() == k && glyphs->GetNumberOfVerts() == k,
    "seed roles and the seed output agree in count");
  CHECK(roles->GetValue(0) == "basic", "the first seed is the basic point");
  for (vtkIdType s = 0; s < k; ++s)
  {
    const vtkIdType id = static_cast<vtkIdType>(ids->GetTuple1(s));
    CHECK(seedId->GetValue(id) == s, "SeedId of seed " << s);
    const std::string r = roles->GetValue(s);
    CHECK(r == "basic" || r == "lucky" || r == "centre" || r == "sample", "role " << r);
  }
  vtkIdType marked = 0;
  for (vtkIdType i = 0; i < seedId->GetNumberOfTuples(); ++i)
  {
    marked += seedId->GetValue(i) >= 0 ? 1 : 0;
  }
  CHECK(marked == k, "only seeds have SeedId >= 0");

  // User seeds replace the automatic selection.
  vtkNew<vtkMeshSegSeedSelection> user;
  user->SetInputData(mesh);
  user->AddSeedId(10);
  user->AddSeedId(20);
  user->AddSeedId(10); // duplicates are dropped
  user->Update();
  auto* userRoles = vtkStringArray::SafeDownCast(user->GetOutput()->GetFieldData()->GetAbstractArray("SeedRoles"));
  CHECK(userRoles && userRoles->GetNumberOfTuples() == 2 && userRoles->GetValue(0) == "user", "user seeds");
  user->AddSeedId(mesh->GetNumberOfPoints());
  CHECK(RunExpectingError(user), "a user seed out of range is an error");
  CHECK(user->GetOutput()->GetNumberOfPoints() == 0, "error: empty output");
}

void TestSegmentation()
{
  auto mesh = ReadMesh("animal.off");
  vtkNew<vtkMeshSegPointGuidedSegmentation> seg;
  seg->SetInputData(mesh);
  seg->Update();
  vtkPolyData* out = seg->GetOutput();
  const int k = CheckLabels(out, out->GetCellData()->GetArray("SegmentId"), "animal");
  std::cout << "toy animal: " << k << " segments\n";
  CHECK(k >= 2, "several segments");
  CHECK(out->GetCellData()->GetScalars() && std::string(out->GetCellData()->GetScalars()->GetName()) == "SegmentId",
    "cell SegmentId is the active scalars");
  CHECK(out->GetPointData()->GetArray("SegmentId") && out->GetPointData()->GetArray("SeedId"), "point arrays");
  CHECK(out->GetCellData()->GetArray("CellTag"), "input arrays pass through");
  vtkDataArray* n = out->GetFieldData()->GetArray("NumberOfSegments");
  CHECK(n && static_cast<int>(n->GetTuple1(0)) == k, "NumberOfSegments field");
  vtkDataArray* seconds = out->GetFieldData()->GetArray("StageSeconds");
  auto* stageNames = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("StageNames"));
  const char* expectedStages[] = { "topology", "curvature", "feature points", "seeds",
    "segmentation", "total" };
  CHECK(seconds && stageNames && seconds->GetNumberOfTuples() == 6 &&
      stageNames->GetNumberOfValues() == 6,
    "StageSeconds has 5 stages and the total");
  double stageSum = 0.0;
  for (vtkIdType i = 0; seconds && stageNames && i < 6 && i < stageNames->GetNumberOfValues(); ++i)
  {
    CHECK(stageNames->GetValue(i) == expectedStages[i], "stage " << i << " is " << expectedStages[i]);
    CHECK(seconds->GetTuple1(i) >= 0.0, "stage seconds are not negative");
    stageSum += i < 5 ? seconds->GetTuple1(i) : 0.0;
  }
  CHECK(seconds && seconds->GetTuple1(5) >= stageSum, "the total covers the stages");

  // Deterministic.
  vtkNew<vtkMeshSegPointGuidedSegmentation> again;
  again->SetInputData(mesh);
  again->Update();
  vtkDataArray* a = out->GetCellData()->GetArray("SegmentId");
  vtkDataArray* b = again->GetOutput()->GetCellData()->GetArray("SegmentId");
  bool same = a && b && a->GetNumberOfTuples() == b->GetNumberOfTuples();
  for (vtkIdType c = 0; same && c < a->GetNumberOfTuples(); ++c)
  {
    same = a->GetTuple1(c) == b->GetTuple1(c);
  }
  CHECK(same, "two runs give the same labels");

  // The step filter on the seed filter's output gives the same labels.
  vtkNew<vtkMeshSegSeedSelection> seeds;
  seeds->SetInputData(mesh);
  vtkNew<vtkMeshSegSegmentation> step;
  step->SetInputConnection(seeds->GetOutputPort());
  step->Update();
  vtkDataArray* s = step->GetOutput()->GetCellData()->GetArray("SegmentId");
  same = s && a && s->GetNumberOfTuples() == a->GetNumberOfTuples();
  for (vtkIdType c = 0; same && c < s->GetNumberOfTuples(); ++c)
  {
    same = a->GetTuple1(c) == s->GetTuple1(c);
  }
  CHECK(same, "the chained steps give the one-shot filter's labels");

  // The four step filters chained give every array of the one-shot filter,
  // value for value.
  vtkNew<vtkMeshSegCurvatures> chainCurvatures;
  chainCurvatures->SetInputData(mesh);
  vtkNew<vtkMeshSegFeaturePoints> chainFeatures;
  chainFeatures->SetInputConnection(chainCurvatures->GetOutputPort());
  vtkNew<vtkMeshSegSeedSelection> chainSeeds;
  chainSeeds->SetInputConnection(chainFeatures->GetOutputPort());
  vtkNew<vtkMeshSegSegmentation> chainSegmentation;
  chainSegmentation->SetInputConnection(chainSeeds->GetOutputPort());
  chainSegmentation->Update();
  vtkPolyData* chained = chainSegmentation->GetOutput();
  for (const char* name : { "MinimumCurvature", "MaximumCurvature", "MeanCurvature",
         "GaussCurvature", "AbsoluteCurvature", "ShapeIndex", "AverageGeodesicDistance",
         "NormalizedAverageGeodesicDistance", "FeaturePoint", "SeedId", "SegmentId",
         "SegmentCost" })
  {
    CHECK(SameValues(out->GetPointData()->GetArray(name), chained->GetPointData()->GetArray(name)),
      "point array " << name << " of the chained steps equals the one-shot filter's");
  }
  CHECK(SameValues(out->GetCellData()->GetArray("SegmentId"), chained->GetCellData()->GetArray("SegmentId")),
    "cell SegmentId of the chained steps equals the one-shot filter's");
  for (const char* name : { "SeedPointIds", "NumberOfSegments" })
  {
    CHECK(SameValues(out->GetFieldData()->GetArray(name), chained->GetFieldData()->GetArray(name)),
      "field array " << name << " of the chained steps equals the one-shot filter's");
  }

  // Polygons: the output keeps the input's 6 quads, one label each.
  auto cube = ReadMesh("quadcube.off");
  vtkNew<vtkMeshSegPointGuidedSegmentation> onQuads;
  onQuads->SetInputData(cube);
  onQuads->AddSeedId(0);
  onQuads->AddSeedId(7);
  onQuads->Update();
  vtkPolyData* q = onQuads->GetOutput();
  CHECK(q->GetNumberOfCells() == 6 && q->GetNumberOfPolys() == 6, "quad input keeps its cells");
  const int kq = CheckLabels(q, q->GetCellData()->GetArray("SegmentId"), "quad cube");
  CHECK(kq >= 1 && kq <= 2, "two user seeds give at most two segments");

  // A warped cube (one quad self-overlapping in projection): vtkTriangleFilter
  // drops that quad, which must still be triangulated and labelled. And a
  // polygon point id out of range is an error, before any triangulation.
  const double warped[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 0, 0, 1 },
    { 1, 0, -1.25 }, { -0.25, -1.25, 1 }, { 1, 1, 1 } };
  const vtkIdType quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  auto makeCube = [&](bool withBadCell, vtkIdType badId) {
    vtkNew<vtkPoints> points;
    for (const auto& p : warped)
    {
      points->InsertNextPoint(p);
    }
    vtkNew<vtkCellArray> cells;
    for (const auto& f : quads)
    {
      cells->InsertNextCell(4, f);
    }
    if (withBadCell)
    {
      const vtkIdType bad[4] = { 0, 1, badId, 2 };
      cells->InsertNextCell(4, bad);
    }
    vtkSmartPointer<vtkPolyData> pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(points);
    pd->SetPolys(cells);
    return pd;
  };
  vtkNew<vtkMeshSegPointGuidedSegmentation> onWarped;
  onWarped->SetInputData(makeCube(false, 0));
  onWarped->AddSeedId(0);
  onWarped->AddSeedId(7);
  CHECK(!RunExpectingError(onWarped), "a warped quad cube segments without error");
  vtkPolyData* w = onWarped->GetOutput();
  CHECK(w->GetNumberOfCells() == 6, "warped cube keeps its cells");
  CheckLabels(w, w->GetCellData()->GetArray("SegmentId"), "warped quad cube");
  for (const vtkIdType badId : { vtkIdType(8), vtkIdType(-1), vtkIdType(1) << 31 })
  {
    vtkNew<vtkMeshSegPointGuidedSegmentation> onBadId;
    onBadId->SetInputData(makeCube(true, badId));
    onBadId->AddSeedId(0);
    CHECK(RunExpectingError(onBadId), "polygon point id " << badId << " is an error");
    CHECK(onBadId->GetOutput()->GetNumberOfCells() == 0, "bad point id: empty output");
  }

  // Errors.
  vtkNew<vtkMeshSegSegmentation> noSeeds;
  noSeeds->SetInputData(mesh);
  CHECK(RunExpectingError(noSeeds), "segmentation without SeedId is an error");
  CHECK(noSeeds->GetOutput()->GetNumberOfPoints() == 0, "error: empty output");
  vtkNew<vtkPolyData> nan;
  nan->DeepCopy(mesh);
  nan->GetPoints()->SetPoint(3, std::nan(""), 0.0, 0.0);
  vtkNew<vtkMeshSegPointGuidedSegmentation> onNaN;
  onNaN->SetInputData(nan);
  CHECK(RunExpectingError(onNaN), "NaN coordinates are an error");
  CHECK(onNaN->GetOutput()->GetNumberOfPoints() == 0, "NaN: empty output");
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkMeshSegPointGuidedSegmentation> onEmpty;
  onEmpty->SetInputData(empty);
  CHECK(!RunExpectingError(onEmpty), "an empty input is not an error");
}
/// Points no face uses (as scans have) are in no segment and change nothing.
void TestUnusedPoints()
{
  vtkSmartPointer<vtkPolyData> mesh = ReadMesh("cup.off");
  vtkNew<vtkPolyData> withUnused;
  withUnused->DeepCopy(mesh);
  const vtkIdType n = mesh->GetNumberOfPoints();
  const int extra = 40;
  for (int i = 0; i < extra; ++i)
  {
    // Scattered around the cup, none on it and none repeated.
    withUnused->GetPoints()->InsertNextPoint(std::cos(i) * 3.0, std::sin(i) * 3.0, 0.1 * i);
  }
  withUnused->GetPointData()->Initialize();
  for (const bool clean : { true, false })
  {
    vtkNew<vtkMeshSegPointGuidedSegmentation> plain, unused;
    plain->SetInputData(mesh);
    unused->SetInputData(withUnused);
    unused->SetMergeDuplicatePoints(clean);
    unused->SetRemoveDegenerateFaces(clean);
    plain->Update();
    unused->Update();
    vtkPolyData* a = plain->GetOutput();
    vtkPolyData* b = unused->GetOutput();
    const std::string what = clean ? "unused points (cleaning on)" : "unused points (cleaning off)";
    CHECK(SameValues(a->GetCellData()->GetArray("SegmentId"), b->GetCellData()->GetArray("SegmentId")),
      what << ": the cells' labels are those of the mesh without them");
    const int k = CheckLabels(b, b->GetCellData()->GetArray("SegmentId"), what);
    vtkDataArray* count = b->GetFieldData()->GetArray("NumberOfSegments");
    CHECK(count && count->GetTuple1(0) == k, what << ": NumberOfSegments counts the cells' segments ("
        << (count ? count->GetTuple1(0) : -1) << " for " << k << ")");
    vtkDataArray* points = b->GetPointData()->GetArray("SegmentId");
    CHECK(points && points->GetNumberOfTuples() == n + extra, what << ": a label for every point");
    for (vtkIdType p = 0; points && p < n + extra; ++p)
    {
      const double expected = p < n ? a->GetPointData()->GetArray("SegmentId")->GetTuple1(p) : -1.0;
      CHECK(points->GetTuple1(p) == expected, what << ": point " << p << " has label "
          << points->GetTuple1(p) << ", expected " << expected);
    }
    // What is measured on the surface has no value at a point off it; the
    // points on it have the values of the mesh without the extra points.
    for (const char* name : { "MeanCurvature", "ShapeIndex", "AverageGeodesicDistance" })
    {
      vtkDataArray* measured = b->GetPointData()->GetArray(name);
      vtkDataArray* reference = a->GetPointData()->GetArray(name);
      bool offSurfaceNaN = measured && reference && measured->GetNumberOfTuples() == n + extra;
      bool onSurfaceSame = offSurfaceNaN;
      for (vtkIdType p = 0; offSurfaceNaN && p < n + extra; ++p)
      {
        if (p < n)
        {
          onSurfaceSame = onSurfaceSame && measured->GetTuple1(p) == reference->GetTuple1(p);
        }
        else
        {
          offSurfaceNaN = std::isnan(measured->GetTuple1(p));
        }
      }
      CHECK(offSurfaceNaN, what << ": " << name << " is NaN at the points no face uses");
      CHECK(onSurfaceSame, what << ": " << name << " on the surface is that of the mesh without them");
    }
  }
}
} // namespace

int TestSegmentationFilters(int, char*[])
{
  TestSeedSelection();
  TestSegmentation();
  TestUnusedPoints();
  if (MeshSegTestCheck::Failures())
  {
    std::cerr << MeshSegTestCheck::Failures() << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
