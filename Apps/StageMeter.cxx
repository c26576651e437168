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
/// The peak resident size in bytes (VmHWM of /proc/self/status), 0 if unknown.
double PeakResidentBytes()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.compare(0, 6, "VmHWM:") == 0)
    {
      std::istringstream in(line.substr(6));
      double kb = 0.0;
      in >> kb;
      return kb * 1024.0;
    }
  }
  return 0.0;
}

/// Resets VmHWM to the current resident size ("5", Linux 4.0 and later).
bool ResetPeak()
{
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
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
  , CanReset(ResetPeak())
  , LastReport(Clock::now())
  , LastCharge(Clock::now())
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
  this->Charge(stage);
}

void StageMeter::End()
{
  this->Charge(std::string());
}

void StageMeter::Charge(const std::string& next)
{
  if (!this->Current.empty())
  {
    const double peak = PeakResidentBytes();
    auto it = this->Peaks.begin();
    while (it != this->Peaks.end() && it->first != this->Current)
    {
      ++it;
    }
    if (it == this->Peaks.end())
    {
      this->Peaks.emplace_back(this->Current, peak);
    }
    else
    {
      it->second = std::max(it->second, peak);
    }
    if (this->CanReset)
    {
      ResetPeak();
    }
  }
  this->Current = next;
  this->LastCharge = Clock::now();
}

void StageMeter::OnEvent(vtkObject*, unsigned long event, void* client, void* data)
{
  auto* self = static_cast<StageMeter*>(client);
  const Clock::time_point now = Clock::now();
  if (event == vtkCommand::StartEvent)
  {
    self->Charge("prepare");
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
  const std::string next = event == vtkCommand::EndEvent ? std::string("output")
                                                         : std::string(StageAt(*static_cast<double*>(data)));
  // Reading and resetting the peak costs a few microseconds: at most every
  // 20 ms within a stage, and whenever the stage changes.
  if (next != self->Current || now - self->LastCharge > std::chrono::milliseconds(20))
  {
    self->Charge(next);
  }
}

} // namespace meshsegapp
