// SPDX-License-Identifier: BSD-3-Clause
// Tests vtkMeshSegGeodesicDistance and vtkMeshSegCurvatures as VTK filters:
// analytic values on a sphere, arrays passed through, picked source points,
// maximum distance, abort, and clear errors (empty output) for bad input.
#include "vtkMeshSegCurvatures.h"
#include "vtkMeshSegGeodesicDistance.h"

#include "MeshSegTestCheck.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdlib>
#include <string>
#include <iostream>

namespace
{
using MeshSegTestCheck::RunExpectingError;


vtkSmartPointer<vtkPolyData> Sphere(double radius, int resolution)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(radius);
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution);
  s->Update();
  vtkSmartPointer<vtkPolyData> mesh = s->GetOutput();
  // Arrays that must pass through.
  vtkNew<vtkIntArray> pointTag;
  pointTag->SetName("PointTag");
  pointTag->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    pointTag->SetValue(i, static_cast<int>(i));
  }
  mesh->GetPointData()->AddArray(pointTag);
  vtkNew<vtkIntArray> cellTag;
  cellTag->SetName("CellTag");
  cellTag->SetNumberOfTuples(mesh->GetNumberOfCells());
  cellTag->FillValue(7);
  mesh->GetCellData()->AddArray(cellTag);
  return mesh;
}

void TestGeodesic()
{
  const double r = 2.0;
  auto sphere = Sphere(r, 80);
  // The north pole of vtkSphereSource is point 0 at (0, 0, r).
  vtkNew<vtkMeshSegGeodesicDistance> geo;
  geo->SetInputData(sphere);
  geo->AddSourceId(0);
  geo->Update();
  vtkPolyData* out = geo->GetOutput();
  auto* d = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("GeodesicDistance"));
  CHECK(d && d->GetNumberOfTuples() == sphere->GetNumberOfPoints(), "GeodesicDistance array");
  CHECK(out->GetPointData()->GetArray("PointTag") && out->GetCellData()->GetArray("CellTag"),
    "input arrays pass through");
  CHECK(out->GetNumberOfCells() == sphere->GetNumberOfCells(), "cells unchanged");
  if (d)
  {
    double maxRel = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      const double angle = std::acos(std::max(-1.0, std::min(1.0, p[2] / r)));
      if (angle > 0.3)
      {
        maxRel = std::max(maxRel, std::abs(d->GetValue(i) - r * angle) / (r * angle));
      }
    }
    std::cout << "exact geodesic on a UV sphere (80x80): max relative error " << maxRel << "\n";
    CHECK(maxRel < 0.01, "exact distance on a sphere within 1% of r * angle");
    CHECK(d->GetValue(0) == 0.0, "the source is at distance 0");
  }

  // The same source given as a picked point on port 1.
  vtkNew<vtkPolyData> picked;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0.01, 0.0, r + 0.05);
  picked->SetPoints(pts);
  vtkNew<vtkMeshSegGeodesicDistance> geo2;
  geo2->SetInputData(sphere);
  geo2->SetInputData(1, picked);
  geo2->Update();
  auto* d2 = vtkDoubleArray::SafeDownCast(geo2->GetOutput()->GetPointData()->GetArray("GeodesicDistance"));
  CHECK(d2 && d && d2->GetValue(100) == d->GetValue(100), "picked point = source id");

  // Heat and Dijkstra agree roughly; Dijkstra is never shorter than exact.
  for (int method : { vtkMeshSegGeodesicDistance::HEAT, vtkMeshSegGeodesicDistance::DIJKSTRA })
  {
    vtkNew<vtkMeshSegGeodesicDistance> g;
    g->SetInputData(sphere);
    g->AddSourceId(0);
    g->SetMethod(method);
    g->Update();
    auto* dm = vtkDoubleArray::SafeDownCast(g->GetOutput()->GetPointData()->GetArray("GeodesicDistance"));
    CHECK(dm != nullptr, "method " << method << " gives an array");
    if (dm && d)
    {
      double sumRel = 0.0, minDiff = 0.0;
      for (vtkIdType i = 1; i < dm->GetNumberOfTuples(); ++i)
      {
        sumRel += std::abs(dm->GetValue(i) - d->GetValue(i)) / d->GetValue(i);
        minDiff = std::min(minDiff, dm->GetValue(i) - d->GetValue(i));
      }
      const double meanRel = sumRel / (dm->GetNumberOfTuples() - 1);
      std::cout << "method " << method << ": mean relative difference to exact " << meanRel << "\n";
      CHECK(meanRel < 0.05, "method " << method << " close to exact");
      if (method == vtkMeshSegGeodesicDistance::DIJKSTRA)
      {
        CHECK(minDiff > -1e-9, "Dijkstra is never shorter than exact");
      }
    }
  }

  // Maximum distance: NaN beyond, same values below; nearest source labels.
  vtkNew<vtkMeshSegGeodesicDistance> capped;
  capped->SetInputData(sphere);
  capped->AddSourceId(0);
  capped->AddSourceId(1); // the south pole
  capped->SetMaximumDistance(1.0);
  capped->ComputeNearestSourceOn();
  capped->Update();
  auto* dc = vtkDoubleArray::SafeDownCast(capped->GetOutput()->GetPointData()->GetArray("GeodesicDistance"));
  auto* ns = vtkIntArray::SafeDownCast(capped->GetOutput()->GetPointData()->GetArray("NearestSource"));
  CHECK(dc && ns, "capped run gives distance and nearest source");
  if (dc && ns && d)
  {
    int beyond = 0;
    for (vtkIdType i = 0; i < dc->GetNumberOfTuples(); ++i)
    {
      double p[3];
      sphere->GetPoint(i, p);
      if (std::isnan(dc->GetValue(i)))
      {
        ++beyond;
        CHECK(ns->GetValue(i) == -1, "no nearest source beyond the cap");
      }
      else
      {
        CHECK(dc->GetValue(i) <= 1.0 + 1e-12, "finite values are within the cap");
        CHECK(ns->GetValue(i) == (p[2] > 0 ? 0 : 1), "nearest source of vertex " << i);
        if (p[2] > 0)
        {
          CHECK(std::abs(dc->GetValue(i) - d->GetValue(i)) < 1e-9, "capped value equals uncapped");
        }
      }
    }
    CHECK(beyond > sphere->GetNumberOfPoints() / 2, "most vertices are beyond the cap");
  }

  // Errors: each gives an error event and an empty output.
  vtkNew<vtkMeshSegGeodesicDistance> bad;
  bad->SetInputData(sphere);
  bad->AddSourceId(sphere->GetNumberOfPoints());
  CHECK(RunExpectingError(bad), "source id out of range is an error");
  CHECK(bad->GetOutput()->GetNumberOfPoints() == 0, "out-of-range source: empty output");
  bad->RemoveAllSourceIds();
  CHECK(RunExpectingError(bad), "no source is an error");
  vtkNew<vtkPlaneSource> quads;
  quads->SetResolution(4, 4);
  vtkNew<vtkMeshSegGeodesicDistance> onQuads;
  onQuads->SetInputConnection(quads->GetOutputPort());
  onQuads->AddSourceId(0);
  onQuads->TriangulatePolygonsOff();
  CHECK(RunExpectingError(onQuads), "quads with TriangulatePolygons off are an error");
  CHECK(onQuads->GetOutput()->GetNumberOfPoints() == 0, "quads, no triangulation: empty output");
  onQuads->TriangulatePolygonsOn(); // the default: triangulated, results per input point
  onQuads->SetMethod(0);
  CHECK(!RunExpectingError(onQuads), "quads are triangulated by default");
  {
    vtkPolyData* out = onQuads->GetOutput();
    vtkDataArray* d = out->GetPointData()->GetArray("GeodesicDistance");
    CHECK(d && d->GetNumberOfTuples() == quads->GetOutput()->GetNumberOfPoints(),
      "quads: a distance per input point");
    CHECK(out->GetNumberOfCells() == quads->GetOutput()->GetNumberOfCells() &&
        out->GetPolys()->GetMaxCellSize() == 4,
      "quads: the input's cells are passed through");
    double worst = 0.0;
    double p0[3];
    out->GetPoint(0, p0);
    for (vtkIdType i = 0; d && i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      worst = std::max(worst, std::abs(d->GetTuple1(i) - std::sqrt(vtkMath::Distance2BetweenPoints(p, p0))));
    }
    CHECK(worst < 1e-9, "quads: exact geodesics on a plane are Euclidean distances");
  }
  vtkNew<vtkPolyData> withNaN;
  withNaN->DeepCopy(sphere);
  withNaN->GetPoints()->SetPoint(5, std::nan(""), 0.0, 0.0);
  vtkNew<vtkMeshSegGeodesicDistance> onNaN;
  onNaN->SetInputData(withNaN);
  onNaN->AddSourceId(0);
  CHECK(RunExpectingError(onNaN), "NaN coordinates are an error");
  CHECK(onNaN->GetOutput()->GetNumberOfPoints() == 0, "NaN coordinates: empty output");

  // Abort from a progress observer: no crash, empty output, no error.
  vtkNew<vtkMeshSegGeodesicDistance> aborted;
  aborted->SetInputData(Sphere(1.0, 200));
  aborted->AddSourceId(0);
  vtkNew<vtkCallbackCommand> abortCb;
  abortCb->SetCallback([](vtkObject* caller, unsigned long, void*, void* callData) {
    if (*static_cast<double*>(callData) > 0.2)
    {
      static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
    }
  });
  aborted->AddObserver(vtkCommand::ProgressEvent, abortCb);
  CHECK(!RunExpectingError(aborted), "abort is not an error");
  CHECK(aborted->GetOutput()->GetPointData()->GetArray("GeodesicDistance") == nullptr,
    "aborted run gives no distance array");
}

void TestCurvatures()
{
  const double r = 2.0;
  // The fit's error falls as O(h^2) (1.3% at 60x60, 0.45% at 100x100).
  auto sphere = Sphere(r, 100);
  vtkNew<vtkMeshSegCurvatures> curv;
  curv->SetInputData(sphere);
  curv->ComputePrincipalDirectionsOn();
  curv->Update();
  vtkPolyData* out = curv->GetOutput();
  for (const char* name : { "MinimumCurvature", "MaximumCurvature", "MeanCurvature", "GaussCurvature",
         "AbsoluteCurvature", "ShapeIndex" })
  {
    vtkDataArray* a = out->GetPointData()->GetArray(name);
    CHECK(a && a->GetNumberOfComponents() == 1 && a->GetNumberOfTuples() == sphere->GetNumberOfPoints(),
      "array " << name);
  }
  for (const char* name : { "MinimumCurvatureDirection", "MaximumCurvatureDirection" })
  {
    vtkDataArray* a = out->GetPointData()->GetArray(name);
    CHECK(a && a->GetNumberOfComponents() == 3, "array " << name);
  }
  CHECK(out->GetPointData()->GetArray("PointTag") && out->GetCellData()->GetArray("CellTag"),
    "input arrays pass through");
  CHECK(out->GetPointData()->GetScalars() &&
      std::string(out->GetPointData()->GetScalars()->GetName()) == "MeanCurvature",
    "MeanCurvature is the active scalar");
  vtkDataArray* kmin = out->GetPointData()->GetArray("MinimumCurvature");
  vtkDataArray* kmax = out->GetPointData()->GetArray("MaximumCurvature");
  vtkDataArray* si = out->GetPointData()->GetArray("ShapeIndex");
  if (kmin && kmax && si)
  {
    double worst = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3];
      out->GetPoint(i, p);
      if (std::abs(p[2]) < 0.8 * r) // away from the poles of the UV tessellation
      {
        worst = std::max(worst, std::abs(kmin->GetTuple1(i) * r - 1.0));
        worst = std::max(worst, std::abs(kmax->GetTuple1(i) * r - 1.0));
        CHECK(si->GetTuple1(i) > 0.9, "shape index of a convex sphere is near +1");
      }
    }
    std::cout << "curvature on a UV sphere: max relative error " << worst << "\n";
    CHECK(worst < 0.01, "sphere curvature within 1% of 1/r");
  }
  vtkNew<vtkPlaneSource> quads;
  vtkNew<vtkMeshSegCurvatures> onQuads;
  onQuads->SetInputConnection(quads->GetOutputPort());
  onQuads->TriangulatePolygonsOff();
  CHECK(RunExpectingError(onQuads), "quads with TriangulatePolygons off are an error");
  CHECK(onQuads->GetOutput()->GetNumberOfPoints() == 0, "quads, no triangulation: empty output");
  onQuads->TriangulatePolygonsOn();
  CHECK(!RunExpectingError(onQuads), "quads are triangulated by default");
  {
    vtkDataArray* h = onQuads->GetOutput()->GetPointData()->GetArray("MeanCurvature");
    CHECK(h && h->GetNumberOfTuples() == onQuads->GetOutput()->GetNumberOfPoints(),
      "quads: a curvature per input point");
    double worst = 0.0;
    for (vtkIdType i = 0; h && i < h->GetNumberOfTuples(); ++i)
    {
      worst = std::max(worst, std::abs(h->GetTuple1(i)));
    }
    CHECK(worst < 1e-9, "quads: a plane has zero mean curvature");
  }
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkMeshSegCurvatures> onEmpty;
  onEmpty->SetInputData(empty);
  CHECK(!RunExpectingError(onEmpty), "empty input is a warning, not an error");
}
} // namespace

int TestGeometryFilters(int, char*[])
{
  TestGeodesic();
  TestCurvatures();
  if (MeshSegTestCheck::Failures())
  {
    std::cerr << MeshSegTestCheck::Failures() << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
