// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg/Curvature.h against analytic principal curvatures.
#include "meshseg/Curvature.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using meshseg::ComputeCurvatures;
using meshseg::CurvatureOptions;
using meshseg::CurvatureResult;
using meshseg::TriMeshTopology;
namespace mt = meshseg::testing;

namespace
{

CurvatureResult Curvatures(const mt::Mesh& m, const CurvatureOptions& o = {})
{
  const TriMeshTopology topo(m.V, m.F);
  return ComputeCurvatures(topo, m.V, o);
}

void ExpectAllFinite(const CurvatureResult& c)
{
  const size_t n = c.MinCurvature.size();
  for (size_t v = 0; v < n; ++v)
  {
    ASSERT_TRUE(std::isfinite(c.MinCurvature[v])) << v;
    ASSERT_TRUE(std::isfinite(c.MaxCurvature[v])) << v;
    ASSERT_TRUE(std::isfinite(c.Mean[v])) << v;
    ASSERT_TRUE(std::isfinite(c.Gauss[v])) << v;
    ASSERT_TRUE(std::isfinite(c.Absolute[v])) << v;
    ASSERT_TRUE(std::isfinite(c.ShapeIndex[v])) << v;
    ASSERT_LE(c.MinCurvature[v], c.MaxCurvature[v]) << v;
    ASSERT_GE(c.ShapeIndex[v], -1.0) << v;
    ASSERT_LE(c.ShapeIndex[v], 1.0) << v;
    ASSERT_TRUE(c.MinDirection.row(v).allFinite()) << v;
    ASSERT_TRUE(c.MaxDirection.row(v).allFinite()) << v;
    ASSERT_NEAR(c.MinDirection.row(v).norm(), 1.0, 1e-9) << v;
    ASSERT_NEAR(c.MaxDirection.row(v).norm(), 1.0, 1e-9) << v;
    ASSERT_NEAR(c.MinDirection.row(v).dot(c.MaxDirection.row(v)), 0.0, 1e-9) << v;
  }
}

/// Height-field patch z = f(x, y) over [-e, e]^2 (n x n cells), faces facing +z.
template <class Fn>
mt::Mesh HeightField(int n, double e, Fn f)
{
  mt::Mesh m = mt::PlanarGrid(n, n, 2 * e, 2 * e);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
  {
    const double x = m.V(i, 0) - e, y = m.V(i, 1) - e;
    m.V.row(i) << x, y, f(x, y);
  }
  return m;
}

/// Index of grid vertex (i, j) of a PlanarGrid(n, n).
int GridVertex(int n, int i, int j)
{
  return j * (n + 1) + i;
}

} // namespace

TEST(Curvature, IcosphereEverywhere)
{
  const double r = 2.0;
  const mt::Mesh m = mt::Icosphere(r, 4); // 5120 faces, valences 5 and 6
  const CurvatureResult c = Curvatures(m);
  ExpectAllFinite(c);
  EXPECT_EQ(c.NumFailed, 0);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    EXPECT_NEAR(c.MinCurvature[v], 1.0 / r, 0.01 / r) << v;
    EXPECT_NEAR(c.MaxCurvature[v], 1.0 / r, 0.01 / r) << v;
    EXPECT_NEAR(c.Mean[v], 1.0 / r, 0.01 / r) << v;
    EXPECT_NEAR(c.Gauss[v], 1.0 / (r * r), 0.02 / (r * r)) << v;
    EXPECT_NEAR(c.Absolute[v], 2.0 / r, 0.02 / r) << v;
    EXPECT_GT(c.ShapeIndex[v], 0.99) << v; // convex umbilic: +1
    // Directions tangent to the sphere.
    const Eigen::RowVector3d nrm = m.V.row(v).normalized();
    EXPECT_LT(std::abs(c.MinDirection.row(v).dot(nrm)), 0.02) << v;
    EXPECT_LT(std::abs(c.MaxDirection.row(v).dot(nrm)), 0.02) << v;
  }
}

TEST(Curvature, IcosphereWithoutLinearTerms)
{
  // On a sphere the area-weighted normal is accurate, so the 3-term fit must
  // also give 1/r.
  const double r = 0.7;
  const mt::Mesh m = mt::Icosphere(r, 4);
  CurvatureOptions o;
  o.FitLinearTerms = false;
  const CurvatureResult c = Curvatures(m, o);
  ExpectAllFinite(c);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    EXPECT_NEAR(c.MinCurvature[v], 1.0 / r, 0.01 / r) << v;
    EXPECT_NEAR(c.MaxCurvature[v], 1.0 / r, 0.01 / r) << v;
  }
}

TEST(Curvature, UVSphereAwayFromPoles)
{
  const double r = 1.5;
  // 96 x 48: the unweighted quadric fit has an O(h^2) bias (1.7% at 64 x 32,
  // 0.7% at 96 x 48, 0.4% at 128 x 64 away from the poles).
  const mt::Mesh m = mt::UVSphere(r, 96, 48);
  const CurvatureResult c = Curvatures(m);
  ExpectAllFinite(c);
  int checked = 0;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    if (std::abs(m.V(v, 2)) > 0.8 * r)
    {
      continue; // near the poles the UV tessellation is very anisotropic
    }
    EXPECT_NEAR(c.MinCurvature[v], 1.0 / r, 0.01 / r) << v;
    EXPECT_NEAR(c.MaxCurvature[v], 1.0 / r, 0.01 / r) << v;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(Curvature, CylinderAwayFromBoundary)
{
  const double r = 1.0, height = 4.0;
  const int nTheta = 64, nH = 64;
  const mt::Mesh m = mt::Cylinder(r, height, nTheta, nH);
  const CurvatureResult c = Curvatures(m);
  ExpectAllFinite(c);
  EXPECT_EQ(c.NumFailed, 0);
  const double dz = height / nH;
  int checked = 0;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    const double z = m.V(v, 2);
    if (z < 3 * dz || z > height - 3 * dz)
    {
      continue; // three rings from the boundary: one-sided neighbourhoods
    }
    EXPECT_NEAR(c.MaxCurvature[v], 1.0 / r, 0.01 / r) << v;
    EXPECT_NEAR(c.MinCurvature[v], 0.0, 0.01 / r) << v;
    EXPECT_NEAR(c.ShapeIndex[v], 0.5, 0.01) << v; // convex ridge
    // kmin along the axis, kmax around it.
    EXPECT_GT(std::abs(c.MinDirection(v, 2)), 0.999) << v;
    EXPECT_LT(std::abs(c.MaxDirection(v, 2)), 0.05) << v;
    ++checked;
  }
  EXPECT_GT(checked, 3000);
}

TEST(Curvature, CylinderBoundaryIsFiniteAndReasonable)
{
  // Boundary vertices only see one side; the fit with linear terms must stay
  // finite and roughly right (within 10%).
  const mt::Mesh m = mt::Cylinder(1.0, 4.0, 64, 64);
  const CurvatureResult c = Curvatures(m);
  ExpectAllFinite(c);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    if (m.V(v, 2) < 1e-12 || m.V(v, 2) > 4.0 - 1e-12)
    {
      EXPECT_NEAR(c.MaxCurvature[v], 1.0, 0.1) << v;
      EXPECT_NEAR(c.MinCurvature[v], 0.0, 0.1) << v;
    }
  }
}

TEST(Curvature, SaddleAtOrigin)
{
  // z = x^2 - y^2 with normal +z at the origin: the surface bends towards the
  // normal along x (curvature -2) and away from it along y (+2).
  const int n = 32;
  const mt::Mesh m = mt::Saddle(n, 1.0);
  const CurvatureResult c = Curvatures(m);
  ExpectAllFinite(c);
  const int o = GridVertex(n, n / 2, n / 2);
  ASSERT_NEAR(m.V.row(o).norm(), 0.0, 1e-12);
  EXPECT_NEAR(c.MinCurvature[o], -2.0, 0.02);
  EXPECT_NEAR(c.MaxCurvature[o], 2.0, 0.02);
  EXPECT_NEAR(c.Mean[o], 0.0, 0.02);
  EXPECT_NEAR(c.Gauss[o], -4.0, 0.08);
  EXPECT_NEAR(c.ShapeIndex[o], 0.0, 0.01); // symmetric saddle
  EXPECT_GT(std::abs(c.MinDirection(o, 0)), 0.999);
  EXPECT_GT(std::abs(c.MaxDirection(o, 1)), 0.999);
}

TEST(Curvature, TorusAllVertices)
{
  // Torus (R, r): around the tube k = 1/r; along the ring
  // k = cos(v) / (R + r cos(v)) (v = 0 on the outer equator, where it is
  // 1/(R+r) > 0; negative on the inner equator, -1/(R-r)).
  const double R = 2.0, r = 0.5;
  const int nu = 192, nv = 64;
  const mt::Mesh m = mt::Torus(R, r, nu, nv);
  const CurvatureResult c = Curvatures(m);
  ExpectAllFinite(c);
  EXPECT_EQ(c.NumFailed, 0);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
  {
    const double rho = std::hypot(m.V(i, 0), m.V(i, 1));
    const double cosv = (rho - R) / r;
    const double kRing = cosv / (R + r * cosv);
    // kmax = 1/r = 2 everywhere, kmin = kRing in [-2/3, 0.4].
    EXPECT_NEAR(c.MaxCurvature[i], 1.0 / r, 0.01 / r) << i;
    EXPECT_NEAR(c.MinCurvature[i], kRing, 0.01 / r) << i;
    EXPECT_NEAR(c.Gauss[i], kRing / r, 0.02 / (r * r)) << i;
  }
}

TEST(Curvature, ShapeIndexCapAndCup)
{
  // Convex cap: the top of a sphere of radius 1 (z = sqrt(1 - x^2 - y^2) - 1),
  // faces towards +z, i.e. seen from outside: shape index +1.
  // Concave cup: the bottom of the inside of a sphere (a bowl,
  // z = 1 - sqrt(1 - x^2 - y^2)) with faces towards +z, i.e. its normal points
  // out of the bowl's opening, towards the sphere's centre: the surface bends
  // towards the normal in every direction, k = -1, shape index -1.
  // (A closed inside-out sphere cannot be used: the topology re-orients closed
  // meshes outward.)
  const int n = 40;
  const double e = 0.5;
  const mt::Mesh cap = HeightField(n, e, [](double x, double y) { return std::sqrt(1 - x * x - y * y) - 1; });
  const mt::Mesh cup = HeightField(n, e, [](double x, double y) { return 1 - std::sqrt(1 - x * x - y * y); });
  const CurvatureResult cc = Curvatures(cap);
  const CurvatureResult cu = Curvatures(cup);
  ExpectAllFinite(cc);
  ExpectAllFinite(cu);
  int checked = 0;
  for (int j = 3; j <= n - 3; ++j)
  {
    for (int i = 3; i <= n - 3; ++i)
    {
      const int v = GridVertex(n, i, j);
      EXPECT_GT(cc.ShapeIndex[v], 0.99) << v;
      EXPECT_LT(cu.ShapeIndex[v], -0.99) << v;
      EXPECT_NEAR(cc.Mean[v], 1.0, 0.01) << v;
      EXPECT_NEAR(cu.Mean[v], -1.0, 0.01) << v;
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(Curvature, ConcaveValleyShapeIndex)
{
  // Inside of a cylinder (a trough z = 1 - sqrt(1 - x^2), facing +z): one
  // curvature -1, the other 0: shape index -0.5.
  const int n = 40;
  const mt::Mesh m = HeightField(n, 0.5, [](double x, double) { return 1 - std::sqrt(1 - x * x); });
  const CurvatureResult c = Curvatures(m);
  ExpectAllFinite(c);
  const int v = GridVertex(n, n / 2, n / 2);
  EXPECT_NEAR(c.MinCurvature[v], -1.0, 0.01);
  EXPECT_NEAR(c.MaxCurvature[v], 0.0, 0.01);
  EXPECT_NEAR(c.ShapeIndex[v], -0.5, 0.01);
}

TEST(Curvature, SignsOutwardWhenFacesAreReversed)
{
  const double r = 1.3;
  const mt::Mesh base = mt::Icosphere(r, 4);
  for (const mt::Mesh& m : { mt::ReverseFaces(base), mt::RandomlyFlipFaces(base, 11) })
  {
    const CurvatureResult c = Curvatures(m);
    ExpectAllFinite(c);
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    {
      EXPECT_NEAR(c.Mean[v], 1.0 / r, 0.01 / r) << v;
      EXPECT_GT(c.ShapeIndex[v], 0.99) << v;
    }
  }
  // Torus with all faces reversed: still outward, kmax = +1/r = 2 everywhere
  // and kmin < 0 on the inner equator (saddle points), > 0 on the outer one.
  const mt::Mesh t = mt::ReverseFaces(mt::Torus(2.0, 0.5, 192, 64));
  const CurvatureResult ct = Curvatures(t);
  for (Eigen::Index v = 0; v < t.V.rows(); ++v)
  {
    EXPECT_NEAR(ct.MaxCurvature[v], 2.0, 0.02) << v;
    const double rho = std::hypot(t.V(v, 0), t.V(v, 1));
    if (rho < 1.6)
    {
      EXPECT_LT(ct.MinCurvature[v], -0.5) << v;
    }
    if (rho > 2.4)
    {
      EXPECT_GT(ct.MinCurvature[v], 0.3) << v;
    }
  }
}

TEST(Curvature, PlaneIsFlat)
{
  const mt::Mesh m = mt::PlanarGrid(12, 9, 1.0, 1.0, 0.3, true, 3);
  const CurvatureResult c = Curvatures(m);
  ExpectAllFinite(c);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    EXPECT_NEAR(c.MinCurvature[v], 0.0, 1e-9) << v;
    EXPECT_NEAR(c.MaxCurvature[v], 0.0, 1e-9) << v;
    EXPECT_EQ(c.ShapeIndex[v], 0.0) << v; // planar: defined as 0
  }
}

TEST(Curvature, TinyAndDegenerateMeshesNeverNaN)
{
  // Single triangle: 2 neighbours per vertex -> no fit possible.
  {
    mt::Mesh m = mt::MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }, { { 0, 1, 2 } });
    const CurvatureResult c = Curvatures(m);
    ExpectAllFinite(c);
    EXPECT_EQ(c.NumFailed, 3);
  }
  // Tetrahedron: 3 neighbours per vertex even after widening -> 3-term fit.
  {
    mt::Mesh m = mt::MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
      { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } });
    const CurvatureResult c = Curvatures(m);
    ExpectAllFinite(c);
    EXPECT_EQ(c.NumFailed + c.NumReducedFit, 4);
    for (int v = 0; v < 4; ++v)
    {
      if (c.MaxCurvature[v] != 0.0)
      {
        EXPECT_GT(c.Mean[v], 0.0) << v; // convex, outward
      }
    }
  }
  // Non-manifold: three triangles sharing one edge, plus an isolated vertex,
  // plus a zero-area face.
  {
    mt::Mesh m = mt::MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 0.5, 1, 0 }, { 0.5, -1, 0.2 },
                                { 0.5, 0, 1 }, { 9, 9, 9 }, { 2, 0, 0 } },
      { { 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 }, { 1, 6, 2 }, { 0, 1, 6 } });
    const CurvatureResult c = Curvatures(m);
    ExpectAllFinite(c);
    EXPECT_EQ(c.MaxCurvature[5], 0.0); // isolated vertex
  }
  // All points collinear on a strip (zero-area faces everywhere).
  {
    mt::Mesh m = mt::MakeMesh({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } },
      { { 0, 1, 2 }, { 1, 2, 3 } });
    const CurvatureResult c = Curvatures(m);
    ExpectAllFinite(c);
  }
}

TEST(Curvature, InvalidInputAndAbort)
{
  const mt::Mesh m = mt::Icosphere(1.0, 2);
  const TriMeshTopology topo(m.V, m.F);
  CurvatureOptions bad;
  bad.NumberOfRings = 0;
  EXPECT_THROW(ComputeCurvatures(topo, m.V, bad), meshseg::Error);
  bad.NumberOfRings = 100;
  EXPECT_THROW(ComputeCurvatures(topo, m.V, bad), meshseg::Error);
  const meshseg::Points fewer = m.V.topRows(m.V.rows() - 1);
  EXPECT_THROW(ComputeCurvatures(topo, fewer, {}), meshseg::Error);
  meshseg::Points nanV = m.V;
  nanV(0, 0) = std::nan("");
  EXPECT_THROW(ComputeCurvatures(topo, nanV, {}), meshseg::Error);
  EXPECT_THROW(ComputeCurvatures(topo, m.V, {}, [](double) { return false; }), meshseg::Aborted);
  double last = -1.0;
  ComputeCurvatures(topo, m.V, {}, [&last](double f) {
    EXPECT_GE(f, last);
    last = f;
    return true;
  });
  EXPECT_EQ(last, 1.0);
}

TEST(Curvature, MoreRingsStillAccurate)
{
  // Rings = 1 (one-ring, 6 points on a regular mesh) and Rings = 3 both work.
  const double r = 1.0;
  const mt::Mesh m = mt::Icosphere(r, 4);
  for (int rings : { 1, 3 })
  {
    CurvatureOptions o;
    o.NumberOfRings = rings;
    const CurvatureResult c = Curvatures(m, o);
    ExpectAllFinite(c);
    for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    {
      EXPECT_NEAR(c.Mean[v], 1.0 / r, 0.02 / r) << rings << " " << v;
    }
  }
}

TEST(Curvature, PSBMeshNoNaNAndTiming)
{
  const std::string dir = mt::SharedDataDir() + "/data/psb/off";
  mt::Mesh m;
  if (!mt::LoadOFF(dir + "/281.off", m))
  {
    GTEST_SKIP() << "PSB mesh " << dir << "/281.off not found (set MESHSEG_SHARED_DIR)";
  }
  const auto t0 = std::chrono::steady_clock::now();
  const TriMeshTopology topo(m.V, m.F);
  const auto t1 = std::chrono::steady_clock::now();
  const CurvatureResult c = ComputeCurvatures(topo, m.V);
  const auto t2 = std::chrono::steady_clock::now();
  ExpectAllFinite(c);
  std::printf("[ info ] 281.off: %ld vertices, %ld faces: topology %.3f s, curvature %.3f s "
              "(widened %d, reduced %d, failed %d)\n",
    static_cast<long>(m.V.rows()), static_cast<long>(m.F.rows()),
    std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count(),
    c.NumWidened, c.NumReducedFit, c.NumFailed);
  // Also every other PSB mesh of the subset (cheap), no NaN.
  int meshes = 0;
  for (const char* id : { "1", "21", "41", "61", "81", "101", "121", "141", "161", "181", "201", "221",
         "241", "301", "321", "341", "361", "381" })
  {
    mt::Mesh mm;
    if (mt::LoadOFF(dir + "/" + id + ".off", mm))
    {
      const TriMeshTopology tt(mm.V, mm.F);
      ExpectAllFinite(ComputeCurvatures(tt, mm.V));
      ++meshes;
    }
  }
  EXPECT_EQ(meshes, 18);
}

// Without directions the same curvatures, and no direction arrays.
TEST(Curvature, DirectionsOnlyWhenAsked)
{
  const auto m = meshseg::testing::Torus(2.0, 0.5, 48, 16);
  const TriMeshTopology topo(m.V, m.F);
  CurvatureOptions without;
  without.ComputeDirections = false;
  const CurvatureResult a = ComputeCurvatures(topo, m.V);
  const CurvatureResult b = ComputeCurvatures(topo, m.V, without);
  EXPECT_EQ(a.MinDirection.rows(), m.V.rows());
  EXPECT_EQ(b.MinDirection.rows(), 0);
  EXPECT_EQ(b.MaxDirection.rows(), 0);
  EXPECT_EQ(a.MinCurvature, b.MinCurvature);
  EXPECT_EQ(a.MaxCurvature, b.MaxCurvature);
  EXPECT_EQ(a.ShapeIndex, b.ShapeIndex);
}
