// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/ConnectedSegments.h"

#include "meshseg/RegionGraph.h"

#include <algorithm>
#include <utility>

namespace meshseg
{

VertexSegments ConnectSegments(
  const TriMeshTopology& topo, const SeedAssignment& assignment, const std::vector<Index>& seeds)
{
  const Index nv = topo.NumVertices();
  const Index ne = topo.NumEdges();
  const Index nseeds = static_cast<Index>(seeds.size());
  const std::vector<Index>& comp = topo.VertexComponents();

  // Pieces of equal label. label = seed index for seeded vertices,
  // nseeds + component id in seedless components (one segment each). A
  // vertex in no face is a piece of its own, but no segment: it gets -1.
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
  std::vector<char> pieceMain(static_cast<size_t>(npieces), 0);
  for (Index v = 0; v < nv; ++v)
  {
    pieceArea[piece[v]] += topo.VertexAreas()[v];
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
        boundaries.push_back({ a, b, length, 0.0 });
      }
    }
    graph.Build(boundaries);
  }
  AbsorbIslands(graph, pieceArea, pieceMain);
  // Labels of the surviving regions (each holds one seed's piece, or is a
  // seedless component).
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
  std::vector<char> isolated(static_cast<size_t>(npieces), 0);
  for (Index v = 0; v < nv; ++v)
  {
    if (topo.IsIsolated(v))
    {
      isolated[piece[v]] = 1; // a piece of one vertex, without edges
    }
  }
  std::vector<Index> roots;
  for (Index p = 0; p < npieces; ++p)
  {
    if (graph.Find(p) == p && !isolated[p])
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
    out.Labels[v] = rootLabel[graph.Find(piece[v])]; // -1 when isolated
  }
  return out;
}

} // namespace meshseg
