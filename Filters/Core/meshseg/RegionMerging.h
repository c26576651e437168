// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RegionMerging.h
 * @brief Clustering steps 2-4 of the segmentation (Segmentation.h): from the
 *        seed assignment to connected vertex segments, merging small ones and
 *        (beyond the paper) neighbours across boundaries that are not concave.
 */
#ifndef meshseg_RegionMerging_h
#define meshseg_RegionMerging_h

#include "meshseg/SegmentAssignment.h"
#include "meshseg/Segmentation.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Vertex segments after the merging steps.
struct VertexSegments
{
  /// #V labels 0..k-1: segments of seeds in seed order, then seedless
  /// segments by their smallest vertex id.
  std::vector<Index> Labels;
  /// Per label, the index in the seed list of its seed (-1: seedless).
  std::vector<Index> SeedIndex;
};

/**
 * Steps 2-4 on the assignment:
 *  2. each segment keeps the edge-connected piece holding its seed; the
 *     other pieces join the neighbour with the longest shared boundary,
 *     smallest first; a seedless component is one segment;
 *  3. while a segment's area is below MinimumSegmentAreaFraction of its
 *     component's area, the smallest such segment joins its neighbour of
 *     longest boundary;
 *  4. while two neighbours share a boundary of concavity below
 *     MergeConcavityThreshold (and not below the MergeNeckRatio guard), the
 *     pair of least concavity is merged, the larger segment absorbing the
 *     smaller.
 * @param topo         the mesh topology.
 * @param assignment   AssignToSeeds' result.
 * @param concaveTurn  #E concave turns (EdgeCosts::ConcaveTurn).
 * @param seeds        the seed list of the assignment.
 * @param options      MinimumSegmentAreaFraction, MergeConcavityThreshold
 *                     and MergeNeckRatio are used.
 */
VertexSegments MergeRegions(const TriMeshTopology& topo, const SeedAssignment& assignment,
  const std::vector<double>& concaveTurn, const std::vector<Index>& seeds,
  const SegmentationOptions& options);

} // namespace meshseg

#endif
