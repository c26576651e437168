// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/DijkstraGeodesic.h"

#include "meshseg/ShortestPaths.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace meshseg
{

void ValidateGeodesicQuery(const std::vector<Index>& sources, Index numVertices, double maxDistance)
{
  if (sources.empty())
  {
    throw Error("geodesic distance: at least one source vertex is required");
  }
  for (size_t i = 0; i < sources.size(); ++i)
  {
    if (sources[i] < 0 || sources[i] >= numVertices)
    {
      throw Error("geodesic distance: source " + std::to_string(i) + " is vertex " +
        std::to_string(sources[i]) + ", outside the valid range [0, " + std::to_string(numVertices) +
        ")");
    }
  }
  if (std::isnan(maxDistance) || maxDistance < 0.0)
  {
    throw Error("geodesic distance: the maximum distance must be >= 0 (got " +
      std::to_string(maxDistance) + ")");
  }
}

DijkstraGeodesicSolver::DijkstraGeodesicSolver(const TriMeshTopology& topology, const Points& V)
{
  if (V.rows() != topology.NumVertices())
  {
    throw Error("DijkstraGeodesicSolver: the points do not match the topology");
  }
  Offsets = topology.OneRingOffsets();
  Neighbors = topology.OneRingVertices();
  Weights.resize(Neighbors.size());
  for (Index v = 0; v < topology.NumVertices(); ++v)
  {
    const IndexRange edges = topology.OneRingEdges(v);
    for (Index i = 0; i < edges.size(); ++i)
    {
      Weights[static_cast<size_t>(Offsets[v] + i)] = topology.EdgeLength(edges[i]);
    }
  }
}

void DijkstraGeodesicSolver::Compute(const std::vector<Index>& sources, std::vector<double>& distance,
  std::vector<Index>* nearestSource, double maxDistance, const ProgressCallback& progress) const
{
  const Index nv = NumVertices();
  ValidateGeodesicQuery(sources, nv, maxDistance);
  ReportProgress(progress, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  ShortestPathSearch search(nv, ShortestPathSearch::Labels);
  for (size_t i = 0; i < sources.size(); ++i)
  {
    search.AddSource(sources[i], static_cast<Index>(i)); // a repeated source keeps its first index
  }
  Index settled = 0;
  search.Run(
    ArcGraph::FromArrays(Offsets, Neighbors), [this](Index, Index arc) { return Weights[arc]; },
    [&](Index, const PathCost& cost) {
      if (cost.Primary > maxDistance)
      {
        return false;
      }
      if ((++settled & 4095) == 0)
      {
        ReportProgress(progress, static_cast<double>(settled) / nv);
      }
      return true;
    },
    ShortestPathTies::SmallerLabel);
  distance = search.Costs();
  std::vector<Index> label = search.SourceLabels();
  for (Index v = 0; v < nv; ++v)
  {
    if (!(distance[v] <= maxDistance))
    {
      distance[v] = inf;
      label[v] = -1;
    }
  }
  if (nearestSource)
  {
    *nearestSource = std::move(label);
  }
  ReportProgress(progress, 1.0);
}

} // namespace meshseg
