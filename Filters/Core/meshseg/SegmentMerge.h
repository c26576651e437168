// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentMerge.h
 * @brief One step of the merge hierarchy of the fine segments
 *        (SegmentHierarchy.h builds the order, Segmentation.h keeps it).
 */
#ifndef meshseg_SegmentMerge_h
#define meshseg_SegmentMerge_h

#include "meshseg/Types.h"

namespace meshseg
{

/// One merge of the hierarchy: fine segment From joins fine segment Into
/// (each the representative of its side).
struct SegmentMerge
{
  Index Into = -1;
  Index From = -1;
  /// -1 for a small segment; else the concavity of the shared boundary
  /// (radians), plus NeckPenalty for a neck or ContactPenalty for a
  /// contact (SegmentHierarchy.h).
  double Score = 0.0;
};

} // namespace meshseg

#endif
