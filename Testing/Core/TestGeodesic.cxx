// SPDX-License-Identifier: BSD-3-Clause
// Tests of DijkstraGeodesic.h, ExactGeodesic.h and Geodesic.h.
#include "meshseg/DijkstraGeodesic.h"
#include "meshseg/ExactGeodesic.h"
#include "meshseg/Geodesic.h"
#if __has_include("meshseg/HeatGeodesic.h")
#include "meshseg/HeatGeodesic.h"
#endif
#include "meshseg/Topology.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dirent.h>
#include <limits>
#include <string>
#include <vector>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{
const double kInf = std::numeric_limits<double>::infinity();

std::vector<double> Exact(const Mesh& m, const std::vector<Index>& src, double maxD = kInf,
  std::vector<Index>* lab = nullptr)
{
  TriMeshTopology t(m.V, m.F);
  ExactGeodesicSolver s(t, m.V);
  std::vector<double> d;
  s.Compute(src, maxD, d, lab);
  return d;
}

std::vector<double> Dijkstra(const Mesh& m, const std::vector<Index>& src)
{
  TriMeshTopology t(m.V, m.F);
  DijkstraGeodesicSolver s(t, m.V);
  std::vector<double> d;
  s.Compute(src, d);
  return d;
}

// Max relative error against Euclidean distance from vertex s (planar meshes).
double MaxRelativeEuclideanError(const Mesh& m, Index s)
{
  const std::vector<double> d = Exact(m, { s });
  double worst = 0.0;
  for (Index v = 0; v < m.V.rows(); ++v)
  {
    const double e = (m.V.row(v) - m.V.row(s)).norm();
    worst = std::max(worst, std::abs(d[v] - e) / std::max(e, 1e-300));
    if (v == s)
    {
      EXPECT_EQ(d[v], 0.0);
    }
  }
  return worst;
}

// A flat cone with total angle theta = 3 pi at its apex (vertex 0): n
// triangles (apex, rim i, rim i+1) with apex angle theta / n, rim at distance
// R, embedded in 3D with a zig-zag rim. Rim vertex i has intrinsic polar angle
// i theta / n.
Mesh SaddleFan(int n, double R, double theta)
{
  const double step = theta / n, azimuth = 2 * kPi / n;
  const double c2 = (1.0 + std::cos(step)) / (1.0 + std::cos(azimuth));
  const double beta = std::acos(std::sqrt(c2));
  std::vector<Eigen::Vector3d> p = { Eigen::Vector3d::Zero() };
  for (int i = 0; i < n; ++i)
  {
    const double b = (i % 2 == 0) ? beta : -beta;
    p.emplace_back(R * std::cos(b) * std::cos(i * azimuth), R * std::cos(b) * std::sin(i * azimuth),
      R * std::sin(b));
  }
  std::vector<Eigen::Vector3i> t;
  for (int i = 0; i < n; ++i)
  {
    t.emplace_back(0, 1 + i, 1 + (i + 1) % n);
  }
  return MakeMesh(p, t);
}

// L-shaped planar domain [0,2]^2 minus (1,2]x(1,2], cells of size 1/n.
Mesh LShape(int n)
{
  const Mesh g = PlanarGrid(2 * n, 2 * n, 2.0, 2.0, 0.0, true, 5);
  std::vector<Eigen::Vector3i> t;
  for (Eigen::Index f = 0; f < g.F.rows(); ++f)
  {
    const Eigen::RowVector3d c = (g.V.row(g.F(f, 0)) + g.V.row(g.F(f, 1)) + g.V.row(g.F(f, 2))) / 3.0;
    if (!(c(0) > 1.0 && c(1) > 1.0))
    {
      t.emplace_back(g.F(f, 0), g.F(f, 1), g.F(f, 2));
    }
  }
  Mesh m;
  m.V = g.V;
  m.F.resize(static_cast<Eigen::Index>(t.size()), 3);
  for (size_t i = 0; i < t.size(); ++i)
  {
    m.F.row(static_cast<Eigen::Index>(i)) = t[i].transpose();
  }
  return m; // vertices of the removed square stay as isolated vertices
}
} // namespace

TEST(ExactGeodesic, PlanarRegularGrid)
{
  const int n = 20;
  const Mesh m = PlanarGrid(n, n, 1.0, 1.0);
  const Index interior = 7 * (n + 1) + 11, corner = 0, edge = 13;
  EXPECT_LT(MaxRelativeEuclideanError(m, interior), 1e-9);
  EXPECT_LT(MaxRelativeEuclideanError(m, corner), 1e-9);
  EXPECT_LT(MaxRelativeEuclideanError(m, edge), 1e-9);
}

TEST(ExactGeodesic, PlanarJitteredRandomDiagonals)
{
  for (unsigned seed : { 1u, 2u, 3u })
  {
    const int n = 16;
    const Mesh m = PlanarGrid(n, n, 2.0, 1.0, 0.24, true, seed);
    // A valid planar triangulation (no fold-over), else Euclidean distance
    // would not be the answer.
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    {
      const Eigen::RowVector3d a = m.V.row(m.F(f, 0));
      ASSERT_GT((m.V.row(m.F(f, 1)) - a).cross(m.V.row(m.F(f, 2)) - a)(2), 0.0);
    }
    const Index interior = 8 * (n + 1) + 5, corner = n, boundary = 4 * (n + 1);
    EXPECT_LT(MaxRelativeEuclideanError(m, interior), 1e-9) << "seed " << seed;
    EXPECT_LT(MaxRelativeEuclideanError(m, corner), 1e-9) << "seed " << seed;
    EXPECT_LT(MaxRelativeEuclideanError(m, boundary), 1e-9) << "seed " << seed;
  }
}

TEST(ExactGeodesic, NonConvexBoundaryLShape)
{
  // Shortest paths that would leave the domain bend around the reflex corner
  // (1, 1): d = |s c| + |c p|.
  const int n = 8;
  const Mesh m = LShape(n);
  const Index s = 2 * (2 * n + 1) + 14; // (1.75, 0.25)
  const std::vector<double> d = Exact(m, { s });
  const Eigen::RowVector2d sp(m.V(s, 0), m.V(s, 1)), c(1.0, 1.0);
  TriMeshTopology t(m.V, m.F);
  int bent = 0;
  for (Index v = 0; v < m.V.rows(); ++v)
  {
    if (t.IsIsolated(v))
    {
      EXPECT_EQ(d[v], kInf);
      continue;
    }
    const Eigen::RowVector2d p(m.V(v, 0), m.V(v, 1));
    bool visible = true;
    for (int k = 1; k < 2000; ++k)
    {
      const Eigen::RowVector2d q = sp + (p - sp) * (k / 2000.0);
      if (q(0) > 1.0 + 1e-9 && q(1) > 1.0 + 1e-9)
      {
        visible = false;
      }
    }
    const double expect = visible ? (p - sp).norm() : (c - sp).norm() + (p - c).norm();
    bent += !visible;
    EXPECT_NEAR(d[v], expect, 1e-9 * expect) << "vertex " << v;
  }
  EXPECT_GT(bent, 10);
}

TEST(ExactGeodesic, SaddleVertexCone)
{
  // Total angle 3 pi at the apex: rim points further apart than pi (both
  // ways round) are joined through the apex (d = 2R), closer ones by a chord.
  const int n = 24;
  const double R = 1.3, theta = 3 * kPi;
  const Mesh m = SaddleFan(n, R, theta);
  for (Index s : { 1, 6 })
  {
    const std::vector<double> d = Exact(m, { s });
    EXPECT_NEAR(d[0], R, 1e-12);
    for (int k = 0; k < n; ++k)
    {
      const double a = std::abs(k - (s - 1)) * theta / n;
      const double sep = std::min(a, theta - a);
      const double expect = sep <= kPi ? 2 * R * std::sin(sep / 2) : 2 * R;
      EXPECT_NEAR(d[1 + k], expect, 1e-9 * std::max(expect, 1.0)) << "rim " << k;
    }
  }
}

TEST(ExactGeodesic, CubeUnfolding)
{
  const int n = 8;
  const Mesh m = CubeSurface(n, 1.0);
  // Source at the centre of the bottom face z = 0.
  Index s = -1;
  for (Index v = 0; v < m.V.rows(); ++v)
  {
    if ((m.V.row(v) - Eigen::RowVector3d(0.5, 0.5, 0.0)).norm() < 1e-12)
    {
      s = v;
    }
  }
  ASSERT_GE(s, 0);
  const std::vector<double> d = Exact(m, { s });
  int adjacent = 0, opposite = 0;
  for (Index v = 0; v < m.V.rows(); ++v)
  {
    const double x = m.V(v, 0), y = m.V(v, 1), z = m.V(v, 2);
    if (z < 1e-12)
    {
      EXPECT_NEAR(d[v], std::hypot(x - 0.5, y - 0.5), 1e-9);
    }
    else if (x < 1e-12 && z < 1 - 1e-12)
    {
      // Adjacent face x = 0 unfolded about the shared edge: (0, y, z) -> (-z, y).
      const double e = std::hypot(0.5 + z, y - 0.5);
      EXPECT_NEAR(d[v], e, 1e-9 * e);
      ++adjacent;
    }
    else if (z > 1 - 1e-12)
    {
      // Opposite face: unfold through one of the four side faces.
      const double e = std::min({ std::hypot(1.5 + x, y - 0.5), std::hypot(2.5 - x, y - 0.5),
        std::hypot(1.5 + y, x - 0.5), std::hypot(2.5 - y, x - 0.5) });
      EXPECT_NEAR(d[v], e, 1e-9 * e) << x << " " << y;
      ++opposite;
    }
  }
  EXPECT_EQ(adjacent, n * (n + 1) - (n + 1)); // face x=0 minus its top row
  EXPECT_EQ(opposite, (n + 1) * (n + 1));
}

TEST(ExactGeodesic, SphereConverges)
{
  const double r = 2.0;
  double err[2];
  const int levels[2] = { 2, 4 };
  for (int i = 0; i < 2; ++i)
  {
    const Mesh m = Icosphere(r, levels[i]);
    const std::vector<double> d = Exact(m, { 0 });
    err[i] = 0.0;
    const Eigen::RowVector3d n0 = m.V.row(0).normalized();
    for (Index v = 0; v < m.V.rows(); ++v)
    {
      const double ang = std::acos(std::max(-1.0, std::min(1.0, n0.dot(m.V.row(v).normalized()))));
      err[i] = std::max(err[i], std::abs(d[v] - r * ang));
    }
  }
  std::printf("[          ] icosphere r=%g: max |exact - r*angle| = %.3e (level 2), %.3e (level 4)\n", r,
    err[0], err[1]);
  EXPECT_LT(err[1], err[0]);
  EXPECT_LT(err[1], 0.01 * r);
}

TEST(ExactGeodesic, DijkstraIsUpperBound)
{
  const std::vector<Mesh> meshes = { Torus(2.0, 0.7, 32, 12), Capsule(0.5, 2.0, 24, 6, 6), Saddle(14),
    PlanarGrid(12, 9, 1.0, 1.0, 0.2, true, 9), RandomlyFlipFaces(UVSphere(1.0, 20, 10), 2) };
  for (size_t i = 0; i < meshes.size(); ++i)
  {
    const Mesh& m = meshes[i];
    const std::vector<Index> src = { 0, static_cast<Index>(m.V.rows() / 2) };
    const std::vector<double> de = Exact(m, src), dd = Dijkstra(m, src);
    int strictly = 0;
    for (Index v = 0; v < m.V.rows(); ++v)
    {
      ASSERT_LE(de[v], dd[v] + 1e-12 * std::max(1.0, dd[v])) << "mesh " << i << " vertex " << v;
      // Exact is no shorter than the straight line through space.
      const double chord = std::min((m.V.row(v) - m.V.row(src[0])).norm(), (m.V.row(v) - m.V.row(src[1])).norm());
      ASSERT_GE(de[v], chord * (1 - 1e-12));
      strictly += de[v] < dd[v] - 1e-9;
    }
    EXPECT_GT(strictly, m.V.rows() / 4) << "mesh " << i;
  }
}

TEST(ExactGeodesic, MultiSourceIsMinimumAndLabels)
{
  const Mesh m = Capsule(0.5, 3.0, 24, 6, 10);
  TriMeshTopology t(m.V, m.F);
  ExactGeodesicSolver solver(t, m.V);
  const std::vector<Index> src = { 3, static_cast<Index>(m.V.rows()) - 5, 200 };
  std::vector<double> multi;
  std::vector<Index> lab;
  solver.Compute(src, kInf, multi, &lab);
  std::vector<std::vector<double>> single(src.size());
  for (size_t i = 0; i < src.size(); ++i)
  {
    solver.Compute({ src[i] }, kInf, single[i]);
  }
  for (Index v = 0; v < m.V.rows(); ++v)
  {
    double mn = kInf;
    for (const auto& s : single)
    {
      mn = std::min(mn, s[v]);
    }
    EXPECT_NEAR(multi[v], mn, 1e-10 * std::max(1.0, mn));
    ASSERT_GE(lab[v], 0);
    ASSERT_LT(lab[v], 3);
    EXPECT_NEAR(single[lab[v]][v], multi[v], 1e-10 * std::max(1.0, mn)) << "vertex " << v;
  }
  for (size_t i = 0; i < src.size(); ++i)
  {
    EXPECT_EQ(lab[src[i]], static_cast<Index>(i));
  }
  // Same with Dijkstra.
  DijkstraGeodesicSolver dj(t, m.V);
  std::vector<double> dm;
  std::vector<Index> dl;
  dj.Compute(src, dm, &dl);
  for (size_t i = 0; i < src.size(); ++i)
  {
    dj.Compute({ src[i] }, single[i]);
  }
  for (Index v = 0; v < m.V.rows(); ++v)
  {
    double mn = kInf;
    for (const auto& s : single)
    {
      mn = std::min(mn, s[v]);
    }
    EXPECT_EQ(dm[v], mn);
    EXPECT_EQ(single[dl[v]][v], dm[v]);
  }
}

TEST(ExactGeodesic, MaxDistance)
{
  const Mesh m = Torus(2.0, 0.6, 40, 14);
  TriMeshTopology t(m.V, m.F);
  ExactGeodesicSolver solver(t, m.V);
  DijkstraGeodesicSolver dj(t, m.V);
  std::vector<double> full, cut, dfull, dcut;
  std::vector<Index> lab, labFull;
  solver.Compute({ 5, 300 }, kInf, full, &labFull);
  dj.Compute({ 5, 300 }, dfull);
  const double cap = 1.7;
  solver.Compute({ 5, 300 }, cap, cut, &lab);
  dj.Compute({ 5, 300 }, dcut, nullptr, cap);
  int below = 0, beyond = 0;
  for (Index v = 0; v < m.V.rows(); ++v)
  {
    if (full[v] <= cap)
    {
      EXPECT_DOUBLE_EQ(cut[v], full[v]);
      EXPECT_EQ(lab[v], labFull[v]);
      ++below;
    }
    else
    {
      EXPECT_EQ(cut[v], kInf);
      EXPECT_EQ(lab[v], -1);
      ++beyond;
    }
    EXPECT_EQ(dcut[v], dfull[v] <= cap ? dfull[v] : kInf);
  }
  EXPECT_GT(below, 20);
  EXPECT_GT(beyond, 20);
  solver.Compute({ 5 }, 0.0, cut);
  EXPECT_EQ(cut[5], 0.0);
  EXPECT_EQ(std::count(cut.begin(), cut.end(), kInf), m.V.rows() - 1);
}

TEST(ExactGeodesic, ComponentsAndIsolated)
{
  const Mesh s2 = TwoDisjointSpheres(2);
  Points V(s2.V.rows() + 1, 3);
  V << s2.V, Eigen::RowVector3d(9, 9, 9);
  TriMeshTopology t(V, s2.F);
  ExactGeodesicSolver solver(t, V);
  std::vector<double> d;
  std::vector<Index> lab;
  solver.Compute({ 0 }, kInf, d, &lab);
  const Index n = 162;
  for (Index v = 0; v < V.rows(); ++v)
  {
    EXPECT_EQ(std::isfinite(d[v]), v < n);
    EXPECT_EQ(lab[v], v < n ? 0 : -1);
  }
  solver.Compute({ static_cast<Index>(V.rows()) - 1, n + 3 }, kInf, d, &lab);
  EXPECT_EQ(d[V.rows() - 1], 0.0);
  EXPECT_EQ(lab[V.rows() - 1], 0);
  EXPECT_EQ(lab[n + 10], 1);
  EXPECT_EQ(d[0], kInf);
}

TEST(ExactGeodesic, InvalidQueriesAndAbort)
{
  const Mesh m = Icosphere(1.0, 5);
  for (GeodesicMethod method : { GeodesicMethod::Exact, GeodesicMethod::Dijkstra })
  {
    GeodesicSolver solver(m.V, m.F, method);
    std::vector<double> d;
    EXPECT_THROW(solver.Compute({}, d), Error);
    EXPECT_THROW(solver.Compute({ -1 }, d), Error);
    EXPECT_THROW(solver.Compute({ 0, static_cast<Index>(m.V.rows()) }, d), Error);
    EXPECT_THROW(solver.Compute({ 0 }, d, nullptr, -1.0), Error);
    EXPECT_THROW(solver.Compute({ 0 }, d, nullptr, std::nan("")), Error);
    int calls = 0;
    EXPECT_THROW(solver.Compute({ 0 }, d, nullptr, kInf, [&calls](double) { return ++calls < 2; }), Aborted);
    EXPECT_EQ(calls, 2);
    // Works again after an abort.
    solver.Compute({ 0 }, d);
    EXPECT_EQ(d[0], 0.0);
    EXPECT_TRUE(std::all_of(d.begin(), d.end(), [](double x) { return std::isfinite(x); }));
  }
}

TEST(Geodesic, InterfaceAgreesWithSolvers)
{
  const Mesh m = Icosphere(1.0, 3);
  std::vector<double> de, dd, dh;
  std::vector<Index> le, ld, lh;
  const std::vector<Index> src = { 0, 100, 400 };
  GeodesicSolver exact(m.V, m.F, GeodesicMethod::Exact);
  GeodesicSolver dijkstra(m.V, m.F, GeodesicMethod::Dijkstra);
  exact.Compute(src, de, &le);
  dijkstra.Compute(src, dd, &ld);
  EXPECT_EQ(de, Exact(m, src));
  EXPECT_EQ(dd, Dijkstra(m, src));
#if __has_include("meshseg/HeatGeodesic.h")
  GeodesicSolver heat(m.V, m.F, GeodesicMethod::Heat);
  heat.Compute(src, dh, &lh, 0.8);
  double maxErr = 0.0;
  int agree = 0, finite = 0;
  for (Index v = 0; v < m.V.rows(); ++v)
  {
    if (de[v] < 0.7)
    {
      ASSERT_TRUE(std::isfinite(dh[v]));
    }
    if (std::isfinite(dh[v]))
    {
      ++finite;
      EXPECT_LE(dh[v], 0.8);
      maxErr = std::max(maxErr, std::abs(dh[v] - de[v]));
      agree += lh[v] == le[v];
      ASSERT_GE(lh[v], 0);
    }
    else
    {
      EXPECT_EQ(lh[v], -1);
    }
  }
  std::printf("[          ] heat vs exact (icosphere level 3): max error %.3e, label agreement %d/%d\n",
    maxErr, agree, finite);
  // The dispatch returns exactly the heat solver's field, capped.
  HeatGeodesicSolver direct(m.V, m.F);
  std::vector<double> dref;
  direct.Compute(src, dref);
  for (Index v = 0; v < m.V.rows(); ++v)
  {
    EXPECT_EQ(dh[v], dref[v] <= 0.8 ? dref[v] : kInf);
  }
  // Heat accuracy itself is tested in TestHeatGeodesic; here only a sanity
  // bound (well below the 0.8 cut-off) and mostly agreeing labels.
  EXPECT_LT(maxErr, 0.25);
  EXPECT_GT(agree, 0.9 * finite);
  for (size_t i = 0; i < src.size(); ++i)
  {
    EXPECT_EQ(lh[src[i]], static_cast<Index>(i));
  }
#endif
}

TEST(ExactGeodesic, BenchmarkMeshes)
{
  // Four models spread over the categories (a fixed list: the data folder
  // grows; these are the ones the test picked from the first 38).
  const std::string dir = SharedDataDir() + "/data/psb/off";
  DIR* dp = opendir(dir.c_str());
  if (!dp)
  {
    GTEST_SKIP() << "shared data not found at " << dir << " (set MESHSEG_SHARED_DIR)";
  }
  closedir(dp);
  const std::vector<std::string> names = { "1.off", "182.off", "281.off", "381.off" };
  int tested = 0;
  for (size_t i = 0; i < names.size(); ++i)
  {
    Mesh m;
    ASSERT_TRUE(LoadOFF(dir + "/" + names[i], m)) << names[i];
    TriMeshTopology t(m.V, m.F);
    ExactGeodesicSolver exact(t, m.V);
    DijkstraGeodesicSolver dj(t, m.V);
    const Index nv = t.NumVertices();
    for (Index s : { Index(0), nv / 3, (2 * nv) / 3 })
    {
      std::vector<double> de, dd;
      exact.Compute({ s }, kInf, de);
      dj.Compute({ s }, dd);
      for (Index v = 0; v < nv; ++v)
      {
        ASSERT_EQ(std::isfinite(de[v]), std::isfinite(dd[v])) << names[i];
        if (std::isfinite(de[v]))
        {
          ASSERT_LE(de[v], dd[v] * (1 + 1e-12) + 1e-12) << names[i] << " v " << v;
        }
      }
      for (Index e = 0; e < t.NumEdges(); ++e)
      {
        const auto& ev = t.EdgeVertices(e);
        if (std::isfinite(de[ev[0]]))
        {
          ASSERT_LE(std::abs(de[ev[0]] - de[ev[1]]), t.EdgeLength(e) * (1 + 1e-9) + 1e-12)
            << names[i] << " edge " << e;
        }
      }
    }
    ++tested;
  }
  EXPECT_EQ(tested, 4);
}
