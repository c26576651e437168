// SPDX-License-Identifier: BSD-3-Clause
#include "TerminalProgress.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace meshsegapp
{
bool StandardErrorIsTerminal()
{
  return isatty(STDERR_FILENO) == 1;
}

ProgressLine::ProgressLine(bool quiet)
  : Enabled(!quiet && StandardErrorIsTerminal())
  , Start(Clock::now())
  , LastDraw(Clock::now() - std::chrono::seconds(1))
{
}

ProgressLine::~ProgressLine()
{
  this->Finish();
}

namespace
{
std::string Seconds(double s)
{
  char buf[32];
  if (s < 60.0)
  {
    std::snprintf(buf, sizeof(buf), "%.0f s", s);
  }
  else
  {
    std::snprintf(buf, sizeof(buf), "%d min %02d s", static_cast<int>(s / 60.0), static_cast<int>(s) % 60);
  }
  return buf;
}
}

void ProgressLine::Update(double fraction, const std::string& label, bool force)
{
  const auto now = Clock::now();
  if (!this->Enabled || (!force && now - this->LastDraw < std::chrono::milliseconds(100)))
  {
    return;
  }
  this->LastDraw = now;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(now - this->Start).count();
  const int width = 24;
  const int filled = static_cast<int>(std::lround(fraction * width));
  std::string line = "\r" + label + " [" + std::string(static_cast<std::size_t>(filled), '#') +
    std::string(static_cast<std::size_t>(width - filled), '.') + "] ";
  char percent[16];
  std::snprintf(percent, sizeof(percent), "%3.0f%%", 100.0 * fraction);
  line += percent;
  line += "  " + Seconds(elapsed);
  if (fraction > 0.02 && fraction < 1.0 && elapsed > 1.0)
  {
    line += ", about " + Seconds(elapsed * (1.0 - fraction) / fraction) + " left";
  }
  line += "\033[K"; // clear the rest of the line
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  this->Drawn = true;
}

void ProgressLine::Finish()
{
  if (this->Drawn)
  {
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    this->Drawn = false;
  }
}

TerminalProgress::TerminalProgress(vtkAlgorithm* algorithm, bool quiet, std::string label)
  : Algorithm(algorithm)
  , Line(quiet)
  , Label(std::move(label))
{
  if (this->Line.Active())
  {
    vtkNew<vtkCallbackCommand> callback;
    callback->SetCallback(&TerminalProgress::OnProgress);
    callback->SetClientData(this);
    this->Tag = algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
  }
}

TerminalProgress::~TerminalProgress()
{
  if (this->Tag)
  {
    this->Algorithm->RemoveObserver(this->Tag);
  }
}

void TerminalProgress::OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* self = static_cast<TerminalProgress*>(clientData);
  const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
  self->Line.Update(fraction, self->Label);
}
}
