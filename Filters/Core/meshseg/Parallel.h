// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Parallel.h
 * @brief A loop over [0, n) shared out among threads, with the progress and
 *        abort of one loop: what the linear stages (topology, curvature,
 *        boundaries) use.
 *
 * The loop is cut into chunks fixed by n and the grain alone, never by the
 * thread count, so a body that writes only the results of its own items (or
 * per-chunk partial results that the caller combines in chunk order) gives
 * the same result, bit for bit, on any number of threads.
 */
#ifndef meshseg_Parallel_h
#define meshseg_Parallel_h

#include "meshseg/Types.h"

#include <functional>

namespace meshseg
{

/// A chunk of a ParallelFor: items [Begin, End), the chunk's number in
/// order, and the worker running it (in [0, threads), for scratch space).
struct ParallelChunk
{
  Index Begin;
  Index End;
  Index Number;
  int Worker;
};

/// The chunks ParallelFor cuts [0, n) into with this grain.
Index ParallelChunkCount(Index n, Index grain);

/**
 * Calls body(chunk) for the chunks of `grain` items of [0, n) (the last may
 * be shorter), on ResolveThreadCount(threads) threads, the calling thread
 * one of them. Only the calling thread reports progress (the fraction of
 * chunks done, after each of its own chunks) and asks whether to stop; when
 * asked, no new chunk starts, and Aborted is thrown once the running ones
 * end. An exception thrown by a body stops the loop in the same way and is
 * rethrown, that of the lowest-numbered chunk when several throw.
 * @param grain  items per chunk, > 0; progress is reported at most once
 *               per chunk, so a chunk should take well under a tenth of a
 *               second.
 */
void ParallelFor(Index n, Index grain, int threads, const std::function<void(const ParallelChunk&)>& body,
  const ProgressCallback& progress = {});

} // namespace meshseg

#endif
