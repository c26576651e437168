// SPDX-License-Identifier: BSD-3-Clause
#ifndef meshseg_apps_StageMeter_h
#define meshseg_apps_StageMeter_h

#include "vtkAlgorithm.h"
#include "vtkSmartPointer.h"

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace meshsegapp
{

/**
 * Measures a `meshseg segment` run for --stats: the peak memory of each
 * stage and the longest time between two progress reports (how long an
 * abort could wait).
 *
 * Stages: those the tool marks (Begin("read"), Begin("write")) and, while
 * the filter runs, the pipeline's own (meshseg::kPipelineStages, told apart
 * by the filter's progress fraction; its reports at 0, its triangulation
 * and cleaning, are "prepare"). Memory, from /proc/self/status at the
 * reports: a stage during which the process's peak resident size (VmHWM)
 * rose has that new peak, exact; any other stage the largest resident size
 * (VmRSS) seen at its reports, a lower bound. The kernel's peak is only
 * read, never reset, so the figure the parent process sees (GNU time's
 * maximum resident size) is untouched.
 */
class StageMeter
{
public:
  explicit StageMeter(vtkAlgorithm* filter);
  ~StageMeter();
  StageMeter(const StageMeter&) = delete;
  StageMeter& operator=(const StageMeter&) = delete;

  /// Starts a stage of the tool's own (e.g. "read", "write").
  void Begin(const std::string& stage);
  /// Ends the last stage.
  void End();

  /// Peak resident bytes per stage, in the order first met.
  const std::vector<std::pair<std::string, double>>& PeakBytes() const { return this->Peaks; }
  /// The longest interval between progress reports of the filter (its start
  /// and end included), in seconds, and the stage it was spent in.
  double LongestGapSeconds() const { return this->LongestGap; }
  const std::string& LongestGapStage() const { return this->LongestGapIn; }

private:
  using Clock = std::chrono::steady_clock;
  static void OnEvent(vtkObject* caller, unsigned long event, void* client, void* data);
  /// Samples the memory for the current stage; when `next` differs, closes
  /// the stage (its peak) and starts `next`.
  void Sample(const std::string& next);

  vtkSmartPointer<vtkAlgorithm> Filter;
  unsigned long Tags[3] = { 0, 0, 0 };
  std::vector<std::pair<std::string, double>> Peaks;
  std::string Current;
  double StageStartPeak = 0.0; ///< VmHWM when the current stage began
  double StageResident = 0.0;  ///< largest VmRSS seen in it
  Clock::time_point LastReport;
  Clock::time_point LastSample;
  double LongestGap = 0.0;
  std::string LongestGapIn;
};

} // namespace meshsegapp

#endif
