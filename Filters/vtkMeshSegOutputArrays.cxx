// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegOutputArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{
/// Per point of `mesh`, whether a polygon or strip uses it.
std::vector<char> PointsOfFaces(vtkPolyData* mesh)
{
  std::vector<char> used(static_cast<std::size_t>(mesh->GetNumberOfPoints()), 0);
  for (vtkCellArray* cells : { mesh->GetPolys(), mesh->GetStrips() })
  {
    vtkDataArray* ids = cells ? cells->GetConnectivityArray() : nullptr;
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfValues(); ++i)
    {
      used[static_cast<std::size_t>(ids->GetComponent(i, 0))] = 1;
    }
  }
  return used;
}

/// A point array of the measured geometry: NaN where no face uses the point
/// (a value measured on no surface), else `values`.
void AddMeasured(vtkPolyData* output, const char* name, const double* values, int components,
  const std::vector<char>& used)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(output->GetNumberOfPoints());
  double* out = a->GetPointer(0);
  for (std::size_t p = 0; p < used.size(); ++p)
  {
    for (int c = 0; c < components; ++c)
    {
      out[p * components + c] = used[p] ? values[p * components + c] : std::numeric_limits<double>::quiet_NaN();
    }
  }
  output->GetPointData()->AddArray(a);
}

void AddScalar(vtkPolyData* output, const char* name, const std::vector<double>& values, const std::vector<char>& used)
{
  AddMeasured(output, name, values.data(), 1, used);
}

void AddVector(vtkPolyData* output, const char* name, const meshseg::Points& values, const std::vector<char>& used)
{
  AddMeasured(output, name, values.data(), 3, used);
}
}

namespace vtkMeshSegInternal
{
void AddCurvatureArrays(vtkPolyData* output, const meshseg::CurvatureResult& result, bool directions)
{
  const std::vector<char> used = PointsOfFaces(output);
  AddScalar(output, "MinimumCurvature", result.MinCurvature, used);
  AddScalar(output, "MaximumCurvature", result.MaxCurvature, used);
  AddScalar(output, "MeanCurvature", result.Mean, used);
  AddScalar(output, "GaussCurvature", result.Gauss, used);
  AddScalar(output, "AbsoluteCurvature", result.Absolute, used);
  AddScalar(output, "ShapeIndex", result.ShapeIndex, used);
  if (directions)
  {
    AddVector(output, "MinimumCurvatureDirection", result.MinDirection, used);
    AddVector(output, "MaximumCurvatureDirection", result.MaxDirection, used);
  }
  output->GetPointData()->SetActiveScalars("MeanCurvature");
}

void AddFeaturePointArrays(vtkPolyData* output, const meshseg::FeaturePointResult& result)
{
  const std::vector<char> used = PointsOfFaces(output);
  AddScalar(output, "AverageGeodesicDistance", result.AverageGeodesicDistance, used);
  AddScalar(output, "NormalizedAverageGeodesicDistance", result.NormalizedAverageGeodesicDistance, used);
  vtkNew<vtkUnsignedCharArray> feature;
  feature->SetName("FeaturePoint");
  feature->SetNumberOfTuples(static_cast<vtkIdType>(result.FeaturePoint.size()));
  std::copy(result.FeaturePoint.begin(), result.FeaturePoint.end(), feature->GetPointer(0));
  output->GetPointData()->AddArray(feature);
  output->GetPointData()->SetActiveScalars("NormalizedAverageGeodesicDistance");
  // The faces of the coarse proxy A was computed on (0: full resolution).
  vtkNew<vtkIntArray> proxy;
  proxy->SetName("ProxyFaces");
  proxy->InsertNextValue(result.ProxyFaces);
  output->GetFieldData()->AddArray(proxy);
}

void AddSeedArrays(vtkPolyData* output, vtkPolyData* seedsOutput, const meshseg::SeedResult& seeds)
{
  vtkNew<vtkIntArray> seedId;
  seedId->SetName("SeedId");
  seedId->SetNumberOfTuples(output->GetNumberOfPoints());
  seedId->FillValue(-1);
  vtkNew<vtkIdTypeArray> seedPointIds;
  seedPointIds->SetName("SeedPointIds");
  vtkNew<vtkStringArray> seedRoles;
  seedRoles->SetName("SeedRoles");

  vtkNew<vtkPoints> seedPoints;
  seedPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> seedIdOut;
  seedIdOut->SetName("SeedId");
  vtkNew<vtkIntArray> roleOut;
  roleOut->SetName("SeedRole");
  vtkNew<vtkIdTypeArray> original;
  original->SetName("vtkOriginalPointIds");
  for (std::size_t k = 0; k < seeds.Seeds.size(); ++k)
  {
    const vtkIdType id = seeds.Seeds[k];
    seedId->SetValue(id, static_cast<int>(k));
    seedPointIds->InsertNextValue(id);
    seedRoles->InsertNextValue(meshseg::SeedRoleName(seeds.Roles[k]));
    double p[3];
    output->GetPoint(id, p);
    verts->InsertNextCell(1);
    verts->InsertCellPoint(seedPoints->InsertNextPoint(p));
    seedIdOut->InsertNextValue(static_cast<int>(k));
    roleOut->InsertNextValue(static_cast<int>(seeds.Roles[k]));
    original->InsertNextValue(id);
  }
  output->GetPointData()->AddArray(seedId);
  output->GetFieldData()->AddArray(seedPointIds);
  output->GetFieldData()->AddArray(seedRoles);

  seedsOutput->SetPoints(seedPoints);
  seedsOutput->SetVerts(verts);
  seedsOutput->GetPointData()->AddArray(seedIdOut);
  seedsOutput->GetPointData()->AddArray(roleOut);
  seedsOutput->GetPointData()->AddArray(original);
  seedsOutput->GetPointData()->SetActiveScalars("SeedRole");
}

void AddSegmentArrays(vtkPolyData* output, const meshseg::SegmentationResult& result)
{
  vtkNew<vtkIntArray> pointLabels;
  pointLabels->SetName("SegmentId");
  pointLabels->SetNumberOfTuples(static_cast<vtkIdType>(result.VertexLabels.size()));
  std::copy(result.VertexLabels.begin(), result.VertexLabels.end(), pointLabels->GetPointer(0));
  output->GetPointData()->AddArray(pointLabels);
  vtkNew<vtkDoubleArray> cost;
  cost->SetName("SegmentCost");
  cost->SetNumberOfTuples(static_cast<vtkIdType>(result.Cost.size()));
  for (std::size_t i = 0; i < result.Cost.size(); ++i)
  {
    const double v = result.Cost[i];
    cost->SetValue(static_cast<vtkIdType>(i), std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN());
  }
  output->GetPointData()->AddArray(cost);
  vtkNew<vtkIntArray> cellLabels;
  cellLabels->SetName("SegmentId");
  cellLabels->SetNumberOfTuples(static_cast<vtkIdType>(result.FaceLabels.size()));
  std::copy(result.FaceLabels.begin(), result.FaceLabels.end(), cellLabels->GetPointer(0));
  output->GetCellData()->AddArray(cellLabels);
  output->GetCellData()->SetActiveScalars("SegmentId");
  output->GetPointData()->SetActiveScalars(nullptr); // colour by the cell labels
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfSegments");
  count->InsertNextValue(static_cast<int>(result.NumberOfSegments));
  output->GetFieldData()->AddArray(count);

  // The hierarchy: the fine segments and their merges, so that any count of
  // segments can be had from this output (see the class documentation of
  // vtkMeshSegSegmentation).
  vtkNew<vtkIntArray> fine;
  fine->SetName("FineSegmentId");
  fine->SetNumberOfTuples(static_cast<vtkIdType>(result.Fine.FaceLabels.size()));
  std::copy(result.Fine.FaceLabels.begin(), result.Fine.FaceLabels.end(), fine->GetPointer(0));
  output->GetCellData()->AddArray(fine);
  vtkNew<vtkIntArray> merges;
  merges->SetName("SegmentMerges");
  merges->SetNumberOfComponents(2);
  merges->SetComponentName(0, "Into");
  merges->SetComponentName(1, "From");
  vtkNew<vtkDoubleArray> scores;
  scores->SetName("SegmentMergeScores");
  for (const meshseg::SegmentMerge& m : result.Merges)
  {
    const int pair[2] = { static_cast<int>(m.Into), static_cast<int>(m.From) };
    merges->InsertNextTypedTuple(pair);
    scores->InsertNextValue(m.Score);
  }
  output->GetFieldData()->AddArray(merges);
  output->GetFieldData()->AddArray(scores);
  vtkNew<vtkIntArray> automatic;
  automatic->SetName("AutomaticNumberOfSegments");
  automatic->InsertNextValue(
    static_cast<int>(result.FineSegmentSeed.size()) - static_cast<int>(result.AutomaticMerges));
  output->GetFieldData()->AddArray(automatic);
}

void AddStageSeconds(vtkPolyData* output, const std::vector<std::pair<std::string, double>>& stages,
  const std::vector<int>& reused)
{
  vtkNew<vtkDoubleArray> seconds;
  seconds->SetName("StageSeconds");
  vtkNew<vtkStringArray> names;
  names->SetName("StageNames");
  for (const auto& stage : stages)
  {
    names->InsertNextValue(stage.first);
    seconds->InsertNextValue(stage.second);
  }
  output->GetFieldData()->AddArray(seconds);
  output->GetFieldData()->AddArray(names);
  if (!reused.empty())
  {
    vtkNew<vtkIntArray> flags;
    flags->SetName("StageReused");
    for (int r : reused)
    {
      flags->InsertNextValue(r);
    }
    output->GetFieldData()->AddArray(flags);
  }
}
}
