// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegProgress.h"

#include "vtkAlgorithm.h"
#include "vtkVersion.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <string>

namespace
{
/// The test hook of Documentation/Development.md: MESHSEG_TEST_ABORT_AT (a
/// progress in (0, 1]) and MESHSEG_TEST_ABORT_CLASS (a class name, any MeshSeg
/// algorithm when unset), read once.
struct TestAbort
{
  double At = -1.0;
  std::string ClassName;

  TestAbort()
  {
    const char* at = std::getenv("MESHSEG_TEST_ABORT_AT");
    const char* name = std::getenv("MESHSEG_TEST_ABORT_CLASS");
    char* end = nullptr;
    const double value = at ? std::strtod(at, &end) : -1.0;
    if (at && end != at && *end == '\0' && value > 0.0 && value <= 1.0)
    {
      this->At = value;
    }
    this->ClassName = name ? name : "";
  }
};

/// Whether the hook aborts `algorithm` at `progress`: true once per process,
/// the first time an algorithm of the class reaches the hook's progress.
bool TestAbortDue(vtkAlgorithm* algorithm, double progress)
{
  static const TestAbort hook;
  static std::atomic<bool> fired(false);
  if (hook.At < 0.0 || progress < hook.At || fired.load() ||
    (!hook.ClassName.empty() && !algorithm->IsA(hook.ClassName.c_str())))
  {
    return false;
  }
  return !fired.exchange(true);
}
}

namespace vtkMeshSegInternal
{
meshseg::ProgressCallback MakeProgress(vtkAlgorithm* algorithm, double begin, double end)
{
  return [algorithm, begin, end](double fraction) {
    const double progress = begin + (end - begin) * std::min(1.0, std::max(0.0, fraction));
    algorithm->UpdateProgress(progress);
    if (TestAbortDue(algorithm, progress))
    {
      // As the abort button of ParaView's GUI does (pqMeshSegAbortBehavior).
      algorithm->SetAbortExecute(1);
    }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
    return !algorithm->CheckAbort();
#else
    return !algorithm->GetAbortExecute();
#endif
  };
}
}
