// SPDX-License-Identifier: BSD-3-Clause
// A progress line on standard error, drawn only when it is a terminal.
#ifndef meshseg_apps_TerminalProgress_h
#define meshseg_apps_TerminalProgress_h

#include <chrono>
#include <string>

class vtkAlgorithm;
class vtkObject;

namespace meshsegapp
{
/// Whether standard error is a terminal (progress is drawn there only).
bool StandardErrorIsTerminal();

/**
 * One line on standard error, redrawn in place: "LABEL  37%  4 s, about 7 s
 * left", at most ten times a second; cleared by Finish (or the destructor).
 * Draws nothing when standard error is not a terminal or `quiet` is set.
 */
class ProgressLine
{
public:
  explicit ProgressLine(bool quiet = false);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool Active() const { return this->Enabled; }
  /// Redraws the line (throttled unless `force`) at `fraction` in [0, 1].
  void Update(double fraction, const std::string& label, bool force = false);
  /// Clears the line.
  void Finish();

private:
  using Clock = std::chrono::steady_clock;
  bool Enabled = false;
  bool Drawn = false;
  Clock::time_point Start;
  Clock::time_point LastDraw;
};

/**
 * Shows `algorithm`'s progress events on a ProgressLine while it lives
 * (nothing when standard error is not a terminal, or when `quiet`).
 */
class TerminalProgress
{
public:
  TerminalProgress(vtkAlgorithm* algorithm, bool quiet, std::string label = "meshseg");
  ~TerminalProgress();
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

private:
  static void OnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData);
  vtkAlgorithm* Algorithm;
  unsigned long Tag = 0;
  ProgressLine Line;
  std::string Label;
};
}

#endif
