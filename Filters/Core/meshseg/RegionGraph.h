// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RegionGraph.h
 * @brief Regions of a labelled mesh and their adjacency, for the clustering
 *        steps of the segmentation (Segmentation.h, steps 2-5): connected
 *        pieces of equal label (UnionFind.h), a region adjacency graph with
 *        boundary lengths and concavities, and the absorption of islands.
 */
#ifndef meshseg_RegionGraph_h
#define meshseg_RegionGraph_h

#include "meshseg/Types.h"
#include "meshseg/UnionFind.h"

#include <vector>

namespace meshseg
{

/// One mesh edge (or a sum of them) between regions A and B, A != B.
struct RegionBoundary
{
  Index A;
  Index B;
  double Length;
  double Concavity; ///< length times the concave bend (SegmentHierarchy.cxx)
  double Bend = 0.0; ///< length times the bend, concave or convex
  /// Concavity and Bend over the faces near the edge only (the neck test's
  /// smoothness, SegmentHierarchy.h: NeckBendRadius).
  double LocalConcavity = 0.0;
  double LocalBend = 0.0;
};

/**
 * Region adjacency graph. Regions are "pieces" (connected sets of equally
 * labelled vertices or faces); each root region keeps a list of links to
 * neighbouring root regions with the total boundary length and the
 * boundary's integrated concavity. Merging `from` into `into` keeps `into`
 * as the root. The number of regions is small (tens to a few thousand), so
 * the per-region lists are plain vectors.
 */
class RegionGraph
{
public:
  struct Link
  {
    Index To;
    double Length;
    double Concavity; ///< sum over boundary edges of length * concave turn
    double Bend;      ///< sum over boundary edges of length * bend, either way
    double LocalConcavity; ///< RegionBoundary::LocalConcavity, summed
    double LocalBend;      ///< RegionBoundary::LocalBend, summed
  };

  explicit RegionGraph(Index n);

  /// Adds the boundaries (per mesh edge; they are summed per pair of regions).
  void Build(std::vector<RegionBoundary>& boundaries);

  /// The root region that region x was merged into (x itself if none).
  Index Find(Index x);

  const std::vector<Link>& Neighbours(Index root) const { return this->Links[root]; }

  /// The neighbour sharing the longest boundary (ties: smaller id); -1 if none.
  Index LongestBoundaryNeighbour(Index root) const;

  /// Merges root `from` into root `into`.
  void Merge(Index from, Index into);

private:
  std::vector<std::vector<Link>> Links;
  std::vector<Index> Root;
};

/**
 * The smallest root region whose area is below its threshold and that has a
 * neighbour (ties: smaller id); -1 if none. The small-segment rule of the
 * merge hierarchy and of the absorption after the boundary refinement.
 */
Index SmallestRegionBelow(RegionGraph& graph, const std::vector<double>& area,
  const std::vector<double>& threshold);

/**
 * Connectivity clean-up: every region that is not a main one (isMain) is
 * merged, smallest area first (ties by region id), into the neighbour it
 * shares the longest boundary with, unless it has been merged into a main
 * region already. Regions without any neighbour are kept (a whole component).
 */
void AbsorbIslands(RegionGraph& graph, const std::vector<double>& area,
  const std::vector<char>& isMain);

} // namespace meshseg

#endif
