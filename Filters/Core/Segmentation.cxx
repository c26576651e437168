// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Segmentation.h"

#include "meshseg/BoundaryRefinement.h"
#include "meshseg/ConnectedSegments.h"
#include "meshseg/EdgeCost.h"
#include "meshseg/FaceLabels.h"
#include "meshseg/SegmentAssignment.h"
#include "meshseg/SegmentHierarchy.h"

#include <cmath>
#include <numeric>
#include <string>
#include <utility>

namespace meshseg
{

SegmentationOptions SegmentationOptions::PaperLiteral()
{
  SegmentationOptions o;
  o.Path = PathMode::ShortestPathThenCost;
  o.Length = LengthTerm::Printed;
  o.Convexity = ConvexityTest::MeanCurvature;
  o.ConvexLengthWeight = 0.4;
  o.ConvexAngleWeight = 0.4;
  o.ConcaveLengthWeight = 0.05;
  o.ConcaveAngleWeight = 0.05;
  o.CurvatureWeight = 0.01;
  o.ConcaveCreaseFactor = 0.0;
  o.MergeConcavityThreshold = 0.0;
  o.MergeHollowConvexity = 0.0;
  o.BoundaryRefinementRings = 0;
  return o;
}

namespace
{

void CheckWeight(double w, const char* name)
{
  if (!std::isfinite(w) || w < 0.0)
  {
    throw Error(std::string("SegmentMesh: ") + name + " must be a finite number >= 0 (got " +
      std::to_string(w) + ")");
  }
}

void CheckArray(const std::vector<double>& a, Index n, const char* name)
{
  if (static_cast<Index>(a.size()) != n)
  {
    throw Error(std::string("SegmentMesh: curvature.") + name + " has " +
      std::to_string(a.size()) + " entries, the mesh has " + std::to_string(n) + " vertices");
  }
}

/// Throws meshseg::Error for input SegmentMesh cannot use (see Segmentation.h).
void CheckInput(const TriMeshTopology& topo, const Points& V, const CurvatureResult& curvature,
  const std::vector<Index>& seeds, const SegmentationOptions& options)
{
  const Index nv = topo.NumVertices();

  if (V.rows() != nv)
  {
    throw Error("SegmentMesh: V has " + std::to_string(V.rows()) +
      " rows but the topology has " + std::to_string(nv) + " vertices");
  }
  CheckArray(curvature.MinCurvature, nv, "MinCurvature");
  CheckArray(curvature.MaxCurvature, nv, "MaxCurvature");
  CheckArray(curvature.Absolute, nv, "Absolute");
  CheckArray(curvature.Mean, nv, "Mean");
  CheckArray(curvature.ShapeIndex, nv, "ShapeIndex");
  if (seeds.empty())
  {
    throw Error("SegmentMesh: at least one seed vertex is needed");
  }
  {
    std::vector<char> used(static_cast<size_t>(nv), 0);
    for (Index s : seeds)
    {
      if (s < 0 || s >= nv)
      {
        throw Error("SegmentMesh: seed id " + std::to_string(s) + " is out of range [0, " +
          std::to_string(nv) + ")");
      }
      if (used[s])
      {
        throw Error("SegmentMesh: seed vertex " + std::to_string(s) + " is listed twice");
      }
      used[s] = 1;
    }
  }
  CheckWeight(options.ConvexLengthWeight, "ConvexLengthWeight");
  CheckWeight(options.ConvexAngleWeight, "ConvexAngleWeight");
  CheckWeight(options.ConcaveLengthWeight, "ConcaveLengthWeight");
  CheckWeight(options.ConcaveAngleWeight, "ConcaveAngleWeight");
  CheckWeight(options.CurvatureWeight, "CurvatureWeight");
  CheckWeight(options.ConcaveCreaseFactor, "ConcaveCreaseFactor");
  CheckWeight(options.MergeNeckRatio, "MergeNeckRatio");
  CheckWeight(options.MergeBendRadius, "MergeBendRadius");
  CheckWeight(options.MergeHollowConvexity, "MergeHollowConvexity");
  CheckWeight(options.MergeConvexWeight, "MergeConvexWeight");
  if (options.MergeConvexWeight > 1.0)
  {
    throw Error("SegmentMesh: MergeConvexWeight must be in [0, 1]");
  }
  CheckWeight(options.MergeConcavityThreshold, "MergeConcavityThreshold");
  if (options.BoundaryRefinementRings < 0 || options.BoundaryRefinementRings > 100)
  {
    throw Error("SegmentMesh: BoundaryRefinementRings must be in [0, 100] (got " +
      std::to_string(options.BoundaryRefinementRings) + ")");
  }
  if (options.NumberOfSegments < 0)
  {
    throw Error("SegmentMesh: NumberOfSegments must be >= 0 (got " +
      std::to_string(options.NumberOfSegments) + ")");
  }
  if (!(options.MinimumSegmentAreaFraction >= 0.0 && options.MinimumSegmentAreaFraction < 1.0))
  {
    throw Error("SegmentMesh: MinimumSegmentAreaFraction must be in [0, 1) (got " +
      std::to_string(options.MinimumSegmentAreaFraction) + ")");
  }
  for (Index v = 0; v < nv; ++v)
  {
    if (!std::isfinite(curvature.MinCurvature[v]) || !std::isfinite(curvature.Absolute[v]) ||
      !std::isfinite(curvature.Mean[v]) || !std::isfinite(curvature.ShapeIndex[v]))
    {
      throw Error("SegmentMesh: curvature of vertex " + std::to_string(v) + " is not finite");
    }
  }
}

} // namespace

SegmentationResult SegmentMesh(const TriMeshTopology& topo, const Points& V,
  const CurvatureResult& curvature, const std::vector<Index>& seeds,
  const SegmentationOptions& options, const ProgressCallback& progress)
{
  CheckInput(topo, V, curvature, seeds, options);
  ReportProgress(progress, 0.0);

  // Eqs. 10-14 per edge, then the assignment (clustering step 1).
  SeedAssignment assignment;
  {
    const EdgeCosts edges = ComputeEdgeCosts(topo, V, curvature, options);
    ReportProgress(progress, 0.02);
    assignment = AssignToSeeds(topo, edges.Cost, seeds, options.Path, SubRange(progress, 0.02, 1.0));
  }
  ReportProgress(progress, 0.85);
  // Step 2 and the face labels of step 5: the fine, connected segments.
  VertexSegments connected = ConnectSegments(topo, assignment, seeds);
  ReportProgress(progress, 0.87);
  const SegmentLabels fine = LabelFaces(topo, connected, assignment.Cost);
  ReportProgress(progress, 0.9);
  // Steps 3-4 as a merge order, cut automatically or at the requested count.
  SegmentationResult result;
  result.Merges = BuildMergeOrder(topo, V, fine, options, result.AutomaticMerges, SubRange(progress, 0.9, 0.97));
  result.Cost = std::move(assignment.Cost);
  result.Fine = fine;
  for (Index i : fine.SeedIndex)
  {
    result.FineSegmentSeed.push_back(i >= 0 ? seeds[i] : -1);
  }
  ReportProgress(progress, 0.97);
  RecutSegmentation(topo, V, result, seeds, options, SubRange(progress, 0.97, 1.0));
  ReportProgress(progress, 1.0);
  return result;
}

void CutSegmentation(SegmentationResult& result, const std::vector<Index>& seeds, int numberOfSegments)
{
  if (numberOfSegments < 0)
  {
    throw Error("CutSegmentation: the number of segments must be >= 0 (got " +
      std::to_string(numberOfSegments) + ")");
  }
  result.MergesUsed = numberOfSegments > 0
    ? MergesForSegments(static_cast<Index>(result.Fine.SeedIndex.size()), result.Merges, numberOfSegments)
    : result.AutomaticMerges;
  SegmentLabels labels = CutMergeOrder(result.Fine, result.Merges, result.MergesUsed);
  result.VertexLabels = std::move(labels.VertexLabels);
  result.FaceLabels = std::move(labels.FaceLabels);
  result.NumberOfSegments = static_cast<Index>(labels.SeedIndex.size());
  result.SegmentSeed.clear();
  for (Index i : labels.SeedIndex)
  {
    result.SegmentSeed.push_back(i >= 0 ? seeds[i] : -1);
  }
}

void RefineSegmentation(const TriMeshTopology& topo, const Points& V, SegmentationResult& result, int rings,
  double absorbBelow, const ProgressCallback& progress)
{
  if (rings < 0)
  {
    throw Error("RefineSegmentation: the number of rings must be >= 0 (got " + std::to_string(rings) + ")");
  }
  if (rings == 0)
  {
    return;
  }
  // SeedIndex here: each segment's label before, to follow the absorption.
  SegmentLabels labels{ std::move(result.VertexLabels), std::move(result.FaceLabels), {} };
  labels.SeedIndex.resize(static_cast<size_t>(result.NumberOfSegments));
  std::iota(labels.SeedIndex.begin(), labels.SeedIndex.end(), Index(0));
  RefineBoundaries(topo, V, labels, rings, SubRange(progress, 0.0, 0.7));
  if (AbsorbSmallSegments(topo, labels, absorbBelow, SubRange(progress, 0.7, 1.0)) > 0)
  {
    std::vector<Index> seeds;
    for (Index before : labels.SeedIndex)
    {
      seeds.push_back(result.SegmentSeed[before]);
    }
    result.SegmentSeed = std::move(seeds);
    result.NumberOfSegments = static_cast<Index>(labels.SeedIndex.size());
  }
  result.VertexLabels = std::move(labels.VertexLabels);
  result.FaceLabels = std::move(labels.FaceLabels);
}

void RecutSegmentation(const TriMeshTopology& topo, const Points& V, SegmentationResult& result,
  const std::vector<Index>& seeds, const SegmentationOptions& options, const ProgressCallback& progress)
{
  CutSegmentation(result, seeds, options.NumberOfSegments);
  ReportProgress(progress, 0.1);
  // An exact count keeps the segments the refinement thins out.
  RefineSegmentation(topo, V, result, options.BoundaryRefinementRings,
    options.NumberOfSegments == 0 ? options.MinimumSegmentAreaFraction : 0.0, SubRange(progress, 0.1, 1.0));
}

} // namespace meshseg
