// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Segmentation.h
 * @brief Seed-guided vertex clustering of a triangle mesh with a concavity
 *        aware path cost (Jiao, Zhang, Wu 2015, section 4).
 *
 * Reference: X. Jiao, T. Zhang, Q. Wu, "Mesh segmentation guided by points",
 * Journal of Advanced Mechanical Design, Systems, and Manufacturing 9(4),
 * 2015, section 4 (equations 10-14) and section 5 (parameter ranges).
 *
 * Every vertex v joins the seed s_i of least path cost (eq. 10)
 *
 *     D(s_i, v) = sum over the edges (p, q) of a path from s_i to v of
 *                 w1(p,q) Dlen(p,q) + w2(p,q) Dangle(p,q) + w3 Corcurv(p,q)
 *
 * with the per-edge terms (our reading of the printed equations; each choice
 * is documented at the option that selects it and in Segmentation.cxx):
 *
 *  - Dlen (eq. 11). LengthTerm::Printed: (1 + |lbar_p - lbar_q|) ||n_p - n_q||,
 *    lbar = mean incident edge length, n = unit vertex normal, exactly as
 *    printed (it vanishes on flat regions and is not a length at all).
 *    LengthTerm::ScaledEdgeLength: (|pq| / s) (1 + ||n_p - n_q||), the
 *    "arc length" the text describes ("approximately identical to the
 *    geodesic distance") with the printed normal variation as a stretch
 *    factor; s = sqrt(area of the connected component), so the term is scale
 *    invariant and of the same order (O(1) across a part) as the angle term.
 *  - Dangle (eq. 12), printed as log(1 + arccos(theta) / pi), which is
 *    ill-defined (theta is called "the angle between n_p and n_q", and arccos
 *    of an angle is meaningless). We read it as log(1 + theta / pi) with
 *    theta = arccos(n_p . n_q) in [0, pi], so Dangle is in [0, log 2].
 *  - f_cur (eq. 13) = kmin(p)/kabs(p) - kmin(q)/kabs(q), kabs = |kmin|+|kmax|
 *    (a ratio in [-1, 1]; taken as 0 where kabs = 0).
 *  - Corcurv (eq. 14) = exp(|f_cur|) + 1 where S_p S_q < 0 (shape indices of
 *    opposite signs), else f_cur / (1 + f_cur). The printed second branch is
 *    negative for f_cur in (-1, 0), infinite at -1, and depends on the
 *    direction of the edge (f_cur(p,q) = -f_cur(q,p)). We use the magnitude:
 *    |f_cur| / (1 + |f_cur|), which equals the printed value whenever
 *    f_cur >= 0, is symmetric, and lies in [0, 2/3] (a path cost must be >= 0
 *    for shortest paths to make sense).
 *  - w1, w2: the "convex" pair when both vertices of the edge are convex
 *    (ConvexityTest decides), else the "concave" pair; w3 is one constant.
 *
 * Two readings of "the path" (PathMode):
 *  - ShortestPathThenCost (paper literal): for each seed, the Dijkstra
 *    shortest path tree by edge length; D(s_i, v) is summed along the tree
 *    path from s_i to v. Cost O(k (V + E) log V) for k seeds.
 *  - CostAsEdgeWeight: one multi-source Dijkstra with the per-edge cost as
 *    edge weight, i.e. D is the least cost over all paths. O((V + E) log V).
 *
 * Clustering (section 4, "vertex clustering"), in the order SegmentMesh
 * runs it:
 *  1. path costs: eqs. 10-14 for every edge (EdgeCost.h);
 *  2. assignment: each vertex takes the seed of least D (ties: smaller edge
 *     length distance, then smaller position in the seed list;
 *     SegmentAssignment.h);
 *  3. connectivity: each segment keeps the edge-connected piece that contains
 *     its seed; every other piece ("island") joins the neighbouring segment it
 *     shares the longest boundary with, smallest islands first
 *     (ConnectedSegments.h);
 *  4. face labels (SegmentationOptions::FaceRule) and face-level
 *     connectivity (FaceLabels.h): the fine segments;
 *  5. the merge order of the fine segments (SegmentHierarchy.h): first the
 *     segments under MinimumSegmentAreaFraction of their component's area,
 *     then, beyond the paper, neighbours by the concavity of their shared
 *     boundary (MergeConcavityThreshold, MergeNeckRatio, MergeBendRadius,
 *     MergeHollowConvexity); cut at the automatic count or at
 *     NumberOfSegments (CutSegmentation);
 *  6. beyond the paper, the boundaries of the cut refined
 *     (BoundaryRefinementRings, BoundaryRefinement.h; RefineSegmentation),
 *     then, at the automatic count, segments left under
 *     MinimumSegmentAreaFraction joined to a neighbour.
 * Face labels are face-connected per segment; a vertex takes a label of
 * one of its faces; labels are renumbered without gaps.
 *
 * Connected components: seeds only grow within their component, so every
 * component is segmented on its own. A component (with faces) that contains
 * no seed becomes one segment of its own (SegmentSeed -1). A vertex that
 * belongs to no face (an unreferenced point, common in scans) is in no
 * segment: its label is -1, and it does not count in NumberOfSegments.
 * Every segment has faces.
 *
 * Labels: 0..k-1 without gaps. Segments are numbered in the order of their
 * seeds in the input list; seedless segments follow, ordered by their
 * smallest vertex id. Everything is deterministic (ties broken by ids).
 */
#ifndef meshseg_Segmentation_h
#define meshseg_Segmentation_h

#include "meshseg/Curvature.h"
#include "meshseg/SegmentLabels.h"
#include "meshseg/SegmentMerge.h"
#include "meshseg/SegmentationOptions.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Result of SegmentMesh.
struct SegmentationResult
{
  std::vector<Index> VertexLabels; ///< #V, 0..k-1, no gaps; -1 for a vertex in no face
  std::vector<Index> FaceLabels;   ///< #F, 0..k-1
  /// #V, D(seed, v) of the assignment (before the clustering fixes);
  /// +infinity in seedless components.
  std::vector<double> Cost;
  Index NumberOfSegments = 0;
  /// Per segment, the seed vertex it grew from (-1 if none, e.g. a seedless
  /// component); for merged segments, the first seed in the list.
  std::vector<Index> SegmentSeed;

  /// @name The hierarchy (SegmentHierarchy.h)
  /// Any count of segments is a cut of it (CutSegmentation): the labels
  /// above are the union of the Fine labels joined by the first MergesUsed
  /// merges of Merges, renumbered, and then, with BoundaryRefinementRings
  /// > 0, their boundaries refined (RefineSegmentation).
  /// @{
  SegmentLabels Fine; ///< the fine segments, ids 0..n-1, with their seed index
  /// Per fine segment, the seed vertex it grew from (-1 if none).
  std::vector<Index> FineSegmentSeed;
  std::vector<SegmentMerge> Merges; ///< in order, until one per component
  Index AutomaticMerges = 0;        ///< merges of the automatic cut
  Index MergesUsed = 0;             ///< merges of this result's cut
  /// @}
};

/**
 * Cuts the hierarchy of `result` again, at `numberOfSegments` segments
 * (0: the automatic cut; see SegmentationOptions::NumberOfSegments): sets
 * VertexLabels, FaceLabels, NumberOfSegments, SegmentSeed and MergesUsed
 * from Fine and Merges, as SegmentMesh would with that count. `seeds` are
 * the seeds SegmentMesh was given. Linear in the mesh size: this is how a
 * change of the count alone is applied without segmenting again.
 */
void CutSegmentation(SegmentationResult& result, const std::vector<Index>& seeds, int numberOfSegments);

/**
 * Refines the boundaries of the labels of `result` (BoundaryRefinement.h)
 * within `rings` face rings (0: unchanged), as SegmentMesh does after the
 * cut with SegmentationOptions::BoundaryRefinementRings; then segments
 * left under `absorbBelow` of their component's area join a neighbour
 * (SegmentMesh passes MinimumSegmentAreaFraction for the automatic count,
 * 0 for an exact one). After a CutSegmentation, this gives SegmentMesh's
 * labels for that count.
 * @throws meshseg::Error when rings < 0.
 */
void RefineSegmentation(const TriMeshTopology& topo, const Points& V, SegmentationResult& result, int rings,
  double absorbBelow, const ProgressCallback& progress = {});

/**
 * The labels SegmentMesh gives with `options` (its NumberOfSegments,
 * BoundaryRefinementRings and MinimumSegmentAreaFraction), from the
 * hierarchy of a result already computed: CutSegmentation, then
 * RefineSegmentation, absorbing slivers for the automatic count only. How a
 * change of the count alone is applied without segmenting again.
 */
void RecutSegmentation(const TriMeshTopology& topo, const Points& V, SegmentationResult& result,
  const std::vector<Index>& seeds, const SegmentationOptions& options, const ProgressCallback& progress = {});

/**
 * Segments a mesh by growing one segment from each seed (see the file
 * documentation for the cost and the clustering).
 *
 * @param[in] topo       topology of (V, F).
 * @param[in] V          #V by 3 vertex positions (the ones topo was built from).
 * @param[in] curvature  ComputeCurvatures(topo, V): MinCurvature, MaxCurvature,
 *                       Absolute, Mean and ShapeIndex must have #V entries.
 * @param[in] seeds      seed vertex ids in [0, #V), at least one, no duplicates.
 * @param[in] options    see SegmentationOptions.
 * @param[in] progress   optional progress callback; returning false throws
 *                       meshseg::Aborted.
 * @return labels, costs and per-segment seeds.
 * @throws meshseg::Error on invalid input (sizes, seed ids, weights that are
 *         negative or not finite, an area fraction outside [0, 1)).
 */
SegmentationResult SegmentMesh(const TriMeshTopology& topo, const Points& V,
  const CurvatureResult& curvature, const std::vector<Index>& seeds,
  const SegmentationOptions& options = {}, const ProgressCallback& progress = {});

} // namespace meshseg

#endif
