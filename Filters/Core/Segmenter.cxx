// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Segmenter.h"

#include "meshseg/FeaturePoints.h"
#include "meshseg/Geodesic.h"
#include "meshseg/Seeds.h"
#include "meshseg/Segmentation.h"
#include "meshseg/Smoothing.h"

#include <chrono>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace meshseg
{

struct Segmenter::Held
{
  std::shared_ptr<const Points> V;
  std::shared_ptr<const Triangles> F;
  PipelineResult Result;
  /// The seeds the segmentation grew from: the selected or given ones, or
  /// the fallback when the selection found none (see Run).
  std::vector<Index> Seeds;
  /// The topology of the measured geometry, built at the first re-cut.
  std::unique_ptr<TriMeshTopology> Topology;
};

namespace
{

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

/// Where stage i's progress range starts (kPipelineStages), 1 past the last.
double StageStart(std::size_t i)
{
  return i < std::size(kPipelineStages) ? kPipelineStages[i].ProgressStart : 1.0;
}

/// The given seeds in their order, repeats removed, with the role User.
SeedResult GivenSeeds(const std::vector<Index>& ids, Index numVertices)
{
  SeedResult r;
  std::vector<char> seen(static_cast<std::size_t>(numVertices), 0);
  for (Index id : ids)
  {
    if (id < 0 || id >= numVertices)
    {
      throw Error("RunPipeline: seed vertex " + std::to_string(id) + " is out of range [0, " +
        std::to_string(numVertices) + ")");
    }
    if (!seen[id])
    {
      seen[id] = 1;
      r.Seeds.push_back(id);
      r.Roles.push_back(SeedRole::User);
    }
  }
  return r;
}

} // namespace

Segmenter::Segmenter() = default;
Segmenter::~Segmenter() = default;
Segmenter::Segmenter(Segmenter&&) noexcept = default;
Segmenter& Segmenter::operator=(Segmenter&&) noexcept = default;

void Segmenter::Run(Points V, Triangles F, const PipelineOptions& options, const ProgressCallback& progress)
{
  Run(std::make_shared<const Points>(std::move(V)), std::make_shared<const Triangles>(std::move(F)), options,
    progress);
}

void Segmenter::Run(std::shared_ptr<const Points> V, std::shared_ptr<const Triangles> F,
  const PipelineOptions& options, const ProgressCallback& progress)
{
  using Clock = std::chrono::steady_clock;
  Clear();
  if (!V || !F)
  {
    throw Error("Segmenter::Run: no mesh given");
  }
  auto held = std::make_unique<Held>();
  held->V = std::move(V);
  held->F = std::move(F);
  PipelineResult& r = held->Result;
  ReportProgress(progress, 0.0);
  const auto t0 = Clock::now();
  // The geometry every stage measures: the input's, or its smoothing
  // (Smoothing.h) on a noisy mesh; the faces, and so the labels, are the
  // input's either way.
  // The first stage's range: the topology 0-40%, the noise estimate, the
  // smoothing 40-80%, the smoothed mesh's topology 80-100%.
  const double s0 = StageStart(0), s1 = StageStart(1), span = s1 - s0;
  std::optional<TriMeshTopology> input(
    std::in_place, *held->V, *held->F, SubRange(progress, s0, s0 + 0.4 * span), options.NumberOfThreads);
  const int iterations = SmoothingIterationsFor(*input, *held->V, options);
  std::optional<TriMeshTopology> measured;
  if (iterations > 0)
  {
    r.SmoothedPoints = TaubinSmooth(*input, *held->V, iterations, SubRange(progress, s0 + 0.4 * span, s0 + 0.8 * span));
    input.reset();
    measured.emplace(r.SmoothedPoints, *held->F, SubRange(progress, s0 + 0.8 * span, s1), options.NumberOfThreads);
  }
  r.SmoothingIterations = iterations;
  const Points& G = iterations > 0 ? r.SmoothedPoints : *held->V;
  const TriMeshTopology& topo = iterations > 0 ? *measured : *input;
  const auto t1 = Clock::now();
  ReportProgress(progress, StageStart(1));
  r.Curvature = ComputeCurvatures(topo, G, options.Curvature, SubRange(progress, StageStart(1), StageStart(2)));
  const auto t2 = Clock::now();
  auto t3 = t2;
  std::vector<Index> seeds;
  if (options.UserSeeds.empty())
  {
    if (UsesCoarseProxy(topo.NumFaces(), options.FeaturePoints))
    {
      r.FeaturePoints =
        ComputeFeaturePointsOnProxy(topo, G, options.FeaturePoints, SubRange(progress, StageStart(2), StageStart(3)));
    }
    else
    {
      // The solver's set-up (the heat method's factorisations) reports the
      // first third of the stage.
      const double s2 = StageStart(2), s3 = StageStart(3), setUp = s2 + (s3 - s2) / 3.0;
      GeodesicSolver solver(topo, G, *held->F, options.FeaturePoints.Method, options.FeaturePoints.NumberOfThreads,
        SubRange(progress, s2, setUp));
      r.FeaturePoints = ComputeFeaturePoints(solver, G, options.FeaturePoints, SubRange(progress, setUp, s3));
    }
    t3 = Clock::now();
    r.Seeds = SelectSeeds(topo, G, r.FeaturePoints.AverageGeodesicDistance,
      r.FeaturePoints.FeaturePoint, options.Seeds, SubRange(progress, StageStart(3), StageStart(4)),
      &r.Curvature.MinCurvature);
    seeds = r.Seeds.Seeds;
    // SegmentMesh needs at least one seed. When the selection returns none
    // (no candidate anywhere, e.g. an exactly symmetric shape), the centres
    // of the components are used, else vertex 0, so that every mesh is
    // segmented.
    if (seeds.empty())
    {
      seeds = r.Seeds.Centres;
    }
    if (seeds.empty() && topo.NumVertices() > 0)
    {
      seeds.push_back(0);
    }
  }
  else
  {
    r.Seeds = GivenSeeds(options.UserSeeds, topo.NumVertices());
    seeds = r.Seeds.Seeds;
  }
  const auto t4 = Clock::now();
  r.Segmentation =
    SegmentMesh(topo, G, r.Curvature, seeds, options.Segmentation, SubRange(progress, StageStart(4), StageStart(5)));
  const auto t5 = Clock::now();
  r.SecondsTopology = Seconds(t0, t1);
  r.SecondsCurvature = Seconds(t1, t2);
  r.SecondsFeaturePoints = Seconds(t2, t3);
  r.SecondsSeeds = Seconds(t3, t4);
  r.SecondsSegmentation = Seconds(t4, t5);
  r.SecondsTotal = Seconds(t0, t5);
  held->Seeds = std::move(seeds);
  Data = std::move(held);
  ReportProgress(progress, 1.0);
}

bool Segmenter::HasResult() const
{
  return Data != nullptr;
}

void Segmenter::Check(const char* what) const
{
  if (!Data)
  {
    throw Error(std::string("Segmenter::") + what + ": there is no segmentation (Run first, and successfully)");
  }
}

void Segmenter::Recut(const SegmentationOptions& options)
{
  Check("Recut");
  if (!Data->Topology)
  {
    Data->Topology = std::make_unique<TriMeshTopology>(MeasuredPoints(), *Data->F);
  }
  RecutSegmentation(*Data->Topology, MeasuredPoints(), Data->Result.Segmentation, Data->Seeds, options);
}

const PipelineResult& Segmenter::Result() const
{
  Check("Result");
  return Data->Result;
}

PipelineResult Segmenter::TakeResult()
{
  Check("TakeResult");
  PipelineResult result = std::move(Data->Result);
  Data.reset();
  return result;
}

const Points& Segmenter::InputPoints() const
{
  Check("InputPoints");
  return *Data->V;
}

const Triangles& Segmenter::Faces() const
{
  Check("Faces");
  return *Data->F;
}

const Points& Segmenter::MeasuredPoints() const
{
  Check("MeasuredPoints");
  return Data->Result.SmoothingIterations > 0 ? Data->Result.SmoothedPoints : *Data->V;
}

void Segmenter::Clear()
{
  Data.reset();
}

} // namespace meshseg
