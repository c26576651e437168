// SPDX-License-Identifier: BSD-3-Clause
// Shared by the fuzz targets: quiet VTK output, error watching and the
// invariant check that aborts (a finding for libFuzzer and a failure for the
// replay tests).
#ifndef MeshSegFuzzSupport_h
#define MeshSegFuzzSupport_h

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

/// Aborts with a message when an invariant of a fuzz target is broken.
#define MESHSEG_FUZZ_CHECK(condition, message)                                                    \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::fprintf(stderr, "%s:%d: invariant broken: %s\n", __FILE__, __LINE__, message);         \
      std::abort();                                                                                \
    }                                                                                              \
  } while (false)

namespace MeshSegFuzz
{
/// Keeps VTK's messages off the terminal (errors are expected and slow to
/// print), unless MESHSEG_FUZZ_VERBOSE is set (to look at one input). Error
/// events are still invoked, so filters see their steps fail.
inline bool SilenceVTK()
{
  if (std::getenv("MESHSEG_FUZZ_VERBOSE"))
  {
    return false;
  }
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  return true;
}

/// Counts the error events of an algorithm and of its executive while alive.
class ErrorWatcher
{
public:
  explicit ErrorWatcher(vtkAlgorithm* algorithm)
    : Algorithm(algorithm)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(&ErrorWatcher::OnError);
    this->Tag = algorithm->AddObserver(vtkCommand::ErrorEvent, this->Callback);
    this->ExecutiveTag =
      algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
  ~ErrorWatcher()
  {
    this->Algorithm->RemoveObserver(this->Tag);
    this->Algorithm->GetExecutive()->RemoveObserver(this->ExecutiveTag);
  }
  ErrorWatcher(const ErrorWatcher&) = delete;
  ErrorWatcher& operator=(const ErrorWatcher&) = delete;

  int Errors = 0;

private:
  static void OnError(vtkObject*, unsigned long, void* clientData, void*)
  {
    ++static_cast<ErrorWatcher*>(clientData)->Errors;
  }
  vtkAlgorithm* Algorithm;
  vtkNew<vtkCallbackCommand> Callback;
  unsigned long Tag = 0;
  unsigned long ExecutiveTag = 0;
};
} // namespace MeshSegFuzz

#endif
