// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/SampleSeeds.h"

#include "meshseg/ShortestPaths.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace meshseg
{

namespace
{

/// Lexicographic order of the positions of vertices a and b.
bool PositionLess(const Points& V, Index a, Index b)
{
  for (int k = 0; k < 3; ++k)
  {
    if (V(a, k) != V(b, k))
    {
      return V(a, k) < V(b, k);
    }
  }
  return a < b;
}

} // namespace

std::vector<char> SmallComponents(const TriMeshTopology& topo, double fraction)
{
  const std::vector<double> area = ComponentAreas(topo);
  double total = 0.0;
  for (double a : area)
  {
    total += a;
  }
  std::vector<char> small(area.size(), 0);
  for (std::size_t c = 0; c < area.size(); ++c)
  {
    small[c] = area[c] < fraction * total ? 1 : 0;
  }
  return small;
}

void AddSampleSeeds(const TriMeshTopology& topo, const Points& V, int count, SeedResult& seeds,
  const ProgressCallback& progress, double smallComponentAreaFraction)
{
  if (count < 0)
  {
    throw Error("AddSampleSeeds: the number of samples must be >= 0 (got " + std::to_string(count) + ")");
  }
  const Index nv = topo.NumVertices();
  const Index nc = topo.NumComponents();
  const std::vector<Index>& comp = topo.VertexComponents();
  // Each component its own count, as if it were alone: a body is not
  // starved of samples by the small pieces around it (eyes, buttons).
  std::vector<Index> faces(static_cast<std::size_t>(nc), 0);
  for (Index f = 0; f < topo.NumFaces(); ++f)
  {
    ++faces[topo.FaceComponents()[f]];
  }
  const std::vector<char> small = SmallComponents(topo, smallComponentAreaFraction);
  std::vector<int> share(static_cast<std::size_t>(nc), 0);
  for (Index c = 0; c < nc; ++c)
  {
    share[c] = small[c] ? 0 : static_cast<int>(std::min<Index>(count, faces[c] / FacesPerSampleSeed));
  }
  if (std::accumulate(share.begin(), share.end(), 0) == 0)
  {
    return;
  }

  // Distances along the edges to the seeds so far, grown with each sample.
  ShortestPathSearch search(nv);
  const std::vector<Index>& ringEdges = topo.OneRingEdgeIds();
  const ArcGraph graph = ArcGraph::OneRings(topo);
  const auto edgeLength = [&](Index, Index arc) { return topo.EdgeLength(ringEdges[arc]); };
  // Each search settles up to the whole mesh: the callback is asked every
  // so many vertices, so that an abort does not wait for the search.
  double fraction = 0.0;
  Index settled = 0;
  const auto all = [&](Index, const PathCost&) {
    if (++settled % 65536 == 0)
    {
      ReportProgress(progress, fraction);
    }
    return true;
  };
  std::vector<char> isSeed(static_cast<std::size_t>(nv), 0);
  std::vector<char> seeded(static_cast<std::size_t>(nc), 0);
  for (Index s : seeds.Seeds)
  {
    isSeed[s] = 1;
    seeded[comp[s]] = 1;
    search.AddSource(s);
  }
  search.Run(graph, edgeLength, all);

  // Vertices per component, for the farthest-vertex scans.
  std::vector<Index> offsets(static_cast<std::size_t>(nc) + 1, 0);
  for (Index v = 0; v < nv; ++v)
  {
    ++offsets[comp[v] + 1];
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<Index> verts(static_cast<std::size_t>(nv));
  {
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (Index v = 0; v < nv; ++v)
    {
      verts[fill[comp[v]]++] = v;
    }
  }
  std::vector<Index> centreOf(static_cast<std::size_t>(nc), -1);
  for (Index c : seeds.Centres)
  {
    centreOf[comp[c]] = c;
  }

  const int total = std::accumulate(share.begin(), share.end(), 0);
  int done = 0;
  for (Index c = 0; c < nc; ++c)
  {
    for (int k = 0; k < share[c]; ++k)
    {
      Index next = -1;
      if (!seeded[c] && centreOf[c] >= 0 && !isSeed[centreOf[c]])
      {
        next = centreOf[c]; // a component without a seed starts at its centre
      }
      else
      {
        double farthest = 0.0;
        for (Index i = offsets[c]; i < offsets[c + 1]; ++i)
        {
          const Index v = verts[i];
          const double d = search.Costs()[v];
          if (isSeed[v] || topo.IsIsolated(v))
          {
            continue;
          }
          // Ties (within rounding: sums along paths of equal length differ
          // in the last bits) by position, not by vertex id, so that a
          // renumbered mesh gets the same samples.
          const bool tie = next >= 0 && std::abs(d - farthest) <= 1e-9 * std::max(farthest, 1e-300);
          if (next < 0 || (tie ? PositionLess(V, v, next) : d > farthest))
          {
            next = v;
            farthest = tie ? std::max(d, farthest) : d;
          }
        }
        if (next >= 0 && !(farthest > 0.0) && seeded[c])
        {
          next = -1; // every vertex is a seed or at distance 0 of one
        }
      }
      if (next < 0)
      {
        break;
      }
      isSeed[next] = 1;
      seeded[c] = 1;
      seeds.Seeds.push_back(next);
      seeds.Roles.push_back(SeedRole::Sample);
      search.AddSource(next);
      search.Run(graph, edgeLength, all);
      fraction = static_cast<double>(++done) / total;
      ReportProgress(progress, fraction);
    }
  }
}

} // namespace meshseg
