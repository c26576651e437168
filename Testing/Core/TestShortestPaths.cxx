// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg::ShortestPathSearch (ShortestPaths.h), the Dijkstra that
// every shortest-path computation of the core uses.
#include "meshseg/ShortestPaths.h"
#include "meshseg/Topology.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using meshseg::ArcGraph;
using meshseg::Index;
using meshseg::PathCost;
using meshseg::ShortestPathSearch;
using meshseg::ShortestPathTies;

namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A path 0 - 1 - ... - (n-1) with unit arcs both ways.
struct PathGraph
{
  std::vector<Index> Offsets, Heads;
  explicit PathGraph(Index n)
  {
    Offsets.push_back(0);
    for (Index v = 0; v < n; ++v)
    {
      if (v > 0)
      {
        Heads.push_back(v - 1);
      }
      if (v + 1 < n)
      {
        Heads.push_back(v + 1);
      }
      Offsets.push_back(static_cast<Index>(Heads.size()));
    }
  }
  ArcGraph View() const { return ArcGraph::FromArrays(Offsets, Heads); }
};

auto UnitArcs = [](Index, Index) { return 1.0; };
auto Always = [](Index, const PathCost&) { return true; };

/// Bellman-Ford on the one-ring graph with edge lengths: the reference.
std::vector<double> BellmanFord(const meshseg::TriMeshTopology& t, const std::vector<Index>& sources)
{
  std::vector<double> d(static_cast<size_t>(t.NumVertices()), kInf);
  for (Index s : sources)
  {
    d[s] = 0.0;
  }
  for (bool changed = true; changed;)
  {
    changed = false;
    for (Index e = 0; e < t.NumEdges(); ++e)
    {
      const Index a = t.EdgeVertices(e)[0], b = t.EdgeVertices(e)[1];
      const double l = t.EdgeLength(e);
      if (d[a] + l < d[b] - 1e-15)
      {
        d[b] = d[a] + l;
        changed = true;
      }
      if (d[b] + l < d[a] - 1e-15)
      {
        d[a] = d[b] + l;
        changed = true;
      }
    }
  }
  return d;
}
} // namespace

TEST(ShortestPaths, MatchesBellmanFordOnAMesh)
{
  const meshseg::testing::Mesh m = meshseg::testing::PlanarGrid(12, 9, 1.0, 1.0, 0.3, true, 5);
  const meshseg::TriMeshTopology t(m.V, m.F);
  const std::vector<Index> sources = { 3, 77 };
  ShortestPathSearch search(t.NumVertices(), ShortestPathSearch::Labels | ShortestPathSearch::Parents);
  for (size_t i = 0; i < sources.size(); ++i)
  {
    search.AddSource(sources[i], static_cast<Index>(i));
  }
  const std::vector<Index>& ringEdges = t.OneRingEdgeIds();
  search.Run(ArcGraph::OneRings(t), [&](Index, Index arc) { return t.EdgeLength(ringEdges[arc]); }, Always);
  const std::vector<double> reference = BellmanFord(t, sources);
  for (Index v = 0; v < t.NumVertices(); ++v)
  {
    EXPECT_NEAR(search.Costs()[v], reference[v], 1e-12) << v;
    // The parent chain is a path of the right length to the labelled source.
    const Index parent = search.ParentVertices()[v];
    if (parent < 0)
    {
      EXPECT_EQ(sources[search.SourceLabels()[v]], v);
      continue;
    }
    EXPECT_EQ(search.SourceLabels()[v], search.SourceLabels()[parent]);
    EXPECT_EQ(t.OneRingVertices()[search.ParentArcs()[v]], v);
    EXPECT_NEAR(search.Costs()[v],
      search.Costs()[parent] + t.EdgeLength(ringEdges[search.ParentArcs()[v]]), 1e-12);
  }
}

TEST(ShortestPaths, TiesGoToTheSmallerLabelOrTheFirstSettled)
{
  // Sources at both ends of a path of 5: vertex 2 is at distance 2 of both.
  const PathGraph g(5);
  for (ShortestPathTies ties : { ShortestPathTies::SmallerLabel, ShortestPathTies::FirstSettled })
  {
    ShortestPathSearch search(5, ShortestPathSearch::Labels);
    search.AddSource(4, 0);
    search.AddSource(0, 1);
    search.Run(g.View(), UnitArcs, Always, ties);
    EXPECT_EQ(search.Costs()[2], 2.0);
    // Vertex 1 (label 1) is settled before vertex 3 (label 0): the first
    // settled neighbour gives label 1; the smaller label rule gives 0.
    EXPECT_EQ(search.SourceLabels()[2], ties == ShortestPathTies::SmallerLabel ? 0 : 1);
  }
}

TEST(ShortestPaths, RepeatedSourceKeepsItsFirstLabel)
{
  const PathGraph g(3);
  ShortestPathSearch search(3, ShortestPathSearch::Labels);
  search.AddSource(1, 5);
  search.AddSource(1, 2);
  search.Run(g.View(), UnitArcs, Always);
  EXPECT_EQ(search.SourceLabels()[0], 5);
  EXPECT_EQ(search.SourceLabels()[2], 5);
}

TEST(ShortestPaths, SecondaryCostBreaksTiesLexicographically)
{
  // 0 -> 1 -> 3 and 0 -> 2 -> 3, both of primary cost 0; the route through
  // 2 is shorter in the secondary part.
  const std::vector<Index> offsets = { 0, 2, 3, 4, 4 };
  const std::vector<Index> heads = { 1, 2, 3, 3 };
  const double secondary[] = { 1.0, 2.0, 5.0, 1.0 };
  ShortestPathSearch search(4, ShortestPathSearch::Secondary | ShortestPathSearch::Parents);
  search.AddSource(0);
  search.Run(ArcGraph::FromArrays(offsets, heads),
    [&](Index, Index arc) { return PathCost(0.0, secondary[arc]); }, Always);
  EXPECT_EQ(search.Costs()[3], 0.0);
  EXPECT_EQ(search.SecondaryCosts()[3], 3.0);
  EXPECT_EQ(search.ParentVertices()[3], 2);
}

TEST(ShortestPaths, EarlyStopLeavesTheRestUnsettled)
{
  const PathGraph g(10);
  ShortestPathSearch search(10);
  search.AddSource(0);
  std::vector<Index> settled;
  search.Run(g.View(), UnitArcs, [&](Index v, const PathCost& c) {
    settled.push_back(v);
    return c.Primary < 3.0;
  });
  EXPECT_EQ(settled, (std::vector<Index>{ 0, 1, 2, 3 }));
  EXPECT_EQ(search.Costs()[3], 3.0);
  EXPECT_EQ(search.Costs()[5], kInf);
}

TEST(ShortestPaths, IncrementalSourcesOnlyImprove)
{
  // Farthest-point sampling: a second run from vertex 9 keeps the costs
  // that vertex 0 gave where they are smaller.
  const PathGraph g(10);
  ShortestPathSearch search(10);
  search.AddSource(0);
  search.Run(g.View(), UnitArcs, Always);
  search.AddSource(9);
  Index relaxedSettles = 0;
  search.Run(g.View(), UnitArcs, [&](Index, const PathCost&) {
    ++relaxedSettles;
    return true;
  });
  for (Index v = 0; v < 10; ++v)
  {
    EXPECT_EQ(search.Costs()[v], static_cast<double>(std::min(v, 9 - v))) << v;
  }
  EXPECT_EQ(relaxedSettles, 5); // 9, 8, 7, 6, 5 only
}

TEST(ShortestPaths, ResetRestoresEverything)
{
  const PathGraph g(6);
  ShortestPathSearch search(6, ShortestPathSearch::Labels | ShortestPathSearch::Parents);
  search.AddSource(2, 3);
  EXPECT_THROW(search.Run(g.View(), UnitArcs,
                 [](Index v, const PathCost&) -> bool {
                   if (v == 4)
                   {
                     throw meshseg::Aborted();
                   }
                   return true;
                 }),
    meshseg::Aborted);
  search.Reset();
  for (Index v = 0; v < 6; ++v)
  {
    EXPECT_EQ(search.Costs()[v], kInf);
    EXPECT_EQ(search.SourceLabels()[v], -1);
    EXPECT_EQ(search.ParentVertices()[v], -1);
  }
  search.AddSource(5, 0);
  search.Run(g.View(), UnitArcs, Always);
  EXPECT_EQ(search.Costs()[0], 5.0);
}

TEST(ShortestPaths, RejectsBadInput)
{
  const PathGraph g(4);
  ShortestPathSearch search(5);
  EXPECT_THROW(search.AddSource(5), meshseg::Error);
  EXPECT_THROW(search.AddSource(-1), meshseg::Error);
  EXPECT_THROW(search.Run(g.View(), UnitArcs, Always), meshseg::Error); // 4 vs 5 vertices
}
