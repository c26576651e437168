// SPDX-License-Identifier: BSD-3-Clause
// The same shape at a finer resolution segments alike: benchmark meshes
// split 1-to-4 twice (16 times the faces, exactly the same surface; each
// human label copied to the face's 16 children) are scored against the
// humans with the defaults, at both resolutions. The merging measures the
// bend across a boundary over a fixed fraction of the shape's size
// (SegmentationOptions::MergeBendRadius); over the faces around each edge
// only, a crease's bend shrinks with the edges and the fine mesh merges
// real parts (the check below fails then: the last test).
#include "meshseg/Pipeline.h"
#include "meshseg/SegmentationMetrics.h"

#include "meshseg/BenchmarkData.h"
#include "meshseg/BenchmarkScores.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace meshseg;
using namespace meshseg::testing;
namespace bench = meshseg::benchmark;

namespace
{

/// An airplane, a hand and a bird (11k-14k faces; 180k-230k split), which
/// the fine mesh made 1 or 2 segments of with the bend over the faces
/// around each edge (1 - RI 0.72, 0.54, 0.72 against 0.19, 0.32, 0.05).
const char* const kModelIds[] = { "62", "181", "247" };

/// How much worse the fine mesh may score than its original (1 - RI).
constexpr double kAllowedLoss = 0.05;

struct Scored
{
  Index Segments = 0;
  double RandError = 1.0;
};

/// The mean 1 - RI of the automatic segmentation of `m` against `truths`.
Scored Segment(const Mesh& m, const std::vector<std::vector<int>>& truths, double bendRadius)
{
  PipelineOptions options;
  options.Segmentation.MergeBendRadius = bendRadius;
  const PipelineResult r = RunPipeline(m.V, m.F, options);
  const std::vector<int> labels(r.Segmentation.FaceLabels.begin(), r.Segmentation.FaceLabels.end());
  const SegmentationEvaluator evaluator(m.V, m.F);
  return { r.Segmentation.NumberOfSegments,
    bench::ScoreAgainst(bench::CompareOn(evaluator), labels, truths).RandIndexComplement };
}

/// Each label repeated for the 16 children of its face (SubdivideMidpoint
/// twice puts the children of face f at 4 f .. 4 f + 3).
std::vector<int> ForChildren(const std::vector<int>& labels)
{
  std::vector<int> out;
  out.reserve(16 * labels.size());
  for (int l : labels)
  {
    out.insert(out.end(), 16, l);
  }
  return out;
}

struct Model
{
  std::string Id;
  Mesh Coarse, Fine;
  std::vector<std::vector<int>> Truths, FineTruths;
};

/// The models of kModelIds, when the shared data folder holds the benchmark.
std::vector<Model> LoadModels()
{
  const std::string data = SharedDataDir() + "/data/psb";
  std::vector<Model> models;
  if (!std::ifstream(bench::ManifestPath(data)))
  {
    return models;
  }
  for (const bench::Model& entry : bench::ReadManifest(bench::ManifestPath(data)))
  {
    Model m;
    m.Id = entry.Id;
    if (std::find(std::begin(kModelIds), std::end(kModelIds), entry.Id) == std::end(kModelIds) ||
      !LoadOFF(bench::MeshPath(data, entry.Id), m.Coarse))
    {
      continue;
    }
    m.Truths = bench::ReadHumanSegmentations(data, entry, m.Coarse.F.rows());
    for (const std::vector<int>& truth : m.Truths)
    {
      m.FineTruths.push_back(ForChildren(truth));
    }
    m.Fine = SubdivideMidpoint(SubdivideMidpoint(m.Coarse));
    models.push_back(std::move(m));
  }
  return models;
}

} // namespace

TEST(Resolution, FinerBenchmarkMeshesSegmentAlike)
{
  const std::vector<Model> models = LoadModels();
  if (models.empty())
  {
    GTEST_SKIP() << "benchmark meshes not found under " << SharedDataDir() << "/data/psb";
  }
  const double radius = SegmentationOptions().MergeBendRadius;
  ASSERT_GT(radius, 0.0);
  for (const Model& m : models)
  {
    const Scored coarse = Segment(m.Coarse, m.Truths, radius);
    const Scored fine = Segment(m.Fine, m.FineTruths, radius);
    std::cout << "model " << m.Id << ": " << m.Coarse.F.rows() << " faces " << coarse.Segments
              << " segments, 1 - RI " << coarse.RandError << "; " << m.Fine.F.rows() << " faces "
              << fine.Segments << " segments, 1 - RI " << fine.RandError << "\n";
    EXPECT_LE(fine.RandError, coarse.RandError + kAllowedLoss) << "model " << m.Id;
  }
}

// With the bend over the faces around each edge only, the same check fails
// on at least one of the models: what the radius is for.
TEST(Resolution, EdgeFacesOnlyLoseParts)
{
  const std::vector<Model> models = LoadModels();
  if (models.empty())
  {
    GTEST_SKIP() << "benchmark meshes not found under " << SharedDataDir() << "/data/psb";
  }
  int failing = 0;
  for (const Model& m : models)
  {
    const Scored coarse = Segment(m.Coarse, m.Truths, 0.0);
    const Scored fine = Segment(m.Fine, m.FineTruths, 0.0);
    std::cout << "model " << m.Id << " (MergeBendRadius 0): " << coarse.Segments << " segments, 1 - RI "
              << coarse.RandError << "; finer: " << fine.Segments << " segments, 1 - RI " << fine.RandError
              << "\n";
    failing += fine.RandError > coarse.RandError + kAllowedLoss;
  }
  EXPECT_GE(failing, 1);
}
