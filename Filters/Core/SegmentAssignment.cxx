// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/SegmentAssignment.h"

#include "meshseg/ShortestPaths.h"

#include <algorithm>
#include <limits>

namespace meshseg
{

namespace
{

/// One multi-source search with the cost of eq. 10 as the arc weight.
SeedAssignment LeastCostPaths(const TriMeshTopology& topo, const std::vector<double>& edgeCost,
  const std::vector<Index>& seeds, const ProgressCallback& progress)
{
  const Index nv = topo.NumVertices();
  const std::vector<Index>& ringEdges = topo.OneRingEdgeIds();
  ShortestPathSearch search(nv, ShortestPathSearch::Secondary | ShortestPathSearch::Labels);
  for (Index i = 0; i < static_cast<Index>(seeds.size()); ++i)
  {
    search.AddSource(seeds[i], i);
  }
  const Index progressStride = std::max<Index>(1, nv / 50);
  Index settled = 0;
  search.Run(
    ArcGraph::OneRings(topo),
    [&](Index, Index arc) {
      const Index e = ringEdges[arc];
      return PathCost(edgeCost[e], topo.EdgeLength(e));
    },
    [&](Index, const PathCost&) {
      if (++settled % progressStride == 0)
      {
        ReportProgress(progress, 0.8 * settled / nv);
      }
      return true;
    });
  return { search.ReleaseCosts(), search.ReleaseSourceLabels() };
}

/// The paper's reading: per seed, D along the shortest path tree by length.
SeedAssignment CostAlongShortestPaths(const TriMeshTopology& topo,
  const std::vector<double>& edgeCost, const std::vector<Index>& seeds,
  const ProgressCallback& progress)
{
  const Index nv = topo.NumVertices();
  const std::vector<Index>& ringEdges = topo.OneRingEdgeIds();
  const double inf = std::numeric_limits<double>::infinity();
  SeedAssignment out;
  out.Cost.assign(static_cast<size_t>(nv), inf);
  out.Seed.assign(static_cast<size_t>(nv), -1);
  std::vector<double> bestLength(static_cast<size_t>(nv), inf);
  std::vector<double> cost(static_cast<size_t>(nv), inf);
  std::vector<Index> settledOrder;
  settledOrder.reserve(static_cast<size_t>(nv));
  ShortestPathSearch search(nv, ShortestPathSearch::Parents);
  const ArcGraph graph = ArcGraph::OneRings(topo);
  const Index nseeds = static_cast<Index>(seeds.size());
  for (Index i = 0; i < nseeds; ++i)
  {
    settledOrder.clear();
    search.AddSource(seeds[i]);
    search.Run(
      graph, [&](Index, Index arc) { return topo.EdgeLength(ringEdges[arc]); },
      [&](Index u, const PathCost&) {
        // Parents are settled first: D of u extends D of its parent.
        const Index parent = search.ParentVertices()[u];
        cost[u] = parent < 0 ? 0.0 : cost[parent] + edgeCost[ringEdges[search.ParentArcs()[u]]];
        settledOrder.push_back(u);
        return true;
      });
    const std::vector<double>& length = search.Costs();
    for (Index u : settledOrder)
    {
      // Keep the least cost; ties: shorter path, then earlier seed.
      if (cost[u] < out.Cost[u] || (cost[u] == out.Cost[u] && length[u] < bestLength[u]))
      {
        out.Cost[u] = cost[u];
        bestLength[u] = length[u];
        out.Seed[u] = i;
      }
      cost[u] = inf;
    }
    search.Reset();
    ReportProgress(progress, 0.8 * (i + 1) / nseeds);
  }
  return out;
}

} // namespace

SeedAssignment AssignToSeeds(const TriMeshTopology& topo, const std::vector<double>& edgeCost,
  const std::vector<Index>& seeds, PathMode path, const ProgressCallback& progress)
{
  return path == PathMode::CostAsEdgeWeight ? LeastCostPaths(topo, edgeCost, seeds, progress)
                                            : CostAlongShortestPaths(topo, edgeCost, seeds, progress);
}

} // namespace meshseg
