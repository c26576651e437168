// SPDX-License-Identifier: BSD-3-Clause
// Tests of AddSampleSeeds (SampleSeeds.h): farthest-point samples along the
// edges, after the seeds already chosen, shared among components by area.
#include "meshseg/SampleSeeds.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <queue>
#include <set>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{

/// Edge-path distances from `sources` by a plain Dijkstra (the reference).
std::vector<double> EdgeDistances(const TriMeshTopology& topo, const std::vector<Index>& sources)
{
  const Index nv = topo.NumVertices();
  std::vector<double> d(static_cast<std::size_t>(nv), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (Index s : sources)
  {
    d[s] = 0.0;
    queue.emplace(0.0, s);
  }
  while (!queue.empty())
  {
    const auto [dv, v] = queue.top();
    queue.pop();
    if (dv > d[v])
    {
      continue;
    }
    for (Index k = topo.OneRingOffsets()[v]; k < topo.OneRingOffsets()[v + 1]; ++k)
    {
      const Index w = topo.OneRingVertices()[k];
      const double dw = dv + topo.EdgeLength(topo.OneRingEdgeIds()[k]);
      if (dw < d[w])
      {
        d[w] = dw;
        queue.emplace(dw, w);
      }
    }
  }
  return d;
}

SeedResult OneSeed(Index v)
{
  SeedResult s;
  s.Seeds = { v };
  s.Roles = { SeedRole::Basic };
  return s;
}

} // namespace

// Each sample is a vertex farthest from the seeds and samples before it, so
// the covering radius (its distance to them) never grows.
TEST(SampleSeeds, FarthestPointOrder)
{
  const Mesh m = Icosphere(1.0, 3);
  const TriMeshTopology topo(m.V, m.F);
  const Points& V = m.V;
  SeedResult seeds = OneSeed(0);
  AddSampleSeeds(topo, V, 12, seeds);
  ASSERT_EQ(seeds.Seeds.size(), 13u);
  EXPECT_EQ(seeds.Seeds[0], 0);
  EXPECT_EQ(seeds.Roles[0], SeedRole::Basic);
  double previous = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < seeds.Seeds.size(); ++k)
  {
    EXPECT_EQ(seeds.Roles[k], SeedRole::Sample);
    const std::vector<Index> before(seeds.Seeds.begin(), seeds.Seeds.begin() + k);
    const std::vector<double> d = EdgeDistances(topo, before);
    const double farthest = *std::max_element(d.begin(), d.end());
    EXPECT_NEAR(d[seeds.Seeds[k]], farthest, 1e-12) << "sample " << k;
    EXPECT_LE(farthest, previous + 1e-12);
    previous = farthest;
  }
  // The first sample on a sphere is the antipode of the seed.
  const Eigen::RowVector3d antipode = -m.V.row(0);
  EXPECT_LT((m.V.row(seeds.Seeds[1]) - antipode).norm(), 0.2);
}

TEST(SampleSeeds, DistinctAndDeterministic)
{
  const ArmShape s = SphereWithArms(5, 3);
  const TriMeshTopology topo(s.M.V, s.M.F);
  const Points& V = s.M.V;
  SeedResult a = OneSeed(7), b = OneSeed(7);
  AddSampleSeeds(topo, V, 40, a);
  AddSampleSeeds(topo, V, 40, b);
  EXPECT_EQ(a.Seeds, b.Seeds);
  EXPECT_EQ(std::set<Index>(a.Seeds.begin(), a.Seeds.end()).size(), a.Seeds.size());
  // A prefix of a longer run: the order does not depend on the count.
  SeedResult c = OneSeed(7);
  AddSampleSeeds(topo, V, 10, c);
  EXPECT_TRUE(std::equal(c.Seeds.begin(), c.Seeds.end(), a.Seeds.begin()));
}

// Each component gets the count of its own, as if it were alone: the
// sphere of radius 1 as many samples as the one of radius 2 (four times its
// area), the same ones as alone. A component below the small-component
// fraction gets none.
TEST(SampleSeeds, EachComponentItsOwnCount)
{
  const Mesh one = Icosphere(1.0, 3);
  const Mesh m = Concatenate(one, Icosphere(2.0, 3, Eigen::Vector3d(5, 0, 0)));
  const TriMeshTopology topo(m.V, m.F);
  const Points& V = m.V;
  SeedResult seeds = OneSeed(0);
  AddSampleSeeds(topo, V, 10, seeds);
  ASSERT_EQ(seeds.Seeds.size(), 21u);
  int small = 0, large = 0;
  std::vector<Index> onFirst = { 0 };
  for (std::size_t k = 1; k < seeds.Seeds.size(); ++k)
  {
    const bool first = topo.VertexComponents()[seeds.Seeds[k]] == topo.VertexComponents()[0];
    (first ? small : large)++;
    if (first)
    {
      onFirst.push_back(seeds.Seeds[k]);
    }
  }
  EXPECT_EQ(small, 10);
  EXPECT_EQ(large, 10);
  const TriMeshTopology alone(one.V, one.F);
  SeedResult aloneSeeds = OneSeed(0);
  AddSampleSeeds(alone, one.V, 10, aloneSeeds);
  EXPECT_EQ(aloneSeeds.Seeds, onFirst);
  // Area pi against 4 pi: below a fraction 0.25 of the total (5 pi), the
  // small sphere gets nothing; the large one its 10.
  SeedResult some = OneSeed(0);
  AddSampleSeeds(topo, V, 10, some, {}, 0.25);
  ASSERT_EQ(some.Seeds.size(), 11u);
  for (std::size_t k = 1; k < some.Seeds.size(); ++k)
  {
    EXPECT_NE(topo.VertexComponents()[some.Seeds[k]], topo.VertexComponents()[0]);
  }
}

// A component without a seed starts from its centre when there is one, else
// from its smallest vertex id farthest from nothing (every distance
// infinite): either way it gets its count.
TEST(SampleSeeds, ComponentWithoutSeed)
{
  const Mesh m = TwoDisjointSpheres(3);
  const TriMeshTopology topo(m.V, m.F);
  const Points& V = m.V;
  const Index first = static_cast<Index>(Icosphere(1.0, 3).V.rows()); // of the second sphere
  SeedResult seeds = OneSeed(0);
  seeds.Centres = { first + 5 };
  AddSampleSeeds(topo, V, 5, seeds);
  ASSERT_EQ(seeds.Seeds.size(), 11u);
  // Five samples on each sphere; the second sphere's first is its centre.
  std::vector<Index> second;
  for (Index v : seeds.Seeds)
  {
    if (v >= first)
    {
      second.push_back(v);
    }
  }
  ASSERT_EQ(second.size(), 5u);
  EXPECT_EQ(second.front(), first + 5);

  SeedResult noCentre = OneSeed(0);
  AddSampleSeeds(topo, V, 5, noCentre);
  ASSERT_EQ(noCentre.Seeds.size(), 11u);
  EXPECT_GE(noCentre.Seeds.back(), first);
}

TEST(SampleSeeds, ZeroNegativeAndTooMany)
{
  const Mesh m = Icosphere(1.0, 2); // 320 faces
  const TriMeshTopology topo(m.V, m.F);
  const Points& V = m.V;
  SeedResult seeds = OneSeed(3);
  AddSampleSeeds(topo, V, 0, seeds);
  EXPECT_EQ(seeds.Seeds.size(), 1u);
  EXPECT_THROW(AddSampleSeeds(topo, V, -1, seeds), Error);
  // At most one sample per FacesPerSampleSeed faces.
  AddSampleSeeds(topo, V, 1000, seeds);
  EXPECT_EQ(seeds.Seeds.size(), 1u + 320 / FacesPerSampleSeed);
  EXPECT_EQ(std::set<Index>(seeds.Seeds.begin(), seeds.Seeds.end()).size(), seeds.Seeds.size());
}

TEST(SampleSeeds, Abort)
{
  const Mesh m = Icosphere(1.0, 3);
  const TriMeshTopology topo(m.V, m.F);
  const Points& V = m.V;
  SeedResult seeds = OneSeed(0);
  int calls = 0;
  EXPECT_THROW(AddSampleSeeds(topo, V, 10, seeds, [&](double) { return ++calls < 3; }), Aborted);
}
