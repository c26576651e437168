// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg::ParallelFor (Parallel.h): every item once, chunks fixed
// by the grain whatever the thread count, progress from the calling thread,
// abort, and exceptions from the bodies.
#include "meshseg/Parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace meshseg;

TEST(Parallel, EveryItemOnceInFixedChunks)
{
  for (int threads : { 1, 2, 3, 8 })
  {
    for (Index n : { 0, 1, 7, 64, 1000 })
    {
      for (Index grain : { 1, 3, 64, 5000 })
      {
        std::vector<int> hits(static_cast<std::size_t>(n), 0);
        std::vector<ParallelChunk> chunks(static_cast<std::size_t>(ParallelChunkCount(n, grain)),
          ParallelChunk{ -1, -1, -1, -1 });
        std::mutex lock;
        ParallelFor(n, grain, threads, [&](const ParallelChunk& c) {
          std::lock_guard<std::mutex> guard(lock);
          chunks[static_cast<std::size_t>(c.Number)] = c;
          for (Index i = c.Begin; i < c.End; ++i)
          {
            ++hits[static_cast<std::size_t>(i)];
          }
        });
        for (int h : hits)
        {
          ASSERT_EQ(h, 1) << "threads " << threads << " n " << n << " grain " << grain;
        }
        for (std::size_t k = 0; k < chunks.size(); ++k)
        {
          EXPECT_EQ(chunks[k].Begin, static_cast<Index>(k) * grain);
          EXPECT_EQ(chunks[k].End, std::min<Index>(n, static_cast<Index>(k + 1) * grain));
          EXPECT_GE(chunks[k].Worker, 0);
          EXPECT_LT(chunks[k].Worker, threads);
        }
      }
    }
  }
}

TEST(Parallel, ChunkCount)
{
  EXPECT_EQ(ParallelChunkCount(0, 10), 0);
  EXPECT_EQ(ParallelChunkCount(10, 10), 1);
  EXPECT_EQ(ParallelChunkCount(11, 10), 2);
  EXPECT_THROW(ParallelChunkCount(10, 0), Error);
}

TEST(Parallel, ProgressFromTheCallingThreadOnly)
{
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<double> seen;
  bool otherThread = false;
  ParallelFor(100000, 100, 3, [](const ParallelChunk&) {}, [&](double f) {
    otherThread = otherThread || std::this_thread::get_id() != caller;
    seen.push_back(f);
    return true;
  });
  EXPECT_FALSE(otherThread);
  ASSERT_FALSE(seen.empty());
  for (std::size_t i = 1; i < seen.size(); ++i)
  {
    EXPECT_GE(seen[i], seen[i - 1]);
  }
  EXPECT_EQ(seen.back(), 1.0);
}

TEST(Parallel, AbortStopsTheLoop)
{
  std::atomic<Index> ran{ 0 };
  EXPECT_THROW(ParallelFor(1000, 1, 2,
                 [&](const ParallelChunk&) {
                   ++ran;
                   std::this_thread::sleep_for(std::chrono::microseconds(200));
                 },
                 [](double f) { return f < 0.05; }),
    Aborted);
  EXPECT_LT(ran.load(), 1000);
}

TEST(Parallel, TheLowestChunksExceptionIsRethrown)
{
  for (int threads : { 1, 2, 4 })
  {
    try
    {
      ParallelFor(100, 10, threads, [](const ParallelChunk& c) {
        if (c.Number == 3 || c.Number == 7)
        {
          throw std::runtime_error("chunk " + std::to_string(c.Number));
        }
      });
      ADD_FAILURE() << "no exception";
    }
    catch (const std::runtime_error& e)
    {
      // Chunks start in order and a started chunk runs to its end, so
      // chunk 3 always runs, even when chunk 7 fails first elsewhere.
      EXPECT_STREQ(e.what(), "chunk 3");
    }
  }
}
