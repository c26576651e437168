// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MaxFlow.h
 * @brief Minimum s-t cut of a small undirected graph by maximum flow
 *        (Dinic's blocking flows), for the boundary refinement.
 */
#ifndef meshseg_MaxFlow_h
#define meshseg_MaxFlow_h

#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/**
 * A graph of `n` nodes with undirected edges of non-negative capacity, a
 * source and a sink; MinCut() gives the source side of a minimum cut.
 * Capacities may be +infinity (an edge the cut may not cross).
 */
class MaxFlowGraph
{
public:
  explicit MaxFlowGraph(Index n);

  /// An undirected edge a - b of capacity c (both directions).
  void AddEdge(Index a, Index b, double capacity);

  /**
   * Runs the maximum flow from `source` to `sink`.
   * @return per node, true on the source side of a minimum cut: the nodes
   *         the source still reaches through edges with capacity left, so
   *         the source side is connected through the graph's edges.
   */
  std::vector<char> MinCut(Index source, Index sink);

  /// The value of the last MinCut's flow (its cut's capacity).
  double FlowValue() const { return this->Flow; }

private:
  struct Arc
  {
    Index To;
    double Residual;
  };
  bool Levels(Index source, Index sink);
  double Push(Index v, Index sink, double limit);

  std::vector<Arc> Arcs; ///< arc 2i and 2i + 1 are the two directions of edge i
  std::vector<std::vector<Index>> Out;
  std::vector<Index> Level;
  std::vector<size_t> Next;
  double Flow = 0.0;
};

} // namespace meshseg

#endif
