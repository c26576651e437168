// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg::Segmenter (Segmenter.h): a re-cut gives the labels a run
// with that count gives, on a shape with parts and on a noisy one (where the
// stages measure a smoothed copy); the held mesh; errors without a result.
#include "meshseg/Pipeline.h"
#include "meshseg/Segmenter.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <random>

using namespace meshseg;
using meshseg::testing::Mesh;

namespace
{

/// The labels of a fresh run at `count` segments against those of a re-cut
/// of `segmenter` at that count.
void ExpectRecutEqualsRun(Segmenter& segmenter, const Mesh& m, PipelineOptions options, int count)
{
  options.Segmentation.NumberOfSegments = count;
  const PipelineResult fresh = RunPipeline(m.V, m.F, options);
  segmenter.Recut(options.Segmentation);
  const SegmentationResult& recut = segmenter.Result().Segmentation;
  EXPECT_EQ(recut.FaceLabels, fresh.Segmentation.FaceLabels) << "count " << count;
  EXPECT_EQ(recut.VertexLabels, fresh.Segmentation.VertexLabels) << "count " << count;
  EXPECT_EQ(recut.NumberOfSegments, fresh.Segmentation.NumberOfSegments) << "count " << count;
  EXPECT_EQ(recut.SegmentSeed, fresh.Segmentation.SegmentSeed) << "count " << count;
}

} // namespace

TEST(Segmenter, RecutGivesTheLabelsOfARun)
{
  const Mesh m = meshseg::testing::SphereWithArms(5, 3).M;
  Segmenter segmenter;
  segmenter.Run(m.V, m.F, {});
  ASSERT_TRUE(segmenter.HasResult());
  const Index automatic = segmenter.Result().Segmentation.NumberOfSegments;
  EXPECT_GE(automatic, 2);
  // Counts in both directions, then back to the automatic one.
  for (int count : { 2, 4, 6, 3, 0 })
  {
    ExpectRecutEqualsRun(segmenter, m, {}, count);
  }
  EXPECT_EQ(segmenter.Result().Segmentation.NumberOfSegments, automatic);
  // Another refinement is a re-cut too.
  PipelineOptions unrefined;
  unrefined.Segmentation.BoundaryRefinementRings = 0;
  ExpectRecutEqualsRun(segmenter, m, unrefined, 4);
}

TEST(Segmenter, RecutOfASmoothedMeshMeasuresTheSmoothing)
{
  Mesh m = meshseg::testing::SphereWithArms(4, 3).M;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    for (int c = 0; c < 3; ++c)
    {
      m.V(v, c) += noise(rng);
    }
  }
  PipelineOptions options;
  options.SmoothingIterations = 20;
  Segmenter segmenter;
  segmenter.Run(m.V, m.F, options);
  ASSERT_EQ(segmenter.Result().SmoothingIterations, 20);
  EXPECT_EQ(segmenter.MeasuredPoints(), segmenter.Result().SmoothedPoints);
  EXPECT_EQ(segmenter.InputPoints(), m.V);
  EXPECT_NE(segmenter.MeasuredPoints(), m.V);
  for (int count : { 3, 5 })
  {
    ExpectRecutEqualsRun(segmenter, m, options, count);
  }
}

TEST(Segmenter, HoldsTheMeshOfItsLastRun)
{
  const Mesh a = meshseg::testing::Capsule(0.5, 2.0);
  const Mesh b = meshseg::testing::SphereWithArms(3, 3).M;
  Segmenter segmenter;
  segmenter.Run(a.V, a.F, {});
  segmenter.Run(b.V, b.F, {});
  EXPECT_EQ(segmenter.Faces(), b.F);
  EXPECT_EQ(segmenter.InputPoints(), b.V);
  EXPECT_EQ(segmenter.Result().Segmentation.FaceLabels, RunPipeline(b.V, b.F).Segmentation.FaceLabels);
}

TEST(Segmenter, NoResultNoCut)
{
  Segmenter segmenter;
  EXPECT_FALSE(segmenter.HasResult());
  EXPECT_THROW(segmenter.Recut({}), Error);
  EXPECT_THROW(segmenter.Result(), Error);
  // A failed run leaves no result, even after a good one.
  const Mesh m = meshseg::testing::Capsule(0.5, 2.0);
  segmenter.Run(m.V, m.F, {});
  ASSERT_TRUE(segmenter.HasResult());
  PipelineOptions bad;
  bad.Segmentation.MinimumSegmentAreaFraction = 2.0;
  EXPECT_THROW(segmenter.Run(m.V, m.F, bad), Error);
  EXPECT_FALSE(segmenter.HasResult());
  EXPECT_THROW(segmenter.Recut({}), Error);
  // A cut with bad options is refused and leaves the result as it was.
  segmenter.Run(m.V, m.F, {});
  const std::vector<Index> before = segmenter.Result().Segmentation.FaceLabels;
  SegmentationOptions negative;
  negative.NumberOfSegments = -1;
  EXPECT_THROW(segmenter.Recut(negative), Error);
  EXPECT_EQ(segmenter.Result().Segmentation.FaceLabels, before);
}

TEST(Segmenter, TakeResultLeavesNone)
{
  const Mesh m = meshseg::testing::Capsule(0.5, 2.0);
  Segmenter segmenter;
  segmenter.Run(m.V, m.F, {});
  const PipelineResult taken = segmenter.TakeResult();
  EXPECT_FALSE(segmenter.HasResult());
  EXPECT_EQ(taken.Segmentation.FaceLabels, RunPipeline(m.V, m.F).Segmentation.FaceLabels);
}

// A shared mesh is held as it is, not copied, and gives the results of a
// Run on a copy, re-cuts included.
TEST(Segmenter, SharesAGivenMesh)
{
  const Mesh m = meshseg::testing::Capsule(0.5, 2.0);
  const auto V = std::make_shared<const Points>(m.V);
  const auto F = std::make_shared<const Triangles>(m.F);
  Segmenter shared, copied;
  shared.Run(V, F, PipelineOptions());
  copied.Run(m.V, m.F, PipelineOptions());
  EXPECT_EQ(&shared.InputPoints(), V.get());
  EXPECT_EQ(&shared.Faces(), F.get());
  EXPECT_EQ(shared.Result().Segmentation.FaceLabels, copied.Result().Segmentation.FaceLabels);
  SegmentationOptions two;
  two.NumberOfSegments = 2;
  shared.Recut(two);
  copied.Recut(two);
  EXPECT_EQ(shared.Result().Segmentation.FaceLabels, copied.Result().Segmentation.FaceLabels);
  EXPECT_THROW(shared.Run(nullptr, F, PipelineOptions()), Error);
  EXPECT_FALSE(shared.HasResult());
}
