// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BoundaryRefinement.h
 * @brief Beyond the paper: moves each boundary between two segments onto the
 *        cheapest cut near it, a concave crease where there is one.
 *
 * The segments' boundaries follow the fine segments' edges (the seeds'
 * regions of least path cost), which run near creases but zig-zag along
 * vertex rows. For every pair of neighbouring segments A, B, the faces of A
 * and B within `rings` face rings of their shared boundary form a band;
 * the band's faces next to A's (B's) faces outside it stay in A (B), and
 * the others are labelled by a minimum cut of the band's dual graph (the
 * fuzzy-region cut of Katz and Tal, "Hierarchical mesh decomposition using
 * fuzzy clustering and cuts", SIGGRAPH 2003). Crossing mesh edge e costs
 *
 *     length(e) / (1 + d(e) / mean d),   d(e) = eta (1 - cos theta_e),
 *
 * with theta_e the dihedral angle between the normals of e's two faces,
 * eta = 1 on concave edges and ConvexEta on convex ones, the mean over the
 * band's edges: the cut is short and runs along concave creases. A pair
 * whose band holds all of A or all of B is left as it is. Afterwards every
 * segment keeps its largest face-connected piece (ConnectFaceSegments) and
 * the vertex labels follow the faces (MatchVertexLabels).
 *
 * A refinement can squeeze a segment between two moved boundaries into a
 * sliver; AbsorbSmallSegments merges such segments away (the automatic
 * count does, an exact count keeps them).
 */
#ifndef meshseg_BoundaryRefinement_h
#define meshseg_BoundaryRefinement_h

#include "meshseg/SegmentLabels.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

namespace meshseg
{

/// The weight of the bend of a convex edge against a concave one in the
/// cut's cost (Katz and Tal use a small weight for convex angles).
constexpr double ConvexEta = 0.2;

/**
 * Refines the boundaries of `labels` in place (see the file comment).
 * @param topo    the mesh topology.
 * @param V       the vertex positions.
 * @param labels  the segmentation; its number of segments is unchanged.
 * @param rings   the band's half-width in face rings (>= 1; 0 leaves the
 *                labels as they are).
 * @param progress  optional; after each pair of neighbouring segments;
 *                returning false throws meshseg::Aborted.
 */
void RefineBoundaries(
  const TriMeshTopology& topo, const Points& V, SegmentLabels& labels, int rings, const ProgressCallback& progress = {});

/**
 * Segments whose area is below `fraction` of their connected component's
 * area join, smallest first, the neighbour they share the longest boundary
 * with; the labels are renumbered without gaps, keeping their order, and
 * SeedIndex keeps the entries of the segments that remain. For the slivers
 * a refinement can leave where two boundaries close in on a segment (a
 * short neck between a head and a body). 0 leaves the labels as they are.
 * @return the number of segments removed.
 */
Index AbsorbSmallSegments(
  const TriMeshTopology& topo, SegmentLabels& labels, double fraction, const ProgressCallback& progress = {});

} // namespace meshseg

#endif
