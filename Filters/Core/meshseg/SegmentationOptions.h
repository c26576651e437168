// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentationOptions.h
 * @brief The options of the segmentation (SegmentMesh, Segmentation.h) and
 *        of its steps: the path cost (EdgeCost.h), the assignment
 *        (SegmentAssignment.h), the merge hierarchy (SegmentHierarchy.h)
 *        and the boundary refinement (BoundaryRefinement.h).
 *
 * Each field states its meaning, range and default; how each default was
 * chosen, and what the alternatives measured on the Princeton Segmentation
 * Benchmark, is in Documentation/PaperMapping.md.
 */
#ifndef meshseg_SegmentationOptions_h
#define meshseg_SegmentationOptions_h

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
  /// bend of the vertex normals across it is convex or flat (EdgeCost.cxx
  /// says why vertex normals and not the two faces' normals); boundary and
  /// non-manifold edges count as convex.
  DihedralAngle
};

/// How a face gets its label from the labels of its three vertices.
enum class FaceLabelRule
{
  /// The label shared by at least two vertices; if all three differ, the
  /// label of the vertex with the least assignment cost (ties: smaller label).
  Majority
};

/// Options of SegmentMesh.
struct SegmentationOptions
{
  /// The path of eq. 10. Default CostAsEdgeWeight.
  PathMode Path = PathMode::CostAsEdgeWeight;
  /// The length term of eq. 10. Default ScaledEdgeLength.
  LengthTerm Length = LengthTerm::ScaledEdgeLength;
  /// Which edges take the convex weights. Default DihedralAngle.
  ConvexityTest Convexity = ConvexityTest::DihedralAngle;
  /**
   * w1 when the edge is convex. The paper gives 0.3 - 0.5 for convex edges
   * and 0.01 - 0.1 otherwise, which makes concave creases *cheaper* to cross
   * than convex regions; the opposite assignment measured much better, so
   * the defaults use the low end of the paper's "concave" range for convex
   * edges and the "convex" range for concave ones: concave bends cost 40
   * times more (as in the angular distance of Katz & Tal 2003, which the
   * angle term follows). Finite, >= 0. Default 0.01.
   */
  double ConvexLengthWeight = 0.01;
  /// w2 when the edge is convex. Finite, >= 0. Default 0.01.
  double ConvexAngleWeight = 0.01;
  /// w1 otherwise. Finite, >= 0. Default 0.4.
  double ConcaveLengthWeight = 0.4;
  /// w2 otherwise. Finite, >= 0. Default 0.4.
  double ConcaveAngleWeight = 0.4;
  /// w3, the weight of the curvature correction term (the paper's value).
  /// Finite, >= 0. Default 0.01.
  double CurvatureWeight = 0.01;
  /// Segments whose area is below this fraction of their connected
  /// component's area are merged into a neighbour (clustering step 3), first
  /// of all merges; 0 disables the step. In [0, 1). Default 0.005.
  double MinimumSegmentAreaFraction = 0.005;

  /// @name Beyond the paper (documented, switchable)
  /// @{
  /**
   * Concave crease barrier (CostAsEdgeWeight only): the cost of an edge with
   * a concave bend theta (see MergeConcavityThreshold) is multiplied by
   * 1 + ConcaveCreaseFactor * (1 - cos theta). It measured without effect
   * (the concave weights already make creases expensive) and is kept for
   * experiments. Finite, >= 0; 0 (default) disables it.
   */
  double ConcaveCreaseFactor = 0.0;
  /**
   * Merge neighbouring segments whose shared boundary is not concave (the
   * automatic cut of the merge order, SegmentHierarchy.h). The concavity of
   * a boundary is the length-weighted mean, over the mesh edges between the
   * two segments' faces, of the concave bend across the edge: the angle
   * between the area-weighted normals of either segment's faces around the
   * edge (and within MergeBendRadius of it), when the two sides fold
   * towards each other, else 0 (radians), less MergeConvexWeight times
   * the convex bend (at most the concave one). Repeatedly, the pair with the smallest concavity is
   * merged (the larger segment keeps its seed) until
   * the smallest reaches this threshold; pairs joined by a neck
   * (MergeNeckRatio) merge last. Finite, >= 0; 0 disables it (paper).
   * Default 0.08.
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
   * zags). Finite, >= 0; 0 disables the guard. Default 1.8.
   */
  double MergeNeckRatio = 1.8;
  /**
   * The reach of the bend across a boundary in the merging above, as a
   * fraction of the square root of the connected component's area: each
   * side's normal at a boundary edge is averaged over the side's faces
   * around the edge and those within this distance of its midpoint
   * (reached through faces of the side). With 0, the faces around the edge
   * only: that reach shrinks with the edges, so that a crease the fine
   * boundary passes one row of faces away bends less on a finer mesh of the
   * same shape, and real parts merge. Faces turned more than
   * BendReachMinCosine allows from the side's face at the edge are not
   * reached (SegmentHierarchy.h), so that the far side of a thin part does
   * not count. The default, about three of the benchmark models' median
   * edge lengths, reads a crease alike whether it is one row of large faces
   * or spread over several rows of small ones (remeshed and scanned
   * surfaces); with it, the roundness of a body reads as concavity at
   * some cuts, which MergeConvexWeight cancels (Documentation/Benchmark.md).
   * Finite, >= 0. Default 0.03.
   */
  double MergeBendRadius = 0.03;
  /**
   * How much of a boundary's convex bend offsets its concave bend in the
   * merge score: the score is (concave bend - MergeConvexWeight * the
   * smaller of the convex and the concave bend) averaged over the
   * boundary's length, so never below 0. A cut across a curved handle or a
   * body's bump is concave on one side and convex on the other, and no
   * part boundary; a junction concave all round keeps its whole score. The
   * offset is scaled down by the boundary's sharpness, its concavity next
   * to it (NeckBendRadius) over its concavity at the reach: a crease keeps
   * its whole score. 0: the concave bend alone. Finite, in [0, 1].
   * Default 1.
   */
  double MergeConvexWeight = 1.0;
  /**
   * A segment that does not stand out of the surface is no part. At the
   * automatic cut of the merging above, a segment whose net convex bend
   * (the sum over its inner mesh edges of length times dihedral angle,
   * convex edges counted positive and concave ones negative, a measure of
   * how much it curves outward that bumps and noise cancel out of) is at
   * most this times the square root of its area is hollow: the floor of a cup, the bottom
   * of a pocket, a dent. Each hollow segment, smallest first, joins the
   * neighbour across its least concave boundary before the cut is made,
   * however concave that boundary (then the merging goes on). For scale: a
   * tube as long as its radius bends 2.5 times the root of its area, a
   * spherical cap of half-angle 24 degrees 1.5 times. No effect when
   * MergeConcavityThreshold is 0 (no merging). Finite, >= 0; 0 disables
   * it. Default 1.5.
   */
  double MergeHollowConvexity = 1.5;
  /**
   * Boundary refinement (BoundaryRefinement.h): each boundary between two
   * segments moves to the minimum cut, by length and concave crease, of
   * the faces within this many face rings of it. 0 disables it (paper);
   * at most 100. Default 4.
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

  /// Threads of the boundary measurements and the refinement
  /// (ResolveThreadCount: 0 automatic, 1 none). The result does not
  /// depend on it.
  int NumberOfThreads = 0;

  /// The paper's method without any addition: PathMode::ShortestPathThenCost,
  /// LengthTerm::Printed, ConvexityTest::MeanCurvature, weights as printed
  /// (w1 = w2 = 0.4 on convex edges, 0.05 otherwise, w3 = 0.01), no
  /// boundary merging and no refinement; the small-segment merging of the
  /// clustering is kept.
  static SegmentationOptions PaperLiteral();
};

} // namespace meshseg

#endif
