// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegPointGuidedSegmentation.h"

#include "vtkMeshSegCoreMesh.h"
#include "vtkMeshSegFilterSupport.h"
#include "vtkMeshSegOutputArrays.h"
#include "vtkMeshSegSplitSegments.h"

#include "meshseg/Pipeline.h"
#include "meshseg/Segmenter.h"

#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMeshSegPointGuidedSegmentation);

//------------------------------------------------------------------------------
struct vtkMeshSegPointGuidedSegmentation::CachedStages
{
  // What the stages were computed from.
  vtkMTimeType OptionsTime = 0;
  vtkDataObject* Input = nullptr; // compared, never dereferenced
  vtkMTimeType InputTime = 0;
  vtkDataObject* Points = nullptr;
  vtkMTimeType PointsTime = 0;
  meshseg::Segmenter Stages;
};

//------------------------------------------------------------------------------
vtkMeshSegPointGuidedSegmentation::vtkMeshSegPointGuidedSegmentation()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  // The defaults live in the core, in one place.
  const meshseg::PipelineOptions defaults;
  vtkMeshSegInternal::SetCurvatureOptions(this, defaults.Curvature);
  this->FeaturePointMode = vtkMeshSegInternal::FromCore(defaults.FeaturePoints.Mode);
  this->NumberOfSamples = defaults.FeaturePoints.NumberOfSamples;
  this->ProxyFaces = defaults.FeaturePoints.ProxyFaces;
  this->NumberOfThreads = defaults.FeaturePoints.NumberOfThreads;
  this->GeodesicMethod = vtkMeshSegInternal::FromCore(defaults.FeaturePoints.Method);
  vtkMeshSegInternal::SetSeedOptions(this, defaults.Seeds);
  vtkMeshSegInternal::SetSegmentationOptions(this, defaults.Segmentation);
  this->SmoothingIterations = defaults.SmoothingIterations;
}

//------------------------------------------------------------------------------
vtkMeshSegPointGuidedSegmentation::~vtkMeshSegPointGuidedSegmentation() = default;

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::SetNumberOfSegments(int count)
{
  count = std::clamp(count, this->GetNumberOfSegmentsMinValue(), this->GetNumberOfSegmentsMaxValue());
  if (count != this->NumberOfSegments)
  {
    this->NumberOfSegments = count;
    this->ModifiedKeepingCachedStages();
  }
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::SetGenerateSegmentBlocks(bool generate)
{
  if (generate != this->GenerateSegmentBlocks)
  {
    this->GenerateSegmentBlocks = generate;
    this->ModifiedKeepingCachedStages();
  }
}

//------------------------------------------------------------------------------
vtkPartitionedDataSetCollection* vtkMeshSegPointGuidedSegmentation::GetSegmentBlocksOutput()
{
  return vtkPartitionedDataSetCollection::SafeDownCast(this->GetOutputDataObject(2));
}

//------------------------------------------------------------------------------
int vtkMeshSegPointGuidedSegmentation::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPartitionedDataSetCollection");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
int vtkMeshSegPointGuidedSegmentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Under MPI, rank 0 runs this again, nested, on the gathered mesh; the
  // outer call splits its own piece, so the nested one does not split.
  ++this->RequestDepth;
  const int status = this->Superclass::RequestData(request, inputVector, outputVector);
  --this->RequestDepth;
  auto* blocks = vtkPartitionedDataSetCollection::GetData(outputVector, 2);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!blocks || this->RequestDepth > 0)
  {
    return status;
  }
  blocks->Initialize();
  if (status && this->GenerateSegmentBlocks && !this->GetAbortExecute() && output &&
    output->GetCellData()->GetArray("SegmentId"))
  {
    vtkNew<vtkPolyData> segmented;
    segmented->ShallowCopy(output);
    vtkNew<vtkMeshSegSplitSegments> split;
    split->SetInputData(segmented);
    split->Update();
    blocks->ShallowCopy(split->GetOutput());
  }
  return status;
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::Modified()
{
  this->Superclass::Modified();
  if (!this->KeepingCachedStages)
  {
    this->OptionsTime = this->GetMTime();
  }
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::ModifiedKeepingCachedStages()
{
  this->KeepingCachedStages = true;
  this->Modified();
  this->KeepingCachedStages = false;
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::ReleaseCachedStages()
{
  this->Cache.reset();
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::SetToPaperLiteral()
{
  meshseg::SegmentationOptions paper = meshseg::SegmentationOptions::PaperLiteral();
  paper.NumberOfSegments = this->NumberOfSegments;
  vtkMeshSegInternal::SetSegmentationOptions(this, paper);
  this->SetNumberOfSampleSeeds(meshseg::SeedOptions::PaperLiteral().NumberOfSampleSeeds);
  this->SetSmoothingIterations(0); // the paper measures the mesh as it is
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
    this->FeaturePointMode, this->NumberOfSamples, this->GeodesicMethod, this->NumberOfThreads,
    this->ProxyFaces);
  options.Seeds = vtkMeshSegInternal::SeedOptionsOf(this);
  options.Segmentation = vtkMeshSegInternal::SegmentationOptionsOf(this);
  options.SmoothingIterations = this->SmoothingIterations;
  options.NumberOfThreads = this->NumberOfThreads;
  options.Curvature.NumberOfThreads = this->NumberOfThreads;
  options.Curvature.ComputeDirections = false; // not among the output's arrays
  options.Segmentation.NumberOfThreads = this->NumberOfThreads;
  std::string error;
  if (!vtkMeshSegInternal::GivenMeshPoints(
        this->PreparedMesh(), this->SeedIds, input, picked, options.UserSeeds, error))
  {
    vtkErrorMacro("Seed " << error << ".");
    return 0;
  }

  // The input as the pipeline gives it (`input` may be a cleaned copy).
  vtkDataObject* pipelineInput = this->GetInputDataObject(0, 0);
  vtkDataObject* pipelinePoints =
    this->GetNumberOfInputConnections(1) > 0 ? this->GetInputDataObject(1, 0) : nullptr;
  CachedStages* cache = this->Cache.get();
  const bool reuse = cache && cache->OptionsTime == this->OptionsTime &&
    cache->Input == pipelineInput && pipelineInput && cache->InputTime == pipelineInput->GetMTime() &&
    cache->Points == pipelinePoints &&
    cache->PointsTime == (pipelinePoints ? pipelinePoints->GetMTime() : 0) && cache->Stages.HasResult() &&
    cache->Stages.Faces().rows() == this->PreparedMesh().F.rows();
  if (reuse)
  {
    try
    {
      cache->Stages.Recut(options.Segmentation);
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("Cannot segment: " << e.what());
      return 0;
    }
  }
  else
  {
    this->Cache.reset();
    auto fresh = std::make_unique<CachedStages>();
    try
    {
      // The Segmenter shares the prepared mesh rather than copying it.
      const std::shared_ptr<const vtkMeshSegPreparedMesh> prepared = this->SharedPreparedMesh();
      fresh->Stages.Run(std::shared_ptr<const meshseg::Points>(prepared, &prepared->V),
        std::shared_ptr<const meshseg::Triangles>(prepared, &prepared->F), options,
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
    fresh->OptionsTime = this->OptionsTime;
    fresh->Input = pipelineInput;
    fresh->InputTime = pipelineInput ? pipelineInput->GetMTime() : 0;
    fresh->Points = pipelinePoints;
    fresh->PointsTime = pipelinePoints ? pipelinePoints->GetMTime() : 0;
    this->Cache = std::move(fresh);
    cache = this->Cache.get();
  }
  const meshseg::PipelineResult& r = cache->Stages.Result();
  if (r.Segmentation.NumberOfSegments < options.Segmentation.NumberOfSegments)
  {
    vtkWarningMacro("NumberOfSegments is " << options.Segmentation.NumberOfSegments << " but the seeds grew "
      << r.Segmentation.NumberOfSegments << " segments only: raise NumberOfSampleSeeds for more.");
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
  vtkNew<vtkIntArray> smoothing;
  smoothing->SetName("SmoothingIterations");
  smoothing->InsertNextValue(r.SmoothingIterations);
  output->GetFieldData()->AddArray(smoothing);
  const double total =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (reuse)
  {
    // Only the cut of the hierarchy ran: the other stages took no time.
    vtkMeshSegInternal::AddStageSeconds(output,
      { { "topology", 0.0 }, { "curvature", 0.0 }, { "feature points", 0.0 }, { "seeds", 0.0 },
        { "segmentation", total }, { "total", total } },
      { 1, 1, 1, 1, 0, 0 });
  }
  else
  {
    vtkMeshSegInternal::AddStageSeconds(output,
      { { "topology", r.SecondsTopology }, { "curvature", r.SecondsCurvature },
        { "feature points", r.SecondsFeaturePoints }, { "seeds", r.SecondsSeeds },
        { "segmentation", r.SecondsSegmentation }, { "total", total } },
      { 0, 0, 0, 0, 0, 0 });
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkMeshSegInternal::PrintCurvatureOptions(this, os, indent);
  os << indent << "GenerateSegmentBlocks: " << (this->GenerateSegmentBlocks ? "On" : "Off") << "\n";
  vtkMeshSegInternal::PrintFeaturePointOptions(this, "FeaturePointMode", this->FeaturePointMode, os, indent);
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  vtkMeshSegInternal::PrintSeedOptions(this, os, indent);
  os << indent << "SeedIds: " << this->SeedIds.size() << "\n";
  vtkMeshSegInternal::PrintSegmentationOptions(this, os, indent);
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
}

//------------------------------------------------------------------------------
const char* vtkMeshSegPointGuidedSegmentation::GetActionDescription() const
{
  return "segment";
}
