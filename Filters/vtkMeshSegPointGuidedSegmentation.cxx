// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegPointGuidedSegmentation.h"

#include "vtkMeshSegCurvatures.h"
#include "vtkMeshSegFeaturePoints.h"
#include "vtkMeshSegInternal.h"
#include "vtkMeshSegSeedSelection.h"
#include "vtkMeshSegSegmentation.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <chrono>
#include <string>

vtkStandardNewMacro(vtkMeshSegPointGuidedSegmentation);

namespace
{
/// Watches one step: maps its progress into the outer filter's range, passes
/// an abort request down, and keeps the step's first error message.
struct StepMonitor
{
  vtkAlgorithm* Outer = nullptr;
  double Begin = 0.0;
  double End = 1.0;
  std::string Error;

  static void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<StepMonitor*>(clientData);
    const double p = *static_cast<double*>(callData);
    self->Outer->UpdateProgress(self->Begin + (self->End - self->Begin) * p);
    if (self->Outer->GetAbortExecute())
    {
      static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
    }
  }
  static void OnError(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<StepMonitor*>(clientData);
    if (self->Error.empty() && callData)
    {
      self->Error = static_cast<const char*>(callData);
      const auto colon = self->Error.find("): ");
      if (colon != std::string::npos)
      {
        self->Error.erase(0, colon + 3);
      }
      while (!self->Error.empty() && (self->Error.back() == '\n' || self->Error.back() == ' '))
      {
        self->Error.pop_back();
      }
    }
  }
};

/// Updates `step` under `monitor`; returns the seconds it took.
double RunStep(vtkAlgorithm* step, StepMonitor& monitor, double begin, double end)
{
  monitor.Begin = begin;
  monitor.End = end;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&monitor);
  progress->SetCallback(&StepMonitor::OnProgress);
  vtkNew<vtkCallbackCommand> error;
  error->SetClientData(&monitor);
  error->SetCallback(&StepMonitor::OnError);
  const unsigned long p = step->AddObserver(vtkCommand::ProgressEvent, progress);
  const unsigned long e1 = step->AddObserver(vtkCommand::ErrorEvent, error);
  const unsigned long e2 = step->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, error);
  const auto start = std::chrono::steady_clock::now();
  step->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  step->RemoveObserver(p);
  step->RemoveObserver(e1);
  step->GetExecutive()->RemoveObserver(e2);
  return seconds;
}
}

//------------------------------------------------------------------------------
vtkMeshSegPointGuidedSegmentation::vtkMeshSegPointGuidedSegmentation()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  // Every default is the step filter's (which takes it from the core).
  vtkNew<vtkMeshSegCurvatures> curvatures;
  this->NumberOfRings = curvatures->GetNumberOfRings();
  this->FitLinearTerms = curvatures->GetFitLinearTerms();
  vtkNew<vtkMeshSegFeaturePoints> features;
  this->FeaturePointMode = features->GetMode();
  this->NumberOfSamples = features->GetNumberOfSamples();
  this->NumberOfThreads = features->GetNumberOfThreads();
  this->GeodesicMethod = features->GetGeodesicMethod();
  vtkNew<vtkMeshSegSeedSelection> seeds;
  this->MaximumNumberOfSeeds = seeds->GetMaximumNumberOfSeeds();
  this->Radius = seeds->GetRadius();
  this->RadiusFactor = seeds->GetRadiusFactor();
  this->CentreRule = seeds->GetCentreRule();
  vtkNew<vtkMeshSegSegmentation> segmentation;
  this->PathMode = segmentation->GetPathMode();
  this->LengthTerm = segmentation->GetLengthTerm();
  this->ConvexityTest = segmentation->GetConvexityTest();
  this->ConvexLengthWeight = segmentation->GetConvexLengthWeight();
  this->ConvexAngleWeight = segmentation->GetConvexAngleWeight();
  this->ConcaveLengthWeight = segmentation->GetConcaveLengthWeight();
  this->ConcaveAngleWeight = segmentation->GetConcaveAngleWeight();
  this->CurvatureWeight = segmentation->GetCurvatureWeight();
  this->MinimumSegmentAreaFraction = segmentation->GetMinimumSegmentAreaFraction();
  this->ConcaveCreaseFactor = segmentation->GetConcaveCreaseFactor();
  this->MergeConcavityThreshold = segmentation->GetMergeConcavityThreshold();
  this->MergeNeckRatio = segmentation->GetMergeNeckRatio();
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::SetToPaperLiteral()
{
  vtkNew<vtkMeshSegSegmentation> paper;
  paper->SetToPaperLiteral();
  this->SetPathMode(paper->GetPathMode());
  this->SetLengthTerm(paper->GetLengthTerm());
  this->SetConvexityTest(paper->GetConvexityTest());
  this->SetConvexLengthWeight(paper->GetConvexLengthWeight());
  this->SetConvexAngleWeight(paper->GetConvexAngleWeight());
  this->SetConcaveLengthWeight(paper->GetConcaveLengthWeight());
  this->SetConcaveAngleWeight(paper->GetConcaveAngleWeight());
  this->SetCurvatureWeight(paper->GetCurvatureWeight());
  this->SetMinimumSegmentAreaFraction(paper->GetMinimumSegmentAreaFraction());
  this->SetConcaveCreaseFactor(paper->GetConcaveCreaseFactor());
  this->SetMergeConcavityThreshold(paper->GetMergeConcavityThreshold());
  this->SetMergeNeckRatio(paper->GetMergeNeckRatio());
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
  // `input` is clean already: the steps need not clean it again.
  vtkPolyData* work = input;
  auto noCleaning = [](vtkMeshSegMeshAlgorithm* step) {
    step->MergeDuplicatePointsOff();
    step->RemoveDegenerateFacesOff();
  };

  vtkNew<vtkMeshSegCurvatures> curvatures;
  curvatures->SetInputData(work);
  curvatures->SetNumberOfRings(this->NumberOfRings);
  curvatures->SetFitLinearTerms(this->FitLinearTerms);
  vtkNew<vtkMeshSegFeaturePoints> features;
  features->SetInputConnection(curvatures->GetOutputPort());
  features->SetMode(this->FeaturePointMode);
  features->SetNumberOfSamples(this->NumberOfSamples);
  features->SetNumberOfThreads(this->NumberOfThreads);
  features->SetGeodesicMethod(this->GeodesicMethod);
  vtkNew<vtkMeshSegSeedSelection> seeds;
  seeds->SetMaximumNumberOfSeeds(this->MaximumNumberOfSeeds);
  seeds->SetRadius(this->Radius);
  seeds->SetRadiusFactor(this->RadiusFactor);
  seeds->SetCentreRule(this->CentreRule);
  for (vtkIdType id : this->SeedIds)
  {
    const vtkIdType meshId = this->PreparedMesh().ToMeshPoint(id);
    if (meshId < 0)
    {
      vtkErrorMacro("Seed point id " << id << " is out of range [0, "
                                     << this->PreparedMesh().NumberOfInputPoints << ").");
      return 0;
    }
    seeds->AddSeedId(meshId);
  }
  if (picked)
  {
    seeds->SetInputData(1, picked);
  }
  const bool userSeeds = !this->SeedIds.empty() || (picked && picked->GetNumberOfPoints() > 0);
  // User seeds need no feature points.
  seeds->SetInputConnection(
    userSeeds ? curvatures->GetOutputPort() : features->GetOutputPort());
  vtkNew<vtkMeshSegSegmentation> segmentation;
  segmentation->SetInputConnection(seeds->GetOutputPort(0));
  for (vtkMeshSegMeshAlgorithm* step :
    { static_cast<vtkMeshSegMeshAlgorithm*>(curvatures), static_cast<vtkMeshSegMeshAlgorithm*>(features),
      static_cast<vtkMeshSegMeshAlgorithm*>(seeds), static_cast<vtkMeshSegMeshAlgorithm*>(segmentation) })
  {
    noCleaning(step);
  }
  segmentation->SetPathMode(this->PathMode);
  segmentation->SetLengthTerm(this->LengthTerm);
  segmentation->SetConvexityTest(this->ConvexityTest);
  segmentation->SetConvexLengthWeight(this->ConvexLengthWeight);
  segmentation->SetConvexAngleWeight(this->ConvexAngleWeight);
  segmentation->SetConcaveLengthWeight(this->ConcaveLengthWeight);
  segmentation->SetConcaveAngleWeight(this->ConcaveAngleWeight);
  segmentation->SetCurvatureWeight(this->CurvatureWeight);
  segmentation->SetMinimumSegmentAreaFraction(this->MinimumSegmentAreaFraction);
  segmentation->SetConcaveCreaseFactor(this->ConcaveCreaseFactor);
  segmentation->SetMergeConcavityThreshold(this->MergeConcavityThreshold);
  segmentation->SetMergeNeckRatio(this->MergeNeckRatio);

  StepMonitor monitor;
  monitor.Outer = this;
  struct Stage
  {
    const char* Name;
    vtkAlgorithm* Step;
    double Begin, End;
    double Seconds;
  };
  Stage stages[] = { { "curvature", curvatures, 0.0, 0.15, 0.0 },
    { "feature points", features, 0.15, 0.6, 0.0 }, { "seeds", seeds, 0.6, 0.7, 0.0 },
    { "segmentation", segmentation, 0.7, 1.0, 0.0 } };
  for (Stage& stage : stages)
  {
    if (stage.Step == features.GetPointer() && userSeeds)
    {
      continue;
    }
    stage.Seconds = RunStep(stage.Step, monitor, stage.Begin, stage.End);
    if (!monitor.Error.empty())
    {
      vtkErrorMacro("Segmentation failed at the " << stage.Name << " step: " << monitor.Error);
      return 0;
    }
    if (this->GetAbortExecute())
    {
      return 1; // aborted: empty output
    }
  }

  output->ShallowCopy(segmentation->GetOutput());
  seedsOutput->ShallowCopy(seeds->GetOutput(1));

  vtkNew<vtkDoubleArray> seconds;
  seconds->SetName("StageSeconds");
  vtkNew<vtkStringArray> names;
  names->SetName("StageNames");
  for (const Stage& stage : stages)
  {
    seconds->InsertNextValue(stage.Seconds);
    names->InsertNextValue(stage.Name);
  }
  seconds->InsertNextValue(
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  names->InsertNextValue("total");
  output->GetFieldData()->AddArray(seconds);
  output->GetFieldData()->AddArray(names);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegPointGuidedSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfRings: " << this->NumberOfRings << "\n";
  os << indent << "FitLinearTerms: " << (this->FitLinearTerms ? "On" : "Off") << "\n";
  os << indent << "FeaturePointMode: " << this->FeaturePointMode << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "GeodesicMethod: " << this->GeodesicMethod << "\n";
  os << indent << "MaximumNumberOfSeeds: " << this->MaximumNumberOfSeeds << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent << "CentreRule: " << (this->CentreRule ? "On" : "Off") << "\n";
  os << indent << "SeedIds: " << this->SeedIds.size() << "\n";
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
const char* vtkMeshSegPointGuidedSegmentation::GetActionDescription() const
{
  return "segment";
}
