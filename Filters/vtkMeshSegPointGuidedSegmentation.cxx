// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegPointGuidedSegmentation.h"

#include "vtkMeshSegCoreMesh.h"
#include "vtkMeshSegFilterSupport.h"
#include "vtkMeshSegOutputArrays.h"

#include "meshseg/Pipeline.h"

#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <chrono>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMeshSegPointGuidedSegmentation);

//------------------------------------------------------------------------------
vtkMeshSegPointGuidedSegmentation::vtkMeshSegPointGuidedSegmentation()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  // The defaults live in the core, in one place.
  const meshseg::PipelineOptions defaults;
  vtkMeshSegInternal::SetCurvatureOptions(this, defaults.Curvature);
  this->FeaturePointMode = vtkMeshSegInternal::FromCore(defaults.FeaturePoints.Mode);
  this->NumberOfSamples = defaults.FeaturePoints.NumberOfSamples;
  this->NumberOfThreads = defaults.FeaturePoints.NumberOfThreads;
  this->GeodesicMethod = vtkMeshSegInternal::FromCore(defaults.FeaturePoints.Method);
  vtkMeshSegInternal::SetSeedOptions(this, defaults.Seeds);
  vtkMeshSegInternal::SetSegmentationOptions(this, defaults.Segmentation);
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::SetToPaperLiteral()
{
  vtkMeshSegInternal::SetSegmentationOptions(this, meshseg::SegmentationOptions::PaperLiteral());
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::AddSeedId(vtkIdType id)
{
  this->SeedIds.push_back(id);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::RemoveAllSeedIds()
{
  if (!this->SeedIds.empty())
  {
    this->SeedIds.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPolyData* vtkMeshSegPointGuidedSegmentation::GetSeedsOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkMeshSegPointGuidedSegmentation::FillInputPortInformation(int port, vtkInformation* info)
{
  return vtkMeshSegInternal::FillMeshAndPointsPorts(port, info);
}

//------------------------------------------------------------------------------
int vtkMeshSegPointGuidedSegmentation::ExecuteMesh(
  vtkPolyData* input, vtkDataSet* picked, vtkPolyData* output, vtkPolyData* seedsOutput)
{
  const auto start = std::chrono::steady_clock::now();
  meshseg::PipelineOptions options;
  options.Curvature = vtkMeshSegInternal::CurvatureOptionsOf(this);
  options.FeaturePoints = vtkMeshSegInternal::FeaturePointOptionsOf(
    this->FeaturePointMode, this->NumberOfSamples, this->GeodesicMethod, this->NumberOfThreads);
  options.Seeds = vtkMeshSegInternal::SeedOptionsOf(this);
  options.Segmentation = vtkMeshSegInternal::SegmentationOptionsOf(this);
  std::string error;
  if (!vtkMeshSegInternal::GivenMeshPoints(
        this->PreparedMesh(), this->SeedIds, input, picked, options.UserSeeds, error))
  {
    vtkErrorMacro("Seed " << error << ".");
    return 0;
  }

  meshseg::PipelineResult r;
  try
  {
    r = meshseg::RunPipeline(this->PreparedMesh().V, this->PreparedMesh().F, options,
      vtkMeshSegInternal::MakeProgress(this));
  }
  catch (const meshseg::Aborted&)
  {
    return 1; // empty output
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot segment: " << e.what());
    return 0;
  }

  // The arrays of every stage, as the step filters would add them.
  output->ShallowCopy(input);
  vtkMeshSegInternal::AddCurvatureArrays(output, r.Curvature, false);
  if (options.UserSeeds.empty())
  {
    vtkMeshSegInternal::AddFeaturePointArrays(output, r.FeaturePoints);
  }
  vtkMeshSegInternal::AddSeedArrays(output, seedsOutput, r.Seeds);
  vtkMeshSegInternal::AddSegmentArrays(output, r.Segmentation);
  const double total =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkMeshSegInternal::AddStageSeconds(output,
    { { "topology", r.SecondsTopology }, { "curvature", r.SecondsCurvature },
      { "feature points", r.SecondsFeaturePoints }, { "seeds", r.SecondsSeeds },
      { "segmentation", r.SecondsSegmentation }, { "total", total } });
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfRings: " << this->NumberOfRings << "\n";
  os << indent << "FitLinearTerms: " << (this->FitLinearTerms ? "On" : "Off") << "\n";
  os << indent << "FeaturePointMode: " << GetFeaturePointModeName(this->FeaturePointMode) << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "GeodesicMethod: " << GetGeodesicMethodName(this->GeodesicMethod) << "\n";
  vtkMeshSegInternal::PrintSeedOptions(this, os, indent);
  os << indent << "SeedIds: " << this->SeedIds.size() << "\n";
  vtkMeshSegInternal::PrintSegmentationOptions(this, os, indent);
}

//------------------------------------------------------------------------------
const char* vtkMeshSegPointGuidedSegmentation::GetActionDescription() const
{
  return "segment";
}
