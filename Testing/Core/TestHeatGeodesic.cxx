// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg::HeatGeodesicSolver (heat method, Crane et al. 2013) and
// meshseg::IntrinsicTriangulation (intrinsic Delaunay flips).
#include "meshseg/ExactGeodesic.h"
#include "meshseg/Geodesic.h"
#include "meshseg/HeatGeodesic.h"
#include "meshseg/IntrinsicDelaunay.h"
#include "meshseg/Topology.h"

#include "meshseg/testing/HeatAccuracy.h"
#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <limits>
#include <random>
#include <vector>

using meshseg::GeodesicMethod;
using meshseg::GeodesicSolver;
using meshseg::HeatGeodesicOptions;
using meshseg::HeatGeodesicSolver;
using meshseg::Index;
using meshseg::IntrinsicTriangulation;
using meshseg::testing::Mesh;

namespace
{
constexpr double kPi = meshseg::testing::kPi;

// Great-circle distance on a sphere of radius r centred at c.
double SphereDistance(const Mesh& m, Index a, Index b, double r, const Eigen::RowVector3d& c)
{
  const Eigen::RowVector3d p = (m.V.row(a) - c).normalized();
  const Eigen::RowVector3d q = (m.V.row(b) - c).normalized();
  // atan2 form: accurate for small and large angles.
  return r * std::atan2(p.cross(q).norm(), p.dot(q));
}

// Mean of |d - exact| / exact over vertices with exact > minDistance.
template <typename Exact>
double MeanRelativeError(const std::vector<double>& d, Index n, Exact exact, double minDistance = 0.0)
{
  double sum = 0.0;
  Index count = 0;
  for (Index i = 0; i < n; ++i)
  {
    const double e = exact(i);
    if (e > minDistance)
    {
      sum += std::abs(d[i] - e) / e;
      ++count;
    }
  }
  return count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

double SphereError(const Mesh& m, double r, Index source, const HeatGeodesicOptions& opts = {})
{
  HeatGeodesicSolver solver(m.V, m.F, opts);
  std::vector<double> d;
  solver.Compute({ source }, d);
  const Eigen::RowVector3d c = m.V.colwise().mean();
  return MeanRelativeError(d, static_cast<Index>(m.V.rows()),
    [&](Index i) { return SphereDistance(m, source, i, r, c); });
}

double PlaneError(const Mesh& m, Index source, const HeatGeodesicOptions& opts, Index* flips = nullptr)
{
  HeatGeodesicSolver solver(m.V, m.F, opts);
  std::vector<double> d;
  solver.Compute({ source }, d);
  if (flips)
  {
    *flips = solver.NumberOfFlips();
  }
  return MeanRelativeError(d, static_cast<Index>(m.V.rows()),
    [&](Index i) { return (m.V.row(i) - m.V.row(source)).norm(); });
}

// Unit square, (n+1)^2 grid vertices, triangulated with extremely poor
// triangles: each row strip is cut by the diagonal from its bottom-left to
// its top-right corner and both halves are fanned from a corner, giving
// needles with angles close to pi. Vertex (i, j) has index j (n+1) + i, as
// in PlanarGrid, so the vertex set equals that of a regular grid.
Mesh SliverGrid(int n)
{
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3i> t;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      p.emplace_back(static_cast<double>(i) / n, static_cast<double>(j) / n, 0.0);
    }
  }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      t.emplace_back(id(0, j), id(i + 1, j + 1), id(i, j + 1));
      t.emplace_back(id(i, j), id(i + 1, j), id(n, j + 1));
    }
  }
  return meshseg::testing::MakeMesh(p, t);
}

// Icosphere with random radial noise (non-Delaunay edges, curved surface).
Mesh BumpySphere(int level, double noise, unsigned seed)
{
  Mesh m = meshseg::testing::Icosphere(1.0, level);
  std::mt19937 rng(seed);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
  {
    const Eigen::RowVector3d tangentNoise(meshseg::testing::Uniform01(rng) - 0.5,
      meshseg::testing::Uniform01(rng) - 0.5, meshseg::testing::Uniform01(rng) - 0.5);
    m.V.row(i) += 0.5 * noise * tangentNoise;
    m.V.row(i) *= 1.0 + noise * (meshseg::testing::Uniform01(rng) - 0.5);
  }
  return m;
}

Index CenterVertex(int n)
{
  return (n / 2) * (n + 1) + n / 2;
}

// Checks the invariants of an intrinsic Delaunay triangulation of m.
void CheckDelaunayInvariants(const Mesh& m, bool planar, const char* name)
{
  SCOPED_TRACE(name);
  IntrinsicTriangulation tri(m.V, m.F);
  const Index edgesBefore = tri.NumberOfEdges();
  const double areaBefore = tri.TotalArea();
  Index nonDelaunayBefore = 0;
  for (Index e = 0; e < tri.NumberOfEdges(); ++e)
  {
    nonDelaunayBefore += tri.IsDelaunay(e) ? 0 : 1;
  }
  // Boundary and fixed edges before flipping (vertex pairs).
  std::vector<std::pair<Index, Index>> keptBefore;
  for (Index e = 0; e < tri.NumberOfEdges(); ++e)
  {
    if (!tri.IsFlippable(e))
    {
      Index a, b;
      tri.EdgeVertices(e, a, b);
      keptBefore.emplace_back(std::min(a, b), std::max(a, b));
    }
  }

  const Index flips = tri.FlipToDelaunay();
  EXPECT_GT(nonDelaunayBefore, 0) << "test mesh should not be Delaunay already";
  EXPECT_GE(flips, nonDelaunayBefore > 0 ? 1 : 0);
  EXPECT_EQ(flips, tri.NumberOfFlips());
  EXPECT_FALSE(tri.HitFlipLimit());
  EXPECT_EQ(tri.NumberOfEdges(), edgesBefore);
  EXPECT_EQ(tri.NumberOfFaces(), static_cast<Index>(m.F.rows()));
  EXPECT_NEAR(tri.TotalArea(), areaBefore, 1e-10 * areaBefore);

  double worst = 0.0;
  for (Index e = 0; e < tri.NumberOfEdges(); ++e)
  {
    if (tri.IsFlippable(e))
    {
      worst = std::max(worst, tri.OppositeAngleSum(e));
    }
  }
  std::printf("[%s] %d flips, largest opposite-angle sum after flips: pi %+.3g\n", name,
    static_cast<int>(flips), worst - kPi);
  EXPECT_LE(worst, kPi + 1e-9);

  // Every face is a valid triangle; on a planar mesh every intrinsic edge is
  // the straight segment between its end vertices.
  double worstLength = 0.0;
  for (Index f = 0; f < tri.NumberOfFaces(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double a = tri.FaceEdgeLength(f, c);
      const double b = tri.FaceEdgeLength(f, (c + 1) % 3);
      const double d = tri.FaceEdgeLength(f, (c + 2) % 3);
      EXPECT_LE(a, (b + d) * (1.0 + 1e-12));
      if (planar)
      {
        const Index i = tri.FaceVertex(f, c);
        const Index j = tri.FaceVertex(f, (c + 1) % 3);
        worstLength = std::max(worstLength, std::abs(a - (m.V.row(i) - m.V.row(j)).norm()));
      }
    }
  }
  if (planar)
  {
    EXPECT_LT(worstLength, 1e-12);
  }

  // Boundary and fixed edges are still there.
  std::vector<std::pair<Index, Index>> keptAfter;
  for (Index e = 0; e < tri.NumberOfEdges(); ++e)
  {
    if (!tri.IsFlippable(e))
    {
      Index a, b;
      tri.EdgeVertices(e, a, b);
      keptAfter.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  EXPECT_EQ(keptAfter, keptBefore);
}
} // namespace

//------------------------------------------------------------------------------
// Intrinsic Delaunay triangulation
//------------------------------------------------------------------------------
TEST(IntrinsicDelaunay, InvariantsOnSliverGrid)
{
  CheckDelaunayInvariants(SliverGrid(30), true, "sliver grid");
}

TEST(IntrinsicDelaunay, InvariantsOnJitteredGrid)
{
  // Jitter of 0.2 cells cannot invert a triangle (each vertex stays closer
  // to its place than half the smallest altitude), so the planar mesh is
  // embedded and every intrinsic edge must be a straight segment.
  const Mesh m = meshseg::testing::PlanarGrid(25, 25, 1.0, 1.0, 0.2, true, 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const Eigen::RowVector3d a = m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0));
    const Eigen::RowVector3d b = m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0));
    ASSERT_GT(a.x() * b.y() - a.y() * b.x(), 0.0);
  }
  CheckDelaunayInvariants(m, true, "jittered grid");
}

TEST(IntrinsicDelaunay, InvariantsOnBumpySphere)
{
  CheckDelaunayInvariants(BumpySphere(3, 0.15, 5), false, "bumpy sphere");
}

TEST(IntrinsicDelaunay, InvariantsOnSubdividedSliverSphere)
{
  // Strong noise, then midpoint subdivision (keeps the poor triangles and
  // makes many coplanar, non-Delaunay configurations).
  Mesh m = meshseg::testing::SubdivideMidpoint(BumpySphere(2, 0.3, 11));
  CheckDelaunayInvariants(m, false, "subdivided bumpy sphere");
}

TEST(IntrinsicDelaunay, SingleFlipAndBack)
{
  // Two triangles of a square with the "long" diagonal of a rhombus.
  Mesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 2, 0, 0, 1, 0.3, 0, 1, -0.3, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 1, 0, 3;
  IntrinsicTriangulation tri(m.V, m.F);
  ASSERT_EQ(tri.NumberOfEdges(), 5);
  Index diagonal = -1;
  for (Index e = 0; e < tri.NumberOfEdges(); ++e)
  {
    if (tri.IsFlippable(e))
    {
      EXPECT_EQ(diagonal, -1) << "only the diagonal is interior";
      diagonal = e;
    }
    else
    {
      EXPECT_TRUE(tri.IsBoundaryEdge(e));
    }
  }
  ASSERT_GE(diagonal, 0);
  EXPECT_FALSE(tri.IsDelaunay(diagonal));
  EXPECT_NEAR(tri.OppositeAngleSum(diagonal), 2.0 * (kPi - 2.0 * std::atan(0.3)), 1e-12);
  ASSERT_TRUE(tri.FlipEdge(diagonal));
  Index a, b;
  tri.EdgeVertices(diagonal, a, b);
  EXPECT_EQ(std::min(a, b), 2);
  EXPECT_EQ(std::max(a, b), 3);
  EXPECT_NEAR(tri.EdgeLength(diagonal), 0.6, 1e-14);
  EXPECT_TRUE(tri.IsDelaunay(diagonal));
  EXPECT_NEAR(tri.TotalArea(), 0.6, 1e-14);
  ASSERT_TRUE(tri.FlipEdge(diagonal));
  EXPECT_NEAR(tri.EdgeLength(diagonal), 2.0, 1e-14);
  // Boundary edges never flip.
  for (Index e = 0; e < tri.NumberOfEdges(); ++e)
  {
    if (e != diagonal)
    {
      EXPECT_FALSE(tri.FlipEdge(e));
    }
  }
  // Non-convex quadrilateral: the flip is refused.
  m.V.row(3) << 3.5, -0.3, 0; // segment 2-3 crosses y = 0 at x = 2.25 > 2
  IntrinsicTriangulation tri2(m.V, m.F);
  EXPECT_FALSE(tri2.FlipEdge(diagonal));
}

TEST(IntrinsicDelaunay, NonManifoldEdgeIsKept)
{
  // Three triangles on one edge (0, 1) plus a fourth: the fin edge is fixed.
  Mesh m;
  m.V.resize(6, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0.5, 0.05, 0, 0.5, -0.05, 0, 0.5, 0, 0.05, 0.5, 1, 1;
  m.F.resize(4, 3);
  m.F << 0, 1, 2, 1, 0, 3, 0, 1, 4, 2, 1, 5;
  IntrinsicTriangulation tri(m.V, m.F);
  EXPECT_EQ(tri.NumberOfFixedEdges(), 1);
  Index fixedEdge = -1;
  for (Index e = 0; e < tri.NumberOfEdges(); ++e)
  {
    if (tri.IsFixedEdge(e))
    {
      fixedEdge = e;
    }
  }
  ASSERT_GE(fixedEdge, 0);
  EXPECT_FALSE(tri.IsFlippable(fixedEdge));
  EXPECT_FALSE(tri.FlipEdge(fixedEdge));
  tri.FlipToDelaunay();
  Index a, b;
  tri.EdgeVertices(fixedEdge, a, b);
  EXPECT_EQ(std::min(a, b), 0);
  EXPECT_EQ(std::max(a, b), 1);

  // The heat method still runs on it.
  HeatGeodesicSolver solver(m.V, m.F);
  std::vector<double> d;
  solver.Compute({ 5 }, d);
  for (double x : d)
  {
    EXPECT_TRUE(std::isfinite(x));
    EXPECT_GE(x, 0.0);
  }
}

TEST(IntrinsicDelaunay, OrientationDoesNotMatter)
{
  // Randomly reversed faces are re-oriented internally: same distances.
  const Mesh m = BumpySphere(3, 0.2, 9);
  const Mesh r = meshseg::testing::RandomlyFlipFaces(m, 4);
  HeatGeodesicSolver s1(m.V, m.F);
  HeatGeodesicSolver s2(r.V, r.F);
  EXPECT_EQ(s1.NumberOfFlips(), s2.NumberOfFlips());
  EXPECT_EQ(s2.NumberOfFixedEdges(), 0);
  std::vector<double> d1, d2;
  s1.Compute({ 3 }, d1);
  s2.Compute({ 3 }, d2);
  for (size_t i = 0; i < d1.size(); ++i)
  {
    EXPECT_NEAR(d1[i], d2[i], 1e-9);
  }
}

TEST(IntrinsicDelaunay, MoebiusStrip)
{
  // Non-orientable: one edge cannot be oriented consistently and is kept.
  const int nu = 40, nw = 4;
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3i> t;
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2.0 * kPi * i / nu;
    for (int j = 0; j <= nw; ++j)
    {
      const double w = -0.3 + 0.6 * j / nw;
      p.emplace_back((1 + w * std::cos(u / 2)) * std::cos(u), (1 + w * std::cos(u / 2)) * std::sin(u),
        w * std::sin(u / 2));
    }
  }
  auto id = [&](int i, int j) {
    if (i == nu)
    {
      return nw - j; // the strip closes with a half twist: w -> -w
    }
    return i * (nw + 1) + j;
  };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nw; ++j)
    {
      t.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      t.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  const Mesh m = meshseg::testing::MakeMesh(p, t);
  HeatGeodesicSolver solver(m.V, m.F);
  EXPECT_GE(solver.NumberOfFixedEdges(), 1);
  EXPECT_EQ(solver.NumberOfComponents(), 1);
  std::vector<double> d;
  solver.Compute({ 2 }, d);
  double largest = 0.0;
  for (double x : d)
  {
    ASSERT_TRUE(std::isfinite(x));
    largest = std::max(largest, x);
  }
  // Farthest point: about half the centre-line length away (pi), at most
  // pi plus the half width.
  EXPECT_GT(largest, 0.9 * kPi);
  EXPECT_LT(largest, 1.1 * (kPi + 0.3));
}

//------------------------------------------------------------------------------
// Heat method accuracy
//------------------------------------------------------------------------------
TEST(HeatGeodesic, IcosphereErrorFallsWithResolution)
{
  const double r = 2.5;
  double previous = std::numeric_limits<double>::infinity();
  for (int level = 2; level <= 5; ++level)
  {
    const Mesh m = meshseg::testing::Icosphere(r, level);
    const double err = SphereError(m, r, 0);
    std::printf("icosphere level %d (%d faces): mean relative error %.4f\n", level,
      static_cast<int>(m.F.rows()), err);
    if (level >= 3)
    {
      EXPECT_LT(err, 0.03);
    }
    EXPECT_LT(err, previous);
    previous = err;
  }
}

TEST(HeatGeodesic, IcosphereAnySource)
{
  // A source that is not an icosahedron vertex (valence 6).
  const Mesh m = meshseg::testing::Icosphere(1.0, 4);
  const Index source = static_cast<Index>(m.V.rows()) - 1;
  const double err = SphereError(m, 1.0, source);
  std::printf("icosphere level 4, source %d: mean relative error %.4f\n", static_cast<int>(source), err);
  EXPECT_LT(err, 0.03);
}

TEST(HeatGeodesic, PlanarGridIsNearEuclidean)
{
  const int n = 60;
  const Mesh m = meshseg::testing::PlanarGrid(n, n);
  HeatGeodesicOptions opts;
  const double errCentre = PlaneError(m, CenterVertex(n), opts);
  const double errCorner = PlaneError(m, 0, opts);
  opts.Boundary = HeatGeodesicOptions().Boundary == meshseg::HeatBoundaryCondition::Neumann
    ? meshseg::HeatBoundaryCondition::Average
    : meshseg::HeatBoundaryCondition::Neumann;
  const double errCentreAvg = PlaneError(m, CenterVertex(n), opts);
  std::printf("planar %dx%d grid: mean relative error centre source %.5f (average BC %.5f), corner source %.4f\n",
    n, n, errCentre, errCentreAvg, errCorner);
  EXPECT_LT(errCentre, 0.02);
  EXPECT_LT(errCentreAvg, 0.02);
  EXPECT_LT(errCorner, 0.02);

  // Distances are ordered like the Euclidean ones along a ray.
  HeatGeodesicSolver solver(m.V, m.F);
  std::vector<double> d;
  solver.Compute({ 0 }, d);
  for (int i = 1; i <= n; ++i)
  {
    EXPECT_GT(d[i], d[i - 1]);
  }
}

TEST(HeatGeodesic, SliversMuchBetterWithIntrinsicDelaunay)
{
  const int n = 40;
  const Mesh sliver = SliverGrid(n);
  const Mesh regular = meshseg::testing::PlanarGrid(n, n);
  // Refinement off in both runs, to compare the flips alone.
  HeatGeodesicOptions on;
  on.RefineLongEdges = 0.0;
  HeatGeodesicOptions off = on;
  off.IntrinsicDelaunay = false;
  Index flips = 0;
  const double errOn = PlaneError(sliver, CenterVertex(n), on, &flips);
  const double errOff = PlaneError(sliver, CenterVertex(n), off);
  const double errRegular = PlaneError(regular, CenterVertex(n), on);
  std::printf("sliver grid %dx%d: mean relative error with iDT %.4f (%d flips), without %.4f; "
              "regular grid %.4f\n",
    n, n, errOn, static_cast<int>(flips), errOff, errRegular);
  EXPECT_GT(flips, 0);
  EXPECT_LT(errOn, 0.25 * errOff);
  // The iDT of the sliver grid's vertices is a regular grid (up to the
  // choice of diagonals), so its error is comparable to the regular grid's.
  EXPECT_LT(errOn, 1.5 * errRegular);
}

TEST(HeatGeodesic, RefinementResolvesLargeFaces)
{
  // Rectangle [0, 3] x [0, 1]: a fine 20 x 20 grid on [0, 1]^2 and, right of
  // it, a fan of long triangles to the two far corners (3, 0) and (3, 1), like
  // the flat bottom of a cup. Distances in the convex rectangle are Euclidean.
  const int n = 20;
  Mesh m = meshseg::testing::PlanarGrid(n, n);
  const Index nv = static_cast<Index>(m.V.rows());
  m.V.conservativeResize(nv + 2, 3);
  m.V.row(nv) << 3, 0, 0;
  m.V.row(nv + 1) << 3, 1, 0;
  const Index nf = static_cast<Index>(m.F.rows());
  m.F.conservativeResize(nf + n + 1, 3);
  for (int j = 0; j < n; ++j)
  {
    const Index a = j * (n + 1) + n;      // (1, j/n)
    const Index b = (j + 1) * (n + 1) + n; // (1, (j+1)/n)
    m.F.row(nf + j) << a, (2 * j < n ? nv : nv + 1), b;
  }
  m.F.row(nf + n) << (n / 2) * (n + 1) + n, nv, nv + 1;
  const Index source = (n / 2) * (n + 1); // (0, 0.5)
  auto farError = [&](double refine, Index* added) {
    HeatGeodesicOptions opts;
    opts.RefineLongEdges = refine;
    HeatGeodesicSolver solver(m.V, m.F, opts);
    *added = solver.NumberOfAddedVertices();
    EXPECT_LE(*added, nv + 2);
    std::vector<double> d;
    solver.Compute({ source }, d);
    EXPECT_EQ(d.size(), static_cast<size_t>(nv + 2));
    const double exact = std::hypot(3.0, 0.5);
    return 0.5 * (std::abs(d[nv] - exact) + std::abs(d[nv + 1] - exact)) / exact;
  };
  Index addedOn = 0, addedOff = 0;
  const double errOn = farError(4.0, &addedOn);
  const double errOff = farError(0.0, &addedOff);
  std::printf("large faces: relative error at the far corners %.4f with refinement (%d vertices added), "
              "%.4f without\n",
    errOn, static_cast<int>(addedOn), errOff);
  EXPECT_GT(addedOn, 0);
  EXPECT_EQ(addedOff, 0);
  EXPECT_LT(errOn, 0.03);
  EXPECT_LT(errOn, 0.5 * errOff);
}

TEST(HeatGeodesic, LongStripFarFromSource)
{
  // 500 mean edge lengths away the heat is ~1e-190: still resolved (the
  // gradient is normalised on scaled differences, see Compute).
  const int len = 500;
  const Mesh m = meshseg::testing::PlanarGrid(len, 4, len, 4);
  HeatGeodesicSolver solver(m.V, m.F);
  std::vector<double> d;
  solver.Compute({ 0 }, d);
  EXPECT_NEAR(d[len], static_cast<double>(len), 0.01 * len);
}

//------------------------------------------------------------------------------
// Solver behaviour
//------------------------------------------------------------------------------
TEST(HeatGeodesic, ReuseEqualsFreshSolvers)
{
  const Mesh m = BumpySphere(3, 0.1, 2);
  HeatGeodesicSolver shared(m.V, m.F);
  std::vector<double> a1, a2, b1, b2;
  shared.Compute({ 0 }, a1);
  shared.Compute({ 17, 200 }, a2);
  HeatGeodesicSolver fresh1(m.V, m.F);
  fresh1.Compute({ 0 }, b1);
  HeatGeodesicSolver fresh2(m.V, m.F);
  fresh2.Compute({ 17, 200 }, b2);
  ASSERT_EQ(a1.size(), b1.size());
  for (size_t i = 0; i < a1.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(a1[i], b1[i]);
    EXPECT_DOUBLE_EQ(a2[i], b2[i]);
  }
  // Compute again with the first set: unchanged (the solver is stateless).
  std::vector<double> a3;
  shared.Compute({ 0 }, a3);
  EXPECT_EQ(a1, a3);
}

TEST(HeatGeodesic, MultiSourceIsMinimumOfSingleSources)
{
  const double r = 1.0;
  const Mesh m = meshseg::testing::Icosphere(r, 4);
  const Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
  HeatGeodesicSolver solver(m.V, m.F);
  const std::vector<Index> sources = { 0, 3, 100 };
  std::vector<double> multi;
  solver.Compute(sources, multi);
  std::vector<double> single(m.V.rows(), std::numeric_limits<double>::infinity());
  for (Index s : sources)
  {
    std::vector<double> d;
    solver.Compute({ s }, d);
    for (size_t i = 0; i < d.size(); ++i)
    {
      single[i] = std::min(single[i], d[i]);
    }
    EXPECT_EQ(multi[s], 0.0);
  }
  // Tolerance: the heat method's multi-source result is a smoothed minimum
  // near the equidistant set, and one constant per component cannot put
  // every source at exactly 0 (the mean over the sources is used). We require
  // the mean deviation from the minimum of single-source runs to be below 3%
  // of the mean distance (the accuracy asked of single sources), the largest
  // below 3 mean edge lengths, and both to be within 3% of the analytic
  // distance.
  double meanDev = 0.0, maxDev = 0.0, meanD = 0.0;
  for (size_t i = 0; i < multi.size(); ++i)
  {
    meanDev += std::abs(multi[i] - single[i]);
    maxDev = std::max(maxDev, std::abs(multi[i] - single[i]));
    meanD += single[i];
  }
  meanDev /= multi.size();
  meanD /= multi.size();
  auto exactMin = [&](Index i) {
    double e = std::numeric_limits<double>::infinity();
    for (Index s : sources)
    {
      e = std::min(e, SphereDistance(m, s, i, r, c));
    }
    return e;
  };
  const double errMulti = MeanRelativeError(multi, static_cast<Index>(m.V.rows()), exactMin);
  const double errSingleMin = MeanRelativeError(single, static_cast<Index>(m.V.rows()), exactMin);
  std::printf("multi-source: mean |multi - min single| = %.4f (mean distance %.4f, max %.4f, h %.4f); "
              "relative error vs analytic: multi %.4f, min of singles %.4f\n",
    meanDev, meanD, maxDev, solver.MeanEdgeLength(), errMulti, errSingleMin);
  EXPECT_LT(meanDev, 0.03 * meanD);
  EXPECT_LT(maxDev, 3.0 * solver.MeanEdgeLength());
  EXPECT_LT(errMulti, 0.03);
  EXPECT_LT(errSingleMin, 0.03);
}

// Blocks of sets give bit for bit what single calls give (any block size,
// any position in a block, factorised with one thread or two).
TEST(HeatGeodesic, ComputeManyEqualsCompute)
{
  const Mesh m = BumpySphere(3, 0.1, 2);
  HeatGeodesicOptions sequential;
  sequential.NumberOfThreads = 1;
  HeatGeodesicOptions parallel;
  parallel.NumberOfThreads = 2;
  HeatGeodesicSolver a(m.V, m.F, sequential);
  HeatGeodesicSolver b(m.V, m.F, parallel);
  std::vector<std::vector<Index>> sets;
  for (Index j = 0; j < 21; ++j) // more than one block of 16
  {
    sets.push_back({ (37 * j) % static_cast<Index>(m.V.rows()) });
  }
  sets.push_back({ 3, 90, 400 });
  std::vector<std::vector<double>> many;
  b.ComputeMany(sets, many);
  ASSERT_EQ(many.size(), sets.size());
  std::vector<double> one;
  for (std::size_t j = 0; j < sets.size(); ++j)
  {
    a.Compute(sets[j], one);
    EXPECT_EQ(one, many[j]) << "set " << j;
  }
  EXPECT_THROW(a.ComputeMany({ { 0 }, {} }, many), meshseg::Error);
  EXPECT_THROW(a.ComputeMany({ { static_cast<Index>(m.V.rows()) } }, many), meshseg::Error);
  // Against the solver through the GeodesicSolver interface, in order.
  GeodesicSolver g(m.V, m.F, GeodesicMethod::Heat, 2);
  std::vector<std::size_t> order;
  g.ComputeMany(sets, [&](std::size_t j, const std::vector<double>& d) {
    order.push_back(j);
    EXPECT_EQ(d, many[j]) << "set " << j;
  });
  ASSERT_EQ(order.size(), sets.size());
  EXPECT_TRUE(std::is_sorted(order.begin(), order.end()));
}

TEST(HeatGeodesic, TwoComponents)
{
  // Two identical spheres: each component's result must equal the one of a
  // solver on that sphere alone (block-diagonal systems, same h).
  const Mesh one = meshseg::testing::Icosphere(1.0, 3);
  const Mesh two = meshseg::testing::Concatenate(one, meshseg::testing::Icosphere(1.0, 3, Eigen::Vector3d(5, 0, 0)));
  const Index n = static_cast<Index>(one.V.rows());
  HeatGeodesicSolver solverTwo(two.V, two.F);
  HeatGeodesicSolver solverOne(one.V, one.F);
  EXPECT_EQ(solverTwo.NumberOfComponents(), 2);
  EXPECT_EQ(solverOne.NumberOfComponents(), 1);

  std::vector<double> d, ref7, ref12;
  solverOne.Compute({ 7 }, ref7);
  solverOne.Compute({ 12 }, ref12);

  // Source only in the first component: the second is unreachable.
  solverTwo.Compute({ 7 }, d);
  for (Index i = 0; i < n; ++i)
  {
    EXPECT_NEAR(d[i], ref7[i], 1e-9);
    EXPECT_EQ(d[n + i], std::numeric_limits<double>::infinity());
  }
  // One source per component.
  solverTwo.Compute({ 7, n + 12 }, d);
  EXPECT_EQ(d[7], 0.0);
  EXPECT_EQ(d[n + 12], 0.0);
  for (Index i = 0; i < n; ++i)
  {
    EXPECT_NEAR(d[i], ref7[i], 1e-9);
    EXPECT_NEAR(d[n + i], ref12[i], 1e-9);
  }

  // Different radii (TwoDisjointSpheres of the test-support library): accurate in both.
  const Mesh m = meshseg::testing::TwoDisjointSpheres(4);
  HeatGeodesicSolver solver(m.V, m.F);
  const Index n1 = static_cast<Index>(meshseg::testing::Icosphere(1.0, 4).V.rows());
  solver.Compute({ 0, n1 + 5 }, d);
  double err1 = 0.0, err2 = 0.0;
  Index c1 = 0, c2 = 0;
  for (Index i = 0; i < static_cast<Index>(m.V.rows()); ++i)
  {
    if (i < n1 && i != 0)
    {
      const double e = SphereDistance(m, 0, i, 1.0, Eigen::RowVector3d::Zero());
      err1 += std::abs(d[i] - e) / e;
      ++c1;
    }
    else if (i >= n1 && i != n1 + 5)
    {
      const double e = SphereDistance(m, n1 + 5, i, 0.5, Eigen::RowVector3d(3, 0, 0));
      err2 += std::abs(d[i] - e) / e;
      ++c2;
    }
  }
  std::printf("two spheres (r = 1 and 0.5): mean relative errors %.4f and %.4f\n", err1 / c1, err2 / c2);
  EXPECT_LT(err1 / c1, 0.03);
  EXPECT_LT(err2 / c2, 0.03);
}

TEST(HeatGeodesic, IsolatedVertices)
{
  Mesh m = meshseg::testing::Icosphere(1.0, 2);
  const Index n = static_cast<Index>(m.V.rows());
  m.V.conservativeResize(n + 1, 3);
  m.V.row(n) << 9, 9, 9; // used by no face
  HeatGeodesicSolver solver(m.V, m.F);
  EXPECT_EQ(solver.NumberOfComponents(), 2);
  std::vector<double> d;
  solver.Compute({ 0 }, d);
  EXPECT_EQ(d[n], std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isfinite(d[1]));
  solver.Compute({ n }, d);
  EXPECT_EQ(d[n], 0.0);
  EXPECT_EQ(d[0], std::numeric_limits<double>::infinity());
}

TEST(HeatGeodesic, TimeStepFactor)
{
  // With one source on a sphere the heat gradient is radial for every t, so
  // t hardly matters; with two sources a large t blurs the equidistant set
  // (u tends to a sum of two wide kernels), so the error must grow.
  const Mesh m = meshseg::testing::Icosphere(1.0, 4);
  const std::vector<Index> sources = { 0, 7 };
  auto error = [&](double factor) {
    HeatGeodesicOptions opts;
    opts.TimeStep = factor;
    HeatGeodesicSolver solver(m.V, m.F, opts);
    EXPECT_NEAR(solver.TimeStep(), factor * solver.MeanEdgeLength() * solver.MeanEdgeLength(), 1e-15);
    std::vector<double> d;
    solver.Compute(sources, d);
    return MeanRelativeError(d, static_cast<Index>(m.V.rows()), [&](Index i) {
      return std::min(SphereDistance(m, 0, i, 1.0, Eigen::RowVector3d::Zero()),
        SphereDistance(m, 7, i, 1.0, Eigen::RowVector3d::Zero()));
    });
  };
  const double err1 = error(1.0);
  const double err100 = error(100.0);
  std::printf("icosphere level 4, two sources: mean relative error m = 1: %.4f, m = 100: %.4f\n", err1, err100);
  EXPECT_GT(err100, 1.5 * err1);
}

TEST(HeatGeodesic, ProgressAndAbort)
{
  const Mesh m = meshseg::testing::Icosphere(1.0, 3);
  std::vector<double> seen;
  HeatGeodesicSolver solver(m.V, m.F, {}, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_THROW(HeatGeodesicSolver(m.V, m.F, {}, [](double f) { return f < 0.5; }), meshseg::Aborted);
}

TEST(HeatGeodesic, BadInputThrows)
{
  const Mesh m = meshseg::testing::Icosphere(1.0, 1);
  {
    Mesh bad = m;
    bad.V(3, 1) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(HeatGeodesicSolver(bad.V, bad.F), meshseg::Error);
    bad.V(3, 1) = std::numeric_limits<double>::infinity();
    EXPECT_THROW(HeatGeodesicSolver(bad.V, bad.F), meshseg::Error);
  }
  {
    Mesh bad = m;
    bad.F(2, 1) = static_cast<Index>(m.V.rows());
    EXPECT_THROW(HeatGeodesicSolver(bad.V, bad.F), meshseg::Error);
    bad.F(2, 1) = -1;
    EXPECT_THROW(HeatGeodesicSolver(bad.V, bad.F), meshseg::Error);
    bad.F(2, 1) = bad.F(2, 0);
    EXPECT_THROW(HeatGeodesicSolver(bad.V, bad.F), meshseg::Error);
  }
  for (double t : { 0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    HeatGeodesicOptions opts;
    opts.TimeStep = t;
    EXPECT_THROW(HeatGeodesicSolver(m.V, m.F, opts), meshseg::Error);
  }
  for (double r : { -1.0, 0.5, std::numeric_limits<double>::quiet_NaN() })
  {
    HeatGeodesicOptions opts;
    opts.RefineLongEdges = r;
    EXPECT_THROW(HeatGeodesicSolver(m.V, m.F, opts), meshseg::Error);
  }
  HeatGeodesicSolver solver(m.V, m.F);
  std::vector<double> d;
  EXPECT_THROW(solver.Compute({}, d), meshseg::Error);
  EXPECT_THROW(solver.Compute({ -1 }, d), meshseg::Error);
  EXPECT_THROW(solver.Compute({ 0, static_cast<Index>(m.V.rows()) }, d), meshseg::Error);
  EXPECT_NO_THROW(solver.Compute({ 0, 0 }, d)); // duplicates are fine
  EXPECT_EQ(d[0], 0.0);
}

TEST(HeatGeodesic, DegenerateFacesAreHandled)
{
  // A grid with a duplicated vertex position (zero-length edge) and a row of
  // collinear (zero-area) triangles: finite, non-negative distances.
  Mesh m = meshseg::testing::PlanarGrid(10, 10);
  m.V.row(CenterVertex(10) + 1) = m.V.row(CenterVertex(10));
  for (bool idt : { true, false })
  {
    HeatGeodesicOptions opts;
    opts.IntrinsicDelaunay = idt;
    HeatGeodesicSolver solver(m.V, m.F, opts);
    std::vector<double> d;
    solver.Compute({ 0 }, d);
    for (double x : d)
    {
      EXPECT_TRUE(std::isfinite(x));
      EXPECT_GE(x, 0.0);
    }
    EXPECT_NEAR(d[10 * 11 + 10], std::sqrt(2.0), 0.1);
  }
}

//------------------------------------------------------------------------------
// Against exact polyhedral geodesics on the Princeton Segmentation Benchmark
//------------------------------------------------------------------------------
TEST(HeatGeodesic, BenchmarkMeshesAgainstExactGeodesics)
{
  // The 38 models the 3% bound was set on (SlowTestModelIds); the figures of
  // every model of the data folder come from Benchmarks/MeasureHeatAccuracy.
  const std::string dir = meshseg::testing::SharedDataDir() + "/data/psb/off";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
  {
    GTEST_SKIP() << "PSB meshes not found in " << dir << " (set MESHSEG_SHARED_DIR)";
  }
  std::printf("%-8s %8s %7s %7s %10s %10s\n", "mesh", "faces", "flips", "added", "mean rel", "no iDT");
  double sum = 0.0;
  int meshes = 0;
  for (const std::string& id : meshseg::testing::SlowTestModelIds())
  {
    Mesh m;
    ASSERT_TRUE(meshseg::testing::LoadOFF(dir + "/" + id + ".off", m)) << id;
    const meshseg::testing::HeatAccuracy a = meshseg::testing::MeasureHeatAccuracy(m);
    std::printf("%-8s %8d %7d %7d %10.4f %10.4f\n", id.c_str(), static_cast<int>(m.F.rows()),
      static_cast<int>(a.Flips), static_cast<int>(a.AddedVertices), a.MeanRelativeError,
      a.MeanRelativeErrorPlain);
    EXPECT_LT(a.MeanRelativeError, 0.03) << id;
    sum += a.MeanRelativeError;
    ++meshes;
  }
  const double mean = sum / meshes;
  std::printf("mean over %d meshes: %.4f\n", meshes, mean);
  EXPECT_LT(mean, 0.02);
}
