// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FaceLabels.h
 * @brief Clustering step 5 of the segmentation (Segmentation.h): face labels
 *        from the vertex labels, face-connected segments, vertex labels
 *        consistent with the faces, labels without gaps.
 */
#ifndef meshseg_FaceLabels_h
#define meshseg_FaceLabels_h

#include "meshseg/RegionMerging.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// The labels SegmentMesh returns.
struct SegmentLabels
{
  std::vector<Index> VertexLabels; ///< #V, 0..k-1
  std::vector<Index> FaceLabels;   ///< #F, 0..k-1
  /// Per segment, the index in the seed list of its seed (-1: seedless).
  std::vector<Index> SeedIndex;
};

/**
 * A face takes the label shared by at least two of its vertices; when all
 * three differ, the label of the vertex of least assignment cost (ties:
 * smaller label). Then each label keeps its face-connected piece of largest
 * area (ties: smallest face id) and the other pieces join the neighbouring
 * piece with the longest shared edge length; a vertex whose label is on none
 * of its faces takes the label of the largest incident face area (ties:
 * smaller label); labels that vanished are removed, the others keep their
 * order.
 * @param topo      the mesh topology.
 * @param segments  MergeRegions' result.
 * @param cost      #V assignment costs (SeedAssignment::Cost).
 */
SegmentLabels LabelFaces(const TriMeshTopology& topo, const VertexSegments& segments,
  const std::vector<double>& cost);

} // namespace meshseg

#endif
