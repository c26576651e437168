// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file UnionFind.h
 * @brief Union-find over the indices 0..n-1, the root of each set its
 *        smallest index, and the numbering of its sets in the order of their
 *        smallest member: the connected components of the topology and of
 *        the heat method's systems, the coarse proxy's clusters, and the
 *        connected pieces of the segmentation's labels.
 */
#ifndef meshseg_UnionFind_h
#define meshseg_UnionFind_h

#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Union-find with path halving; the root of a union is the smaller root.
class UnionFind
{
public:
  explicit UnionFind(Index n);
  Index Find(Index x);
  /// Joins the sets of a and b; the root is the smaller of the two roots.
  void Unite(Index a, Index b);

private:
  std::vector<Index> Parent;
};

/**
 * Numbers the sets of `uf` over elements 0..n-1 in the order of their
 * smallest element: piece[i] is the number of i's set.
 * @return the number of pieces.
 */
Index NumberPieces(UnionFind& uf, Index n, std::vector<Index>& piece);

} // namespace meshseg

#endif
