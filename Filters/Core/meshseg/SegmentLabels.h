// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentLabels.h
 * @brief The labels of a segmentation: per vertex, per face, and the seed
 *        of each segment (FaceLabels.h, SegmentHierarchy.h, Segmentation.h).
 */
#ifndef meshseg_SegmentLabels_h
#define meshseg_SegmentLabels_h

#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Vertex and face labels 0..k-1 and the seed of each of the k segments.
struct SegmentLabels
{
  std::vector<Index> VertexLabels; ///< #V, 0..k-1; -1 for a vertex in no face
  std::vector<Index> FaceLabels;   ///< #F, 0..k-1
  /// Per segment, the index in the seed list of its seed (-1: seedless).
  std::vector<Index> SeedIndex;
};

} // namespace meshseg

#endif
