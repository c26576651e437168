// SPDX-License-Identifier: BSD-3-Clause
#include "Progress.h"

namespace py = pybind11;

namespace meshseg_python
{
namespace
{

long long NowNs()
{
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

// Acquiring the GIL for every report of a tight loop would slow the
// computation down: between the first and the last report, reports closer
// than this are skipped (Ctrl-C is still seen within it).
constexpr long long kReportIntervalNs = 20'000'000;

} // namespace

PythonProgress::PythonProgress(py::object callback)
  : User(std::move(callback))
{
}

PythonProgress::~PythonProgress()
{
  // The failure holds Python objects: released with the GIL held (the
  // owner is destroyed on the Python side).
  Failure.reset();
}

meshseg::ProgressCallback PythonProgress::Callback()
{
  return [this](double fraction) { return this->Report(fraction); };
}

bool PythonProgress::Report(double fraction)
{
  if (Stopped.load())
  {
    return false;
  }
  const long long now = NowNs();
  const bool endpoint = fraction <= 0.0 || fraction >= 1.0;
  long long last = LastReportNs.load();
  if (!endpoint && now - last < kReportIntervalNs)
  {
    return true;
  }
  LastReportNs.store(now);
  py::gil_scoped_acquire gil;
  try
  {
    if (PyErr_CheckSignals() != 0)
    {
      throw py::error_already_set();
    }
    if (!User.is_none())
    {
      User(fraction);
    }
    return true;
  }
  catch (py::error_already_set& e)
  {
    std::lock_guard<std::mutex> hold(Lock);
    if (!Failure)
    {
      Failure = std::make_unique<py::error_already_set>(std::move(e));
    }
    Stopped.store(true);
    return false;
  }
}

void PythonProgress::Rethrow()
{
  std::unique_ptr<py::error_already_set> failure;
  {
    std::lock_guard<std::mutex> hold(Lock);
    failure = std::move(Failure);
  }
  if (failure)
  {
    failure->restore();
    throw py::error_already_set();
  }
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

} // namespace meshseg_python
