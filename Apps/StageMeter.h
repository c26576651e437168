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
 * by the filter's progress fraction; the filter's work before its first
 * report is "prepare"). Memory: the kernel's peak resident size (VmHWM) is
 * read and reset (/proc/self/clear_refs) at each report, so the peak between
 * two reports goes to the stage the earlier one was in. Where the peak
 * cannot be reset, the figures are the peak of the whole process so far.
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
  /// Whether the peak could be reset (the figures are per stage).
  bool PerStage() const { return this->CanReset; }

private:
  using Clock = std::chrono::steady_clock;
  static void OnEvent(vtkObject* caller, unsigned long event, void* client, void* data);
  /// Charges the peak since the last reset to the current stage, then moves
  /// to `next`.
  void Charge(const std::string& next);

  vtkSmartPointer<vtkAlgorithm> Filter;
  unsigned long Tags[3] = { 0, 0, 0 };
  std::vector<std::pair<std::string, double>> Peaks;
  std::string Current;
  bool CanReset = false;
  Clock::time_point LastReport;
  Clock::time_point LastCharge;
  double LongestGap = 0.0;
  std::string LongestGapIn;
};

} // namespace meshsegapp

#endif
