// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/RegionMerging.h"

#include "meshseg/RegionGraph.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace meshseg
{

namespace
{

/// Step 3: the smallest segment below the area threshold joins its
/// neighbour of longest boundary, until none is below it.
void MergeSmallSegments(RegionGraph& graph, std::vector<double>& rootArea,
  const std::vector<double>& threshold)
{
  const Index n = static_cast<Index>(rootArea.size());
  for (;;)
  {
    Index smallest = -1;
    for (Index p = 0; p < n; ++p)
    {
      if (graph.Find(p) != p || graph.Neighbours(p).empty())
      {
        continue;
      }
      if (rootArea[p] < threshold[p] && (smallest < 0 || rootArea[p] < rootArea[smallest]))
      {
        smallest = p;
      }
    }
    if (smallest < 0)
    {
      return;
    }
    const Index into = graph.LongestBoundaryNeighbour(smallest);
    graph.Merge(smallest, into);
    rootArea[into] += rootArea[smallest];
    rootArea[smallest] = 0.0;
  }
}

/// Step 4 (beyond the paper): merges neighbours across boundaries that are
/// not concave, least concave first, the larger segment absorbing the
/// smaller; a boundary short against the smaller segment (a neck) is kept.
void MergeNonConcaveBoundaries(RegionGraph& graph, std::vector<double>& rootArea,
  double concavityThreshold, double neckRatio)
{
  const Index n = static_cast<Index>(rootArea.size());
  for (;;)
  {
    Index bestA = -1, bestB = -1;
    double bestValue = concavityThreshold;
    for (Index p = 0; p < n; ++p)
    {
      if (graph.Find(p) != p)
      {
        continue;
      }
      for (const RegionGraph::Link& l : graph.Neighbours(p))
      {
        if (l.To < p || l.Length <= 0.0)
        {
          continue;
        }
        if (l.Length < neckRatio * std::sqrt(std::min(rootArea[p], rootArea[l.To])))
        {
          continue;
        }
        const double value = l.Concavity / l.Length;
        if (value < bestValue)
        {
          bestValue = value;
          bestA = p;
          bestB = l.To;
        }
      }
    }
    if (bestA < 0)
    {
      return;
    }
    // The larger region absorbs the smaller (ties: the smaller id stays).
    if (rootArea[bestB] > rootArea[bestA])
    {
      std::swap(bestA, bestB);
    }
    graph.Merge(bestB, bestA);
    rootArea[bestA] += rootArea[bestB];
    rootArea[bestB] = 0.0;
  }
}

} // namespace

VertexSegments MergeRegions(const TriMeshTopology& topo, const SeedAssignment& assignment,
  const std::vector<double>& concaveTurn, const std::vector<Index>& seeds,
  const SegmentationOptions& options)
{
  const Index nv = topo.NumVertices();
  const Index ne = topo.NumEdges();
  const Index nseeds = static_cast<Index>(seeds.size());
  const std::vector<Index>& comp = topo.VertexComponents();
  std::vector<double> compArea(static_cast<size_t>(topo.NumComponents()), 0.0);
  for (Index v = 0; v < nv; ++v)
  {
    compArea[comp[v]] += topo.VertexAreas()[v];
  }

  // Step 2: pieces of equal label. label = seed index for seeded vertices,
  // nseeds + component id in seedless components (one segment each).
  std::vector<Index> label(static_cast<size_t>(nv));
  for (Index v = 0; v < nv; ++v)
  {
    label[v] = assignment.Seed[v] >= 0 ? assignment.Seed[v] : nseeds + comp[v];
  }
  std::vector<Index> piece;
  Index npieces = 0;
  {
    UnionFind uf(nv);
    for (Index e = 0; e < ne; ++e)
    {
      const Index a = topo.EdgeVertices(e)[0], b = topo.EdgeVertices(e)[1];
      if (label[a] == label[b])
      {
        uf.Unite(a, b);
      }
    }
    npieces = NumberPieces(uf, nv, piece);
  }
  std::vector<double> pieceArea(static_cast<size_t>(npieces), 0.0);
  std::vector<Index> pieceComp(static_cast<size_t>(npieces), -1);
  std::vector<char> pieceMain(static_cast<size_t>(npieces), 0);
  for (Index v = 0; v < nv; ++v)
  {
    pieceArea[piece[v]] += topo.VertexAreas()[v];
    pieceComp[piece[v]] = comp[v];
    if (label[v] >= nseeds)
    {
      pieceMain[piece[v]] = 1; // a seedless component is one piece
    }
  }
  for (Index i = 0; i < nseeds; ++i)
  {
    pieceMain[piece[seeds[i]]] = 1;
  }
  RegionGraph graph(npieces);
  {
    std::vector<RegionBoundary> boundaries;
    for (Index e = 0; e < ne; ++e)
    {
      const Index a = piece[topo.EdgeVertices(e)[0]], b = piece[topo.EdgeVertices(e)[1]];
      if (a != b)
      {
        const double length = topo.EdgeLength(e);
        boundaries.push_back({ a, b, length, length * concaveTurn[e] });
      }
    }
    graph.Build(boundaries);
  }
  AbsorbIslands(graph, pieceArea, pieceMain);
  std::vector<double> rootArea(static_cast<size_t>(npieces), 0.0);
  for (Index p = 0; p < npieces; ++p)
  {
    rootArea[graph.Find(p)] += pieceArea[p];
  }

  // Steps 3 and 4.
  if (options.MinimumSegmentAreaFraction > 0.0)
  {
    std::vector<double> threshold(static_cast<size_t>(npieces));
    for (Index p = 0; p < npieces; ++p)
    {
      threshold[p] = options.MinimumSegmentAreaFraction * compArea[pieceComp[p]];
    }
    MergeSmallSegments(graph, rootArea, threshold);
  }
  if (options.MergeConcavityThreshold > 0.0)
  {
    MergeNonConcaveBoundaries(
      graph, rootArea, options.MergeConcavityThreshold, options.MergeNeckRatio);
  }

  // Labels of the surviving regions. A region's seed: the seed of smallest
  // index among its main pieces (regions absorb seeds only in steps 3, 4).
  std::vector<Index> rootSeedIndex(static_cast<size_t>(npieces), -1);
  std::vector<Index> rootMinVertex(static_cast<size_t>(npieces), -1);
  for (Index i = 0; i < nseeds; ++i)
  {
    const Index r = graph.Find(piece[seeds[i]]);
    if (rootSeedIndex[r] < 0)
    {
      rootSeedIndex[r] = i;
    }
  }
  for (Index v = 0; v < nv; ++v)
  {
    const Index r = graph.Find(piece[v]);
    if (rootMinVertex[r] < 0)
    {
      rootMinVertex[r] = v;
    }
  }
  std::vector<Index> roots;
  for (Index p = 0; p < npieces; ++p)
  {
    if (graph.Find(p) == p)
    {
      roots.push_back(p);
    }
  }
  // Order: seeded regions by seed index, then seedless by smallest vertex id.
  std::sort(roots.begin(), roots.end(), [&](Index a, Index b) {
    const bool sa = rootSeedIndex[a] >= 0, sb = rootSeedIndex[b] >= 0;
    if (sa != sb)
    {
      return sa;
    }
    if (sa)
    {
      return rootSeedIndex[a] < rootSeedIndex[b];
    }
    return rootMinVertex[a] < rootMinVertex[b];
  });
  std::vector<Index> rootLabel(static_cast<size_t>(npieces), -1);
  VertexSegments out;
  for (size_t i = 0; i < roots.size(); ++i)
  {
    rootLabel[roots[i]] = static_cast<Index>(i);
    out.SeedIndex.push_back(rootSeedIndex[roots[i]]);
  }
  out.Labels.resize(static_cast<size_t>(nv));
  for (Index v = 0; v < nv; ++v)
  {
    out.Labels[v] = rootLabel[graph.Find(piece[v])];
  }
  return out;
}

} // namespace meshseg
