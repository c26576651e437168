// SPDX-License-Identifier: BSD-3-Clause
// The boundary refinement (BoundaryRefinement.h) and its minimum cut
// (MaxFlow.h): a cut of known value, the boundary of a bent tube moved onto
// its mitre crease, and the invariants (segment count, connectivity).
#include "meshseg/BoundaryRefinement.h"
#include "meshseg/FaceLabels.h"
#include "meshseg/MaxFlow.h"
#include "meshseg/Pipeline.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <numeric>
#include <vector>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{

double MeanEdgeLength(const TriMeshTopology& topo)
{
  double sum = 0.0;
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    sum += topo.EdgeLength(e);
  }
  return sum / static_cast<double>(topo.NumEdges());
}

/// The largest distance from a vertex of the boundary between segments to
/// the nearest mitre vertex.
double FarthestBoundaryVertex(const TriMeshTopology& topo, const Elbow& elbow, const std::vector<Index>& flab)
{
  std::vector<char> boundary(static_cast<size_t>(topo.NumVertices()), 0);
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    const IndexRange ef = topo.EdgeFaces(e);
    if (ef.size() == 2 && flab[ef[0]] != flab[ef[1]])
    {
      boundary[topo.EdgeVertices(e)[0]] = boundary[topo.EdgeVertices(e)[1]] = 1;
    }
  }
  double farthest = 0.0;
  for (Index v = 0; v < topo.NumVertices(); ++v)
  {
    if (!boundary[v])
    {
      continue;
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (Index u = 0; u < topo.NumVertices(); ++u)
    {
      if (elbow.OnMitre[u])
      {
        nearest = std::min(nearest, (elbow.M.V.row(u) - elbow.M.V.row(v)).norm());
      }
    }
    farthest = std::max(farthest, nearest);
  }
  return farthest;
}

} // namespace

// A ladder of two rails (0-1-2 and 3-4-5) with a rung 1-4; source 0 and 3
// (through node 6), sink 2 and 5 (node 7). The cuts: {0, 3} 3.5,
// {0, 1, 3} 1 + 0.25 + 0.5 = 1.75, {0, 1, 3, 4} 3, {0, 3, 4} 5.25.
TEST(MaxFlow, CutOfKnownValue)
{
  MaxFlowGraph g(8);
  const double inf = std::numeric_limits<double>::infinity();
  g.AddEdge(6, 0, inf);
  g.AddEdge(6, 3, inf);
  g.AddEdge(2, 7, inf);
  g.AddEdge(5, 7, inf);
  g.AddEdge(0, 1, 3.0);
  g.AddEdge(1, 2, 1.0);
  g.AddEdge(3, 4, 0.5);
  g.AddEdge(4, 5, 2.0);
  g.AddEdge(1, 4, 0.25);
  g.AddEdge(0, 3, 10.0);
  const std::vector<char> side = g.MinCut(6, 7);
  EXPECT_DOUBLE_EQ(g.FlowValue(), 1.75);
  EXPECT_TRUE(side[0] && side[1] && side[3] && side[6]);
  EXPECT_FALSE(side[2] || side[4] || side[5] || side[7]);
}

// A boundary across a bent tube, on a plane tilted against the mitre (1.6
// edge lengths off the crease at most), moves onto the mitre ring with the
// default band.
TEST(BoundaryRefinement, TiltedCutMovesOntoTheMitreCrease)
{
  const Elbow elbow = MitredElbow();
  const TriMeshTopology topo(elbow.M.V, elbow.M.F);
  const double h = MeanEdgeLength(topo);
  const Eigen::Vector3d tilted =
    Eigen::AngleAxisd(0.15, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()) * elbow.MitreNormal;
  SegmentLabels labels;
  labels.SeedIndex = { 0, 1 };
  for (Eigen::Index f = 0; f < elbow.M.F.rows(); ++f)
  {
    const Eigen::Vector3d c =
      (elbow.M.V.row(elbow.M.F(f, 0)) + elbow.M.V.row(elbow.M.F(f, 1)) + elbow.M.V.row(elbow.M.F(f, 2))).transpose() / 3.0;
    labels.FaceLabels.push_back(c.dot(tilted) > 0.0 ? 1 : 0);
  }
  labels.VertexLabels.assign(static_cast<size_t>(elbow.M.V.rows()), 0);
  MatchVertexLabels(topo, labels.FaceLabels, labels.VertexLabels);
  const double before = FarthestBoundaryVertex(topo, elbow, labels.FaceLabels);
  ASSERT_GT(before, 1.5 * h) << "the tilted cut should start off the crease";
  std::cout << "farthest boundary vertex from the crease before: " << before / h << " mean edge lengths\n";
  RefineBoundaries(topo, elbow.M.V, labels, SegmentationOptions().BoundaryRefinementRings);
  EXPECT_LE(FarthestBoundaryVertex(topo, elbow, labels.FaceLabels), 1e-9) << "mean edge length " << h;
  EXPECT_EQ(PiecesPerLabel(topo, labels.FaceLabels, 2), std::vector<int>({ 1, 1 }));
}

// The pipeline cut of the bent tube into two: with the default refinement
// every boundary vertex is within one edge length of the crease; without
// it the boundary follows the seeds' regions and leaves the crease.
TEST(BoundaryRefinement, PipelineBoundaryLiesOnTheCrease)
{
  const Elbow elbow = MitredElbow();
  const TriMeshTopology topo(elbow.M.V, elbow.M.F);
  const double h = MeanEdgeLength(topo);
  PipelineOptions refined;
  refined.Segmentation.NumberOfSegments = 2;
  PipelineOptions unrefined = refined;
  unrefined.Segmentation.BoundaryRefinementRings = 0;
  ASSERT_GT(refined.Segmentation.BoundaryRefinementRings, 0);
  const PipelineResult a = RunPipeline(elbow.M.V, elbow.M.F, unrefined);
  const PipelineResult b = RunPipeline(elbow.M.V, elbow.M.F, refined);
  ASSERT_EQ(a.Segmentation.NumberOfSegments, 2);
  ASSERT_EQ(b.Segmentation.NumberOfSegments, 2);
  const double off = FarthestBoundaryVertex(topo, elbow, a.Segmentation.FaceLabels);
  const double on = FarthestBoundaryVertex(topo, elbow, b.Segmentation.FaceLabels);
  std::cout << "farthest boundary vertex from the crease: unrefined " << off / h << ", refined " << on / h
            << " mean edge lengths\n";
  EXPECT_GT(off, h);
  EXPECT_LE(on, h);
}

// On shapes of many parts, the refinement keeps every segment, each in one
// face-connected piece, and the vertex labels on faces of their label.
TEST(BoundaryRefinement, KeepsSegmentsConnected)
{
  for (int k : { 3, 6 })
  {
    const ArmShape arms = SphereWithArms(k, 4);
    PipelineOptions o;
    o.Segmentation.BoundaryRefinementRings = 0;
    o.Segmentation.NumberOfSegments = 2 * k;
    const PipelineResult r = RunPipeline(arms.M.V, arms.M.F, o);
    const TriMeshTopology topo(arms.M.V, arms.M.F);
    SegmentLabels labels{ r.Segmentation.VertexLabels, r.Segmentation.FaceLabels, {} };
    labels.SeedIndex.resize(static_cast<size_t>(r.Segmentation.NumberOfSegments));
    RefineBoundaries(topo, arms.M.V, labels, 6);
    const std::vector<int> pieces = PiecesPerLabel(topo, labels.FaceLabels, r.Segmentation.NumberOfSegments);
    EXPECT_EQ(pieces, std::vector<int>(pieces.size(), 1)) << k << " arms";
    for (Index v = 0; v < topo.NumVertices(); ++v)
    {
      bool onItsFaces = false;
      for (Index f : topo.VertexFaces(v))
      {
        onItsFaces = onItsFaces || labels.FaceLabels[f] == labels.VertexLabels[v];
      }
      ASSERT_TRUE(onItsFaces) << "vertex " << v;
    }
  }
}
