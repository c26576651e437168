// SPDX-License-Identifier: BSD-3-Clause
#include "Segment.h"

#include "Progress.h"

#include <chrono>
#include <string>

namespace py = pybind11;

namespace meshseg_python
{
namespace
{

/// The arrays of the Segmenter's current cut; `seconds` per stage.
Segmentation Collect(const std::shared_ptr<SegmentationStages>& shared, const py::dict& seconds)
{
  const PreparedMesh& mesh = shared->Mesh;
  const meshseg::PipelineResult& r = shared->Stages.Result();
  const meshseg::SegmentationResult& s = r.Segmentation;
  Segmentation out;
  out.Shared = shared;
  out.Labels = PerInputFace(mesh, s.FaceLabels);
  out.Seeds = ToInputPointIds(mesh, r.Seeds.Seeds);
  for (meshseg::SeedRole role : r.Seeds.Roles)
  {
    out.SeedRoles.append(meshseg::SeedRoleName(role));
  }
  out.FineLabels = PerInputFace(mesh, s.Fine.FaceLabels);
  out.Merges = py::array_t<std::int64_t>({ static_cast<py::ssize_t>(s.Merges.size()), py::ssize_t{ 2 } });
  out.MergeScores = py::array_t<double>(static_cast<py::ssize_t>(s.Merges.size()));
  auto merges = out.Merges.mutable_unchecked<2>();
  auto scores = out.MergeScores.mutable_unchecked<1>();
  for (std::size_t i = 0; i < s.Merges.size(); ++i)
  {
    const auto k = static_cast<py::ssize_t>(i);
    merges(k, 0) = s.Merges[i].Into;
    merges(k, 1) = s.Merges[i].From;
    scores(k) = s.Merges[i].Score;
  }
  out.AutomaticMerges = s.AutomaticMerges;
  out.MergesUsed = s.MergesUsed;
  out.NumberOfSegments = s.NumberOfSegments;

  // The counts meshseg.segment gives (its "candidates" counts input points).
  py::ssize_t candidates = 0;
  if (!r.FeaturePoints.FeaturePoint.empty())
  {
    for (meshseg::Index p = 0; p < mesh.InputPoints; ++p)
    {
      candidates += r.FeaturePoints.FeaturePoint[static_cast<std::size_t>(
                      mesh.Clean.PointToClean[static_cast<std::size_t>(p)])] != 0;
    }
  }
  out.Stats["vertices"] = mesh.InputPoints;
  out.Stats["faces"] = mesh.InputFaces;
  out.Stats["candidates"] = candidates;
  out.Stats["seeds"] = r.Seeds.Seeds.size();
  out.Stats["segments"] = s.NumberOfSegments;
  out.Stats["smoothing_iterations"] = r.SmoothingIterations;
  out.Stats["merged_points"] = mesh.Clean.MergedPoints;
  out.Stats["removed_faces"] = mesh.Clean.RemovedFaces();
  out.Stats["seconds"] = seconds;
  return out;
}

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

Segmentation Segment(const py::handle& points, const py::handle& faces, py::object progress, const py::dict& options)
{
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
  {
    throw py::type_error("progress must be a callable taking the fraction done, or None");
  }
  const auto start = std::chrono::steady_clock::now();
  SegmentRequest request = ParseSegmentOptions(options);
  auto shared = std::make_shared<SegmentationStages>();
  shared->Mesh = PrepareMesh(points, faces, request.Clean);
  const PreparedMesh& mesh = shared->Mesh;
  if (!request.SeedIds.is_none())
  {
    // Input point ids, as the filter's AddSeedId takes them, on the clean mesh.
    for (meshseg::Index id : ToVertexIds(request.SeedIds, mesh.InputPoints, "seed_ids"))
    {
      request.Pipeline.UserSeeds.push_back(mesh.Clean.PointToClean[static_cast<std::size_t>(id)]);
    }
  }
  shared->Options = request.Pipeline;

  PythonProgress reporter(std::move(progress));
  try
  {
    py::gil_scoped_release release;
    shared->Stages.Run(mesh.Clean.V, mesh.Clean.F, shared->Options, reporter.Callback());
  }
  catch (const meshseg::Aborted&)
  {
    reporter.Rethrow();
  }
  const meshseg::PipelineResult& r = shared->Stages.Result();
  py::dict seconds;
  seconds["topology"] = r.SecondsTopology;
  seconds["curvature"] = r.SecondsCurvature;
  seconds["feature_points"] = r.SecondsFeaturePoints;
  seconds["seeds"] = r.SecondsSeeds;
  seconds["segmentation"] = r.SecondsSegmentation;
  seconds["total"] = SecondsSince(start);
  return Collect(shared, seconds);
}

Segmentation Recut(const Segmentation& result, const py::handle& numberOfSegments)
{
  if (!result.Shared)
  {
    throw py::value_error("this result holds no segmentation to cut again");
  }
  const auto start = std::chrono::steady_clock::now();
  const std::shared_ptr<SegmentationStages>& shared = result.Shared;
  meshseg::SegmentationOptions options = shared->Options.Segmentation;
  options.NumberOfSegments = CheckNumberOfSegments(numberOfSegments);
  // The Segmenter holds one cut at a time: the cut and the copy of its
  // arrays happen under the lock.
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> hold(shared->Lock);
  shared->Stages.Recut(options);
  py::gil_scoped_acquire gil;
  py::dict seconds;
  // Only the cut ran: the other stages took no time (as the filter reports).
  for (const char* stage : { "topology", "curvature", "feature_points", "seeds" })
  {
    seconds[stage] = 0.0;
  }
  seconds["segmentation"] = SecondsSince(start);
  seconds["total"] = SecondsSince(start);
  return Collect(shared, seconds);
}

} // namespace meshseg_python
