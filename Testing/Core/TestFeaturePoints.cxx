// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg/FeaturePoints.h (average geodesic distance, eq. 1, and
// candidate feature points, eq. 2, of Jiao, Zhang, Wu 2015).
#include "meshseg/FeaturePoints.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numeric>
#include <random>
#include <set>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{


Index CountCandidates(const FeaturePointResult& r)
{
  return static_cast<Index>(std::count(r.FeaturePoint.begin(), r.FeaturePoint.end(), 1));
}

double Pearson(const std::vector<double>& a, const std::vector<double>& b)
{
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

} // namespace

// A unit sphere: A(p) = mean geodesic distance = pi r / 2 (the polar angle
// theta has density sin(theta) / 2). Exact geodesics on a fine icosphere are
// slightly shorter than on the sphere (chords), heat distances err by about
// 1%: tolerance 2%.
TEST(FeaturePoints, SphereAverageIsPiROverTwo)
{
  const double r = 1.7;
  const Mesh m = Icosphere(r, 3);
  FeaturePointOptions all;
  all.Mode = AverageGeodesicMode::All;
  all.Method = GeodesicMethod::Heat;
  const FeaturePointResult a = ComputeFeaturePoints(m.V, m.F, all);
  for (double x : a.AverageGeodesicDistance)
  {
    EXPECT_NEAR(x, kPi * r / 2, 0.02 * kPi * r / 2);
  }
  EXPECT_EQ(static_cast<Index>(a.SampleVertices.size()), static_cast<Index>(m.V.rows()));
  // Sampled with exact geodesics approximates the same integral.
  FeaturePointOptions ex;
  ex.Method = GeodesicMethod::Exact;
  const FeaturePointResult s = ComputeFeaturePoints(m.V, m.F, ex);
  for (double x : s.AverageGeodesicDistance)
  {
    EXPECT_NEAR(x, kPi * r / 2, 0.02 * kPi * r / 2);
  }
}

// Sampled with every vertex as sample reproduces All exactly up to the
// symmetry of the distance (exact with Dijkstra: d(p, q) = d(q, p)).
TEST(FeaturePoints, SampledWithAllVerticesEqualsAll)
{
  const ArmShape s = SphereWithArms(3, 2);
  FeaturePointOptions all;
  all.Mode = AverageGeodesicMode::All;
  all.Method = GeodesicMethod::Dijkstra;
  FeaturePointOptions smp = all;
  smp.Mode = AverageGeodesicMode::Sampled;
  smp.NumberOfSamples = 100000; // clamped to #V
  const FeaturePointResult a = ComputeFeaturePoints(s.M.V, s.M.F, all);
  const FeaturePointResult b = ComputeFeaturePoints(s.M.V, s.M.F, smp);
  ASSERT_EQ(static_cast<Index>(b.SampleVertices.size()), static_cast<Index>(s.M.V.rows()));
  std::set<Index> distinct(b.SampleVertices.begin(), b.SampleVertices.end());
  EXPECT_EQ(distinct.size(), b.SampleVertices.size());
  for (size_t v = 0; v < a.AverageGeodesicDistance.size(); ++v)
  {
    // fields are stored as float: relative 1e-6
    EXPECT_NEAR(a.AverageGeodesicDistance[v], b.AverageGeodesicDistance[v], 1e-6 * a.AverageGeodesicDistance[v]);
  }
}

TEST(FeaturePoints, SampledCloseToAll)
{
  const ArmShape s = SphereWithArms(4, 3);
  FeaturePointOptions all;
  all.Mode = AverageGeodesicMode::All;
  const FeaturePointResult a = ComputeFeaturePoints(s.M.V, s.M.F, all);
  const FeaturePointResult b = ComputeFeaturePoints(s.M.V, s.M.F);
  EXPECT_GT(Pearson(a.AverageGeodesicDistance, b.AverageGeodesicDistance), 0.995);
  FeaturePointOptions few;
  few.NumberOfSamples = 4;
  const FeaturePointResult c = ComputeFeaturePoints(s.M.V, s.M.F, few);
  EXPECT_EQ(c.SampleVertices.size(), 4u);
  // More samples should not be worse than very few.
  EXPECT_GT(Pearson(a.AverageGeodesicDistance, b.AverageGeodesicDistance),
    Pearson(a.AverageGeodesicDistance, c.AverageGeodesicDistance));
}

// Heat against Exact on the arm shape: A differs by the heat method's error
// (about 1% of the distances on meshes of this quality).
TEST(FeaturePoints, HeatCloseToExact)
{
  const ArmShape s = SphereWithArms(3, 4);
  FeaturePointOptions h, e;
  h.NumberOfSamples = 32;
  e.NumberOfSamples = 32;
  e.Method = GeodesicMethod::Exact;
  const FeaturePointResult a = ComputeFeaturePoints(s.M.V, s.M.F, h);
  const FeaturePointResult b = ComputeFeaturePoints(s.M.V, s.M.F, e);
  double rel = 0.0;
  for (size_t v = 0; v < a.AverageGeodesicDistance.size(); ++v)
  {
    rel += std::abs(a.AverageGeodesicDistance[v] - b.AverageGeodesicDistance[v]) / b.AverageGeodesicDistance[v];
  }
  rel /= static_cast<double>(a.AverageGeodesicDistance.size());
  std::printf("Heat vs Exact on arms: r = %.5f, mean relative difference %.4f\n",
    Pearson(a.AverageGeodesicDistance, b.AverageGeodesicDistance), rel);
  EXPECT_LT(rel, 0.02);
  EXPECT_GT(Pearson(a.AverageGeodesicDistance, b.AverageGeodesicDistance), 0.995);
}

// Every arm tip is a candidate (up to one ring),
// for k = 2..8, and the normalised A is in [0, 1] with both ends attained.
TEST(FeaturePoints, ArmTipsAreCandidates)
{
  for (int k = 2; k <= 8; ++k)
  {
    SCOPED_TRACE("k = " + std::to_string(k));
    const ArmShape s = SphereWithArms(k);
    const FeaturePointResult r = ComputeFeaturePoints(s.M.V, s.M.F);
    const TriMeshTopology topo(s.M.V, s.M.F);
    for (int i = 0; i < k; ++i)
    {
      // The mesh tip of arm i: its vertex farthest from the origin.
      Index tip = -1;
      for (Index v = 0; v < s.M.V.rows(); ++v)
      {
        if (s.Region(v) == i && (tip < 0 || s.M.V.row(v).norm() > s.M.V.row(tip).norm()))
        {
          tip = v;
        }
      }
      ASSERT_GE(tip, 0);
      // The tip or one of its one-ring neighbours is a candidate (the
      // maximum of A need not be the vertex of largest radius on a discrete
      // tip; it is within one ring of it).
      bool found = r.FeaturePoint[tip] != 0;
      for (Index u : topo.OneRing(tip))
      {
        found = found || r.FeaturePoint[u] != 0;
      }
      EXPECT_TRUE(found) << "arm " << i;
    }
    const auto [lo, hi] = std::minmax_element(
      r.NormalizedAverageGeodesicDistance.begin(), r.NormalizedAverageGeodesicDistance.end());
    EXPECT_EQ(*lo, 0.0);
    EXPECT_EQ(*hi, 1.0);
    // The global maximum of A is the tip of the longest arm.
    const Index vmax = static_cast<Index>(std::max_element(r.AverageGeodesicDistance.begin(),
                                            r.AverageGeodesicDistance.end()) -
      r.AverageGeodesicDistance.begin());
    EXPECT_EQ(s.Region(vmax), k - 1);
  }
}

// Cube: the 8 corners are candidates (strict local maxima of A).
TEST(FeaturePoints, CubeCornersAreCandidates)
{
  const Mesh m = CubeSurface(8, 2.0);
  const FeaturePointResult r = ComputeFeaturePoints(m.V, m.F);
  int corners = 0;
  for (Index v = 0; v < m.V.rows(); ++v)
  {
    const bool corner = (m.V.row(v).array() == 0.0 || m.V.row(v).array() == 2.0).all();
    if (corner)
    {
      ++corners;
      EXPECT_EQ(r.FeaturePoint[v], 1) << "corner " << v;
    }
  }
  EXPECT_EQ(corners, 8);
}

// Candidates are exactly the strict one-ring maxima of A (eq. 2).
TEST(FeaturePoints, CandidatesAreStrictLocalMaxima)
{
  const ArmShape s = SphereWithArms(5, 3);
  const FeaturePointResult r = ComputeFeaturePoints(s.M.V, s.M.F);
  const TriMeshTopology topo(s.M.V, s.M.F);
  for (Index v = 0; v < topo.NumVertices(); ++v)
  {
    bool isMax = true;
    for (Index u : topo.OneRing(v))
    {
      isMax = isMax && r.AverageGeodesicDistance[v] > r.AverageGeodesicDistance[u];
    }
    EXPECT_EQ(r.FeaturePoint[v], isMax ? 1 : 0);
  }
}

// Components are independent; isolated vertices get A = 0, no candidate.
TEST(FeaturePoints, ComponentsAndIsolatedVertices)
{
  const ArmShape a = SphereWithArms(3, 3), b = SphereWithArms(5, 3);
  Mesh ab = Concatenate(a.M, b.M);
  // Append an isolated vertex.
  Mesh m;
  m.V.resize(ab.V.rows() + 1, 3);
  m.V << ab.V, Eigen::RowVector3d(10, 10, 10);
  m.V.block(a.M.V.rows(), 0, b.M.V.rows(), 3).rowwise() += Eigen::RowVector3d(8, 0, 0);
  m.F = ab.F;
  // Dijkstra: distances in one component do not depend on the others (the
  // heat method's time step uses the mean edge length of the whole mesh).
  FeaturePointOptions o;
  o.Method = GeodesicMethod::Dijkstra;
  const FeaturePointResult r = ComputeFeaturePoints(m.V, m.F, o);
  const Index iso = static_cast<Index>(m.V.rows()) - 1;
  EXPECT_EQ(r.AverageGeodesicDistance[iso], 0.0);
  EXPECT_EQ(r.NormalizedAverageGeodesicDistance[iso], 0.0);
  EXPECT_EQ(r.FeaturePoint[iso], 0);
  // Each component alone gives the same A.
  const FeaturePointResult ra = ComputeFeaturePoints(a.M.V, a.M.F, o);
  Points vb = b.M.V;
  vb.rowwise() += Eigen::RowVector3d(8, 0, 0);
  const FeaturePointResult rb = ComputeFeaturePoints(vb, b.M.F, o);
  const Index na = static_cast<Index>(a.M.V.rows());
  for (Index v = 0; v < na; ++v)
  {
    EXPECT_NEAR(r.AverageGeodesicDistance[v], ra.AverageGeodesicDistance[v], 1e-12);
    EXPECT_EQ(r.FeaturePoint[v], ra.FeaturePoint[v]);
  }
  for (Index v = 0; v < static_cast<Index>(b.M.V.rows()); ++v)
  {
    EXPECT_NEAR(r.AverageGeodesicDistance[na + v], rb.AverageGeodesicDistance[v], 1e-12);
    EXPECT_EQ(r.FeaturePoint[na + v], rb.FeaturePoint[v]);
  }
  // 64 samples per component.
  EXPECT_EQ(r.SampleVertices.size(), 2u * 64u);
  for (Index v : r.SampleVertices)
  {
    EXPECT_NE(v, iso);
  }
}

TEST(FeaturePoints, Deterministic)
{
  const ArmShape s = SphereWithArms(6, 3);
  const FeaturePointResult a = ComputeFeaturePoints(s.M.V, s.M.F);
  const FeaturePointResult b = ComputeFeaturePoints(s.M.V, s.M.F);
  EXPECT_EQ(a.AverageGeodesicDistance, b.AverageGeodesicDistance);
  EXPECT_EQ(a.FeaturePoint, b.FeaturePoint);
  EXPECT_EQ(a.SampleVertices, b.SampleVertices);
}

TEST(FeaturePoints, InvariantToRotationScalingRenumbering)
{
  const ArmShape s = SphereWithArms(5, 3);
  const FeaturePointResult ref = ComputeFeaturePoints(s.M.V, s.M.F);
  // Rotation + translation.
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -1, 0.4).normalized()).toRotationMatrix();
  Points vr = (s.M.V * rot.transpose()).rowwise() + Eigen::RowVector3d(3, -2, 5);
  const FeaturePointResult r = ComputeFeaturePoints(vr, s.M.F);
  EXPECT_EQ(r.FeaturePoint, ref.FeaturePoint);
  EXPECT_EQ(r.SampleVertices, ref.SampleVertices);
  // Uniform scaling: A scales, candidates do not change.
  const Points vs = 3.5 * s.M.V;
  const FeaturePointResult sc = ComputeFeaturePoints(vs, s.M.F);
  EXPECT_EQ(sc.FeaturePoint, ref.FeaturePoint);
  for (size_t v = 0; v < ref.AverageGeodesicDistance.size(); ++v)
  {
    EXPECT_NEAR(r.AverageGeodesicDistance[v], ref.AverageGeodesicDistance[v], 1e-6 * ref.AverageGeodesicDistance[v]);
    EXPECT_NEAR(sc.AverageGeodesicDistance[v], 3.5 * ref.AverageGeodesicDistance[v],
      1e-6 * sc.AverageGeodesicDistance[v]);
  }
  // Renumbering of vertices and faces.
  std::vector<Index> newId;
  const Mesh p = Renumber(s.M, newId, 11);
  const FeaturePointResult rp = ComputeFeaturePoints(p.V, p.F);
  for (size_t v = 0; v < newId.size(); ++v)
  {
    EXPECT_NEAR(rp.AverageGeodesicDistance[newId[v]], ref.AverageGeodesicDistance[v],
      1e-6 * ref.AverageGeodesicDistance[v]);
    EXPECT_EQ(rp.FeaturePoint[newId[v]], ref.FeaturePoint[v]);
  }
  ASSERT_EQ(rp.SampleVertices.size(), ref.SampleVertices.size());
  for (size_t i = 0; i < ref.SampleVertices.size(); ++i)
  {
    EXPECT_EQ(rp.SampleVertices[i], newId[ref.SampleVertices[i]]);
  }
}

TEST(FeaturePoints, BadInputThrows)
{
  const Mesh m = Icosphere(1.0, 1);
  FeaturePointOptions o;
  o.NumberOfSamples = 0;
  EXPECT_THROW(ComputeFeaturePoints(m.V, m.F, o), Error);
  o.NumberOfSamples = -5;
  EXPECT_THROW(ComputeFeaturePoints(m.V, m.F, o), Error);
  o = FeaturePointOptions{};
  o.Mode = static_cast<AverageGeodesicMode>(7);
  EXPECT_THROW(ComputeFeaturePoints(m.V, m.F, o), Error);
  o = FeaturePointOptions{};
  o.Method = static_cast<GeodesicMethod>(9);
  EXPECT_THROW(ComputeFeaturePoints(m.V, m.F, o), Error);
  Triangles bad = m.F;
  bad(3, 1) = static_cast<Index>(m.V.rows()) + 2;
  EXPECT_THROW(ComputeFeaturePoints(m.V, bad), Error);
  Points nan = m.V;
  nan(2, 0) = std::nan("");
  EXPECT_THROW(ComputeFeaturePoints(nan, m.F), Error);
  GeodesicSolver solver(m.V, m.F, GeodesicMethod::Heat);
  const Points fewer = m.V.topRows(m.V.rows() - 1);
  EXPECT_THROW(ComputeFeaturePoints(solver, fewer), Error);
  // NumberOfSamples is ignored (not validated) in mode All.
  o = FeaturePointOptions{};
  o.Mode = AverageGeodesicMode::All;
  o.NumberOfSamples = 0;
  EXPECT_NO_THROW(ComputeFeaturePoints(m.V, m.F, o));
}

TEST(FeaturePoints, ProgressAndAbort)
{
  const ArmShape s = SphereWithArms(3, 3);
  std::vector<double> seen;
  const FeaturePointResult r = ComputeFeaturePoints(s.M.V, s.M.F, {}, [&seen](double x) {
    seen.push_back(x);
    return true;
  });
  ASSERT_GT(seen.size(), 10u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GE(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  int calls = 0;
  EXPECT_THROW(ComputeFeaturePoints(s.M.V, s.M.F, {}, [&calls](double) { return ++calls < 5; }), Aborted);
  FeaturePointOptions all;
  all.Mode = AverageGeodesicMode::All;
  calls = 0;
  EXPECT_THROW(ComputeFeaturePoints(s.M.V, s.M.F, all, [&calls](double) { return ++calls < 20; }), Aborted);
  EXPECT_EQ(calls, 20);
}

// PSB smoke test: candidates exist and A is finite on a real mesh.
TEST(FeaturePoints, PSBMesh)
{
  Mesh m;
  const std::string path = SharedDataDir() + "/data/psb/off/341.off";
  if (!LoadOFF(path, m))
  {
    GTEST_SKIP() << "PSB data not found at " << path << " (set MESHSEG_SHARED_DIR)";
  }
  const FeaturePointResult r = ComputeFeaturePoints(m.V, m.F);
  EXPECT_GT(CountCandidates(r), 0);
  for (double x : r.AverageGeodesicDistance)
  {
    EXPECT_TRUE(std::isfinite(x));
    EXPECT_GT(x, 0.0);
  }
}
