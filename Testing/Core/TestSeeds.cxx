// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg/Seeds.h (seed selection of Jiao, Zhang, Wu 2015, sections
// 3.2-3.3).
#include "meshseg/FeaturePoints.h"
#include "meshseg/Seeds.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{

// These tests check the paper's seed rules: the sample seeds that the
// defaults add after them (SeedOptions::NumberOfSampleSeeds) are tested in
// TestSampleSeeds.cxx.
const SeedOptions Paper = SeedOptions::PaperLiteral();

struct Pipeline
{
  FeaturePointResult FP;
  SeedResult S;
};

Pipeline RunPipeline(const Mesh& m, const SeedOptions& so = Paper)
{
  Pipeline p;
  p.FP = ComputeFeaturePoints(m.V, m.F);
  const TriMeshTopology topo(m.V, m.F);
  p.S = SelectSeeds(topo, m.V, p.FP.AverageGeodesicDistance, p.FP.FeaturePoint, so);
  return p;
}

Points RandomPoints(int n, std::mt19937& rng)
{
  Points P(n, 3);
  for (int i = 0; i < n; ++i)
  {
    P.row(i) << Uniform01(rng), Uniform01(rng), Uniform01(rng);
  }
  return P;
}

} // namespace

// Sphere with k arms, k = 2..8: exactly one seed per arm and exactly one on
// the body (the centre when the body has no candidate of its own).
TEST(Seeds, OnePerArmPlusBody)
{
  for (int k = 2; k <= 8; ++k)
  {
    SCOPED_TRACE("k = " + std::to_string(k));
    const ArmShape s = SphereWithArms(k);
    const Pipeline p = RunPipeline(s.M);
    std::vector<int> perRegion(k + 1, 0);
    for (Index v : p.S.Seeds)
    {
      ++perRegion[s.Region(v) + 1];
    }
    EXPECT_EQ(perRegion[0], 1) << "body seeds";
    for (int i = 0; i < k; ++i)
    {
      EXPECT_EQ(perRegion[i + 1], 1) << "arm " << i;
    }
    ASSERT_EQ(p.S.Seeds.size(), p.S.Roles.size());
    EXPECT_EQ(p.S.Roles[0], SeedRole::Basic);
    ASSERT_EQ(p.S.Centres.size(), 1u);
    EXPECT_EQ(s.Region(p.S.Centres[0]), -1); // the centre is on the body
    // Every non-centre seed is a candidate; a centre seed is the centre.
    for (size_t i = 0; i < p.S.Seeds.size(); ++i)
    {
      if (p.S.Roles[i] == SeedRole::Centre)
      {
        EXPECT_EQ(p.S.Seeds[i], p.S.Centres[0]);
      }
      else
      {
        EXPECT_EQ(p.FP.FeaturePoint[p.S.Seeds[i]], 1);
      }
    }
    // Without the centre rule, the body keeps a seed only if it has a lucky
    // point of its own.
    SeedOptions noRule = Paper;
    noRule.CentreRule = false;
    const TriMeshTopology topo(s.M.V, s.M.F);
    const SeedResult q = SelectSeeds(topo, s.M.V, p.FP.AverageGeodesicDistance, p.FP.FeaturePoint, noRule);
    const bool centreAdded = std::count(p.S.Roles.begin(), p.S.Roles.end(), SeedRole::Centre) == 1;
    EXPECT_EQ(q.Seeds.size() + (centreAdded ? 1 : 0), p.S.Seeds.size());
  }
}

// A star (arms in one plane): one seed per arm plus the body.
TEST(Seeds, Star)
{
  const ArmShape s = SphereWithArms(5, 4, true);
  const Pipeline p = RunPipeline(s.M);
  std::vector<int> perRegion(6, 0);
  for (Index v : p.S.Seeds)
  {
    ++perRegion[s.Region(v) + 1];
  }
  for (int i = 0; i <= 5; ++i)
  {
    EXPECT_EQ(perRegion[i], 1) << "region " << i - 1;
  }
}

// Convex shapes: the centre rule never fires (no concavity). Cube: the seeds
// are the 8 corners.
TEST(Seeds, ConvexShapes)
{
  const Mesh cube = CubeSurface(8, 2.0);
  const Pipeline p = RunPipeline(cube);
  EXPECT_EQ(p.S.Seeds.size(), 8u);
  for (Index v : p.S.Seeds)
  {
    EXPECT_TRUE((cube.V.row(v).array() == 0.0 || cube.V.row(v).array() == 2.0).all()) << v;
  }
  for (SeedRole r : p.S.Roles)
  {
    EXPECT_NE(r, SeedRole::Centre);
  }
  const Mesh capsule = Capsule(0.5, 3.0, 24, 6, 12);
  const Pipeline c = RunPipeline(capsule);
  ASSERT_EQ(c.S.Seeds.size(), 2u); // the two poles
  EXPECT_NEAR(std::abs(capsule.V(c.S.Seeds[0], 2)), 2.0, 1e-9);
  EXPECT_NEAR(std::abs(capsule.V(c.S.Seeds[1], 2)), 2.0, 1e-9);
  EXPECT_LT(capsule.V(c.S.Seeds[0], 2) * capsule.V(c.S.Seeds[1], 2), 0.0);
  // Sphere: featureless; whatever the noise candidates, no centre seed and
  // every seed is a candidate at distance >= R from the others.
  const Mesh sphere = Icosphere(1.0, 3);
  const Pipeline sp = RunPipeline(sphere);
  for (size_t i = 0; i < sp.S.Seeds.size(); ++i)
  {
    EXPECT_EQ(sp.FP.FeaturePoint[sp.S.Seeds[i]], 1);
    for (size_t j = 0; j < i; ++j)
    {
      EXPECT_GE((sphere.V.row(sp.S.Seeds[i]) - sphere.V.row(sp.S.Seeds[j])).norm(),
        Paper.RadiusFactor * 2.0 * 0.999);
    }
  }
}

// Lucky-point step against a brute-force evaluation of eqs. 7-9 on random
// point sets.
TEST(Seeds, HausdorffStepBruteForce)
{
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial)
  {
    const int n = 6 + static_cast<int>(rng() % 60); // > max |S|, so T is non-empty
    const Points P = RandomPoints(n, rng);
    std::vector<Index> all(n);
    std::iota(all.begin(), all.end(), 0);
    std::shuffle(all.begin(), all.end(), rng);
    const int ns = 1 + static_cast<int>(rng() % 5);
    const std::vector<Index> S(all.begin(), all.begin() + ns);
    const std::vector<Index> T(all.begin() + ns, all.end());
    double score = -1.0;
    const Index t = HausdorffLuckyPoint(P, S, T, &score);
    ASSERT_GE(t, 0);
    // Brute force: h(T', S) by eq. 9 over all pairs, and its witnesses.
    double h = 0.0;
    std::vector<double> m(n, 1e300);
    for (Index a : T)
    {
      for (Index b : S)
      {
        m[a] = std::min(m[a], (P.row(a) - P.row(b)).norm());
      }
      h = std::max(h, m[a]);
    }
    Index witness = n;
    for (Index a : T)
    {
      if (m[a] == h)
      {
        witness = std::min(witness, a);
      }
    }
    EXPECT_EQ(t, witness);
    EXPECT_EQ(score, h);
    EXPECT_EQ(DirectedHausdorffDistance(P, T, S), h);
    const double H = HausdorffDistance(P, S, T);
    EXPECT_GE(H, h);
    double hf = 0.0; // eq. 8
    for (Index b : S)
    {
      double mm = 1e300;
      for (Index a : T)
      {
        mm = std::min(mm, (P.row(a) - P.row(b)).norm());
      }
      hf = std::max(hf, mm);
    }
    EXPECT_EQ(H, std::max(h, hf));
  }
  // Empty candidates, empty seeds, bad index.
  const Points P = Points::Random(4, 3);
  EXPECT_EQ(HausdorffLuckyPoint(P, { 0 }, {}), -1);
  EXPECT_THROW(HausdorffLuckyPoint(P, {}, { 1 }), Error);
  EXPECT_THROW(HausdorffLuckyPoint(P, { 0 }, { 4 }), Error);
}

// The whole selection against a brute-force simulation of sections
// 3.2-3.3 (from the definitions, recomputed from scratch each iteration) on a
// jittered sphere with random A and random candidates.
TEST(Seeds, SelectionBruteForce)
{
  std::mt19937 rng(9);
  Mesh m = Icosphere(1.0, 3);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    m.V.row(v) *= 1.0 + 0.3 * Uniform01(rng);
  }
  const TriMeshTopology topo(m.V, m.F);
  const Index nv = topo.NumVertices();
  for (int trial = 0; trial < 30; ++trial)
  {
    std::vector<double> A(nv);
    std::vector<unsigned char> f(nv, 0);
    for (Index v = 0; v < nv; ++v)
    {
      A[v] = Uniform01(rng);
      f[v] = Uniform01(rng) < 0.1 ? 1 : 0;
    }
    SeedOptions o = Paper;
    o.CentreRule = false;
    o.Radius = 0.1 + 0.5 * Uniform01(rng);
    o.MaximumNumberOfSeeds = 1 + static_cast<int>(rng() % 15);
    const SeedResult r = SelectSeeds(topo, m.V, A, f, o);
    // Brute force.
    const Index vc = static_cast<Index>(std::min_element(A.begin(), A.end()) - A.begin());
    std::vector<Index> T;
    for (Index v = 0; v < nv; ++v)
    {
      if (f[v])
      {
        T.push_back(v);
      }
    }
    std::vector<Index> S;
    Index vb = -1;
    for (Index t : T)
    {
      if (vb < 0 || (m.V.row(t) - m.V.row(vc)).norm() > (m.V.row(vb) - m.V.row(vc)).norm())
      {
        vb = t;
      }
    }
    std::vector<Index> Tp = T;
    Index newest = vb;
    S.push_back(vb);
    while (static_cast<int>(S.size()) < o.MaximumNumberOfSeeds)
    {
      std::vector<Index> kept;
      for (Index t : Tp)
      {
        if (t != newest && (m.V.row(t) - m.V.row(newest)).norm() >= o.Radius)
        {
          kept.push_back(t);
        }
      }
      Tp = kept;
      if (Tp.empty())
      {
        break;
      }
      const double h = DirectedHausdorffDistance(m.V, Tp, S);
      Index next = -1;
      for (Index t : Tp) // witness of h(T', S), smallest id
      {
        if (DirectedHausdorffDistance(m.V, { t }, S) == h && (next < 0 || t < next))
        {
          next = t;
        }
      }
      S.push_back(next);
      newest = next;
    }
    EXPECT_EQ(r.Seeds, S) << "trial " << trial;
    EXPECT_EQ(r.Centres, std::vector<Index>{ vc });
    EXPECT_EQ(r.NumberOfCandidates, static_cast<Index>(T.size()));
  }
}

// Several components: each has its own centre and its own budget, so that
// each gets the seeds it would get alone (with the same feature points),
// whatever the budget; basic points first, the larger component's first.
TEST(Seeds, Components)
{
  const ArmShape a = SphereWithArms(5), b = SphereWithArms(6);
  Mesh m = Concatenate(a.M, b.M);
  m.V.bottomRows(b.M.V.rows()).rowwise() += Eigen::RowVector3d(10, 0, 0);
  const Index na = static_cast<Index>(a.M.V.rows());
  SeedOptions big = Paper;
  big.MaximumNumberOfSeeds = 20;
  const Pipeline p = RunPipeline(m, big);
  ASSERT_EQ(p.S.Centres.size(), 2u);
  EXPECT_LT(p.S.Centres[0], na);
  EXPECT_GE(p.S.Centres[1], na);
  const TriMeshTopology topo(m.V, m.F);
  const double areaA = MeshArea(a.M), areaB = MeshArea(b.M);
  // Component c alone, with the feature points computed on the whole mesh.
  const auto alone = [&](int c, const SeedOptions& o) {
    const Mesh& piece = c == 0 ? a.M : b.M;
    const Index first = c == 0 ? 0 : na, n = static_cast<Index>(piece.V.rows());
    Points V = m.V.middleRows(first, n);
    const TriMeshTopology t(V, piece.F);
    const std::vector<double> agd(p.FP.AverageGeodesicDistance.begin() + first,
      p.FP.AverageGeodesicDistance.begin() + first + n);
    const std::vector<unsigned char> fp(p.FP.FeaturePoint.begin() + first, p.FP.FeaturePoint.begin() + first + n);
    std::set<Index> seeds;
    for (Index v : SelectSeeds(t, V, agd, fp, o).Seeds)
    {
      seeds.insert(v + first);
    }
    return seeds;
  };
  for (int budget : { 20, 4, 1 })
  {
    SeedOptions o = Paper;
    o.MaximumNumberOfSeeds = budget;
    const SeedResult r = SelectSeeds(topo, m.V, p.FP.AverageGeodesicDistance, p.FP.FeaturePoint, o);
    std::set<Index> inA, inB;
    int basic = 0;
    for (std::size_t i = 0; i < r.Seeds.size(); ++i)
    {
      (r.Seeds[i] < na ? inA : inB).insert(r.Seeds[i]);
      basic += r.Roles[i] == SeedRole::Basic;
    }
    EXPECT_EQ(inA, alone(0, o)) << "budget " << budget;
    EXPECT_EQ(inB, alone(1, o)) << "budget " << budget;
    EXPECT_EQ(basic, 2);
    EXPECT_EQ(r.Roles[0], SeedRole::Basic);
    EXPECT_EQ(r.Roles[1], SeedRole::Basic);
    EXPECT_EQ(r.Seeds[0] < na, areaA > areaB);
    if (budget == 20)
    {
      EXPECT_EQ(inA.size(), 6u); // five arms and the body
      EXPECT_EQ(inB.size(), 7u);
    }
  }
  // A component under SmallComponentAreaFraction of the mesh gets one seed.
  SeedOptions small = Paper;
  small.SmallComponentAreaFraction = std::max(areaA, areaB) / (areaA + areaB) - 1e-9;
  const SeedResult one = SelectSeeds(topo, m.V, p.FP.AverageGeodesicDistance, p.FP.FeaturePoint, small);
  std::set<Index> inSmaller;
  for (Index v : one.Seeds)
  {
    if ((v < na) == (areaA < areaB))
    {
      inSmaller.insert(v);
    }
  }
  EXPECT_EQ(inSmaller.size(), 1u);
  EXPECT_EQ(one.Seeds.size(), 1u + alone(areaA < areaB ? 1 : 0, Paper).size());
  // A component without candidates gets its centre (rule on) or nothing.
  std::vector<unsigned char> f = p.FP.FeaturePoint;
  std::fill(f.begin(), f.begin() + na, 0);
  const SeedResult nc = SelectSeeds(topo, m.V, p.FP.AverageGeodesicDistance, f, Paper);
  EXPECT_EQ(std::count(nc.Seeds.begin(), nc.Seeds.end(), p.S.Centres[0]), 1);
  SeedOptions off = Paper;
  off.CentreRule = false;
  const SeedResult nc2 = SelectSeeds(topo, m.V, p.FP.AverageGeodesicDistance, f, off);
  for (Index v : nc2.Seeds)
  {
    EXPECT_GE(v, na);
  }
}

TEST(Seeds, IsolatedVertexHasNoCentre)
{
  const Mesh s = Icosphere(1.0, 2);
  Mesh m;
  m.V.resize(s.V.rows() + 1, 3);
  m.V << s.V, Eigen::RowVector3d(5, 5, 5);
  m.F = s.F;
  const Pipeline p = RunPipeline(m);
  EXPECT_EQ(p.S.Centres.size(), 1u);
  for (Index v : p.S.Seeds)
  {
    EXPECT_LT(v, static_cast<Index>(s.V.rows()));
  }
}

TEST(Seeds, DeterministicAndInvariant)
{
  const ArmShape s = SphereWithArms(6);
  const Pipeline ref = RunPipeline(s.M);
  const Pipeline again = RunPipeline(s.M);
  EXPECT_EQ(ref.S.Seeds, again.S.Seeds);
  EXPECT_EQ(ref.S.Roles, again.S.Roles);
  // Rotation + translation.
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(2.1, Eigen::Vector3d(1, 0.3, -0.6).normalized()).toRotationMatrix();
  Mesh r = s.M;
  r.V = (s.M.V * rot.transpose()).rowwise() + Eigen::RowVector3d(-4, 1, 2);
  const Pipeline pr = RunPipeline(r);
  EXPECT_EQ(pr.S.Seeds, ref.S.Seeds);
  EXPECT_EQ(pr.S.Roles, ref.S.Roles);
  // Uniform scaling (RadiusFactor is relative).
  Mesh sc = s.M;
  sc.V *= 0.01;
  const Pipeline ps = RunPipeline(sc);
  EXPECT_EQ(ps.S.Seeds, ref.S.Seeds);
  EXPECT_EQ(ps.S.Roles, ref.S.Roles);
  // Renumbering.
  std::vector<Index> newId;
  const Mesh pm = Renumber(s.M, newId, 3);
  const Pipeline pp = RunPipeline(pm);
  ASSERT_EQ(pp.S.Seeds.size(), ref.S.Seeds.size());
  for (size_t i = 0; i < ref.S.Seeds.size(); ++i)
  {
    EXPECT_EQ(pp.S.Seeds[i], newId[ref.S.Seeds[i]]);
  }
  EXPECT_EQ(pp.S.Roles, ref.S.Roles);
  EXPECT_EQ(pp.S.Centres[0], newId[ref.S.Centres[0]]);
}

TEST(Seeds, BadInputThrows)
{
  const Mesh m = Icosphere(1.0, 2);
  const TriMeshTopology topo(m.V, m.F);
  const Index nv = topo.NumVertices();
  std::vector<double> A(nv, 1.0);
  std::vector<unsigned char> f(nv, 0);
  f[3] = 1;
  auto expectThrow = [&](const SeedOptions& o) { EXPECT_THROW(SelectSeeds(topo, m.V, A, f, o), Error); };
  SeedOptions o = Paper;
  o.Radius = -1.0;
  expectThrow(o);
  o = {};
  o.Radius = std::nan("");
  expectThrow(o);
  o = {};
  o.RadiusFactor = -0.1;
  expectThrow(o);
  o = {};
  o.RadiusFactor = std::numeric_limits<double>::infinity();
  expectThrow(o);
  o = {};
  o.MaximumNumberOfSeeds = 0;
  expectThrow(o);
  o = {};
  o.CentreConcavity = 0.0;
  expectThrow(o);
  o = {};
  o.CentreCurvatureFloor = -1.0;
  expectThrow(o);
  std::vector<double> shortA(nv - 1, 1.0);
  EXPECT_THROW(SelectSeeds(topo, m.V, shortA, f), Error);
  std::vector<unsigned char> shortF(nv + 1, 0);
  EXPECT_THROW(SelectSeeds(topo, m.V, A, shortF), Error);
  const Points fewer = m.V.topRows(nv - 1);
  EXPECT_THROW(SelectSeeds(topo, fewer, A, f), Error);
  std::vector<double> nanA = A;
  nanA[7] = std::nan("");
  EXPECT_THROW(SelectSeeds(topo, m.V, nanA, f), Error);
  EXPECT_NO_THROW(SelectSeeds(topo, m.V, A, f));
}

TEST(Seeds, Abort)
{
  const ArmShape s = SphereWithArms(4, 3);
  const FeaturePointResult fp = ComputeFeaturePoints(s.M.V, s.M.F);
  const TriMeshTopology topo(s.M.V, s.M.F);
  std::vector<double> seen;
  SelectSeeds(topo, s.M.V, fp.AverageGeodesicDistance, fp.FeaturePoint, {}, [&seen](double x) {
    seen.push_back(x);
    return true;
  });
  ASSERT_GE(seen.size(), 3u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), 1.0);
  for (size_t stopAt = 1; stopAt <= 3; ++stopAt)
  {
    size_t calls = 0;
    EXPECT_THROW(SelectSeeds(topo, s.M.V, fp.AverageGeodesicDistance, fp.FeaturePoint, {},
                   [&](double) { return ++calls < stopAt; }),
      Aborted);
  }
}

// PSB smoke test: a plausible number of seeds on a real mesh.
TEST(Seeds, PSBMesh)
{
  Mesh m;
  const std::string path = SharedDataDir() + "/data/psb/off/241.off";
  if (!LoadOFF(path, m))
  {
    GTEST_SKIP() << "PSB data not found at " << path << " (set MESHSEG_SHARED_DIR)";
  }
  const Pipeline p = RunPipeline(m);
  EXPECT_GE(p.S.Seeds.size(), 2u);
  EXPECT_LE(p.S.Seeds.size(), static_cast<size_t>(Paper.MaximumNumberOfSeeds) + 1);
}
