// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Progress.h
 * @brief The core's progress callback for a computation that runs without
 *        the GIL: it re-acquires the GIL to check for signals (Ctrl-C) and to
 *        call the user's Python callback, and stops the computation
 *        (meshseg::Aborted) when either raises; Rethrow then raises that
 *        Python exception (KeyboardInterrupt, or the callback's own).
 */
#ifndef meshseg_python_Progress_h
#define meshseg_python_Progress_h

#include "meshseg/Types.h"

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>

namespace meshseg_python
{

class PythonProgress
{
public:
  /// `callback`: None, or a callable taking the fraction done (0 to 1).
  explicit PythonProgress(pybind11::object callback);
  ~PythonProgress();
  PythonProgress(const PythonProgress&) = delete;
  PythonProgress& operator=(const PythonProgress&) = delete;

  /// The callback to hand to the core; valid while this object lives.
  meshseg::ProgressCallback Callback();

  /// After the core threw meshseg::Aborted (with the GIL held): raises the
  /// Python exception that stopped it, or KeyboardInterrupt.
  [[noreturn]] void Rethrow();

private:
  bool Report(double fraction);

  pybind11::object User;
  std::mutex Lock; // guards Failure (the core may report from several threads)
  std::unique_ptr<pybind11::error_already_set> Failure;
  std::atomic<bool> Stopped{ false };
  std::atomic<long long> LastReportNs{ 0 };
};

} // namespace meshseg_python

#endif
