// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegSegmentation.h"

#include "vtkMeshSegInternal.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "meshseg/Curvature.h"
#include "meshseg/Segmentation.h"
#include "meshseg/Topology.h"

#include <algorithm>
#include <numeric>
#include <cmath>
#include <limits>
#include <utility>

vtkStandardNewMacro(vtkMeshSegSegmentation);

namespace
{
void FromCore(const meshseg::SegmentationOptions& o, vtkMeshSegSegmentation* self)
{
  self->SetPathMode(o.Path == meshseg::PathMode::ShortestPathThenCost
      ? vtkMeshSegSegmentation::SHORTEST_PATH_THEN_COST
      : vtkMeshSegSegmentation::COST_AS_EDGE_WEIGHT);
  self->SetLengthTerm(o.Length == meshseg::LengthTerm::Printed ? vtkMeshSegSegmentation::PRINTED
                                                               : vtkMeshSegSegmentation::SCALED_EDGE_LENGTH);
  self->SetConvexityTest(o.Convexity == meshseg::ConvexityTest::MeanCurvature
      ? vtkMeshSegSegmentation::MEAN_CURVATURE
      : (o.Convexity == meshseg::ConvexityTest::ShapeIndex ? vtkMeshSegSegmentation::SHAPE_INDEX
                                                           : vtkMeshSegSegmentation::DIHEDRAL_ANGLE));
  self->SetConvexLengthWeight(o.ConvexLengthWeight);
  self->SetConvexAngleWeight(o.ConvexAngleWeight);
  self->SetConcaveLengthWeight(o.ConcaveLengthWeight);
  self->SetConcaveAngleWeight(o.ConcaveAngleWeight);
  self->SetCurvatureWeight(o.CurvatureWeight);
  self->SetMinimumSegmentAreaFraction(o.MinimumSegmentAreaFraction);
  self->SetConcaveCreaseFactor(o.ConcaveCreaseFactor);
  self->SetMergeConcavityThreshold(o.MergeConcavityThreshold);
  self->SetMergeNeckRatio(o.MergeNeckRatio);
}

/// Reads point array `name` into `out` (#V values); false when absent.
bool ReadPointArray(vtkPolyData* input, const char* name, std::vector<double>& out)
{
  vtkDataArray* a = input->GetPointData()->GetArray(name);
  if (!a || a->GetNumberOfComponents() != 1 || a->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    return false;
  }
  out.resize(static_cast<std::size_t>(a->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    out[static_cast<std::size_t>(i)] = a->GetTuple1(i);
  }
  return true;
}
}

//------------------------------------------------------------------------------
vtkMeshSegSegmentation::vtkMeshSegSegmentation()
{
  // The defaults live in the core, in one place.
  FromCore(meshseg::SegmentationOptions(), this);
}

//------------------------------------------------------------------------------
void vtkMeshSegSegmentation::SetToPaperLiteral()
{
  FromCore(meshseg::SegmentationOptions::PaperLiteral(), this);
}

//------------------------------------------------------------------------------
int vtkMeshSegSegmentation::ExecuteMesh(
  vtkPolyData* input, vtkDataSet* vtkNotUsed(points), vtkPolyData* output, vtkPolyData*)
{
  vtkDataArray* seedArray = input->GetPointData()->GetArray("SeedId");
  if (!seedArray || seedArray->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The input has no point array SeedId: apply Seed Selection (vtkMeshSegSeedSelection) first.");
    return 0;
  }
  const meshseg::Points& V = this->PreparedMesh().V;
  const meshseg::Triangles& F = this->PreparedMesh().F;
  std::vector<vtkIdType> triangleCell(static_cast<std::size_t>(F.rows()));
  std::iota(triangleCell.begin(), triangleCell.end(), vtkIdType(0));
  // Seeds in SeedId order.
  std::vector<std::pair<double, meshseg::Index>> order;
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    const double s = seedArray->GetTuple1(i);
    if (std::isfinite(s) && s >= 0)
    {
      order.emplace_back(s, static_cast<meshseg::Index>(i));
    }
  }
  std::sort(order.begin(), order.end());
  std::vector<meshseg::Index> seeds;
  for (const auto& o : order)
  {
    seeds.push_back(o.second);
  }
  if (seeds.empty())
  {
    vtkErrorMacro("SeedId marks no seed (every value is -1).");
    return 0;
  }

  meshseg::SegmentationOptions options;
  options.Path = this->PathMode == SHORTEST_PATH_THEN_COST ? meshseg::PathMode::ShortestPathThenCost
                                                           : meshseg::PathMode::CostAsEdgeWeight;
  options.Length = this->LengthTerm == PRINTED ? meshseg::LengthTerm::Printed
                                               : meshseg::LengthTerm::ScaledEdgeLength;
  options.Convexity = this->ConvexityTest == MEAN_CURVATURE
    ? meshseg::ConvexityTest::MeanCurvature
    : (this->ConvexityTest == SHAPE_INDEX ? meshseg::ConvexityTest::ShapeIndex
                                          : meshseg::ConvexityTest::DihedralAngle);
  options.ConvexLengthWeight = this->ConvexLengthWeight;
  options.ConvexAngleWeight = this->ConvexAngleWeight;
  options.ConcaveLengthWeight = this->ConcaveLengthWeight;
  options.ConcaveAngleWeight = this->ConcaveAngleWeight;
  options.CurvatureWeight = this->CurvatureWeight;
  options.MinimumSegmentAreaFraction = this->MinimumSegmentAreaFraction;
  options.ConcaveCreaseFactor = this->ConcaveCreaseFactor;
  options.MergeConcavityThreshold = this->MergeConcavityThreshold;
  options.MergeNeckRatio = this->MergeNeckRatio;

  meshseg::SegmentationResult result;
  try
  {
    const meshseg::TriMeshTopology topology(V, F);
    meshseg::CurvatureResult curvature;
    const bool have = ReadPointArray(input, "MinimumCurvature", curvature.MinCurvature) &&
      ReadPointArray(input, "MaximumCurvature", curvature.MaxCurvature) &&
      ReadPointArray(input, "MeanCurvature", curvature.Mean) &&
      ReadPointArray(input, "AbsoluteCurvature", curvature.Absolute) &&
      ReadPointArray(input, "ShapeIndex", curvature.ShapeIndex);
    if (!have)
    {
      curvature = meshseg::ComputeCurvatures(
        topology, V, {}, vtkMeshSegInternal::MakeProgress(this, 0.0, 0.3));
    }
    else if (!ReadPointArray(input, "GaussCurvature", curvature.Gauss))
    {
      curvature.Gauss.resize(curvature.Mean.size());
      for (std::size_t i = 0; i < curvature.Gauss.size(); ++i)
      {
        curvature.Gauss[i] = curvature.MinCurvature[i] * curvature.MaxCurvature[i];
      }
    }
    result = meshseg::SegmentMesh(
      topology, V, curvature, seeds, options, vtkMeshSegInternal::MakeProgress(this, 0.3, 1.0));
  }
  catch (const meshseg::Aborted&)
  {
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot segment: " << e.what());
    return 0;
  }

  output->ShallowCopy(input);
  vtkMeshSegInternal::AddSegmentArrays(output, V, F, triangleCell, result.VertexLabels,
    result.FaceLabels, result.NumberOfSegments, &result.Cost);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PathMode: " << this->PathMode << "\n";
  os << indent << "LengthTerm: " << this->LengthTerm << "\n";
  os << indent << "ConvexityTest: " << this->ConvexityTest << "\n";
  os << indent << "ConvexLengthWeight: " << this->ConvexLengthWeight << "\n";
  os << indent << "ConvexAngleWeight: " << this->ConvexAngleWeight << "\n";
  os << indent << "ConcaveLengthWeight: " << this->ConcaveLengthWeight << "\n";
  os << indent << "ConcaveAngleWeight: " << this->ConcaveAngleWeight << "\n";
  os << indent << "CurvatureWeight: " << this->CurvatureWeight << "\n";
  os << indent << "MinimumSegmentAreaFraction: " << this->MinimumSegmentAreaFraction << "\n";
  os << indent << "ConcaveCreaseFactor: " << this->ConcaveCreaseFactor << "\n";
  os << indent << "MergeConcavityThreshold: " << this->MergeConcavityThreshold << "\n";
  os << indent << "MergeNeckRatio: " << this->MergeNeckRatio << "\n";
}

//------------------------------------------------------------------------------
const char* vtkMeshSegSegmentation::GetActionDescription() const
{
  return "segment";
}
