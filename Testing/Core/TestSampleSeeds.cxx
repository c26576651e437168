// SPDX-License-Identifier: BSD-3-Clause
// Tests of AddSampleSeeds (SampleSeeds.h): farthest-point samples along the
// edges, after the seeds already chosen, shared among components by area.
#include "meshseg/SampleSeeds.h"

#include "TestMeshes.h"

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

// The count is shared out by area: a sphere of radius 2 has four times the
// area of one of radius 1, so it gets 8 of 10 samples.
TEST(SampleSeeds, SharedByComponentArea)
{
  const Mesh m = Concatenate(Icosphere(1.0, 3), Icosphere(2.0, 3, Eigen::Vector3d(5, 0, 0)));
  const TriMeshTopology topo(m.V, m.F);
  const Points& V = m.V;
  SeedResult seeds = OneSeed(0);
  AddSampleSeeds(topo, V, 10, seeds);
  ASSERT_EQ(seeds.Seeds.size(), 11u);
  int small = 0, large = 0;
  for (std::size_t k = 1; k < seeds.Seeds.size(); ++k)
  {
    (topo.VertexComponents()[seeds.Seeds[k]] == topo.VertexComponents()[0] ? small : large)++;
  }
  EXPECT_EQ(small, 2);
  EXPECT_EQ(large, 8);
}

// A component without a seed starts from its centre when there is one, else
// from its smallest vertex id farthest from nothing (every distance
// infinite): either way it gets its share.
TEST(SampleSeeds, ComponentWithoutSeed)
{
  const Mesh m = TwoDisjointSpheres(3);
  const TriMeshTopology topo(m.V, m.F);
  const Points& V = m.V;
  const Index first = static_cast<Index>(Icosphere(1.0, 3).V.rows()); // of the second sphere
  SeedResult seeds = OneSeed(0);
  seeds.Centres = { first + 5 };
  AddSampleSeeds(topo, V, 5, seeds);
  ASSERT_EQ(seeds.Seeds.size(), 6u);
  // Area 4 pi against pi: 4 samples on the first sphere, 1 on the second,
  // which is its centre.
  EXPECT_EQ(seeds.Seeds.back(), first + 5);

  SeedResult noCentre = OneSeed(0);
  AddSampleSeeds(topo, V, 5, noCentre);
  ASSERT_EQ(noCentre.Seeds.size(), 6u);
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
