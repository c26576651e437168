// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg::SegmentMesh (Segmentation.h).
//
// Shapes with known parts are built here as unions of signed distance
// functions (a sphere body with capsule arms, a dumbbell, a cup with a
// handle) and meshed by marching tetrahedra; the ground-truth part of a face
// is the primitive whose distance function is smallest at the face centroid.
// Unions (min) give sharp concave creases where the parts meet, as in the
// shapes the method is designed for.
#include "meshseg/Curvature.h"
#include "meshseg/DijkstraGeodesic.h"
#include "meshseg/Segmentation.h"
#include "meshseg/SegmentationMetrics.h"
#include "meshseg/Topology.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <set>
#include <unordered_map>
#include <vector>

using namespace meshseg;
using meshseg::testing::CapsuleSdf;
using meshseg::testing::CylinderSdf;
using meshseg::testing::MarchingTetrahedra;
using meshseg::testing::Mesh;
using meshseg::testing::Sdf;
using meshseg::testing::SphereSdf;

namespace
{

// ---------------------------------------------------------------------------
// Implicit shapes (the mesher and distance functions are in meshseg/testing/ImplicitSurfaces.h).
// ---------------------------------------------------------------------------

/// A shape made of parts: the union (min) of the part distance functions.
struct PartShape
{
  std::vector<Sdf> Parts;
  Mesh M;
  double Eval(const Eigen::Vector3d& p) const
  {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& s : Parts)
    {
      d = std::min(d, s(p));
    }
    return d;
  }
  /// Ground truth per face: the part of smallest distance at the centroid.
  std::vector<int> Truth() const
  {
    std::vector<int> t(static_cast<size_t>(M.F.rows()));
    for (Eigen::Index f = 0; f < M.F.rows(); ++f)
    {
      const Eigen::Vector3d c =
        (M.V.row(M.F(f, 0)) + M.V.row(M.F(f, 1)) + M.V.row(M.F(f, 2))).transpose() / 3.0;
      int best = 0;
      for (size_t i = 1; i < Parts.size(); ++i)
      {
        if (Parts[i](c) < Parts[best](c))
        {
          best = static_cast<int>(i);
        }
      }
      t[f] = best;
    }
    return t;
  }
  /// Vertex nearest to a point.
  Index Nearest(const Eigen::Vector3d& p) const
  {
    Index best = 0;
    for (Eigen::Index v = 1; v < M.V.rows(); ++v)
    {
      if ((M.V.row(v).transpose() - p).squaredNorm() < (M.V.row(best).transpose() - p).squaredNorm())
      {
        best = static_cast<Index>(v);
      }
    }
    return best;
  }
};

PartShape Build(PartShape s, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double h)
{
  s.M = MarchingTetrahedra([&s](const Eigen::Vector3d& p) { return s.Eval(p); }, lo, hi, h);
  return s;
}

/// Sphere body (radius 1) with three capsule arms (radius 0.3) along +x, -x, +y.
PartShape BodyWithArms()
{
  PartShape s;
  s.Parts.push_back([](const Eigen::Vector3d& p) { return SphereSdf(p, Eigen::Vector3d::Zero(), 1.0); });
  for (const Eigen::Vector3d& dir : { Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0) })
  {
    s.Parts.push_back([dir](const Eigen::Vector3d& p) {
      return CapsuleSdf(p, 0.9 * dir, 2.1 * dir, 0.3);
    });
  }
  return Build(s, Eigen::Vector3d(-2.6, -1.2, -1.2), Eigen::Vector3d(2.6, 2.6, 1.2), 0.05);
}

/// Two spheres (radius 0.8) joined by a bar (capsule of radius 0.3).
PartShape Dumbbell()
{
  PartShape s;
  s.Parts.push_back([](const Eigen::Vector3d& p) { return SphereSdf(p, Eigen::Vector3d(-1.5, 0, 0), 0.8); });
  s.Parts.push_back([](const Eigen::Vector3d& p) { return SphereSdf(p, Eigen::Vector3d(1.5, 0, 0), 0.8); });
  s.Parts.push_back([](const Eigen::Vector3d& p) {
    return CapsuleSdf(p, Eigen::Vector3d(-1.0, 0, 0), Eigen::Vector3d(1.0, 0, 0), 0.3);
  });
  return Build(s, Eigen::Vector3d(-2.5, -1.0, -1.0), Eigen::Vector3d(2.5, 1.0, 1.0), 0.05);
}

/// A big sphere (radius 1) and a small one (radius 0.5) overlapping: the
/// geodesic midpoint between the two poles is far from the concave crease.
PartShape Snowman()
{
  PartShape s;
  s.Parts.push_back([](const Eigen::Vector3d& p) { return SphereSdf(p, Eigen::Vector3d(0, 0, 0), 1.0); });
  s.Parts.push_back([](const Eigen::Vector3d& p) { return SphereSdf(p, Eigen::Vector3d(0, 0, 1.3), 0.5); });
  return Build(s, Eigen::Vector3d(-1.2, -1.2, -1.2), Eigen::Vector3d(1.2, 1.2, 2.0), 0.04);
}

/// A cup: hollow cylinder (outer radius 1, wall 0.15, floor 0.15, height 2)
/// with a ring handle (torus in the xz plane) on the +x side.
PartShape CupWithHandle()
{
  PartShape s;
  s.Parts.push_back([](const Eigen::Vector3d& p) {
    return std::max(CylinderSdf(p, 1.0, 0.0, 2.0), -CylinderSdf(p, 0.85, 0.15, 3.0));
  });
  s.Parts.push_back([](const Eigen::Vector3d& p) {
    const double qx = std::hypot(p.x() - 1.2, p.z() - 1.0) - 0.45;
    const double torus = std::hypot(qx, p.y()) - 0.12;
    return std::max(torus, 0.92 - p.x());
  });
  return Build(s, Eigen::Vector3d(-1.2, -1.2, -0.2), Eigen::Vector3d(1.9, 1.2, 2.2), 0.04);
}

struct Prepared
{
  std::unique_ptr<TriMeshTopology> Topo;
  CurvatureResult Curv;
};

Prepared Prepare(const Mesh& m)
{
  Prepared p;
  p.Topo = std::make_unique<TriMeshTopology>(m.V, m.F);
  p.Curv = ComputeCurvatures(*p.Topo, m.V);
  return p;
}

double RandError(const Mesh& m, const SegmentationResult& r, const std::vector<int>& truth)
{
  std::vector<int> lab(r.FaceLabels.begin(), r.FaceLabels.end());
  return CompareSegmentations(m.V, m.F, lab, truth).RandIndexComplement;
}

/// Checks labels: sizes, range, contiguity (every label used by a face),
/// each segment face-connected and vertex-connected, SegmentSeed size.
void ExpectValidLabels(const TriMeshTopology& topo, const SegmentationResult& r)
{
  const Index nv = topo.NumVertices(), nf = topo.NumFaces(), k = r.NumberOfSegments;
  ASSERT_EQ(static_cast<Index>(r.VertexLabels.size()), nv);
  ASSERT_EQ(static_cast<Index>(r.FaceLabels.size()), nf);
  ASSERT_EQ(static_cast<Index>(r.Cost.size()), nv);
  ASSERT_EQ(static_cast<Index>(r.SegmentSeed.size()), k);
  ASSERT_GE(k, 1);
  // Vertices in no face are in no segment; every segment has faces.
  for (Index v = 0; v < nv; ++v)
  {
    const Index l = r.VertexLabels[v];
    if (topo.IsIsolated(v))
    {
      ASSERT_EQ(l, -1) << "vertex " << v << " is in no face";
      continue;
    }
    ASSERT_GE(l, 0);
    ASSERT_LT(l, k);
  }
  std::vector<char> used(static_cast<size_t>(k), 0);
  for (Index l : r.FaceLabels)
  {
    ASSERT_GE(l, 0);
    ASSERT_LT(l, k);
    used[l] = 1;
  }
  for (Index l = 0; l < k; ++l)
  {
    EXPECT_TRUE(used[l]) << "label " << l << " has no face";
  }
  // Face connectivity per label (union-find over shared edges).
  std::vector<Index> parent(static_cast<size_t>(nf));
  for (Index f = 0; f < nf; ++f)
  {
    parent[f] = f;
  }
  std::function<Index(Index)> find = [&](Index x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    const IndexRange ef = topo.EdgeFaces(e);
    for (Index i = 1; i < ef.size(); ++i)
    {
      if (r.FaceLabels[ef[0]] == r.FaceLabels[ef[i]])
      {
        parent[find(ef[0])] = find(ef[i]);
      }
    }
  }
  std::vector<std::set<Index>> roots(static_cast<size_t>(k));
  for (Index f = 0; f < nf; ++f)
  {
    roots[r.FaceLabels[f]].insert(find(f));
  }
  for (Index l = 0; l < k; ++l)
  {
    EXPECT_LE(roots[l].size(), 1u) << "segment " << l << " has " << roots[l].size() << " face pieces";
  }
  // Vertex connectivity per label.
  std::vector<Index> vp(static_cast<size_t>(nv));
  for (Index v = 0; v < nv; ++v)
  {
    vp[v] = v;
  }
  std::function<Index(Index)> vfind = [&](Index x) { return vp[x] == x ? x : vp[x] = vfind(vp[x]); };
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    const Index a = topo.EdgeVertices(e)[0], b = topo.EdgeVertices(e)[1];
    if (r.VertexLabels[a] == r.VertexLabels[b])
    {
      vp[vfind(a)] = vfind(b);
    }
  }
  std::vector<std::set<Index>> vroots(static_cast<size_t>(k));
  for (Index v = 0; v < nv; ++v)
  {
    if (r.VertexLabels[v] >= 0)
    {
      vroots[r.VertexLabels[v]].insert(vfind(v));
    }
  }
  for (Index l = 0; l < k; ++l)
  {
    EXPECT_EQ(vroots[l].size(), 1u) << "segment " << l << " has " << vroots[l].size() << " vertex pieces";
  }
}

} // namespace

TEST(Segmentation, BodyWithArmsMatchesParts)
{
  const PartShape s = BodyWithArms();
  ASSERT_GT(s.M.F.rows(), 5000);
  const Prepared p = Prepare(s.M);
  ASSERT_TRUE(p.Topo->IsComponentClosed(0));
  ASSERT_EQ(p.Topo->NumComponents(), 1);
  const std::vector<Index> seeds = { s.Nearest({ 2.4, 0, 0 }), s.Nearest({ -2.4, 0, 0 }),
    s.Nearest({ 0, 2.4, 0 }), s.Nearest({ 0, -1, 0 }) };
  const SegmentationResult r = SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds);
  ExpectValidLabels(*p.Topo, r);
  EXPECT_EQ(r.NumberOfSegments, 4);
  // Segments are numbered in seed order.
  ASSERT_EQ(r.SegmentSeed.size(), 4u);
  for (size_t i = 0; i < 4; ++i)
  {
    EXPECT_EQ(r.SegmentSeed[i], seeds[i]);
    EXPECT_EQ(r.VertexLabels[seeds[i]], static_cast<Index>(i));
    EXPECT_EQ(r.Cost[seeds[i]], 0.0);
  }
  EXPECT_LT(RandError(s.M, r, s.Truth()), 0.05);
}

TEST(Segmentation, DumbbellMatchesParts)
{
  const PartShape s = Dumbbell();
  const Prepared p = Prepare(s.M);
  const std::vector<Index> seeds = { s.Nearest({ -2.3, 0, 0 }), s.Nearest({ 2.3, 0, 0 }),
    s.Nearest({ 0, 0.3, 0 }) };
  const SegmentationResult r = SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds);
  ExpectValidLabels(*p.Topo, r);
  EXPECT_EQ(r.NumberOfSegments, 3);
  EXPECT_LT(RandError(s.M, r, s.Truth()), 0.05);
}

TEST(Segmentation, ConcaveCreaseMovesTheBoundaryAwayFromTheGeodesicMidpoint)
{
  // Seeds at the two poles: a pure geodesic Voronoi split lies at the
  // geodesic midpoint, well inside the big sphere; the concavity-aware cost
  // puts it on the crease.
  const PartShape s = Snowman();
  const Prepared p = Prepare(s.M);
  const std::vector<Index> seeds = { s.Nearest({ 0, 0, -1.0 }), s.Nearest({ 0, 0, 1.8 }) };
  const std::vector<int> truth = s.Truth();
  SegmentationOptions lengthOnly;
  lengthOnly.ConvexAngleWeight = lengthOnly.ConcaveAngleWeight = 0.0;
  lengthOnly.ConvexLengthWeight = lengthOnly.ConcaveLengthWeight = 1.0;
  lengthOnly.CurvatureWeight = 0.0;
  lengthOnly.MergeConcavityThreshold = 0.0;
  const SegmentationResult geo = SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds, lengthOnly);
  const SegmentationResult r = SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds);
  ExpectValidLabels(*p.Topo, r);
  EXPECT_EQ(r.NumberOfSegments, 2);
  const double eGeo = RandError(s.M, geo, truth), eDef = RandError(s.M, r, truth);
  EXPECT_LT(eDef, 0.05);
  EXPECT_GT(eGeo, 2 * eDef + 0.02) << "geodesic-only split should be clearly worse";
}

TEST(Segmentation, CupWithHandleMatchesParts)
{
  const PartShape s = CupWithHandle();
  const Prepared p = Prepare(s.M);
  ASSERT_EQ(p.Topo->NumComponents(), 1);
  // Outside of the body (far from the handle), and the handle's outer point.
  const std::vector<Index> seeds = { s.Nearest({ -1.0, 0, 1.0 }), s.Nearest({ 1.77, 0, 1.0 }) };
  const SegmentationResult r = SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds);
  ExpectValidLabels(*p.Topo, r);
  EXPECT_EQ(r.NumberOfSegments, 2);
  EXPECT_LT(RandError(s.M, r, s.Truth()), 0.05);
}

TEST(Segmentation, NonConcaveBoundariesAreMerged)
{
  // A capsule is convex everywhere: two seeds at its ends give two segments
  // whose boundary is not concave, so the default merging joins them; with
  // MergeConcavityThreshold = 0 (the paper) they stay two.
  const Mesh m = meshseg::testing::Capsule(0.5, 2.0, 48, 12, 24);
  const Prepared p = Prepare(m);
  Index bottom = 0, top = 0;
  for (Index v = 0; v < p.Topo->NumVertices(); ++v)
  {
    bottom = m.V(v, 2) < m.V(bottom, 2) ? v : bottom;
    top = m.V(v, 2) > m.V(top, 2) ? v : top;
  }
  SegmentationOptions paper;
  paper.MergeConcavityThreshold = 0.0;
  const SegmentationResult two = SegmentMesh(*p.Topo, m.V, p.Curv, { bottom, top }, paper);
  ExpectValidLabels(*p.Topo, two);
  EXPECT_EQ(two.NumberOfSegments, 2);
  const SegmentationResult one = SegmentMesh(*p.Topo, m.V, p.Curv, { bottom, top });
  ExpectValidLabels(*p.Topo, one);
  EXPECT_EQ(one.NumberOfSegments, 1);
  EXPECT_EQ(one.SegmentSeed, (std::vector<Index>{ bottom }));
  // The concave junctions of the dumbbell are kept.
  const PartShape s = Dumbbell();
  const Prepared q = Prepare(s.M);
  const SegmentationResult d = SegmentMesh(*q.Topo, s.M.V, q.Curv,
    { s.Nearest({ -2.3, 0, 0 }), s.Nearest({ 2.3, 0, 0 }), s.Nearest({ 0, 0.3, 0 }) });
  EXPECT_EQ(d.NumberOfSegments, 3);
}

TEST(Segmentation, EveryModeGivesValidLabels)
{
  const PartShape s = Dumbbell();
  const Prepared p = Prepare(s.M);
  const std::vector<Index> seeds = { s.Nearest({ -2.3, 0, 0 }), s.Nearest({ 2.3, 0, 0 }),
    s.Nearest({ 0, 0.3, 0 }) };
  for (PathMode path : { PathMode::ShortestPathThenCost, PathMode::CostAsEdgeWeight })
    for (LengthTerm len : { LengthTerm::Printed, LengthTerm::ScaledEdgeLength })
      for (ConvexityTest conv :
        { ConvexityTest::MeanCurvature, ConvexityTest::ShapeIndex, ConvexityTest::DihedralAngle })
      {
        SegmentationOptions o;
        o.Path = path;
        o.Length = len;
        o.Convexity = conv;
        const SegmentationResult r = SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds, o);
        ExpectValidLabels(*p.Topo, r);
        for (size_t i = 0; i < seeds.size(); ++i)
        {
          EXPECT_EQ(r.Cost[seeds[i]], 0.0);
        }
        for (double c : r.Cost)
        {
          EXPECT_TRUE(std::isfinite(c) && c >= 0.0);
        }
      }
  // The paper-literal set gives valid labels too, but with the printed
  // weights (concave edges cheaper than convex ones) its boundaries miss the
  // creases (about 0.24 here), so no accuracy is asserted for it.
  const SegmentationResult lit =
    SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds, SegmentationOptions::PaperLiteral());
  ExpectValidLabels(*p.Topo, lit);
  EXPECT_EQ(lit.NumberOfSegments, 3);
}

TEST(Segmentation, ZeroWeightsGiveTheEdgeGraphVoronoiSplit)
{
  // With every weight 0 the cost is exactly 0 everywhere and ties are broken
  // by the edge-graph path length, in both path modes: each vertex joins the
  // seed nearest along edges (checked with the Dijkstra solver).
  const Mesh m = meshseg::testing::PlanarGrid(20, 10, 2.0, 1.0, 0.2, true, 3);
  const Prepared p = Prepare(m);
  const Index left = 5 * 21 + 2, right = 5 * 21 + 18;
  DijkstraGeodesicSolver dijkstra(*p.Topo, m.V);
  std::vector<double> dl, dr;
  dijkstra.Compute({ left }, dl);
  dijkstra.Compute({ right }, dr);
  for (PathMode path : { PathMode::ShortestPathThenCost, PathMode::CostAsEdgeWeight })
  {
    SegmentationOptions o;
    o.Path = path;
    o.ConvexLengthWeight = o.ConvexAngleWeight = o.ConcaveLengthWeight = o.ConcaveAngleWeight = 0.0;
    o.CurvatureWeight = 0.0;
    o.MergeConcavityThreshold = 0.0;
    o.MinimumSegmentAreaFraction = 0.0;
    const SegmentationResult r = SegmentMesh(*p.Topo, m.V, p.Curv, { left, right }, o);
    ExpectValidLabels(*p.Topo, r);
    ASSERT_EQ(r.NumberOfSegments, 2);
    for (Index v = 0; v < p.Topo->NumVertices(); ++v)
    {
      EXPECT_EQ(r.Cost[v], 0.0);
      if (std::abs(dl[v] - dr[v]) > 1e-9)
      {
        EXPECT_EQ(r.VertexLabels[v], dl[v] < dr[v] ? 0 : 1) << v;
      }
    }
  }
}

TEST(Segmentation, PathModesAgreeOnTheCostOfTheSeedTree)
{
  // ShortestPathThenCost sums the edge costs along the shortest path by
  // length, so its cost is >= the least-cost path of CostAsEdgeWeight with a
  // single seed (same edge costs).
  const PartShape s = Snowman();
  const Prepared p = Prepare(s.M);
  const std::vector<Index> seeds = { s.Nearest({ 0, 0, -1.0 }) };
  SegmentationOptions a, b;
  a.Path = PathMode::ShortestPathThenCost;
  b.Path = PathMode::CostAsEdgeWeight;
  const SegmentationResult ra = SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds, a);
  const SegmentationResult rb = SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds, b);
  Index strictly = 0;
  for (Index v = 0; v < p.Topo->NumVertices(); ++v)
  {
    EXPECT_GE(ra.Cost[v], rb.Cost[v] - 1e-12 * (1 + rb.Cost[v]));
    strictly += ra.Cost[v] > rb.Cost[v] * (1 + 1e-9);
  }
  EXPECT_GT(strictly, 0);
}

TEST(Segmentation, Deterministic)
{
  const PartShape s = BodyWithArms();
  const Prepared p = Prepare(s.M);
  const std::vector<Index> seeds = { s.Nearest({ 2.4, 0, 0 }), s.Nearest({ -2.4, 0, 0 }),
    s.Nearest({ 0, 2.4, 0 }), s.Nearest({ 0, -1, 0 }) };
  for (PathMode path : { PathMode::ShortestPathThenCost, PathMode::CostAsEdgeWeight })
  {
    SegmentationOptions o;
    o.Path = path;
    const SegmentationResult a = SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds, o);
    const SegmentationResult b = SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds, o);
    EXPECT_EQ(a.VertexLabels, b.VertexLabels);
    EXPECT_EQ(a.FaceLabels, b.FaceLabels);
    EXPECT_EQ(a.Cost, b.Cost);
    EXPECT_EQ(a.SegmentSeed, b.SegmentSeed);
  }
}

TEST(Segmentation, ComponentsAreSegmentedSeparatelyAndSeedlessOnesGetASegment)
{
  // Three spheres: two seeds on the first, one on the second, none on the
  // third (it becomes one segment with SegmentSeed -1, numbered last).
  const Mesh a = meshseg::testing::Icosphere(1.0, 3);
  const Mesh b = meshseg::testing::Icosphere(0.5, 3, Eigen::Vector3d(3, 0, 0));
  const Mesh c = meshseg::testing::Icosphere(0.7, 3, Eigen::Vector3d(0, 3, 0));
  const Mesh m = meshseg::testing::Concatenate(meshseg::testing::Concatenate(a, b), c);
  const Prepared p = Prepare(m);
  ASSERT_EQ(p.Topo->NumComponents(), 3);
  const Index na = static_cast<Index>(a.V.rows()), nb = static_cast<Index>(b.V.rows());
  // Seed order: second sphere first, then the two poles of the first.
  Index top = 0, bottom = 0;
  for (Index v = 0; v < na; ++v)
  {
    if (m.V(v, 2) > m.V(top, 2))
      top = v;
    if (m.V(v, 2) < m.V(bottom, 2))
      bottom = v;
  }
  const std::vector<Index> seeds = { na + 5, top, bottom };
  SegmentationOptions o;
  o.MergeConcavityThreshold = 0.0; // keep the two halves of the first sphere
  o.MinimumSegmentAreaFraction = 0.0;
  const SegmentationResult r = SegmentMesh(*p.Topo, m.V, p.Curv, seeds, o);
  ExpectValidLabels(*p.Topo, r);
  ASSERT_EQ(r.NumberOfSegments, 4);
  EXPECT_EQ(r.SegmentSeed, (std::vector<Index>{ na + 5, top, bottom, -1 }));
  const std::vector<Index>& comp = p.Topo->VertexComponents();
  for (Index v = 0; v < p.Topo->NumVertices(); ++v)
  {
    const Index l = r.VertexLabels[v];
    if (comp[v] == comp[0])
    {
      EXPECT_TRUE(l == 1 || l == 2);
    }
    else if (comp[v] == comp[na])
    {
      EXPECT_EQ(l, 0);
    }
    else
    {
      EXPECT_EQ(l, 3);
      EXPECT_TRUE(std::isinf(r.Cost[v]));
    }
  }
  (void)nb;
  // With the default merging, the two halves of the first sphere (a smooth
  // convex boundary) are merged.
  const SegmentationResult d = SegmentMesh(*p.Topo, m.V, p.Curv, seeds);
  ExpectValidLabels(*p.Topo, d);
  EXPECT_EQ(d.NumberOfSegments, 3);
}

TEST(Segmentation, IsolatedVerticesAreInNoSegment)
{
  // Scans carry points no face uses. They are no segment of their own: a
  // count of segments counts parts of the surface.
  Mesh m = meshseg::testing::Icosphere(1.0, 2);
  const Index n = static_cast<Index>(m.V.rows());
  m.V.conservativeResize(n + 3, 3);
  m.V.row(n) << 5, 5, 5;
  m.V.row(n + 1) << 6, 6, 6;
  m.V.row(n + 2) << 0, 0, 0; // inside the sphere, nearer to it than to the others
  const Prepared p = Prepare(m);
  Index top = 0, bottom = 0;
  for (Index v = 0; v < n; ++v)
  {
    top = m.V(v, 2) > m.V(top, 2) ? v : top;
    bottom = m.V(v, 2) < m.V(bottom, 2) ? v : bottom;
  }
  SegmentationOptions o;
  o.MergeConcavityThreshold = 0.0; // keep both halves
  o.MinimumSegmentAreaFraction = 0.0;
  // A seed given at a vertex in no face grows nothing and makes no segment.
  const SegmentationResult r = SegmentMesh(*p.Topo, m.V, p.Curv, { top, n, bottom }, o);
  ExpectValidLabels(*p.Topo, r);
  ASSERT_EQ(r.NumberOfSegments, 2);
  EXPECT_EQ(r.SegmentSeed, (std::vector<Index>{ top, bottom }));
  for (Index v = n; v < n + 3; ++v)
  {
    EXPECT_EQ(r.VertexLabels[v], -1);
  }
  // The isolated vertices change nothing on the sphere.
  const Mesh sphere = meshseg::testing::Icosphere(1.0, 2);
  const Prepared q = Prepare(sphere);
  const SegmentationResult s = SegmentMesh(*q.Topo, sphere.V, q.Curv, { top, bottom }, o);
  EXPECT_EQ(s.FaceLabels, r.FaceLabels);
  EXPECT_EQ(s.VertexLabels, std::vector<Index>(r.VertexLabels.begin(), r.VertexLabels.begin() + n));
  // Any count of the hierarchy, and the automatic cut, keep them out.
  for (Index count : { 0, 1, 2 })
  {
    SegmentationOptions c;
    c.NumberOfSegments = count;
    const SegmentationResult t = SegmentMesh(*p.Topo, m.V, p.Curv, { top, n, bottom }, c);
    ExpectValidLabels(*p.Topo, t);
    EXPECT_EQ(t.VertexLabels[n + 1], -1) << "count " << count;
  }
}

TEST(Segmentation, SmallSegmentsAreMerged)
{
  // Two seeds next to each other on a sphere: with a large minimum area the
  // smaller segment is merged; labels stay contiguous.
  const Mesh m = meshseg::testing::Icosphere(1.0, 3);
  const Prepared p = Prepare(m);
  const Index s0 = 0, s1 = p.Topo->OneRing(0)[0];
  SegmentationOptions o;
  o.MergeConcavityThreshold = 0.0;
  o.MinimumSegmentAreaFraction = 0.0;
  const SegmentationResult two = SegmentMesh(*p.Topo, m.V, p.Curv, { s0, s1 }, o);
  EXPECT_EQ(two.NumberOfSegments, 2);
  o.MinimumSegmentAreaFraction = 0.6;
  const SegmentationResult one = SegmentMesh(*p.Topo, m.V, p.Curv, { s0, s1 }, o);
  ExpectValidLabels(*p.Topo, one);
  EXPECT_EQ(one.NumberOfSegments, 1);
}

TEST(Segmentation, InvalidInputThrows)
{
  const Mesh m = meshseg::testing::Icosphere(1.0, 2);
  const Prepared p = Prepare(m);
  const Index nv = p.Topo->NumVertices();
  EXPECT_THROW(SegmentMesh(*p.Topo, m.V, p.Curv, {}), Error);
  EXPECT_THROW(SegmentMesh(*p.Topo, m.V, p.Curv, { nv }), Error);
  EXPECT_THROW(SegmentMesh(*p.Topo, m.V, p.Curv, { -1 }), Error);
  EXPECT_THROW(SegmentMesh(*p.Topo, m.V, p.Curv, { 3, 3 }), Error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int field = 0; field < 5; ++field)
  {
    for (double bad : { -0.1, nan, std::numeric_limits<double>::infinity() })
    {
      SegmentationOptions o;
      double* w[] = { &o.ConvexLengthWeight, &o.ConvexAngleWeight, &o.ConcaveLengthWeight,
        &o.ConcaveAngleWeight, &o.CurvatureWeight };
      *w[field] = bad;
      EXPECT_THROW(SegmentMesh(*p.Topo, m.V, p.Curv, { 0 }, o), Error) << field << " " << bad;
    }
  }
  for (double bad : { -0.1, 1.0, nan })
  {
    SegmentationOptions o;
    o.MinimumSegmentAreaFraction = bad;
    EXPECT_THROW(SegmentMesh(*p.Topo, m.V, p.Curv, { 0 }, o), Error);
  }
  {
    SegmentationOptions o;
    o.MergeConcavityThreshold = -1;
    EXPECT_THROW(SegmentMesh(*p.Topo, m.V, p.Curv, { 0 }, o), Error);
    o = SegmentationOptions();
    o.MergeNeckRatio = nan;
    EXPECT_THROW(SegmentMesh(*p.Topo, m.V, p.Curv, { 0 }, o), Error);
    for (double bad : { -0.01, nan, std::numeric_limits<double>::infinity() })
    {
      o = SegmentationOptions();
      o.MergeBendRadius = bad;
      EXPECT_THROW(SegmentMesh(*p.Topo, m.V, p.Curv, { 0 }, o), Error) << bad;
    }
    for (double bad : { -0.01, nan, std::numeric_limits<double>::infinity() })
    {
      o = SegmentationOptions();
      o.MergeHollowConvexity = bad;
      EXPECT_THROW(SegmentMesh(*p.Topo, m.V, p.Curv, { 0 }, o), Error) << bad;
    }
  }
  for (int field = 0; field < 5; ++field)
  {
    CurvatureResult c = p.Curv;
    std::vector<double>* a[] = { &c.MinCurvature, &c.MaxCurvature, &c.Absolute, &c.Mean, &c.ShapeIndex };
    a[field]->pop_back();
    EXPECT_THROW(SegmentMesh(*p.Topo, m.V, c, { 0 }), Error) << field;
  }
  {
    CurvatureResult c = p.Curv;
    c.Mean[3] = nan;
    EXPECT_THROW(SegmentMesh(*p.Topo, m.V, c, { 0 }), Error);
  }
  Points V2 = m.V.topRows(m.V.rows() - 1);
  EXPECT_THROW(SegmentMesh(*p.Topo, V2, p.Curv, { 0 }), Error);
}

TEST(Segmentation, ProgressAndAbort)
{
  const PartShape s = Dumbbell();
  const Prepared p = Prepare(s.M);
  const std::vector<Index> seeds = { s.Nearest({ -2.3, 0, 0 }), s.Nearest({ 2.3, 0, 0 }) };
  for (PathMode path : { PathMode::ShortestPathThenCost, PathMode::CostAsEdgeWeight })
  {
    SegmentationOptions o;
    o.Path = path;
    std::vector<double> seen;
    SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds, o, [&](double f) {
      seen.push_back(f);
      return true;
    });
    ASSERT_GE(seen.size(), 3u);
    EXPECT_EQ(seen.front(), 0.0);
    EXPECT_EQ(seen.back(), 1.0);
    for (size_t i = 1; i < seen.size(); ++i)
    {
      EXPECT_GE(seen[i], seen[i - 1]);
    }
    int calls = 0;
    EXPECT_THROW(SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds, o, [&](double) { return ++calls < 3; }),
      Aborted);
    EXPECT_THROW(SegmentMesh(*p.Topo, s.M.V, p.Curv, seeds, o, [](double) { return false; }), Aborted);
  }
}
