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
 * Clustering (section 4, "vertex clustering"), always in this order:
 *  1. assignment: each vertex takes the seed of least D (ties: smaller edge
 *     length distance, then smaller position in the seed list);
 *  2. connectivity: each segment keeps the edge-connected piece that contains
 *     its seed; every other piece ("island") joins the neighbouring segment it
 *     shares the longest boundary with (boundary length = sum of the lengths
 *     of the mesh edges joining the two pieces), smallest islands first;
 *  3. small segments: while some segment has an area below
 *     MinimumSegmentAreaFraction times the area of its connected component, the
 *     smallest one is merged into the neighbour it shares the longest boundary
 *     with (area = sum of barycentric vertex areas);
 *  4. optional step beyond the paper (SegmentationOptions::
 *     MergeConcavityThreshold, MergeNeckRatio; documented and switchable):
 *     merging neighbours whose shared boundary is not concave;
 *  5. face labels (see SegmentationOptions::FaceRule), then face-level
 *     connectivity (each segment keeps its face piece of largest area; any
 *     other face piece joins the neighbouring face segment with the longest
 *     shared edge length); a vertex whose label then appears on none of its
 *     faces takes the label of the largest incident face area, and labels
 *     are renumbered without gaps. Face labels are always face-connected per
 *     segment; vertex labels are edge-connected except, in rare cases, around
 *     the vertices relabelled in this last step.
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
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// How the path of eq. 10 is chosen.
enum class PathMode
{
  /// Paper literal: Dijkstra by edge length from each seed, then D is
  /// measured along that shortest path.
  ShortestPathThenCost,
  /// Dijkstra with the per-edge cost of D as edge weight (least-cost path).
  CostAsEdgeWeight
};

/// Which length term Dlen is used in eq. 10.
enum class LengthTerm
{
  /// Eq. 11 as printed: (1 + |lbar_p - lbar_q|) * ||n_p - n_q||.
  Printed,
  /// (|pq| / sqrt(component area)) * (1 + ||n_p - n_q||): a true, scale
  /// invariant arc length stretched by the normal variation.
  ScaledEdgeLength
};

/// How "both vertices of the edge are convex" is decided for w1/w2.
enum class ConvexityTest
{
  /// A vertex is convex when its mean curvature is >= 0 (outward normals).
  MeanCurvature,
  /// A vertex is convex when its shape index is >= 0.
  ShapeIndex,
  /// Per edge rather than per vertex: the edge counts as convex when the
  /// dihedral angle between its two faces is convex or flat (boundary and
  /// non-manifold edges count as convex).
  DihedralAngle
};

/// How a face gets its label from the labels of its three vertices.
enum class FaceLabelRule
{
  /// The label shared by at least two vertices; if all three differ, the
  /// label of the vertex with the least assignment cost (ties: smaller label).
  Majority
};

/**
 * Options of SegmentMesh. The defaults were chosen by measuring the mean
 * 1 - Rand index (face pairs, mean over each model's human segmentations,
 * then over models) on the 38-mesh PSB subset with the seeds of
 * meshseg::SelectSeeds at its defaults (SeedOptions::MaximumNumberOfSeeds 10,
 * RadiusFactor 0.1; Benchmarks/EvaluatePSB.cxx); the figure quoted at a
 * default is the score of the full default set with only that field changed
 * (default set: 0.178). PaperLiteral() gives the paper's method without the
 * additions (0.284). The figures depend on the seeds: with an earlier seed
 * default (20 seeds, RadiusFactor 0.15) the default set scored 0.177 and the
 * same choices were the best ones. Caveat: the defaults were tuned on the
 * very 38 meshes they are scored on. The same comparison on all 114 models
 * of the data folder (default set 0.194) is in Documentation/PaperMapping.md.
 */
struct SegmentationOptions
{
  /// Default CostAsEdgeWeight (0.178; ShortestPathThenCost: 0.226).
  PathMode Path = PathMode::CostAsEdgeWeight;
  /// Default ScaledEdgeLength (0.178; Printed: 0.215).
  LengthTerm Length = LengthTerm::ScaledEdgeLength;
  /// Default DihedralAngle (0.178; MeanCurvature: 0.200, ShapeIndex:
  /// 0.200 -- the sign of the shape index is the sign of the mean curvature,
  /// so the two vertex tests differ only at planar points).
  ConvexityTest Convexity = ConvexityTest::DihedralAngle;
  /**
   * w1 when the edge is convex. The paper gives 0.3 - 0.5 for convex edges
   * and 0.01 - 0.1 otherwise, which makes concave creases *cheaper* to cross
   * than convex regions; measured, the opposite assignment is much better
   * (convex 0.4 / concave 0.05 as printed: 0.463 instead of 0.178), so
   * the defaults use the low end of the paper's "concave" range for convex
   * edges and the "convex" range for concave ones, i.e. concave bends cost
   * 40 times more (as in the angular distance of Katz & Tal 2003, which the
   * angle term follows). Default 0.01.
   */
  double ConvexLengthWeight = 0.01;
  /// w2 when the edge is convex. Default 0.01 (see ConvexLengthWeight).
  double ConvexAngleWeight = 0.01;
  /// w1 otherwise. Default 0.4 (see ConvexLengthWeight).
  double ConcaveLengthWeight = 0.4;
  /// w2 otherwise. Default 0.4.
  double ConcaveAngleWeight = 0.4;
  /// w3, the weight of the curvature correction term (paper: 0.01; 0 scores
  /// 0.214). Default 0.01.
  double CurvatureWeight = 0.01;
  /// Segments whose area is below this fraction of their connected
  /// component's area are merged into a neighbour (clustering step 3), first
  /// of all merges; 0 disables the step. Must be in [0, 1). Default 0.005
  /// (no crumbs; 0 and 0.01 measure within 0.005 of it, see
  /// Documentation/PaperMapping.md).
  double MinimumSegmentAreaFraction = 0.005;

  /// @name Beyond the paper (documented, switchable)
  /// @{
  /**
   * Concave crease barrier (CostAsEdgeWeight only): the cost of an edge with
   * a concave bend theta (see MergeConcavityThreshold) is multiplied by
   * 1 + ConcaveCreaseFactor * (1 - cos theta). 0 disables it (default).
   * Measured without effect (factor 20: 0.1785 vs 0.1784 for the default
   * set): the per-edge bends are small, and the concave weights already make
   * creases expensive. Kept for experiments.
   */
  double ConcaveCreaseFactor = 0.0;
  /**
   * Merge neighbouring segments whose shared boundary is not concave (the
   * automatic cut of the merge order, SegmentHierarchy.h). The concavity of
   * a boundary is the length-weighted mean, over the mesh edges between the
   * two segments' faces, of the concave bend across the edge: the angle
   * between the area-weighted normals of either segment's faces around the
   * edge (and within MergeBendRadius of it), when the two sides fold
   * towards each other, else 0 (radians).
   * Repeatedly, the pair with the smallest concavity is merged (the larger
   * segment keeps its seed) until the smallest reaches this threshold;
   * pairs joined by a neck (MergeNeckRatio) merge last. 0 disables it
   * (paper). Default 0.08, measured with the sample seeds of
   * SeedOptions::NumberOfSampleSeeds (see Documentation/PaperMapping.md).
   */
  double MergeConcavityThreshold = 0.08;
  /**
   * Neck guard of the merging above: a pair whose boundary is shorter than
   * MergeNeckRatio * sqrt(area of the smaller segment) merges after every
   * other pair, so that a part attached through a short boundary (an arm, a
   * fin, a leg) stays a part even when its junction is hardly concave. The
   * boundary length is the summed length of the mesh edges between the two
   * segments' faces; a hemisphere (cut 2 pi r, area 2 pi r^2) is at a ratio
   * of 2.5, a finger of length 3 r at about 1.4 (more where the cut zig-
   * zags). 0 disables the guard. Default 1.8 (see
   * Documentation/PaperMapping.md).
   */
  double MergeNeckRatio = 1.8;
  /**
   * The reach of the bend across a boundary in the merging above, as a
   * fraction of the square root of the connected component's area: each
   * side's normal at a boundary edge is averaged over the side's faces
   * around the edge and those within this distance of its midpoint
   * (reached through faces of the side). 0: the faces around the edge only,
   * whose reach shrinks with the edges, so that a crease that the fine
   * boundary passes one row of faces away bends less on a finer mesh of the
   * same shape, and real parts merge (the 114 benchmark models split 1-to-4
   * twice: 1 - RI 0.212 against 0.117 at their own resolution). Default
   * 0.01, about the benchmark models' median edge length (0.012 of the
   * square root of their area), so that it acts little there: 1 - RI 0.118
   * against 0.117 with 0 on the 114 models (Cup +0.023, Armadillo +0.013,
   * Mech -0.022), and 0.151 against 0.212 on their 16-times-finer copies;
   * 0.008 0.119 / 0.153, 0.015 0.126 / 0.142 (MeshSegEvaluatePSB
   * --subdivide 2, see Documentation/PaperMapping.md). Must be >= 0.
   */
  double MergeBendRadius = 0.01;
  /**
   * Beyond the paper: a segment that does not stand out of the surface is
   * no part. At the automatic cut of the merging above, a segment whose
   * convex bend (the sum over its inner mesh edges that are convex of
   * length times dihedral angle, a measure of how much it curves outward)
   * is at most this times the square root of its area is hollow: the floor
   * of a cup, the bottom of a pocket, a dent. Each hollow segment, smallest
   * first, joins the neighbour across its least concave boundary before the
   * cut is made, however concave that boundary (then the merging goes on).
   * For scale: a tube as long as its radius bends 2.5 times the root of its
   * area, a spherical cap of half-angle 24 degrees 1.5 times. Default 1.5:
   * on the 114 benchmark models 1 - RI 0.111 against 0.116 with 0 (off;
   * Cup 0.114 -> 0.066, Chair -0.012, Table -0.009, Glasses -0.009; Mech
   * +0.004, Bird +0.003), cut discrepancy 0.285 against 0.377; 0.5 0.113,
   * 1 0.113, 2 and 3 0.111 (MeshSegEvaluatePSB, key hollow=). The
   * bundled cup comes out as body and handle (its floor was a segment).
   * No effect when MergeConcavityThreshold is 0 (no merging). Must be >= 0.
   */
  double MergeHollowConvexity = 1.5;
  /**
   * Boundary refinement (BoundaryRefinement.h): each boundary between two
   * segments moves to the minimum cut, by length and concave crease, of
   * the faces within this many face rings of it. 0 disables it (paper);
   * at most 100. Default 4: on the 114 benchmark models 1 - RI 0.118
   * against 0.124 without (0.117 against 0.122 at the humans' counts),
   * every category as good or better; 2 rings 0.120, 6 rings 0.118
   * (MeshSegEvaluatePSB, see Documentation/PaperMapping.md).
   */
  int BoundaryRefinementRings = 4;
  /// @}

  FaceLabelRule FaceRule = FaceLabelRule::Majority;

  /**
   * The number of segments: 0 (default) the automatic cut of the merge
   * order (SegmentHierarchy.h), K > 0 exactly max(K, number of connected
   * components) segments, as long as there are that many fine segments
   * (the seeds' segments before merging). Must be >= 0.
   */
  int NumberOfSegments = 0;

  /// The paper's method without any addition: PathMode::ShortestPathThenCost,
  /// LengthTerm::Printed, ConvexityTest::MeanCurvature, weights as printed
  /// (w1 = w2 = 0.4 on convex edges, 0.05 otherwise, w3 = 0.01), no
  /// boundary merging; the small-segment merging of the clustering is kept.
  static SegmentationOptions PaperLiteral();
};

/// One merge of the hierarchy (SegmentHierarchy.h): fine segment From
/// joins fine segment Into (each the representative of its side).
struct SegmentMerge
{
  Index Into = -1;
  Index From = -1;
  /// -1 for a small segment; else the concavity of the shared boundary
  /// (radians), plus NeckPenalty for a neck or ContactPenalty for a
  /// contact (SegmentHierarchy.h).
  double Score = 0.0;
};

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
void RefineSegmentation(
  const TriMeshTopology& topo, const Points& V, SegmentationResult& result, int rings, double absorbBelow);

/**
 * The labels SegmentMesh gives with `options` (its NumberOfSegments,
 * BoundaryRefinementRings and MinimumSegmentAreaFraction), from the
 * hierarchy of a result already computed: CutSegmentation, then
 * RefineSegmentation, absorbing slivers for the automatic count only. How a
 * change of the count alone is applied without segmenting again.
 */
void RecutSegmentation(const TriMeshTopology& topo, const Points& V, SegmentationResult& result,
  const std::vector<Index>& seeds, const SegmentationOptions& options);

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
