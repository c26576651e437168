// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ConnectedSegments.h
 * @brief Clustering step 2 of the segmentation (Segmentation.h): from the
 *        seed assignment to connected vertex segments, one per seed.
 */
#ifndef meshseg_ConnectedSegments_h
#define meshseg_ConnectedSegments_h

#include "meshseg/SegmentAssignment.h"
#include "meshseg/SegmentationOptions.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Connected vertex segments, one per seed (and per seedless component).
struct VertexSegments
{
  /// #V labels 0..k-1: segments of seeds in seed order, then seedless
  /// segments by their smallest vertex id; -1 for a vertex in no face
  /// (no segment of its own: segments are made of faces).
  std::vector<Index> Labels;
  /// Per label, the index in the seed list of its seed (-1: seedless).
  std::vector<Index> SeedIndex;
};

/**
 * Each seed's segment keeps the edge-connected piece of its assignment that
 * holds the seed; every other piece (an island) joins the neighbour it
 * shares the longest boundary with, smallest first; a component without a
 * seed is one segment.
 * @param topo        the mesh topology.
 * @param assignment  AssignToSeeds' result.
 * @param seeds       the seed list of the assignment.
 */
VertexSegments ConnectSegments(
  const TriMeshTopology& topo, const SeedAssignment& assignment, const std::vector<Index>& seeds);

} // namespace meshseg

#endif
