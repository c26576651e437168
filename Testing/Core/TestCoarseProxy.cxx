// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg/CoarseProxy.h (a coarse copy of a large mesh and the
// transfer back) and of the average geodesic distance computed on it
// (ComputeFeaturePointsOnProxy, FeaturePoints.h).
#include "meshseg/CoarseProxy.h"
#include "meshseg/FeaturePoints.h"
#include "meshseg/Pipeline.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{

double ProxyArea(const CoarseProxy& p)
{
  double area = 0.0;
  for (Eigen::Index f = 0; f < p.F.rows(); ++f)
  {
    const Eigen::RowVector3d a = p.V.row(p.F(f, 0));
    area += 0.5 * (p.V.row(p.F(f, 1)) - a).cross(p.V.row(p.F(f, 2)) - a).norm();
  }
  return area;
}

/// Largest |a - b| relative to the largest |b|.
double RelativeMaxDifference(const std::vector<double>& a, const std::vector<double>& b)
{
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    diff = std::max(diff, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return diff / scale;
}

} // namespace

// The proxy of a fine sphere: about the asked number of faces, each vertex
// stands for a mesh vertex of its cluster, every mesh vertex has one, the
// map round-trips, its faces are distinct and cover the sphere's area.
TEST(CoarseProxy, SphereCopy)
{
  const Mesh m = Icosphere(2.0, 6); // 81,920 faces
  const TriMeshTopology topo(m.V, m.F);
  for (Index target : { 2000, 8000, 20000 })
  {
    SCOPED_TRACE("target " + std::to_string(target));
    const CoarseProxy p = BuildCoarseProxy(topo, m.V, target);
    EXPECT_GT(p.F.rows(), 0.8 * target);
    EXPECT_LT(p.F.rows(), 1.25 * target);
    ASSERT_EQ(p.MeshVertexOf.size(), static_cast<std::size_t>(p.V.rows()));
    for (Index q = 0; q < p.V.rows(); ++q)
    {
      const Index v = p.MeshVertexOf[q];
      ASSERT_GE(v, 0);
      EXPECT_EQ(p.ProxyVertexOf[v], q);
      EXPECT_LE((p.V.row(q) - m.V.row(v)).norm(), std::sqrt(3.0) * p.CellSize);
    }
    for (Index v = 0; v < m.V.rows(); ++v)
    {
      ASSERT_GE(p.ProxyVertexOf[v], 0);
      // A vertex is in the cube of its proxy vertex: within a cube diagonal.
      EXPECT_LE((m.V.row(v) - p.V.row(p.ProxyVertexOf[v])).norm(), std::sqrt(3.0) * p.CellSize);
    }
    std::set<std::array<Index, 3>> keys;
    for (Eigen::Index f = 0; f < p.F.rows(); ++f)
    {
      std::array<Index, 3> key = { p.F(f, 0), p.F(f, 1), p.F(f, 2) };
      std::sort(key.begin(), key.end());
      EXPECT_TRUE(key[0] != key[1] && key[1] != key[2]);
      EXPECT_TRUE(keys.insert(key).second) << "face " << f << " repeated";
    }
    EXPECT_NEAR(ProxyArea(p), MeshArea(m), 0.03 * MeshArea(m));
  }
  EXPECT_THROW(BuildCoarseProxy(topo, m.V, 7), Error);
}

// A thin slab, thinner than the cubes: the clusters of its top and bottom
// sides stay apart away from the rim (they are joined only through it).
TEST(CoarseProxy, ThinPlateSidesStayApart)
{
  Mesh m = CubeSurface(40, 1.0);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    m.V(v, 2) *= 0.01;
  }
  const TriMeshTopology topo(m.V, m.F);
  const CoarseProxy p = BuildCoarseProxy(topo, m.V, 400);
  ASSERT_GT(p.CellSize, 0.02); // the slab is thinner than a cube
  std::set<Index> top, bottom;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    const double rim = std::min({ m.V(v, 0), 1.0 - m.V(v, 0), m.V(v, 1), 1.0 - m.V(v, 1) });
    if (rim > 2.0 * p.CellSize)
    {
      (m.V(v, 2) > 0.005 ? top : bottom).insert(p.ProxyVertexOf[v]);
    }
  }
  ASSERT_FALSE(top.empty());
  for (Index q : top)
  {
    EXPECT_EQ(bottom.count(q), 0u) << "proxy vertex " << q << " holds both sides";
  }
  // Both sides keep their faces: had one collapsed onto the other, half of
  // the area would be gone (the rim's clusters, at their centroids, cut a
  // little off the corners: 90% is kept).
  EXPECT_GT(ProxyArea(p), 0.85 * MeshArea(m));
}

// The transfer reproduces a linear field up to the distance to the proxy
// and gives 0 to vertices in no face.
TEST(CoarseProxy, TransferOfALinearField)
{
  Mesh m = Icosphere(1.0, 5);
  // One unreferenced vertex.
  m.V.conservativeResize(m.V.rows() + 1, 3);
  m.V.row(m.V.rows() - 1) << 5.0, 5.0, 5.0;
  const TriMeshTopology topo(m.V, m.F);
  const CoarseProxy p = BuildCoarseProxy(topo, m.V, 1000);
  const Eigen::RowVector3d g(1.0, 2.0, -0.5);
  std::vector<double> values(static_cast<std::size_t>(p.V.rows()));
  for (Index q = 0; q < p.V.rows(); ++q)
  {
    values[q] = p.V.row(q).dot(g);
  }
  const std::vector<double> out = TransferToMesh(p, topo, m.V, values);
  ASSERT_EQ(out.size(), static_cast<std::size_t>(m.V.rows()));
  for (Index v = 0; v + 1 < m.V.rows(); ++v)
  {
    // On a unit sphere the proxy is within h^2 of the surface, and the
    // closest point can move along it by at most a cube's diagonal.
    EXPECT_NEAR(out[v], m.V.row(v).dot(g), std::sqrt(3.0) * p.CellSize * g.norm());
  }
  EXPECT_EQ(out.back(), 0.0);
  EXPECT_THROW(TransferToMesh(p, topo, m.V, std::vector<double>(3)), Error);
}

// On the sphere A is pi r / 2 everywhere; from a proxy of an eighth of the
// faces it stays within the 2% the full-resolution test allows.
TEST(CoarseProxy, SphereAverageFromProxy)
{
  const double r = 1.3;
  const Mesh m = Icosphere(r, 5);
  FeaturePointOptions o;
  o.ProxyFaces = 2500;
  const FeaturePointResult a = ComputeFeaturePoints(m.V, m.F, o);
  EXPECT_GT(a.ProxyFaces, 2000);
  EXPECT_LT(a.ProxyFaces, 3200);
  for (double x : a.AverageGeodesicDistance)
  {
    EXPECT_NEAR(x, kPi * r / 2, 0.02 * kPi * r / 2);
  }
}

// The arm shapes: A from a proxy of a quarter of the faces is within 2.5%
// of the largest A of A at full resolution (1.7-2.1% measured), and the
// paper's seeds are the same parts' seeds: as many on the body, one in each
// arm within a few edge lengths of the full-resolution one.
TEST(CoarseProxy, ArmShapesKeepTheirAverageAndSeeds)
{
  for (int k : { 3, 5, 7 })
  {
    SCOPED_TRACE("k = " + std::to_string(k));
    const ArmShape s = SphereWithArms(k, 5); // 20,480 faces
    const TriMeshTopology topo(s.M.V, s.M.F);
    FeaturePointOptions full;
    full.ProxyFaces = 0;
    FeaturePointOptions coarse;
    coarse.ProxyFaces = 5000;
    const FeaturePointResult a = ComputeFeaturePoints(s.M.V, s.M.F, full);
    const FeaturePointResult b = ComputeFeaturePoints(s.M.V, s.M.F, coarse);
    EXPECT_EQ(a.ProxyFaces, 0);
    EXPECT_GT(b.ProxyFaces, 4000);
    const double diff = RelativeMaxDifference(b.AverageGeodesicDistance, a.AverageGeodesicDistance);
    std::printf("k = %d: largest difference of A %.4f of its maximum\n", k, diff);
    EXPECT_LT(diff, 0.025);
    const double edge = topo.MeanEdgeLengths().mean();
    // The paper's seeds (the farthest-point samples added by default are
    // quadrature-like and move with any change of A).
    const SeedOptions paper = SeedOptions::PaperLiteral();
    const SeedResult sa = SelectSeeds(topo, s.M.V, a.AverageGeodesicDistance, a.FeaturePoint, paper);
    const SeedResult sb = SelectSeeds(topo, s.M.V, b.AverageGeodesicDistance, b.FeaturePoint, paper);
    std::multiset<int> regionsA, regionsB;
    for (Index t : sa.Seeds)
    {
      regionsA.insert(s.Region(t));
    }
    for (std::size_t i = 0; i < sb.Seeds.size(); ++i)
    {
      regionsB.insert(s.Region(sb.Seeds[i]));
      if (s.Region(sb.Seeds[i]) < 0)
      {
        continue; // on the round body A is nearly flat: the place is loose
      }
      double nearest = 1e300;
      for (Index t : sa.Seeds)
      {
        nearest = std::min(nearest, (s.M.V.row(sb.Seeds[i]) - s.M.V.row(t)).norm());
      }
      EXPECT_LE(nearest, 4.0 * edge) << "seed " << i;
    }
    auto list = [](const std::multiset<int>& r) {
      std::string t;
      for (int x : r)
      {
        t += std::to_string(x) + " ";
      }
      return t;
    };
    EXPECT_EQ(regionsA, regionsB) << "full resolution: " << list(regionsA) << "; proxy: " << list(regionsB);
    for (int i = 0; i < k; ++i)
    {
      EXPECT_EQ(regionsB.count(i), 1u) << "arm " << i;
    }
  }
}

// The pipeline on a mesh of 1.3 million faces (default options, so the
// proxy): every face labelled, each segment connected. (Not the count of
// parts: at this resolution the automatic cut merges arms into the body,
// with or without the proxy, as the merge score is a per-edge bend.)
TEST(CoarseProxy, MillionFacePipeline)
{
  const ArmShape s = SphereWithArms(4, 8); // 1,310,720 faces
  const PipelineResult r = RunPipeline(s.M.V, s.M.F);
  EXPECT_GT(r.FeaturePoints.ProxyFaces, 0);
  const TriMeshTopology topo(s.M.V, s.M.F);
  const SegmentationResult& seg = r.Segmentation;
  ASSERT_EQ(seg.FaceLabels.size(), static_cast<std::size_t>(s.M.F.rows()));
  for (Index l : seg.FaceLabels)
  {
    ASSERT_GE(l, 0);
    ASSERT_LT(l, seg.NumberOfSegments);
  }
  const std::vector<int> pieces = PiecesPerLabel(topo, seg.FaceLabels, seg.NumberOfSegments);
  EXPECT_EQ(pieces, std::vector<int>(pieces.size(), 1));
  EXPECT_GE(seg.NumberOfSegments, 2);
}

// The proxy is used above twice ProxyFaces faces, never with 0, and a
// ProxyFaces of 1 to 7 is refused.
TEST(CoarseProxy, WhenTheProxyIsUsed)
{
  FeaturePointOptions o;
  o.ProxyFaces = 1000;
  EXPECT_FALSE(UsesCoarseProxy(2000, o));
  EXPECT_TRUE(UsesCoarseProxy(2001, o));
  o.ProxyFaces = 0;
  EXPECT_FALSE(UsesCoarseProxy(1 << 29, o));
  o.ProxyFaces = 2000000000; // twice overflows an int
  EXPECT_FALSE(UsesCoarseProxy(1 << 29, o));
  EXPECT_EQ(FeaturePointOptions().ProxyFaces, 50000);
  const Mesh m = Icosphere(1.0, 2);
  o.ProxyFaces = 7;
  EXPECT_THROW(ComputeFeaturePoints(m.V, m.F, o), Error);
  o.ProxyFaces = -1;
  EXPECT_THROW(ComputeFeaturePoints(m.V, m.F, o), Error);
}
