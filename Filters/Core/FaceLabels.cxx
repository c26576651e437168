// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/FaceLabels.h"

#include "meshseg/RegionGraph.h"

#include <utility>

namespace meshseg
{

namespace
{

/// Majority of the three vertex labels; when all three differ, the label of
/// the vertex with the least assignment cost (ties: smaller label).
std::vector<Index> MajorityLabels(
  const TriMeshTopology& topo, const std::vector<Index>& vlab, const std::vector<double>& cost)
{
  const Index nf = topo.NumFaces();
  std::vector<Index> flab(static_cast<size_t>(nf));
  const Triangles& Fo = topo.OrientedFaces();
  for (Index f = 0; f < nf; ++f)
  {
    const Index a = Fo(f, 0), b = Fo(f, 1), c = Fo(f, 2);
    const Index la = vlab[a], lb = vlab[b], lc = vlab[c];
    if (la == lb || la == lc)
    {
      flab[f] = la;
    }
    else if (lb == lc)
    {
      flab[f] = lb;
    }
    else
    {
      Index best = a;
      for (Index x : { b, c })
      {
        if (cost[x] < cost[best] || (cost[x] == cost[best] && vlab[x] < vlab[best]))
        {
          best = x;
        }
      }
      flab[f] = vlab[best];
    }
  }
  return flab;
}

} // namespace

std::vector<RegionBoundary> LabelBoundaries(const TriMeshTopology& topo, const std::vector<Index>& flab)
{
  std::vector<RegionBoundary> boundaries;
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    const IndexRange ef = topo.EdgeFaces(e);
    for (Index k = 1; k < ef.size(); ++k)
    {
      const Index a = flab[ef[0]], b = flab[ef[k]];
      if (a != b)
      {
        boundaries.push_back({ a, b, topo.EdgeLength(e), 0.0 });
      }
    }
  }
  return boundaries;
}

void ConnectFaceSegments(
  const TriMeshTopology& topo, Index nlabels, std::vector<Index>& flab, const ProgressCallback& progress)
{
  const Index nf = topo.NumFaces();
  const Index ne = topo.NumEdges();
  if (nf == 0)
  {
    return;
  }
  UnionFind uf(nf);
  for (Index e = 0; e < ne; ++e)
  {
    const IndexRange ef = topo.EdgeFaces(e);
    for (Index k = 1; k < ef.size(); ++k)
    {
      if (flab[ef[0]] == flab[ef[k]])
      {
        uf.Unite(ef[0], ef[k]);
      }
    }
  }
  ReportProgress(progress, 0.4);
  std::vector<Index> fpiece;
  const Index nfp = NumberPieces(uf, nf, fpiece);
  ReportProgress(progress, 0.7);
  std::vector<double> fpArea(static_cast<size_t>(nfp), 0.0);
  std::vector<Index> fpLabel(static_cast<size_t>(nfp), -1);
  for (Index f = 0; f < nf; ++f)
  {
    fpArea[fpiece[f]] += topo.FaceAreas()[f];
    fpLabel[fpiece[f]] = flab[f];
  }
  std::vector<Index> bestPiece(static_cast<size_t>(nlabels), -1);
  for (Index p = 0; p < nfp; ++p)
  {
    Index& b = bestPiece[fpLabel[p]];
    if (b < 0 || fpArea[p] > fpArea[b])
    {
      b = p;
    }
  }
  std::vector<char> fpMain(static_cast<size_t>(nfp), 0);
  bool anyStray = false;
  for (Index p = 0; p < nfp; ++p)
  {
    fpMain[p] = bestPiece[fpLabel[p]] == p;
    anyStray = anyStray || !fpMain[p];
  }
  if (!anyStray)
  {
    return;
  }
  RegionGraph graph(nfp);
  std::vector<RegionBoundary> boundaries = LabelBoundaries(topo, fpiece);
  graph.Build(boundaries);
  AbsorbIslands(graph, fpArea, fpMain);
  for (Index f = 0; f < nf; ++f)
  {
    flab[f] = fpLabel[graph.Find(fpiece[f])];
  }
}

LabelAreas AreasOfLabels(const TriMeshTopology& topo, const std::vector<Index>& flab, Index n)
{
  const std::vector<double> componentArea = ComponentAreas(topo);
  LabelAreas out;
  out.Area.assign(static_cast<std::size_t>(n), 0.0);
  out.ComponentArea.assign(static_cast<std::size_t>(n), 0.0);
  for (Index f = 0; f < topo.NumFaces(); ++f)
  {
    out.Area[flab[f]] += topo.FaceAreas()[f];
    out.ComponentArea[flab[f]] = componentArea[topo.FaceComponents()[f]];
  }
  return out;
}

void MatchVertexLabels(
  const TriMeshTopology& topo, const std::vector<Index>& flab, std::vector<Index>& vlab)
{
  std::vector<std::pair<Index, double>> acc;
  for (Index v = 0; v < topo.NumVertices(); ++v)
  {
    const IndexRange vf = topo.VertexFaces(v);
    if (vf.empty())
    {
      continue;
    }
    bool present = false;
    for (Index f : vf)
    {
      present = present || flab[f] == vlab[v];
    }
    if (present)
    {
      continue;
    }
    acc.clear();
    for (Index f : vf)
    {
      bool found = false;
      for (auto& x : acc)
      {
        if (x.first == flab[f])
        {
          x.second += topo.FaceAreas()[f];
          found = true;
        }
      }
      if (!found)
      {
        acc.push_back({ flab[f], topo.FaceAreas()[f] });
      }
    }
    auto best = acc.front();
    for (const auto& x : acc)
    {
      if (x.second > best.second || (x.second == best.second && x.first < best.first))
      {
        best = x;
      }
    }
    vlab[v] = best.first;
  }
}

SegmentLabels LabelFaces(const TriMeshTopology& topo, const VertexSegments& segments,
  const std::vector<double>& cost)
{
  const Index nlabels = static_cast<Index>(segments.SeedIndex.size());
  SegmentLabels out;
  out.VertexLabels = segments.Labels;
  out.FaceLabels = MajorityLabels(topo, out.VertexLabels, cost);
  ConnectFaceSegments(topo, nlabels, out.FaceLabels);
  MatchVertexLabels(topo, out.FaceLabels, out.VertexLabels);

  // Compact the labels (segments may have vanished above), keeping their order.
  // Vertices in no face keep -1.
  std::vector<char> used(static_cast<size_t>(nlabels), 0);
  for (Index l : out.FaceLabels)
  {
    used[l] = 1;
  }
  std::vector<Index> remap(static_cast<size_t>(nlabels), -1);
  Index k = 0;
  for (Index l = 0; l < nlabels; ++l)
  {
    if (used[l])
    {
      remap[l] = k++;
      out.SeedIndex.push_back(segments.SeedIndex[l]);
    }
  }
  for (Index& l : out.VertexLabels)
  {
    l = l >= 0 ? remap[l] : -1;
  }
  for (Index& l : out.FaceLabels)
  {
    l = remap[l];
  }
  return out;
}

} // namespace meshseg
