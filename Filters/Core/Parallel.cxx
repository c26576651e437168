// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Parallel.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace meshseg
{

Index ParallelChunkCount(Index n, Index grain)
{
  if (grain <= 0)
  {
    throw Error("ParallelFor: the grain must be > 0");
  }
  return n <= 0 ? 0 : 1 + (n - 1) / grain;
}

void ParallelFor(Index n, Index grain, int threads, const std::function<void(const ParallelChunk&)>& body,
  const ProgressCallback& progress)
{
  const Index chunks = ParallelChunkCount(n, grain);
  if (chunks == 0)
  {
    ReportProgress(progress, 1.0);
    return;
  }
  const int used = static_cast<int>(std::min<Index>(ResolveThreadCount(threads), chunks));
  std::atomic<Index> next{ 0 };
  std::atomic<Index> done{ 0 };
  std::atomic<bool> stop{ false };
  std::mutex failureLock;
  std::exception_ptr failure;
  Index failedChunk = chunks;
  bool aborted = false;

  const auto work = [&](int worker) {
    for (;;)
    {
      if (stop.load(std::memory_order_relaxed))
      {
        return;
      }
      const Index c = next.fetch_add(1);
      if (c >= chunks)
      {
        return;
      }
      const Index begin = c * grain;
      const Index end = begin + grain < n ? begin + grain : n;
      try
      {
        body({ begin, end, c, worker });
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(failureLock);
        if (c < failedChunk)
        {
          failedChunk = c;
          failure = std::current_exception();
        }
        stop = true;
        return;
      }
      const Index finished = done.fetch_add(1) + 1;
      if (worker == 0 && progress)
      {
        // The callback may throw (it may be a user's); that stops the loop
        // like a body's exception, reported after the workers end.
        bool goOn = false;
        try
        {
          goOn = progress(static_cast<double>(finished) / static_cast<double>(chunks));
        }
        catch (...)
        {
          std::lock_guard<std::mutex> lock(failureLock);
          failedChunk = -1;
          failure = std::current_exception();
        }
        if (!goOn)
        {
          aborted = true;
          stop = true;
          return;
        }
      }
    }
  };

  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(used - 1));
  try
  {
    for (int t = 1; t < used; ++t)
    {
      workers.emplace_back(work, t);
    }
  }
  catch (...)
  {
    // No thread could be started: the calling thread does the rest alone.
  }
  work(0);
  for (std::thread& w : workers)
  {
    w.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  if (aborted)
  {
    throw Aborted();
  }
  ReportProgress(progress, 1.0);
}

} // namespace meshseg
