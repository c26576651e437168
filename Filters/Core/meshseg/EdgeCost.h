// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file EdgeCost.h
 * @brief The per-edge path cost of eq. 10 (Jiao, Zhang, Wu 2015, section 4):
 *        w1 Dlen (eq. 11) + w2 Dangle (eq. 12) + w3 Corcurv (eqs. 13, 14),
 *        with the readings documented in Segmentation.h.
 *
 * First stage of SegmentMesh (Segmentation.h); the assignment
 * (SegmentAssignment.h) sums these costs along paths.
 */
#ifndef meshseg_EdgeCost_h
#define meshseg_EdgeCost_h

#include "meshseg/Curvature.h"
#include "meshseg/SegmentationOptions.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Per mesh edge (TriMeshTopology edge ids).
struct EdgeCosts
{
  /// The cost of eq. 10 for the edge (>= 0).
  std::vector<double> Cost;
};

/**
 * Computes the cost of every edge.
 * @param topo       topology of (V, F).
 * @param V          the vertex positions.
 * @param curvature  the curvatures (MinCurvature, Absolute, Mean, ShapeIndex
 *                   with #V finite entries; checked by SegmentMesh).
 * @param options    Path, Length, Convexity, the weights and
 *                   ConcaveCreaseFactor are used.
 */
EdgeCosts ComputeEdgeCosts(const TriMeshTopology& topo, const Points& V,
  const CurvatureResult& curvature, const SegmentationOptions& options);

} // namespace meshseg

#endif
