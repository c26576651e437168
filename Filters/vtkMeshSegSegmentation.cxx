// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegSegmentation.h"

#include "vtkMeshSegCoreMesh.h"
#include "vtkMeshSegFilterSupport.h"
#include "vtkMeshSegOutputArrays.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "meshseg/Curvature.h"
#include "meshseg/Segmentation.h"
#include "meshseg/Topology.h"

#include <algorithm>
#include <cmath>
#include <utility>

vtkStandardNewMacro(vtkMeshSegSegmentation);

namespace
{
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
  vtkMeshSegInternal::SetSegmentationOptions(this, meshseg::SegmentationOptions());
}

//------------------------------------------------------------------------------
void vtkMeshSegSegmentation::SetToPaperLiteral()
{
  meshseg::SegmentationOptions paper = meshseg::SegmentationOptions::PaperLiteral();
  paper.NumberOfSegments = this->NumberOfSegments;
  vtkMeshSegInternal::SetSegmentationOptions(this, paper);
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

  const meshseg::SegmentationOptions options = vtkMeshSegInternal::SegmentationOptionsOf(this);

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
  vtkMeshSegInternal::AddSegmentArrays(output, result);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkMeshSegInternal::PrintSegmentationOptions(this, os, indent);
}

//------------------------------------------------------------------------------
const char* vtkMeshSegSegmentation::GetActionDescription() const
{
  return "segment";
}
