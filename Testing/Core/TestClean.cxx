// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Clean.h"
#include "meshseg/Topology.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace meshseg;
using namespace meshseg::testing;


TEST(Clean, CleanMeshIsUnchanged)
{
  const Mesh m = Icosphere(1.0, 2);
  const CleanMeshResult r = CleanMesh(m.V, m.F);
  EXPECT_FALSE(r.Changed());
  EXPECT_TRUE(r.Summary().empty());
  EXPECT_EQ(r.V, m.V);
  EXPECT_EQ(r.F, m.F);
  for (Index i = 0; i < m.V.rows(); ++i)
  {
    EXPECT_EQ(r.PointToClean[i], i);
    EXPECT_EQ(r.CleanToPoint[i], i);
  }
  for (Index f = 0; f < m.F.rows(); ++f)
  {
    EXPECT_EQ(r.FaceToClean[f], f);
    EXPECT_EQ(r.CleanToFace[f], f);
  }
}

TEST(Clean, SoupIsWelded)
{
  const Mesh m = Icosphere(1.0, 2);
  const Mesh s = Soup(m);
  const CleanMeshResult r = CleanMesh(s.V, s.F);
  EXPECT_EQ(r.V.rows(), m.V.rows());
  EXPECT_EQ(r.F.rows(), m.F.rows());
  EXPECT_EQ(r.MergedPoints, s.V.rows() - m.V.rows());
  EXPECT_EQ(r.RemovedFaces(), 0);
  // Every soup point maps to a clean vertex at the same place, and every
  // clean vertex is the first soup point there.
  for (Index i = 0; i < s.V.rows(); ++i)
  {
    EXPECT_EQ(r.V.row(r.PointToClean[i]), s.V.row(i));
    EXPECT_LE(r.CleanToPoint[r.PointToClean[i]], i);
  }
  // The welded soup is one closed component, like the sphere.
  const TriMeshTopology t(r.V, r.F);
  EXPECT_EQ(t.NumComponents(), 1);
  EXPECT_EQ(t.NumBoundaryEdges(), 0);
  // Without merging it stays a soup of separate triangles.
  CleanOptions keep;
  keep.MergeDuplicatePoints = false;
  const CleanMeshResult k = CleanMesh(s.V, s.F, keep);
  EXPECT_FALSE(k.Changed());
  EXPECT_EQ(TriMeshTopology(k.V, k.F).NumComponents(), m.F.rows());
}

TEST(Clean, NegativeZeroIsZero)
{
  Points V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, -0.0, 0, -0.0;
  Triangles F(2, 3);
  F << 0, 1, 2, 3, 2, 1;
  const CleanMeshResult r = CleanMesh(V, F);
  EXPECT_EQ(r.MergedPoints, 1);
  EXPECT_EQ(r.PointToClean[3], 0);
}

TEST(Clean, DegenerateFacesRemovedAndMapped)
{
  Mesh m = PlanarGrid(4, 4); // 25 points, 32 triangles
  const Index nf = static_cast<Index>(m.F.rows());
  m.F.conservativeResize(nf + 4, 3);
  m.F.row(nf) << 0, 0, 1;                      // uses a vertex twice
  m.F.row(nf + 1) << 0, 1, 2;                  // collinear: zero area
  m.F.row(nf + 2) = m.F.row(3);                // repeats face 3
  m.F.row(nf + 3) << m.F(5, 2), m.F(5, 0), m.F(5, 1); // face 5, rotated
  const CleanMeshResult r = CleanMesh(m.V, m.F);
  EXPECT_EQ(r.RepeatedVertexFaces, 1);
  EXPECT_EQ(r.ZeroAreaFaces, 1);
  EXPECT_EQ(r.DuplicateFaces, 2);
  EXPECT_EQ(r.F.rows(), nf);
  EXPECT_EQ(r.Fates[nf], FaceFate::RepeatedVertex);
  EXPECT_EQ(r.Fates[nf + 1], FaceFate::ZeroArea);
  EXPECT_EQ(r.Fates[nf + 2], FaceFate::Duplicate);
  EXPECT_EQ(r.FaceToClean[nf + 2], 3); // takes the results of the face it repeats
  EXPECT_EQ(r.FaceToClean[nf + 3], 5);
  // The others take those of a face at one of their vertices.
  for (Index f : { nf, nf + 1 })
  {
    const Index c = r.FaceToClean[f];
    ASSERT_GE(c, 0);
    bool shares = false;
    for (int k = 0; k < 3; ++k)
    {
      for (int j = 0; j < 3; ++j)
      {
        shares = shares || r.F(c, k) == r.PointToClean[m.F(f, j)];
      }
    }
    EXPECT_TRUE(shares) << "face " << f;
  }
  EXPECT_NE(r.Summary().find("removed 4 degenerate faces"), std::string::npos) << r.Summary();
}

TEST(Clean, NeedlesAreKept)
{
  Points V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5, 1e-6, 0;
  Triangles F(1, 3);
  F << 0, 1, 2;
  EXPECT_FALSE(CleanMesh(V, F).Changed());
  V(2, 1) = 1e-14;
  EXPECT_EQ(CleanMesh(V, F).ZeroAreaFaces, 1);
}

TEST(Clean, KeepingDegenerateFaces)
{
  Mesh m = PlanarGrid(2, 2);
  const Index nf = static_cast<Index>(m.F.rows());
  m.F.conservativeResize(nf + 1, 3);
  m.F.row(nf) = m.F.row(0);
  CleanOptions keep;
  keep.RemoveDegenerateFaces = false;
  const CleanMeshResult r = CleanMesh(m.V, m.F, keep);
  EXPECT_EQ(r.F.rows(), nf + 1); // the repeat is kept
  m.F.row(nf) << 1, 1, 2;
  EXPECT_THROW(CleanMesh(m.V, m.F, keep), Error);
}

TEST(Clean, BadInputThrowsNamingTheCulprit)
{
  Mesh m = PlanarGrid(2, 2);
  Mesh nan = m;
  nan.V(4, 1) = std::numeric_limits<double>::quiet_NaN();
  try
  {
    CleanMesh(nan.V, nan.F);
    FAIL() << "NaN accepted";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("point 4"), std::string::npos) << e.what();
  }
  Mesh inf = m;
  inf.V(2, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(CleanMesh(inf.V, inf.F), Error);
  Mesh out = m;
  out.F(3, 1) = static_cast<Index>(m.V.rows());
  EXPECT_THROW(CleanMesh(out.V, out.F), Error);
  Mesh negative = m;
  negative.F(0, 0) = -1;
  EXPECT_THROW(CleanMesh(negative.V, negative.F), Error);
}

TEST(Clean, AllFacesDegenerate)
{
  Points V = Points::Zero(4, 3); // all vertices the same point
  Triangles F(2, 3);
  F << 0, 1, 2, 1, 2, 3;
  const CleanMeshResult r = CleanMesh(V, F);
  EXPECT_EQ(r.V.rows(), 1);
  EXPECT_EQ(r.F.rows(), 0);
  EXPECT_EQ(r.RepeatedVertexFaces, 2);
  EXPECT_EQ(r.FaceToClean[0], -1);
}

TEST(Clean, StrayDegenerateFacesTakeTheNearestFace)
{
  // A grid, and far to its right a sliver and a face using a point twice,
  // touching nothing kept: they take the face at the nearest grid vertex.
  Mesh m = PlanarGrid(3, 3); // x, y in [0, 1]
  const Index nv = static_cast<Index>(m.V.rows());
  const Index nf = static_cast<Index>(m.F.rows());
  m.V.conservativeResize(nv + 3, 3);
  m.V.row(nv) << 5.0, 0.0, 0.0;
  m.V.row(nv + 1) << 6.0, 0.0, 0.0;
  m.V.row(nv + 2) << 7.0, 0.0, 0.0;
  m.F.conservativeResize(nf + 2, 3);
  m.F.row(nf) << nv, nv + 1, nv + 2;     // collinear
  m.F.row(nf + 1) << nv + 1, nv + 1, nv; // a point twice
  const CleanMeshResult r = CleanMesh(m.V, m.F);
  ASSERT_EQ(r.RemovedFaces(), 2);
  // The grid vertex nearest to (5, 0, 0) and (6, 0, 0) is (1, 0, 0).
  Index corner = -1;
  for (Index c = 0; c < r.V.rows(); ++c)
  {
    if (r.V(c, 0) == 1.0 && r.V(c, 1) == 0.0)
    {
      corner = c;
    }
  }
  ASSERT_GE(corner, 0);
  for (Index f : { nf, nf + 1 })
  {
    const Index c = r.FaceToClean[f];
    ASSERT_GE(c, 0) << "face " << f;
    EXPECT_TRUE(r.F(c, 0) == corner || r.F(c, 1) == corner || r.F(c, 2) == corner) << "face " << f;
  }
}
