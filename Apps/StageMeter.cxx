// SPDX-License-Identifier: BSD-3-Clause
#include "StageMeter.h"

#include "meshseg/Pipeline.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace meshsegapp
{

namespace
{
/// The peak and current resident sizes in bytes (VmHWM, VmRSS of
/// /proc/self/status); 0 where unknown.
std::pair<double, double> ResidentBytes()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  double peak = 0.0, now = 0.0;
  while (std::getline(status, line))
  {
    const bool isPeak = line.compare(0, 6, "VmHWM:") == 0;
    if (isPeak || line.compare(0, 6, "VmRSS:") == 0)
    {
      std::istringstream in(line.substr(6));
      double kb = 0.0;
      in >> kb;
      (isPeak ? peak : now) = kb * 1024.0;
    }
  }
  return { peak, now };
}

/// The pipeline stage a progress fraction of the filter is in.
const char* StageAt(double fraction)
{
  const char* name = meshseg::kPipelineStages[0].Name;
  for (const auto& stage : meshseg::kPipelineStages)
  {
    if (fraction >= stage.ProgressStart)
    {
      name = stage.Name;
    }
  }
  return name;
}
} // namespace

StageMeter::StageMeter(vtkAlgorithm* filter)
  : Filter(filter)
  , LastReport(Clock::now())
  , LastSample(Clock::now())
{
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(&StageMeter::OnEvent);
  callback->SetClientData(this);
  this->Tags[0] = filter->AddObserver(vtkCommand::StartEvent, callback);
  this->Tags[1] = filter->AddObserver(vtkCommand::ProgressEvent, callback);
  this->Tags[2] = filter->AddObserver(vtkCommand::EndEvent, callback);
}

StageMeter::~StageMeter()
{
  for (unsigned long tag : this->Tags)
  {
    this->Filter->RemoveObserver(tag);
  }
}

void StageMeter::Begin(const std::string& stage)
{
  this->Sample(stage);
}

void StageMeter::End()
{
  this->Sample(std::string());
}

void StageMeter::Sample(const std::string& next)
{
  const auto [peak, resident] = ResidentBytes();
  this->StageResident = std::max(this->StageResident, resident);
  this->LastSample = Clock::now();
  if (next == this->Current)
  {
    return;
  }
  if (!this->Current.empty())
  {
    const double stagePeak = peak > this->StageStartPeak ? peak : this->StageResident;
    auto it = this->Peaks.begin();
    while (it != this->Peaks.end() && it->first != this->Current)
    {
      ++it;
    }
    if (it == this->Peaks.end())
    {
      this->Peaks.emplace_back(this->Current, stagePeak);
    }
    else
    {
      it->second = std::max(it->second, stagePeak);
    }
  }
  this->Current = next;
  this->StageStartPeak = peak;
  this->StageResident = resident;
}

void StageMeter::OnEvent(vtkObject*, unsigned long event, void* client, void* data)
{
  auto* self = static_cast<StageMeter*>(client);
  const Clock::time_point now = Clock::now();
  if (event == vtkCommand::StartEvent)
  {
    self->Sample("prepare");
    self->LastReport = now;
    return;
  }
  const double gap = std::chrono::duration<double>(now - self->LastReport).count();
  if (gap > self->LongestGap)
  {
    self->LongestGap = gap;
    self->LongestGapIn = self->Current;
  }
  self->LastReport = now;
  const double fraction = event == vtkCommand::EndEvent ? 1.0 : *static_cast<double*>(data);
  std::string next = event == vtkCommand::EndEvent ? std::string("output") : std::string(StageAt(fraction));
  if (fraction == 0.0 && self->Current == "prepare")
  {
    next = self->Current; // the preparation's own reports are at 0
  }
  // Reading /proc costs a few microseconds: at most every 20 ms within a
  // stage, and whenever the stage changes.
  if (next != self->Current || now - self->LastSample > std::chrono::milliseconds(20))
  {
    self->Sample(next);
  }
}

} // namespace meshsegapp
