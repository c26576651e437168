// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DisjointSets.h
 * @brief Union-find over the indices 0..n-1, the root of each set its
 *        smallest index (so numbering sets by their roots in increasing
 *        order numbers them by their smallest member): the connected
 *        components of the topology and of the heat method's systems, the
 *        clusters of the coarse proxy.
 */
#ifndef meshseg_DisjointSets_h
#define meshseg_DisjointSets_h

#include "meshseg/Types.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace meshseg
{

class DisjointSets
{
public:
  /// n singletons.
  explicit DisjointSets(Index n)
    : Parent(static_cast<std::size_t>(n))
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  /// The root of x's set (path halving).
  Index Find(Index x)
  {
    while (this->Parent[x] != x)
    {
      this->Parent[x] = this->Parent[this->Parent[x]];
      x = this->Parent[x];
    }
    return x;
  }
  /// Joins the sets of a and b; the smaller root stays the root.
  void Join(Index a, Index b)
  {
    const Index ra = this->Find(a), rb = this->Find(b);
    if (ra != rb)
    {
      this->Parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }

private:
  std::vector<Index> Parent;
};

} // namespace meshseg

#endif
