// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentHierarchy.h
 * @brief The merging of the segmentation (Segmentation.h, clustering steps
 *        3-4) as a hierarchy: the fine segments the seeds grow (an
 *        over-segmentation when SeedOptions::NumberOfSampleSeeds adds
 *        samples) and the order in which they merge, one pair at a time,
 *        until each connected component is one segment. Cutting the order
 *        after m merges gives the segmentation into (fine count - m)
 *        segments, each the union of its fine segments: the automatic cut
 *        stops at the first merge whose score reaches the threshold (once
 *        no hollow segment is left, step 3), an exact count of segments
 *        cuts where that many remain.
 *
 * The order (deterministic, ties by region id):
 *  1. small segments first: while some segment's area is below
 *     SegmentationOptions::MinimumSegmentAreaFraction of its component's
 *     area, the smallest one joins the neighbour it shares the longest
 *     boundary with (score -1);
 *  2. then the neighbouring pair of least score, the larger segment
 *     absorbing the smaller. The score is the concavity of their shared
 *     boundary, the mesh edges between faces of the two: the
 *     length-weighted mean over those edges of the concave bend across the
 *     edge (the angle between the two sides' normals around it, when they
 *     fold towards each other; radians; each side's normal averaged over
 *     its faces around the edge and within
 *     SegmentationOptions::MergeBendRadius of it, so that the bend of a
 *     crease does not depend on the mesh's resolution), less
 *     MergeConvexWeight times the mean convex bend, but never more than
 *     the concave bend (a cut concave on one side and convex on the other,
 *     across a curved handle or a bump, is no part boundary; a convex fold
 *     is none either, but no better reason to merge than a flat cut); plus NeckPenalty when the boundary
 *     is a neck, shorter than MergeNeckRatio times the square root of the
 *     smaller segment's area (a limb on a narrow junction stays a part even
 *     where the junction is hardly concave, and merges last), unless the
 *     surface is smooth and convex across it (no concave edge, or at most
 *     NeckConcaveShare of its bend concave there and at the reach; mean
 *     bend at most NeckSmoothBend; over the faces within NeckBendRadius:
 *     two patches of one round body are no parts);
 *     plus ContactPenalty when such a smooth boundary is a mere contact,
 *     shorter than ContactRatio times the square root of the smaller
 *     segment's area;
 *  3. at the automatic cut (the first pair whose score reaches
 *     MergeConcavityThreshold), hollow segments first
 *     (SegmentationOptions::MergeHollowConvexity: a segment whose net
 *     convex bend is too small to stand out, a cup's floor), smallest first, each
 *     into the neighbour across its least concave boundary (their score:
 *     that boundary's concavity, which may exceed the threshold); then
 *     step 2 goes on, and the automatic cut is at the first pair reaching
 *     the threshold when no hollow segment is left;
 *  4. past the automatic cut, the pair of least score times the square
 *     root of the smaller segment's share of its component's area: for
 *     fewer segments than the automatic count, small parts join their
 *     neighbours before large ones do. And a narrow boundary across which
 *     the surface widens on neither side (BoundaryWidening.h, below
 *     ThinPartWidening), a cut across a tentacle or a leg, is no neck
 *     there: the pieces of a thin part merge before the part joins the
 *     body.
 * Only segments that share a mesh edge between their faces are neighbours,
 * so every union of fine segments is face-connected.
 */
#ifndef meshseg_SegmentHierarchy_h
#define meshseg_SegmentHierarchy_h

#include "meshseg/SegmentLabels.h"
#include "meshseg/SegmentMerge.h"
#include "meshseg/SegmentationOptions.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Added to the score of a pair joined by a neck: above every concavity
/// (at most pi) and every MergeConcavityThreshold (at most 3.2 in the
/// filters), so that necks merge last and never in the automatic cut.
constexpr double NeckPenalty = 4.0;

/**
 * Past the automatic cut, a neck whose wider side widens less than this
 * (BoundaryWidening.h; a tube reads about 1, a body around a limb about 2)
 * is a cut across a thin part, and no neck. Without it, asked for the
 * humans' count, an octopus's tentacles, each curled and cut in pieces
 * whose cuts all read as necks, joined the body before their pieces joined
 * each other. Only past the automatic cut: there it orders merges that
 * are asked for, while in the automatic cut it would merge the rims and
 * temples of glasses, all tubes, into one piece.
 */
constexpr double ThinPartWidening = 1.1;

/**
 * A short boundary with no concave edge and a length-weighted mean bend of
 * at most this (radians, about 8.6 degrees) is no neck: without the
 * exception, the patches of a round body (a sphere with arms) met each
 * other on "necks" and the body stayed in pieces. A sharp convex rim (a
 * bearing's, a plier's) bends far more and stays a neck. (The
 * measurements of this and the two constants below are in
 * Documentation/PaperMapping.md.)
 */
constexpr double NeckSmoothBend = 0.15;

/**
 * The share of its bend that such a smooth boundary may have concave, both
 * next to it (as NeckSmoothBend) and at the merge score's reach: near the
 * junctions of a round body's limbs a few of its edges are concave, and
 * with none allowed, three patches of a sphere carrying six arms met on
 * "necks" and stayed apart. On flat faces the bends are rounding noise,
 * about half of it concave, and those boundaries stay necks.
 */
constexpr double NeckConcaveShare = 0.1;

/**
 * The reach of the neck test's bend (NeckSmoothBend), as a fraction of the
 * square root of the component's area: whether the surface is smooth across
 * a junction is a question about the faces next to it. At the merge score's
 * reach (MergeBendRadius), a thin curved part (a glasses' temple) bends
 * enough along its length that each cut across it read as a neck, and the
 * part stayed in pieces.
 */
constexpr double NeckBendRadius = 0.01;

/**
 * The bend at a boundary edge averages a side's faces within the reach only
 * where their normals are within this cosine (60 degrees) of the normal of
 * the side's face at the edge: past that, the walk would go round a thin
 * part (a handle, a temple, a finger) and average its far side in, and the
 * side's normal would say nothing about the surface at the boundary.
 */
constexpr double BendReachMinCosine = 0.5;

/**
 * On a mesh whose edges are shorter than half this fraction of a reach (the
 * merge score's, MergeBendRadius, or the neck test's, NeckBendRadius), a
 * boundary edge takes the bend at that reach measured at an edge of the
 * same two segments within this fraction of it (each side's faces are then
 * almost the same), so that the walk over the reach is done for a few
 * edges per boundary and not for each: on millions of faces it was most of
 * the segmentation's time. Coarser meshes measure every edge (at the neck
 * test's reach, every mesh of the benchmark does, its finest copies too).
 */
constexpr double BendSampleSpacing = 0.25;

/**
 * A boundary that is no neck (smooth and convex, see NeckSmoothBend) but
 * shorter than ContactRatio times the square root of the smaller segment's
 * area is a contact, a few edges where two segments touch, and its score
 * is its concavity plus ContactPenalty (radians): the bend of a few edges
 * says little, so a segment joins the neighbour it shares a boundary with
 * before one it only touches. Without it, a patch of a body that touched an
 * arm at two edges of no bend went to the arm, whose ids came first, and
 * stayed there as a strip of body down the arm.
 */
constexpr double ContactRatio = 0.3;
constexpr double ContactPenalty = 0.02;

/**
 * Builds the merge order of the fine segments `fine` (LabelFaces' result;
 * its labels are the fine segment ids).
 * @param topo         the mesh topology.
 * @param V            the vertex positions.
 * @param fine         the fine segments (vertex and face labels, seeds).
 * @param options      MinimumSegmentAreaFraction, MergeNeckRatio,
 *                     MergeBendRadius, MergeConvexWeight,
 *                     MergeHollowConvexity and MergeConcavityThreshold (the
 *                     automatic cut) are used.
 * @param progress     reported while the boundaries are measured (may be
 *                     empty; returning false aborts, throwing Aborted).
 * @return the merges in order; Into and From are fine segment ids (the
 *         representative of each side when they merge), and AutomaticMerges
 *         the length of the automatic cut.
 */
std::vector<SegmentMerge> BuildMergeOrder(const TriMeshTopology& topo, const Points& V,
  const SegmentLabels& fine, const SegmentationOptions& options, Index& automaticMerges,
  const ProgressCallback& progress = {});

/**
 * The segmentation after the first `merges` merges of `order`: the fine
 * labels joined and renumbered 0..k-1 (segments holding seeds in the order
 * of their first seed, then seedless ones by smallest vertex id), with the
 * seed index of each segment (its smallest fine seed index).
 */
SegmentLabels CutMergeOrder(
  const SegmentLabels& fine, const std::vector<SegmentMerge>& order, Index merges);

/**
 * The number of merges that leaves `segments` segments (clamped: never more
 * merges than the order holds, never fewer than none).
 */
Index MergesForSegments(Index fineSegments, const std::vector<SegmentMerge>& order, Index segments);

} // namespace meshseg

#endif
