// SPDX-License-Identifier: BSD-3-Clause
// The merge order, asked for fewer segments than the automatic count: the
// patches of one body merge before its limbs join it, and the pieces of a
// thin curled part before the part joins the body. Each shape's truth is
// its solids (KnownParts.h).
#include "meshseg/Pipeline.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{
/// A smooth convex body with shallow bumps (an ellipsoid lifted by eight
/// Gaussian bumps of a tenth of its smallest radius) and four limbs.
std::vector<double> BumpyBodyWithLimbs(const Eigen::Vector3d& p)
{
  const Eigen::Vector3d radii(1.3, 0.8, 0.6);
  double body = Ellipsoid(p, Eigen::Vector3d::Zero(), radii);
  for (int i = 0; i < 8; ++i)
  {
    const double phi = 0.8 * i + 0.3, z = 0.7 * std::sin(1.7 * i);
    const Eigen::Vector3d c(radii.x() * std::cos(phi) * std::sqrt(1 - z * z),
      radii.y() * std::sin(phi) * std::sqrt(1 - z * z), radii.z() * z);
    body -= 0.06 * std::exp(-(p - c).squaredNorm() / 0.08);
  }
  std::vector<double> d{ body };
  for (double sx : { -0.7, 0.7 })
  {
    for (double sy : { -0.45, 0.45 })
    {
      d.push_back(CapsuleSdf(p, { sx, sy, -0.3 }, { 1.2 * sx, 1.6 * sy, -1.5 }, 0.16));
    }
  }
  return d;
}
} // namespace

// Merge order: asked for five segments, the body with its bumps is one
// segment and each limb one (the body's patches merge before any limb).
TEST(MergeOrder, BumpyBodyAndFourLimbsAtFive)
{
  const Mesh m = SolidsAt(BumpyBodyWithLimbs, { -1.6, -1.3, -1.8 }, { 1.6, 1.3, 0.8 }, 0.06);
  const std::vector<int> truth = TruthLabels(m, BumpyBodyWithLimbs);
  PipelineOptions five;
  five.Segmentation.NumberOfSegments = 5;
  const PipelineResult r = RunPipeline(m.V, m.F, five);
  const double error = RandError(m, r.Segmentation.FaceLabels, truth);
  std::cout << "bumpy body with four limbs (" << m.F.rows() << " faces) at 5 segments: 1 - RI " << error << "\n";
  EXPECT_EQ(r.Segmentation.NumberOfSegments, 5);
  EXPECT_TRUE(PartsInDistinctSegments(r.Segmentation.FaceLabels, truth));
  EXPECT_LE(error, 0.05);
}


namespace
{
/// A round body and four thin tentacles, each curling down and sideways
/// (a chain of capsules along a wavy arc), as an octopus's.
std::vector<double> BodyWithCurledTentacles(const Eigen::Vector3d& p)
{
  std::vector<double> d{ Ellipsoid(p, Eigen::Vector3d::Zero(), { 0.8, 0.8, 0.7 }) };
  const Eigen::Vector3d root(0.0, 0.0, -0.35);
  for (int t = 0; t < 4; ++t)
  {
    const double phi = 0.5 * M_PI * t + 0.4;
    const Eigen::Vector3d out(std::cos(phi), std::sin(phi), 0.0), side(-std::sin(phi), std::cos(phi), 0.0);
    double nearest = std::numeric_limits<double>::infinity();
    Eigen::Vector3d from = root + 0.55 * out;
    for (int k = 1; k <= 8; ++k)
    {
      const double s = 0.35 * k;
      const Eigen::Vector3d to = root + (0.55 + s * std::cos(0.15 * k)) * out + Eigen::Vector3d(0.0, 0.0, -0.25 * s) +
        0.3 * std::sin(0.45 * k) * side;
      nearest = std::min(nearest, CapsuleSdf(p, from, to, 0.1));
      from = to;
    }
    d.push_back(nearest);
  }
  return d;
}
} // namespace

// Asked for five segments, the body is one and each tentacle one. The
// automatic count cuts the tentacles in pieces, and every cut across a
// curled tube is as narrow as a neck: before thin parts were told from
// necks (SegmentHierarchy.h, ThinPartWidening), the tentacles joined the
// body at five segments while their pieces stayed apart.
TEST(MergeOrder, CurledTentaclesAtFive)
{
  const Mesh m = SolidsAt(BodyWithCurledTentacles, { -3.6, -3.6, -2.6 }, { 3.6, 3.6, 0.9 }, 0.05);
  const std::vector<int> truth = TruthLabels(m, BodyWithCurledTentacles);
  const PipelineResult automatic = RunPipeline(m.V, m.F);
  PipelineOptions five;
  five.Segmentation.NumberOfSegments = 5;
  const PipelineResult r = RunPipeline(m.V, m.F, five);
  const double error = RandError(m, r.Segmentation.FaceLabels, truth);
  std::cout << "body with four curled tentacles (" << m.F.rows() << " faces): "
            << automatic.Segmentation.NumberOfSegments << " segments automatically; at 5: 1 - RI " << error << "\n";
  // The case is one only if the automatic cut leaves tentacles in pieces.
  ASSERT_GT(automatic.Segmentation.NumberOfSegments, 5);
  EXPECT_EQ(r.Segmentation.NumberOfSegments, 5);
  EXPECT_TRUE(PartsInDistinctSegments(r.Segmentation.FaceLabels, truth));
  EXPECT_LE(error, 0.02);
}
