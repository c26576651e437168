// SPDX-License-Identifier: BSD-3-Clause
// Tests of Smoothing.h and of the pipeline's automatic smoothing: the noise
// estimate tells noise from shape (smooth surfaces, sharp CAD creases) and
// grows with the noise; Taubin smoothing removes noise without shrinking,
// keeps holes where they are, reports progress and aborts; the pipeline
// smooths a noisy mesh, leaves a clean one alone, and keeps the faces.
#include "meshseg/Pipeline.h"
#include "meshseg/Smoothing.h"
#include "meshseg/Topology.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <algorithm>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{
double MeanEdge(const Mesh& m)
{
  const TriMeshTopology t(m.V, m.F);
  double h = 0.0;
  for (Index e = 0; e < t.NumEdges(); ++e)
  {
    h += t.EdgeLength(e);
  }
  return h / t.NumEdges();
}

/// `m` with Gaussian noise of `sigma` mean edge lengths on every coordinate.
Mesh Noisy(Mesh m, double sigma, unsigned seed = 5)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma * MeanEdge(m));
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      m.V(v, k) += noise(rng);
    }
  }
  return m;
}

double Estimate(const Mesh& m)
{
  const TriMeshTopology t(m.V, m.F);
  return EstimateNoise(t, m.V);
}

/// Mean and standard deviation of the vertices' distances from the origin.
std::pair<double, double> Radii(const Points& V)
{
  double sum = 0.0, sum2 = 0.0;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
  {
    const double r = V.row(v).norm();
    sum += r;
    sum2 += r * r;
  }
  const double n = static_cast<double>(V.rows()), mean = sum / n;
  return { mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean)) };
}
} // namespace

TEST(Smoothing, NoiseEstimateTellsNoiseFromShape)
{
  const PipelineOptions defaults;
  // Shapes without noise: smooth, coarse, with sharp creases.
  for (const Mesh& m : { Icosphere(1.0, 4), Icosphere(1.0, 2), Torus(), Capsule(), CubeSurface(1), CubeSurface(6),
         MitredElbow().M })
  {
    EXPECT_LT(Estimate(m), defaults.NoiseThreshold);
  }
  // Noise: above the threshold from 0.1 mean edge lengths, growing with it.
  double previous = 0.0;
  for (double sigma : { 0.1, 0.3, 0.6 })
  {
    const double e = Estimate(Noisy(Icosphere(1.0, 4), sigma));
    EXPECT_GT(e, defaults.NoiseThreshold) << sigma;
    EXPECT_GT(e, previous) << sigma;
    previous = e;
  }
}

TEST(Smoothing, TaubinRemovesNoiseWithoutShrinking)
{
  const Mesh noisy = Noisy(Icosphere(1.0, 4), 0.3);
  const TriMeshTopology t(noisy.V, noisy.F);
  const Points smooth = TaubinSmooth(t, noisy.V, 100);
  // The radial noise mostly gone: the spread of the radii.
  EXPECT_LT(Radii(smooth).second, 0.25 * Radii(noisy.V).second);
  // Taubin's point: little shrinking (100 plain umbrella steps, lambda 0.5,
  // shrink this sphere by about a third).
  EXPECT_NEAR(Radii(smooth).first, 1.0, 0.02);
  // Zero steps: the input.
  EXPECT_EQ(TaubinSmooth(t, noisy.V, 0), noisy.V);
  EXPECT_THROW(TaubinSmooth(t, noisy.V, -1), Error);
}

TEST(Smoothing, BoundaryStays)
{
  // A flat grid with noise out of the plane: smoothed inside, its rim
  // (the rim of a hole in a scan) unmoved.
  Mesh grid = PlanarGrid(20, 20);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (Eigen::Index v = 0; v < grid.V.rows(); ++v)
  {
    grid.V(v, 2) += noise(rng);
  }
  const TriMeshTopology t(grid.V, grid.F);
  const Points smooth = TaubinSmooth(t, grid.V, 50);
  double before = 0.0, after = 0.0;
  for (Eigen::Index v = 0; v < grid.V.rows(); ++v)
  {
    before += std::abs(grid.V(v, 2));
    after += std::abs(smooth(v, 2));
  }
  EXPECT_LT(after, 0.5 * before);
  // The rim stays where it is.
  int onRim = 0;
  for (Index v = 0; v < t.NumVertices(); ++v)
  {
    bool rim = false;
    for (Index e : t.OneRingEdges(v))
    {
      rim = rim || t.IsBoundaryEdge(e);
    }
    if (rim)
    {
      EXPECT_EQ(smooth.row(v), grid.V.row(v)) << "vertex " << v;
      ++onRim;
    }
  }
  EXPECT_EQ(onRim, 4 * 20);
}

TEST(Smoothing, ProgressAndAbort)
{
  const Mesh m = Noisy(Icosphere(1.0, 3), 0.3);
  const TriMeshTopology t(m.V, m.F);
  int calls = 0;
  double last = 0.0;
  TaubinSmooth(t, m.V, 10, [&](double f) {
    ++calls;
    EXPECT_GE(f, last);
    last = f;
    return true;
  });
  EXPECT_EQ(calls, 10);
  EXPECT_DOUBLE_EQ(last, 1.0);
  EXPECT_THROW(TaubinSmooth(t, m.V, 10, [](double) { return false; }), Aborted);
}

TEST(Smoothing, PipelineSmoothsNoisyMeshesOnly)
{
  Mesh animal;
  ASSERT_TRUE(LoadOFF(RepositoryDataFile("animal.off"), animal));
  // Clean: no smoothing, the same result as with smoothing off.
  PipelineOptions automatic, off;
  off.SmoothingIterations = 0;
  const PipelineResult clean = RunPipeline(animal.V, animal.F, automatic);
  EXPECT_EQ(clean.SmoothingIterations, 0);
  EXPECT_EQ(clean.SmoothedPoints.rows(), 0);
  EXPECT_EQ(clean.Segmentation.FaceLabels, RunPipeline(animal.V, animal.F, off).Segmentation.FaceLabels);
  // Noisy (0.3 mean edge lengths): smoothed, far fewer segments than
  // without, and every face labelled in its order.
  const Mesh noisy = Noisy(animal, 0.3);
  const PipelineResult smoothed = RunPipeline(noisy.V, noisy.F, automatic);
  const PipelineResult raw = RunPipeline(noisy.V, noisy.F, off);
  EXPECT_GT(smoothed.SmoothingIterations, 0);
  EXPECT_EQ(smoothed.SmoothedPoints.rows(), noisy.V.rows());
  EXPECT_EQ(smoothed.Segmentation.FaceLabels.size(), static_cast<std::size_t>(noisy.F.rows()));
  EXPECT_LT(smoothed.Segmentation.NumberOfSegments, raw.Segmentation.NumberOfSegments);
  EXPECT_LE(smoothed.Segmentation.NumberOfSegments, 12);
  std::cout << "noisy animal: " << raw.Segmentation.NumberOfSegments << " segments unsmoothed, "
            << smoothed.Segmentation.NumberOfSegments << " after " << smoothed.SmoothingIterations << " steps\n";
  // A fixed count of steps is taken as given.
  PipelineOptions fixed;
  fixed.SmoothingIterations = 3;
  EXPECT_EQ(RunPipeline(animal.V, animal.F, fixed).SmoothingIterations, 3);
}
