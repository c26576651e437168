// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentAssignment.h
 * @brief Vertex assignment of the segmentation (Jiao, Zhang, Wu 2015,
 *        section 4, "vertex clustering"): every vertex joins the seed of
 *        least path cost D (eq. 10), in either reading of "the path"
 *        (PathMode, see Segmentation.h).
 */
#ifndef meshseg_SegmentAssignment_h
#define meshseg_SegmentAssignment_h

#include "meshseg/SegmentationOptions.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Per vertex, the seed it joins.
struct SeedAssignment
{
  /// D(seed, v) of the chosen seed; +infinity where no seed reaches v.
  std::vector<double> Cost;
  /// Index into the seed list, -1 where no seed reaches v.
  std::vector<Index> Seed;
};

/**
 * Assigns every vertex to a seed.
 *  - PathMode::CostAsEdgeWeight: one multi-source Dijkstra with the edge
 *    cost as weight, keyed by (cost, length): D is the least cost over all
 *    paths; the length breaks ties on plateaus of zero cost.
 *  - PathMode::ShortestPathThenCost (the paper): per seed, the Dijkstra tree
 *    by edge length, D summed along the tree path; each vertex keeps the least
 *    D (ties: the shorter path, then the earlier seed).
 * @param topo      the mesh topology.
 * @param edgeCost  #E costs of eq. 10 (EdgeCosts::Cost).
 * @param seeds     distinct vertex ids.
 * @param path      the reading of eq. 10.
 * @param progress  optional, reported over [0, 0.8] (the assignment is
 *                  most of SegmentMesh's work); returning false throws
 *                  meshseg::Aborted.
 */
SeedAssignment AssignToSeeds(const TriMeshTopology& topo, const std::vector<double>& edgeCost,
  const std::vector<Index>& seeds, PathMode path, const ProgressCallback& progress);

} // namespace meshseg

#endif
