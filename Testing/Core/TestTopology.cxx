// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Topology.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{
Index Euler(const TriMeshTopology& t)
{
  return t.NumVertices() - t.NumEdges() + t.NumFaces();
}

// Every face normal points away from the centre c (for star-shaped closed
// surfaces around c), and so does every vertex normal.
void ExpectOutward(const Mesh& m, const TriMeshTopology& t, const Eigen::RowVector3d& c)
{
  for (Index f = 0; f < t.NumFaces(); ++f)
  {
    const Triangles& o = t.OrientedFaces();
    const Eigen::RowVector3d mid = (m.V.row(o(f, 0)) + m.V.row(o(f, 1)) + m.V.row(o(f, 2))) / 3.0;
    ASSERT_GT(t.FaceNormals().row(f).dot(mid - c), 0.0) << "face " << f;
  }
  for (Index v = 0; v < t.NumVertices(); ++v)
  {
    ASSERT_GT(t.VertexNormals().row(v).dot((m.V.row(v) - c).normalized()), 0.9) << "vertex " << v;
  }
}
} // namespace

TEST(Topology, SphereCounts)
{
  const Mesh m = Icosphere(1.0, 2);
  TriMeshTopology t(m.V, m.F);
  EXPECT_EQ(t.NumVertices(), 162);
  EXPECT_EQ(t.NumFaces(), 320);
  EXPECT_EQ(t.NumEdges(), 480);
  EXPECT_EQ(Euler(t), 2);
  EXPECT_EQ(t.NumBoundaryEdges(), 0);
  EXPECT_EQ(t.NumNonManifoldEdges(), 0);
  EXPECT_EQ(t.NumComponents(), 1);
  EXPECT_TRUE(t.IsComponentClosed(0));
  EXPECT_FALSE(t.OrientationChanged());
  EXPECT_TRUE(t.IsOrientable());
  // Every edge of a closed manifold has two faces; 2E = 3F.
  EXPECT_EQ(2 * t.NumEdges(), 3 * t.NumFaces());
  const Mesh u = UVSphere(1.0, 24, 12);
  TriMeshTopology tu(u.V, u.F);
  EXPECT_EQ(Euler(tu), 2);
  const Mesh c = CubeSurface(3);
  TriMeshTopology tc(c.V, c.F);
  EXPECT_EQ(Euler(tc), 2);
  EXPECT_EQ(tc.NumBoundaryEdges(), 0);
  EXPECT_FALSE(tc.OrientationChanged());
  const Mesh cap = Capsule();
  TriMeshTopology tcap(cap.V, cap.F);
  EXPECT_EQ(Euler(tcap), 2);
  EXPECT_FALSE(tcap.OrientationChanged());
}

TEST(Topology, TorusCounts)
{
  const Mesh m = Torus(2.0, 0.5, 24, 12);
  TriMeshTopology t(m.V, m.F);
  EXPECT_EQ(Euler(t), 0);
  EXPECT_EQ(t.NumBoundaryEdges(), 0);
  EXPECT_TRUE(t.IsComponentClosed(0));
  EXPECT_FALSE(t.OrientationChanged());
}

TEST(Topology, GridBoundaryAndRings)
{
  const int nx = 5, ny = 4;
  const Mesh m = PlanarGrid(nx, ny);
  TriMeshTopology t(m.V, m.F);
  EXPECT_EQ(t.NumBoundaryEdges(), 2 * (nx + ny));
  EXPECT_EQ(Euler(t), 1); // a disk
  EXPECT_FALSE(t.IsComponentClosed(0));
  // Boundary edges join boundary vertices and are axis aligned on the border.
  for (Index e = 0; e < t.NumEdges(); ++e)
  {
    if (!t.IsBoundaryEdge(e))
    {
      EXPECT_EQ(t.EdgeFaces(e).size(), 2);
      continue;
    }
    for (Index v : t.EdgeVertices(e))
    {
      const double x = m.V(v, 0), y = m.V(v, 1);
      EXPECT_TRUE(x < 1e-12 || y < 1e-12 || x > 1 - 1e-12 || y > 1 - 1e-12);
    }
  }
  // One-ring of an interior vertex with the regular diagonal: 6 neighbours,
  // sorted; edges parallel to the ring.
  const Index v = 2 * (nx + 1) + 2;
  const IndexRange r = t.OneRing(v);
  ASSERT_EQ(r.size(), 6);
  EXPECT_TRUE(std::is_sorted(r.begin(), r.end()));
  for (Index i = 0; i < r.size(); ++i)
  {
    const auto& ev = t.EdgeVertices(t.OneRingEdges(v)[i]);
    EXPECT_TRUE((ev[0] == v && ev[1] == r[i]) || (ev[1] == v && ev[0] == r[i]));
    EXPECT_EQ(t.FindEdge(v, r[i]), t.OneRingEdges(v)[i]);
  }
  EXPECT_EQ(t.FindEdge(0, nx + 3), -1);
  EXPECT_EQ(t.VertexFaces(v).size(), 6);
  // Two-ring = union of the neighbours' one-rings minus v: compare with a set.
  std::set<Index> expect;
  for (Index u : r)
  {
    expect.insert(u);
    for (Index w : t.OneRing(u))
    {
      expect.insert(w);
    }
  }
  expect.erase(v);
  std::vector<Index> two;
  t.TwoRing(v, two);
  EXPECT_EQ(two, std::vector<Index>(expect.begin(), expect.end()));
  EXPECT_EQ(two.size(), 18u); // hexagonal lattice: 6 + 12
  // Per-face edge ids.
  for (Index f = 0; f < t.NumFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto& ev = t.EdgeVertices(t.FaceEdge(f, k));
      const Index a = std::min(m.F(f, k), m.F(f, (k + 1) % 3));
      const Index b = std::max(m.F(f, k), m.F(f, (k + 1) % 3));
      EXPECT_EQ(ev[0], a);
      EXPECT_EQ(ev[1], b);
      const IndexRange ef = t.EdgeFaces(t.FaceEdge(f, k));
      EXPECT_NE(std::find(ef.begin(), ef.end(), f), ef.end());
    }
  }
  // Mean edge length of a corner vertex (0): edges of length 1/5, 1/4 and the
  // diagonal (the corner (0,0) has 3 edges in the regular pattern).
  const double h0 = 1.0 / nx, h1 = 1.0 / ny;
  EXPECT_NEAR(t.MeanEdgeLengths()[0], (h0 + h1 + std::hypot(h0, h1)) / 3.0, 1e-12);
}

TEST(Topology, NonManifoldEdge)
{
  // Three triangles sharing edge (0, 1).
  Points V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  Triangles F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  TriMeshTopology t(V, F);
  EXPECT_EQ(t.NumNonManifoldEdges(), 1);
  const Index e = t.FindEdge(0, 1);
  ASSERT_GE(e, 0);
  EXPECT_TRUE(t.IsNonManifoldEdge(e));
  EXPECT_EQ(t.EdgeFaces(e).size(), 3);
  EXPECT_EQ(t.NumBoundaryEdges(), 6);
  EXPECT_EQ(t.NumComponents(), 1);
  EXPECT_FALSE(t.IsComponentClosed(0));
}

TEST(Topology, TwoComponentsAndIsolatedVertex)
{
  Mesh m = TwoDisjointSpheres(1);
  // Append an isolated vertex.
  Points V(m.V.rows() + 1, 3);
  V << m.V, Eigen::RowVector3d(10, 10, 10);
  TriMeshTopology t(V, m.F);
  EXPECT_EQ(t.NumComponents(), 3);
  const Index n1 = 42; // level-1 icosphere vertex count
  for (Index v = 0; v < t.NumVertices(); ++v)
  {
    EXPECT_EQ(t.VertexComponents()[v], v < n1 ? 0 : (v < 2 * n1 ? 1 : 2));
  }
  for (Index f = 0; f < t.NumFaces(); ++f)
  {
    EXPECT_EQ(t.FaceComponents()[f], f < 80 ? 0 : 1);
  }
  EXPECT_TRUE(t.IsComponentClosed(0));
  EXPECT_TRUE(t.IsComponentClosed(1));
  EXPECT_FALSE(t.IsComponentClosed(2));
  const Index iso = t.NumVertices() - 1;
  EXPECT_TRUE(t.IsIsolated(iso));
  EXPECT_TRUE(t.OneRing(iso).empty());
  EXPECT_EQ(t.VertexAreas()[iso], 0.0);
  EXPECT_EQ(t.VertexNormals().row(iso).norm(), 0.0);
  EXPECT_EQ(t.MeanEdgeLengths()[iso], 0.0);
  std::vector<Index> two;
  t.TwoRing(iso, two);
  EXPECT_TRUE(two.empty());
  // Euler characteristic 2 + 2 + 1 (isolated point).
  EXPECT_EQ(Euler(t), 5);
}

TEST(Topology, NormalsOutwardAfterReversal)
{
  const Mesh base = Icosphere(2.0, 2);
  {
    const Mesh m = ReverseFaces(base);
    TriMeshTopology t(m.V, m.F);
    EXPECT_TRUE(t.OrientationChanged());
    EXPECT_TRUE(t.ComponentOrientationChanged(0));
    for (Index f = 0; f < t.NumFaces(); ++f)
    {
      EXPECT_TRUE(t.IsFaceFlipped(f));
    }
    ExpectOutward(m, t, Eigen::RowVector3d::Zero());
  }
  {
    const Mesh m = RandomlyFlipFaces(base, 3);
    TriMeshTopology t(m.V, m.F);
    EXPECT_TRUE(t.OrientationChanged());
    ExpectOutward(m, t, Eigen::RowVector3d::Zero());
    // Oriented faces equal the original (outward) ones up to rotation.
    for (Index f = 0; f < t.NumFaces(); ++f)
    {
      const auto o = t.OrientedFaces().row(f);
      const auto b = base.F.row(f);
      const bool same = (o == b) || (o(0) == b(1) && o(1) == b(2) && o(2) == b(0)) ||
        (o(0) == b(2) && o(1) == b(0) && o(2) == b(1));
      EXPECT_TRUE(same) << "face " << f;
    }
  }
  {
    // Two disjoint spheres, the second one reversed, the first random.
    const Mesh a = RandomlyFlipFaces(Icosphere(1.0, 2), 11);
    const Mesh b = ReverseFaces(Icosphere(0.5, 2, Eigen::Vector3d(3, 0, 0)));
    const Mesh m = Concatenate(a, b);
    TriMeshTopology t(m.V, m.F);
    EXPECT_EQ(t.NumComponents(), 2);
    for (Index f = 0; f < t.NumFaces(); ++f)
    {
      const Eigen::RowVector3d c = f < a.F.rows() ? Eigen::RowVector3d(0, 0, 0) : Eigen::RowVector3d(3, 0, 0);
      const Triangles& o = t.OrientedFaces();
      const Eigen::RowVector3d mid = (m.V.row(o(f, 0)) + m.V.row(o(f, 1)) + m.V.row(o(f, 2))) / 3.0;
      ASSERT_GT(t.FaceNormals().row(f).dot(mid - c), 0.0);
    }
  }
  {
    // Torus with random flips: consistent and outward (normal away from the
    // core circle).
    const Mesh m = RandomlyFlipFaces(Torus(2.0, 0.5, 24, 12), 5);
    TriMeshTopology t(m.V, m.F);
    for (Index v = 0; v < t.NumVertices(); ++v)
    {
      const Eigen::RowVector3d p = m.V.row(v);
      Eigen::RowVector3d core(p(0), p(1), 0.0);
      core = 2.0 * core.normalized();
      ASSERT_GT(t.VertexNormals().row(v).dot((p - core).normalized()), 0.9);
    }
  }
}

TEST(Topology, OpenSurfaceConsistentOrientation)
{
  // A randomly flipped open cylinder: orientation made consistent (all face
  // normals point the same way relative to the axis), not "outward" forced.
  const Mesh m = RandomlyFlipFaces(Cylinder(1.0, 2.0, 16, 4), 9);
  TriMeshTopology t(m.V, m.F);
  EXPECT_FALSE(t.IsComponentClosed(0));
  EXPECT_EQ(t.NumBoundaryEdges(), 32);
  int out = 0, in = 0;
  for (Index f = 0; f < t.NumFaces(); ++f)
  {
    const Triangles& o = t.OrientedFaces();
    Eigen::RowVector3d mid = (m.V.row(o(f, 0)) + m.V.row(o(f, 1)) + m.V.row(o(f, 2))) / 3.0;
    mid(2) = 0.0;
    (t.FaceNormals().row(f).dot(mid) > 0 ? out : in)++;
  }
  EXPECT_TRUE(out == 0 || in == 0) << out << " " << in;
}

TEST(Topology, ClosedSurfaceWithHolesFacesOutward)
{
  // A sphere stored inside out with holes, as scans may be: outward, from
  // either orientation and with either face first. (An open sheet, the
  // cylinder above, a cap, keeps the file's orientation.)
  const Mesh sphere = Icosphere(1.0, 3);
  Mesh holed = sphere;
  std::vector<Eigen::Vector3i> kept;
  for (Index f = 0; f < sphere.F.rows(); ++f)
  {
    const Eigen::RowVector3d mid =
      (sphere.V.row(sphere.F(f, 0)) + sphere.V.row(sphere.F(f, 1)) + sphere.V.row(sphere.F(f, 2))) / 3.0;
    const bool inHole = (mid - Eigen::RowVector3d(0, 0, 1)).norm() < 0.25 || (mid - Eigen::RowVector3d(1, 0, 0)).norm() < 0.15;
    if (!inHole)
    {
      kept.push_back(sphere.F.row(f).transpose());
    }
  }
  holed.F.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t f = 0; f < kept.size(); ++f)
  {
    holed.F.row(static_cast<Eigen::Index>(f)) = kept[f].transpose();
  }
  for (const Mesh& m : { holed, ReverseFaces(holed), RandomlyFlipFaces(holed, 4) })
  {
    TriMeshTopology t(m.V, m.F);
    ASSERT_FALSE(t.IsComponentClosed(0));
    for (Index f = 0; f < t.NumFaces(); ++f)
    {
      const Triangles& o = t.OrientedFaces();
      const Eigen::RowVector3d mid = (m.V.row(o(f, 0)) + m.V.row(o(f, 1)) + m.V.row(o(f, 2))) / 3.0;
      ASSERT_GT(t.FaceNormals().row(f).dot(mid), 0.0) << "face " << f;
    }
  }
}

TEST(Topology, Areas)
{
  const Mesh m = PlanarGrid(7, 5, 2.0, 3.0, 0.3, true, 4);
  TriMeshTopology t(m.V, m.F);
  EXPECT_NEAR(t.VertexAreas().sum(), 6.0, 1e-12);
  EXPECT_NEAR(t.FaceAreas().sum(), 6.0, 1e-12);
  for (Index v = 0; v < t.NumVertices(); ++v)
  {
    EXPECT_NEAR(std::abs(t.VertexNormals()(v, 2)), 1.0, 1e-12);
  }
  const Mesh s = Icosphere(1.5, 3);
  TriMeshTopology ts(s.V, s.F);
  EXPECT_NEAR(ts.VertexAreas().sum(), MeshArea(s), 1e-10);
  EXPECT_NEAR(ts.TotalArea(), MeshArea(s), 1e-10);
  // Polyhedral area approaches 4 pi r^2 from below.
  EXPECT_LT(ts.TotalArea(), 4 * kPi * 1.5 * 1.5);
  EXPECT_GT(ts.TotalArea(), 0.98 * 4 * kPi * 1.5 * 1.5);
}

TEST(Topology, InvalidInput)
{
  Points V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  Triangles F(1, 3);
  F << 0, 1, 3;
  try
  {
    TriMeshTopology t(V, F);
    FAIL() << "expected meshseg::Error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("face 0"), std::string::npos) << e.what();
  }
  F << 0, 1, -1;
  EXPECT_THROW(TriMeshTopology(V, F), Error);
  Triangles F2(2, 3);
  F2 << 0, 1, 2, 1, 1, 2;
  try
  {
    TriMeshTopology t(V, F2);
    FAIL() << "expected meshseg::Error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("face 1"), std::string::npos) << e.what();
  }
  F << 0, 1, 2;
  V(1, 2) = std::nan("");
  EXPECT_THROW(TriMeshTopology(V, F), Error);
  V(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(TriMeshTopology(V, F), Error);
}

TEST(Topology, EmptyAndDegenerate)
{
  Points V(0, 3);
  Triangles F(0, 3);
  TriMeshTopology t(V, F);
  EXPECT_EQ(t.NumEdges(), 0);
  EXPECT_EQ(t.NumComponents(), 0);
  // Zero-area face (collinear) is accepted with zero normal.
  Points V2(3, 3);
  V2 << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  Triangles F2(1, 3);
  F2 << 0, 1, 2;
  TriMeshTopology t2(V2, F2);
  EXPECT_EQ(t2.FaceAreas()[0], 0.0);
  EXPECT_EQ(t2.FaceNormals().row(0).norm(), 0.0);
  EXPECT_EQ(t2.NumBoundaryEdges(), 3);
}
