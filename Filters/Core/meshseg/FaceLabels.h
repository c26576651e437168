// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FaceLabels.h
 * @brief Clustering step 5 of the segmentation (Segmentation.h): face labels
 *        from the vertex labels, face-connected segments, vertex labels
 *        consistent with the faces, labels without gaps.
 */
#ifndef meshseg_FaceLabels_h
#define meshseg_FaceLabels_h

#include "meshseg/ConnectedSegments.h"
#include "meshseg/RegionGraph.h"
#include "meshseg/SegmentLabels.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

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
 * @param segments  ConnectSegments' result.
 * @param cost      #V assignment costs (SeedAssignment::Cost).
 */
SegmentLabels LabelFaces(const TriMeshTopology& topo, const VertexSegments& segments,
  const std::vector<double>& cost);

/// The boundaries between faces of different labels `flab`, one entry per
/// mesh edge and pair of its faces (the first face with each other one),
/// with the edge's length and no concavity: the region graph of a
/// labelling (RegionGraph::Build).
std::vector<RegionBoundary> LabelBoundaries(const TriMeshTopology& topo, const std::vector<Index>& flab);

/// Per label 0..n-1 of `flab`: its area, and the area of the connected
/// component its faces are in (the scale of the small-segment rule).
struct LabelAreas
{
  std::vector<double> Area;
  std::vector<double> ComponentArea;
};
LabelAreas AreasOfLabels(const TriMeshTopology& topo, const std::vector<Index>& flab, Index n);

/// Each of the `nlabels` labels of `flab` keeps its face-connected piece of
/// largest area (ties: smallest face id); the other pieces join the
/// neighbouring piece sharing the longest edge length. `progress`, optional,
/// is called between its passes; returning false throws meshseg::Aborted.
void ConnectFaceSegments(
  const TriMeshTopology& topo, Index nlabels, std::vector<Index>& flab, const ProgressCallback& progress = {});

/// A (non-isolated) vertex whose label `vlab` appears on none of its faces
/// takes the label of the largest incident face area (ties: smaller label):
/// around face pieces ConnectFaceSegments moved, segments that got no face
/// by the majority, and faces a boundary refinement relabelled.
void MatchVertexLabels(const TriMeshTopology& topo, const std::vector<Index>& flab, std::vector<Index>& vlab);

} // namespace meshseg

#endif
