// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg::RunPipeline (Pipeline.h): the whole method on shapes with
// known parts, consistency with the individual stages, input validation,
// progress and abort, and a smoke test on a PSB mesh when the shared data is
// there.
//
// The shapes are unions of signed distance functions meshed by marching
// tetrahedra (the same construction as in TestSegmentation.cxx, kept short
// here); ground truth = the primitive of smallest distance at a face centroid.
#include "meshseg/Clean.h"
#include "meshseg/Pipeline.h"
#include "meshseg/SegmentationMetrics.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <limits>
#include <unordered_map>
#include <vector>

using namespace meshseg;
using meshseg::testing::CapsuleSdf;
using meshseg::testing::MarchingTetrahedra;
using meshseg::testing::Mesh;
using meshseg::testing::RandError;
using meshseg::testing::Sdf;

namespace
{

struct Shape
{
  std::vector<Sdf> Parts;
  Mesh M;
  std::vector<int> Truth;
};

Shape Build(std::vector<Sdf> parts, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double h)
{
  Shape s;
  s.Parts = std::move(parts);
  auto eval = [&s](const Eigen::Vector3d& p) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& f : s.Parts)
    {
      d = std::min(d, f(p));
    }
    return d;
  };
  s.M = MarchingTetrahedra(eval, lo, hi, h);
  s.Truth.resize(static_cast<size_t>(s.M.F.rows()));
  for (Eigen::Index f = 0; f < s.M.F.rows(); ++f)
  {
    const Eigen::Vector3d c =
      (s.M.V.row(s.M.F(f, 0)) + s.M.V.row(s.M.F(f, 1)) + s.M.V.row(s.M.F(f, 2))).transpose() / 3.0;
    int best = 0;
    for (size_t i = 1; i < s.Parts.size(); ++i)
    {
      best = s.Parts[i](c) < s.Parts[best](c) ? static_cast<int>(i) : best;
    }
    s.Truth[f] = best;
  }
  return s;
}

/// A sphere body (radius 1) with four capsule arms (radius 0.3) in the xy
/// plane: five parts, the arms ending in obvious extremities.
Shape Starfish()
{
  std::vector<Sdf> parts;
  parts.push_back([](const Eigen::Vector3d& p) { return p.norm() - 1.0; });
  for (const Eigen::Vector3d& dir : { Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0),
         Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, -1, 0) })
  {
    parts.push_back(
      [dir](const Eigen::Vector3d& p) { return CapsuleSdf(p, 0.9 * dir, 2.2 * dir, 0.3); });
  }
  return Build(parts, Eigen::Vector3d(-2.7, -2.7, -1.2), Eigen::Vector3d(2.7, 2.7, 1.2), 0.06);
}

/// Two spheres (radius 0.8) joined by a bar (capsule radius 0.3), meshed
/// with grid cell h.
Shape Dumbbell(double h = 0.05, double leftRadius = 0.8)
{
  std::vector<Sdf> parts;
  parts.push_back([leftRadius](const Eigen::Vector3d& p) { return (p - Eigen::Vector3d(-1.5, 0, 0)).norm() - leftRadius; });
  parts.push_back([](const Eigen::Vector3d& p) { return (p - Eigen::Vector3d(1.5, 0, 0)).norm() - 0.8; });
  parts.push_back([](const Eigen::Vector3d& p) {
    return CapsuleSdf(p, Eigen::Vector3d(-1.0, 0, 0), Eigen::Vector3d(1.0, 0, 0), 0.3);
  });
  return Build(parts, Eigen::Vector3d(-2.5, -1.0, -1.0), Eigen::Vector3d(2.5, 1.0, 1.0), h);
}

void ExpectContiguous(const PipelineResult& r, Index nv, Index nf)
{
  const SegmentationResult& s = r.Segmentation;
  ASSERT_EQ(static_cast<Index>(s.VertexLabels.size()), nv);
  ASSERT_EQ(static_cast<Index>(s.FaceLabels.size()), nf);
  std::vector<char> used(static_cast<size_t>(s.NumberOfSegments), 0);
  for (Index l : s.FaceLabels)
  {
    ASSERT_GE(l, 0);
    ASSERT_LT(l, s.NumberOfSegments);
    used[l] = 1;
  }
  for (Index l = 0; l < s.NumberOfSegments; ++l)
  {
    EXPECT_TRUE(used[l]);
  }
}

} // namespace

TEST(Pipeline, StarfishMatchesParts)
{
  const Shape s = Starfish();
  const PipelineResult r = RunPipeline(s.M.V, s.M.F);
  ExpectContiguous(r, static_cast<Index>(s.M.V.rows()), static_cast<Index>(s.M.F.rows()));
  EXPECT_EQ(r.Segmentation.NumberOfSegments, 5);
  EXPECT_LT(RandError(s.M, r.Segmentation.FaceLabels, s.Truth), 0.05);
  // Stage outputs are consistent with each other.
  EXPECT_EQ(r.Curvature.Mean.size(), static_cast<size_t>(s.M.V.rows()));
  EXPECT_EQ(r.FeaturePoints.AverageGeodesicDistance.size(), static_cast<size_t>(s.M.V.rows()));
  EXPECT_FALSE(r.Seeds.Seeds.empty());
  for (Index seed : r.Segmentation.SegmentSeed)
  {
    if (seed >= 0)
    {
      EXPECT_NE(std::find(r.Seeds.Seeds.begin(), r.Seeds.Seeds.end(), seed), r.Seeds.Seeds.end());
    }
  }
  // Timings.
  for (double t : { r.SecondsTopology, r.SecondsCurvature, r.SecondsFeaturePoints, r.SecondsSeeds,
         r.SecondsSegmentation })
  {
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, r.SecondsTotal + 1e-9);
  }
  EXPECT_NEAR(r.SecondsTopology + r.SecondsCurvature + r.SecondsFeaturePoints + r.SecondsSeeds +
      r.SecondsSegmentation,
    r.SecondsTotal, 1e-3 + 0.01 * r.SecondsTotal);
}

// The mesher leaves vertices 1e-9 apart at the tips of the balls, with
// exactly equal A: read strictly, eq. (2) gave no candidate there and no seed
// on the balls (one segment). Plateaus of equal A count as one maximum
// (FeaturePoints.h), and both tips become candidates.
TEST(Pipeline, DumbbellMatchesParts)
{
  const Shape s = Dumbbell();
  const PipelineResult r = RunPipeline(s.M.V, s.M.F);
  ExpectContiguous(r, static_cast<Index>(s.M.V.rows()), static_cast<Index>(s.M.F.rows()));
  for (double tip : { -2.3, 2.3 })
  {
    bool found = false;
    for (Index v = 0; v < s.M.V.rows(); ++v)
    {
      found = found || (r.FeaturePoints.FeaturePoint[v] && std::abs(s.M.V(v, 0) - tip) < 0.05);
    }
    EXPECT_TRUE(found) << "no candidate at the tip x = " << tip;
  }
  EXPECT_EQ(r.Segmentation.NumberOfSegments, 3);
  EXPECT_LT(RandError(s.M, r.Segmentation.FaceLabels, s.Truth), 0.05)
    << r.Segmentation.NumberOfSegments << " segments";
}

TEST(Pipeline, SameAsTheStagesRunOneByOne)
{
  const Shape s = Dumbbell(0.1);
  PipelineOptions o;
  const PipelineResult r = RunPipeline(s.M.V, s.M.F, o);
  GeodesicSolver solver(s.M.V, s.M.F, o.FeaturePoints.Method);
  const TriMeshTopology& topo = solver.Topology();
  const CurvatureResult c = ComputeCurvatures(topo, s.M.V, o.Curvature);
  const FeaturePointResult fp = ComputeFeaturePoints(solver, s.M.V, o.FeaturePoints);
  const SeedResult sr = SelectSeeds(topo, s.M.V, fp.AverageGeodesicDistance, fp.FeaturePoint, o.Seeds);
  const SegmentationResult seg = SegmentMesh(topo, s.M.V, c, sr.Seeds, o.Segmentation);
  EXPECT_EQ(r.Seeds.Seeds, sr.Seeds);
  EXPECT_EQ(r.Segmentation.FaceLabels, seg.FaceLabels);
  EXPECT_EQ(r.Segmentation.VertexLabels, seg.VertexLabels);
}

TEST(Pipeline, Deterministic)
{
  const Shape s = Dumbbell(0.1);
  const PipelineResult a = RunPipeline(s.M.V, s.M.F);
  const PipelineResult b = RunPipeline(s.M.V, s.M.F);
  EXPECT_EQ(a.Seeds.Seeds, b.Seeds.Seeds);
  EXPECT_EQ(a.Segmentation.FaceLabels, b.Segmentation.FaceLabels);
  EXPECT_EQ(a.Segmentation.Cost, b.Segmentation.Cost);
}

// Threads (concurrent factorisations, blocks of heat solves) change nothing.
TEST(Pipeline, SameForAnyThreadCount)
{
  const Shape s = Dumbbell(0.1);
  PipelineOptions one;
  one.FeaturePoints.NumberOfThreads = 1;
  PipelineOptions three;
  three.FeaturePoints.NumberOfThreads = 3;
  const PipelineResult a = RunPipeline(s.M.V, s.M.F, one);
  const PipelineResult b = RunPipeline(s.M.V, s.M.F, three);
  const PipelineResult c = RunPipeline(s.M.V, s.M.F); // automatic
  EXPECT_EQ(a.FeaturePoints.AverageGeodesicDistance, b.FeaturePoints.AverageGeodesicDistance);
  EXPECT_EQ(a.FeaturePoints.AverageGeodesicDistance, c.FeaturePoints.AverageGeodesicDistance);
  EXPECT_EQ(a.Seeds.Seeds, b.Seeds.Seeds);
  EXPECT_EQ(a.Segmentation.FaceLabels, b.Segmentation.FaceLabels);
  EXPECT_EQ(a.Segmentation.FaceLabels, c.Segmentation.FaceLabels);
}

TEST(Pipeline, SeveralComponents)
{
  const Mesh m = meshseg::testing::Concatenate(
    meshseg::testing::Capsule(0.5, 2.0), meshseg::testing::TwoDisjointSpheres(3));
  const PipelineResult r = RunPipeline(m.V, m.F);
  ExpectContiguous(r, static_cast<Index>(m.V.rows()), static_cast<Index>(m.F.rows()));
  // No segment spans two components.
  const TriMeshTopology topo(m.V, m.F);
  ASSERT_EQ(topo.NumComponents(), 3);
  std::vector<Index> compOfLabel(static_cast<size_t>(r.Segmentation.NumberOfSegments), -1);
  for (Index f = 0; f < topo.NumFaces(); ++f)
  {
    Index& c = compOfLabel[r.Segmentation.FaceLabels[f]];
    if (c < 0)
    {
      c = topo.FaceComponents()[f];
    }
    EXPECT_EQ(c, topo.FaceComponents()[f]);
  }
  EXPECT_GE(r.Segmentation.NumberOfSegments, 3);
}

TEST(Pipeline, InvalidInputThrows)
{
  Mesh m = meshseg::testing::Icosphere(1.0, 2);
  Triangles bad = m.F;
  bad(3, 1) = static_cast<Index>(m.V.rows());
  EXPECT_THROW(RunPipeline(m.V, bad), Error);
  Points nanV = m.V;
  nanV(2, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(RunPipeline(nanV, m.F), Error);
  PipelineOptions o;
  o.Segmentation.CurvatureWeight = -1.0;
  EXPECT_THROW(RunPipeline(m.V, m.F, o), Error);
  o = PipelineOptions();
  o.Curvature.NumberOfRings = 0;
  EXPECT_THROW(RunPipeline(m.V, m.F, o), Error);
  o = PipelineOptions();
  o.Seeds.MaximumNumberOfSeeds = 0;
  EXPECT_THROW(RunPipeline(m.V, m.F, o), Error);
}

TEST(Pipeline, ProgressAndAbort)
{
  const Shape s = Dumbbell(0.1);
  std::vector<double> seen;
  RunPipeline(s.M.V, s.M.F, {}, [&](double f) {
    seen.push_back(f);
    return true;
  });
  ASSERT_GE(seen.size(), 5u);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  for (size_t i = 1; i < seen.size(); ++i)
  {
    EXPECT_GE(seen[i], seen[i - 1] - 1e-12);
  }
  // Abort in every stage: stop at the first call past each threshold.
  for (double stop : { 0.0, 0.1, 0.5, 0.78, 0.9 })
  {
    EXPECT_THROW(RunPipeline(s.M.V, s.M.F, {}, [stop](double f) { return f < stop; }),
      Aborted)
      << stop;
  }
}

TEST(Pipeline, PSBMeshSmoke)
{
  const std::string path = meshseg::testing::SharedDataDir() + "/data/psb/off/341.off";
  Mesh m;
  if (!meshseg::testing::LoadOFF(path, m))
  {
    GTEST_SKIP() << "PSB data not found at " << path << " (set MESHSEG_SHARED_DIR)";
  }
  const PipelineResult r = RunPipeline(m.V, m.F);
  ExpectContiguous(r, static_cast<Index>(m.V.rows()), static_cast<Index>(m.F.rows()));
  EXPECT_GE(r.Segmentation.NumberOfSegments, 2);
}

TEST(Pipeline, SoupSegmentsLikeTheWeldedMesh)
{
  // Cleaned first (as the filters do by default), a triangle soup becomes
  // the mesh it was made from, with its vertices numbered in another order.
  // Not a symmetric dumbbell: there, seeds tie by symmetry, and which of two
  // mirror-image vertices wins a tie depends on the numbering.
  const Shape s = Dumbbell(0.1, 0.75);
  const Mesh soup = Soup(s.M);
  const CleanMeshResult clean = CleanMesh(soup.V, soup.F);
  ASSERT_EQ(clean.V.rows(), s.M.V.rows());
  ASSERT_EQ(clean.F.rows(), s.M.F.rows());
  std::vector<Index> original(static_cast<std::size_t>(clean.V.rows())); // clean -> mesh vertex
  for (Index c = 0; c < clean.V.rows(); ++c)
  {
    const Index p = clean.CleanToPoint[static_cast<std::size_t>(c)];
    original[static_cast<std::size_t>(c)] = s.M.F(p / 3, p % 3);
    ASSERT_EQ(clean.V.row(c), s.M.V.row(original[static_cast<std::size_t>(c)]));
  }
  for (Index f = 0; f < clean.F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_EQ(original[static_cast<std::size_t>(clean.F(f, k))], s.M.F(f, k));
    }
  }
  // So the segmentations agree up to what a renumbering changes (sums in
  // another order, ties broken by other ids): a few faces on boundaries.
  const PipelineResult a = RunPipeline(s.M.V, s.M.F);
  const PipelineResult b = RunPipeline(clean.V, clean.F);
  EXPECT_GT(a.Segmentation.NumberOfSegments, 1);
  EXPECT_EQ(a.Segmentation.NumberOfSegments, b.Segmentation.NumberOfSegments);
  const double difference = RandError(s.M, a.Segmentation.FaceLabels,
    std::vector<int>(b.Segmentation.FaceLabels.begin(), b.Segmentation.FaceLabels.end()));
  std::cout << "soup vs mesh: 1 - RI " << difference << "\n";
  EXPECT_LT(difference, 0.01);
}

TEST(Pipeline, GivenSeedsSkipTheSelection)
{
  const Shape s = Starfish();
  PipelineOptions o;
  const PipelineResult automatic = RunPipeline(s.M.V, s.M.F, o);
  // The automatic seeds given back, repeated and in the same order: the same
  // segmentation, without feature points, every seed with the role User.
  o.UserSeeds = automatic.Seeds.Seeds;
  o.UserSeeds.push_back(o.UserSeeds.front());
  const PipelineResult given = RunPipeline(s.M.V, s.M.F, o);
  EXPECT_EQ(given.Seeds.Seeds, automatic.Seeds.Seeds);
  EXPECT_EQ(given.Seeds.Roles, std::vector<SeedRole>(automatic.Seeds.Seeds.size(), SeedRole::User));
  EXPECT_TRUE(given.FeaturePoints.AverageGeodesicDistance.empty());
  EXPECT_EQ(given.SecondsFeaturePoints, 0.0);
  EXPECT_EQ(given.Segmentation.FaceLabels, automatic.Segmentation.FaceLabels);
  EXPECT_EQ(given.Segmentation.VertexLabels, automatic.Segmentation.VertexLabels);

  o.UserSeeds = { static_cast<Index>(s.M.V.rows()) };
  EXPECT_THROW(RunPipeline(s.M.V, s.M.F, o), Error);
  o.UserSeeds = { -1 };
  EXPECT_THROW(RunPipeline(s.M.V, s.M.F, o), Error);
}

// On a mesh of many chunks for every shared-out pass (vertices in random
// order, so that chunks cut through the surface anywhere), the topology,
// the curvatures and the segmentation are the same, bit for bit, on one
// thread and on three.
TEST(Pipeline, SameForAnyThreadCountOnAFineMesh)
{
  const Shape s = Dumbbell(0.1);
  std::vector<Index> newId;
  const Mesh fine = meshseg::testing::Renumber(
    meshseg::testing::SubdivideMidpoint(meshseg::testing::SubdivideMidpoint(s.M)), newId, 11);
  ASSERT_GT(fine.V.rows(), 65536) << "too coarse for two chunks of the topology's vertex passes";

  const TriMeshTopology t1(fine.V, fine.F, {}, 1), t3(fine.V, fine.F, {}, 3);
  ASSERT_EQ(t1.NumEdges(), t3.NumEdges());
  for (Index e = 0; e < t1.NumEdges(); ++e)
  {
    ASSERT_EQ(t1.EdgeVertices(e), t3.EdgeVertices(e));
    ASSERT_TRUE(std::equal(t1.EdgeFaces(e).begin(), t1.EdgeFaces(e).end(), t3.EdgeFaces(e).begin(),
      t3.EdgeFaces(e).end()));
    ASSERT_EQ(t1.EdgeLength(e), t3.EdgeLength(e));
  }
  EXPECT_EQ(t1.NumBoundaryEdges(), t3.NumBoundaryEdges());
  EXPECT_EQ(t1.NumNonManifoldEdges(), t3.NumNonManifoldEdges());
  EXPECT_TRUE(t1.VertexNormals() == t3.VertexNormals());
  EXPECT_TRUE(t1.FaceNormals() == t3.FaceNormals());
  EXPECT_TRUE(t1.VertexAreas() == t3.VertexAreas());

  PipelineOptions one, three;
  for (PipelineOptions* o : { &one, &three })
  {
    const int n = o == &one ? 1 : 3;
    o->NumberOfThreads = n;
    o->Curvature.NumberOfThreads = n;
    o->FeaturePoints.NumberOfThreads = n;
    o->Segmentation.NumberOfThreads = n;
  }
  const PipelineResult a = RunPipeline(fine.V, fine.F, one);
  const PipelineResult b = RunPipeline(fine.V, fine.F, three);
  EXPECT_EQ(a.Curvature.MinCurvature, b.Curvature.MinCurvature);
  EXPECT_EQ(a.Curvature.MaxCurvature, b.Curvature.MaxCurvature);
  EXPECT_TRUE(a.Curvature.MaxDirection == b.Curvature.MaxDirection);
  EXPECT_EQ(a.Curvature.NumWidened, b.Curvature.NumWidened);
  EXPECT_EQ(a.Seeds.Seeds, b.Seeds.Seeds);
  ASSERT_EQ(a.Segmentation.Merges.size(), b.Segmentation.Merges.size());
  for (std::size_t i = 0; i < a.Segmentation.Merges.size(); ++i)
  {
    EXPECT_EQ(a.Segmentation.Merges[i].Into, b.Segmentation.Merges[i].Into);
    EXPECT_EQ(a.Segmentation.Merges[i].From, b.Segmentation.Merges[i].From);
    EXPECT_EQ(a.Segmentation.Merges[i].Score, b.Segmentation.Merges[i].Score);
  }
  EXPECT_EQ(a.Segmentation.FaceLabels, b.Segmentation.FaceLabels);
  EXPECT_GE(a.Segmentation.NumberOfSegments, 2);
}
