// SPDX-License-Identifier: BSD-3-Clause
// Shapes whose parts are known by construction, segmented with the defaults
// and scored with 1 - Rand index against those parts: the toy animal and
// the cup of Data/ (built by Data/make_meshes.py as unions of simple solids;
// a face belongs to the solid whose surface is nearest to its centre, as
// Examples/Python/evaluate_against_truth.py labels them), and synthetic
// shapes of the test-support library (meshseg/testing/Shapes.h). Automatically and with the right segment count.
#include "meshseg/Pipeline.h"
#include "meshseg/SegmentationMetrics.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <vector>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{

struct Scores
{
  Index AutomaticSegments = 0;
  double Automatic = 1.0;
  bool AutomaticDistinct = false;
  double WithCount = 1.0;
  bool WithCountDistinct = false;
};

/// The default segmentation of `m`, automatic and at `parts` segments, against `truth`.
Scores Segment(const Mesh& m, const std::vector<int>& truth, int parts, const std::string& what)
{
  Scores s;
  PipelineResult r = RunPipeline(m.V, m.F);
  s.AutomaticSegments = r.Segmentation.NumberOfSegments;
  s.Automatic = RandError(m, r.Segmentation.FaceLabels, truth);
  s.AutomaticDistinct = PartsInDistinctSegments(r.Segmentation.FaceLabels, truth);
  SegmentationOptions withCount;
  withCount.NumberOfSegments = parts;
  RecutSegmentation(TriMeshTopology(m.V, m.F), m.V, r.Segmentation, r.Seeds.Seeds, withCount);
  EXPECT_EQ(r.Segmentation.NumberOfSegments, parts) << what;
  s.WithCount = RandError(m, r.Segmentation.FaceLabels, truth);
  s.WithCountDistinct = PartsInDistinctSegments(r.Segmentation.FaceLabels, truth);
  std::cout << what << ": automatic " << s.AutomaticSegments << " segments, 1 - RI " << s.Automatic << "; "
            << parts << " segments: 1 - RI " << s.WithCount << "\n";
  return s;
}

std::vector<int> SphereWithArmsTruth(const ArmShape& a)
{
  std::vector<int> truth;
  for (Eigen::Index f = 0; f < a.M.F.rows(); ++f)
  {
    // The region most of the face's vertices are in.
    const int r0 = a.Region(a.M.F(f, 0)), r1 = a.Region(a.M.F(f, 1)), r2 = a.Region(a.M.F(f, 2));
    truth.push_back(1 + (r1 == r2 ? r1 : r0));
  }
  return truth;
}

} // namespace

// The toy animal in its seven parts (head with neck, body, tail, four
// legs), automatically and asked for 7.
TEST(KnownParts, ToyAnimalSevenParts)
{
  Mesh m;
  ASSERT_TRUE(LoadOFF(RepositoryDataFile("animal.off"), m));
  const Scores s = Segment(m, TruthLabels(m, AnimalParts), 7, "toy animal");
  EXPECT_EQ(s.AutomaticSegments, 7);
  EXPECT_TRUE(s.AutomaticDistinct);
  EXPECT_TRUE(s.WithCountDistinct);
  EXPECT_LE(s.Automatic, 0.05);
  EXPECT_LE(s.WithCount, 0.05);
}

/// `m` without the faces whose centres are within `radius` of `centres`.
Mesh WithHoles(const Mesh& m, const std::vector<Eigen::Vector3d>& centres, double radius)
{
  std::vector<Eigen::Vector3d> points;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    points.push_back(m.V.row(v).transpose());
  }
  std::vector<Eigen::Vector3i> faces;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const Eigen::Vector3d c = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3.0;
    if (std::none_of(centres.begin(), centres.end(), [&](const Eigen::Vector3d& h) { return (c - h).norm() < radius; }))
    {
      faces.push_back(m.F.row(f).transpose());
    }
  }
  return MakeMesh(points, faces);
}

// A scan has holes, and its file may store it inside out (as Data/animal.off
// is): the open surface is turned outward, and the parts are found.
TEST(KnownParts, ToyAnimalWithHolesSevenParts)
{
  Mesh animal;
  ASSERT_TRUE(LoadOFF(RepositoryDataFile("animal.off"), animal));
  const Mesh m = WithHoles(animal, { { 0.0, 0.0, 0.6 }, { -0.5, 0.7, 0.0 }, { 0.5, 0.0, -0.6 } }, 0.15);
  ASSERT_LT(m.F.rows(), animal.F.rows());
  const Scores s = Segment(m, TruthLabels(m, AnimalParts), 7, "toy animal with three holes");
  EXPECT_EQ(s.AutomaticSegments, 7);
  EXPECT_TRUE(s.AutomaticDistinct);
  EXPECT_LE(s.Automatic, 0.05);
  EXPECT_LE(s.WithCount, 0.05);
}

/// The toy animal as a character made of many pieces: two eyes beside its
/// head and 28 buttons in two rows along its back, 30 small spheres that
/// touch nothing. Truth: the animal's seven parts, then one per sphere.
Mesh ManyPieceCharacter(const Mesh& animal, std::vector<int>& truth)
{
  Mesh m = animal;
  truth = TruthLabels(animal, AnimalParts);
  int label = 7;
  const auto add = [&](const Eigen::Vector3d& centre, double radius) {
    const Mesh piece = Icosphere(radius, 2, centre);
    m = Concatenate(m, piece);
    truth.insert(truth.end(), static_cast<std::size_t>(piece.F.rows()), label++);
  };
  for (double y : { -0.2, 0.2 })
  {
    add({ 2.27, y, 0.7 }, 0.05); // eyes, in front of the head (x <= 2.2)
  }
  for (double y : { -0.25, 0.25 })
  {
    for (int i = 0; i < 14; ++i)
    {
      // Over the body ellipsoid (1.4, 0.7, 0.6), 0.1 above its surface.
      const double x = -0.9 + 1.8 * i / 13.0;
      const double z = 0.6 * std::sqrt(1.0 - x * x / (1.4 * 1.4) - y * y / (0.7 * 0.7)) + 0.1;
      add({ x, y, z }, 0.04);
    }
  }
  return m;
}

// A character made of many pieces: the small ones do not take the body's
// seeds (each is one segment), and the body keeps its seven parts.
TEST(KnownParts, ManyPieceCharacterKeepsItsBodyParts)
{
  Mesh animal;
  ASSERT_TRUE(LoadOFF(RepositoryDataFile("animal.off"), animal));
  std::vector<int> truth;
  const Mesh m = ManyPieceCharacter(animal, truth);
  const Scores s = Segment(m, truth, 37, "toy animal with 30 small pieces");
  EXPECT_EQ(s.AutomaticSegments, 37);
  EXPECT_TRUE(s.AutomaticDistinct);
  EXPECT_TRUE(s.WithCountDistinct);
  EXPECT_LE(s.Automatic, 0.05);
  EXPECT_LE(s.WithCount, 0.05);
  // The body alone, against its seven parts.
  const PipelineResult r = RunPipeline(m.V, m.F);
  const std::vector<Index> body(r.Segmentation.FaceLabels.begin(), r.Segmentation.FaceLabels.begin() + animal.F.rows());
  const std::vector<int> bodyTruth(truth.begin(), truth.begin() + animal.F.rows());
  const double bodyError = RandError(animal, body, bodyTruth);
  std::cout << "its body: 1 - RI " << bodyError << "\n";
  EXPECT_LE(bodyError, 0.05);
  EXPECT_TRUE(PartsInDistinctSegments(body, bodyTruth));
  // Each small piece one seed: the seeds of the body are those of the
  // animal alone.
  const PipelineResult alone = RunPipeline(animal.V, animal.F);
  Index bodySeeds = 0;
  for (Index v : r.Seeds.Seeds)
  {
    bodySeeds += v < animal.V.rows() ? 1 : 0;
  }
  EXPECT_EQ(bodySeeds, static_cast<Index>(alone.Seeds.Seeds.size()));
  EXPECT_EQ(r.Seeds.Seeds.size(), alone.Seeds.Seeds.size() + 30);
}

// A sphere with k arms comes out in its k + 1 parts without being told k,
// each under 0.05, automatically and with its count (5 arms: 0.077 before
// the contact rule of SegmentHierarchy.h, 0.034 with it).
TEST(KnownParts, SphereWithArmsUnderBar)
{
  for (int k : { 3, 5, 6 })
  {
    const ArmShape a = SphereWithArms(k, 4);
    const Scores s = Segment(a.M, SphereWithArmsTruth(a), k + 1, "sphere with " + std::to_string(k) + " arms");
    EXPECT_EQ(s.AutomaticSegments, k + 1) << k << " arms";
    EXPECT_TRUE(s.AutomaticDistinct) << k << " arms";
    EXPECT_LE(s.Automatic, 0.05) << k << " arms";
    EXPECT_LE(s.WithCount, 0.05) << k << " arms";
  }
}

// The cup in its body and handle, automatically and asked for 2. Its floor
// is bounded by a concave crease but does not stand out
// (SegmentationOptions::MergeHollowConvexity); without the hollow rule it is
// a segment of its own, or comes apart in pieces (a fan of long thin
// triangles whose pieces' boundaries climb the concave inner wall).
TEST(KnownParts, CupIsBodyAndHandle)
{
  Mesh m;
  ASSERT_TRUE(LoadOFF(RepositoryDataFile("cup.off"), m));
  const Scores s = Segment(m, TruthLabels(m, CupParts), 2, "cup");
  EXPECT_EQ(s.AutomaticSegments, 2);
  EXPECT_TRUE(s.AutomaticDistinct);
  EXPECT_LE(s.Automatic, 0.05);
  EXPECT_TRUE(s.WithCountDistinct);
  EXPECT_LE(s.WithCount, 0.05);
  PipelineOptions off;
  off.Segmentation.MergeHollowConvexity = 0.0;
  const PipelineResult r = RunPipeline(m.V, m.F, off);
  EXPECT_GT(r.Segmentation.NumberOfSegments, 2);
}
