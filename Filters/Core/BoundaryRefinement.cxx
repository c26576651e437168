// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/BoundaryRefinement.h"

#include "meshseg/FaceLabels.h"
#include "meshseg/MaxFlow.h"
#include "meshseg/RegionGraph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace meshseg
{

namespace
{

/// d(e) of the cut's cost between faces f and g: eta (1 - cos theta).
double AngularDistance(const TriMeshTopology& topo, const Points& V, Index f, Index g)
{
  const Triangles& F = topo.OrientedFaces();
  const Eigen::RowVector3d nf = topo.FaceNormals().row(f), ng = topo.FaceNormals().row(g);
  Eigen::RowVector3d cf = Eigen::RowVector3d::Zero(), cg = Eigen::RowVector3d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    cf += V.row(F(f, k));
    cg += V.row(F(g, k));
  }
  // Concave when the normals turn towards each other, as in BendAcross.
  const bool concave = (ng - nf).dot(cg - cf) < 0.0;
  return (concave ? 1.0 : ConvexEta) * (1.0 - std::clamp(nf.dot(ng), -1.0, 1.0));
}

/// The neighbouring pairs (a < b) of segments, in order, each with the
/// faces on its boundary (a face of a or b with a neighbour of the other
/// across an edge), sorted.
std::map<std::pair<Index, Index>, std::vector<Index>> BoundaryFacesByPair(
  const TriMeshTopology& topo, const std::vector<Index>& flab)
{
  std::map<std::pair<Index, Index>, std::vector<Index>> pairs;
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    const IndexRange ef = topo.EdgeFaces(e);
    for (Index i = 0; i < ef.size(); ++i)
    {
      for (Index j = i + 1; j < ef.size(); ++j)
      {
        const Index a = flab[ef[i]], b = flab[ef[j]];
        if (a != b)
        {
          std::vector<Index>& faces = pairs[{ std::min(a, b), std::max(a, b) }];
          faces.push_back(ef[i]);
          faces.push_back(ef[j]);
        }
      }
    }
  }
  for (auto& [pair, faces] : pairs)
  {
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  }
  return pairs;
}

/// Scratch space of one pair's refinement, reused across pairs.
struct Band
{
  std::vector<Index> Depth; ///< #F, face ring from the boundary; -1 outside
  std::vector<Index> Faces; ///< the band's faces; node i is Faces[i]
  std::vector<Index> Node;  ///< #F, node of a band face
};

/// The faces of a and b within `rings` rings of their shared boundary, whose
/// faces are among `candidates` (sorted).
void GrowBand(const TriMeshTopology& topo, const std::vector<Index>& flab, Index a, Index b, int rings,
  const std::vector<Index>& candidates, Band& band)
{
  const auto inPair = [&](Index g) { return flab[g] == a || flab[g] == b; };
  band.Faces.clear();
  for (Index f : candidates)
  {
    if (!inPair(f))
    {
      continue;
    }
    for (int k = 0; k < 3 && band.Depth[f] < 0; ++k)
    {
      for (Index g : topo.EdgeFaces(topo.FaceEdge(f, k)))
      {
        if (g != f && inPair(g) && flab[g] != flab[f])
        {
          band.Depth[f] = 0;
          band.Faces.push_back(f);
          break;
        }
      }
    }
  }
  for (size_t i = 0; i < band.Faces.size(); ++i)
  {
    const Index f = band.Faces[i];
    if (band.Depth[f] >= rings)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      for (Index g : topo.EdgeFaces(topo.FaceEdge(f, k)))
      {
        if (inPair(g) && band.Depth[g] < 0)
        {
          band.Depth[g] = band.Depth[f] + 1;
          band.Faces.push_back(g);
        }
      }
    }
  }
  for (size_t i = 0; i < band.Faces.size(); ++i)
  {
    band.Node[band.Faces[i]] = static_cast<Index>(i);
  }
}

/// The minimum cut between a's and b's faces outside the band; relabels
/// the band. False (labels unchanged) when a or b lies wholly in the band.
bool CutBand(const TriMeshTopology& topo, const Points& V, std::vector<Index>& flab, Index a, Index b, const Band& band)
{
  const Index n = static_cast<Index>(band.Faces.size());
  const Index source = n, sink = n + 1;
  MaxFlowGraph graph(n + 2);
  struct Crossing
  {
    Index F, G;
    double Length, D;
  };
  std::vector<Crossing> crossings;
  bool anchoredA = false, anchoredB = false;
  const double unlimited = std::numeric_limits<double>::infinity();
  for (Index i = 0; i < n; ++i)
  {
    const Index f = band.Faces[i];
    bool anchored = false;
    for (int k = 0; k < 3; ++k)
    {
      const Index e = topo.FaceEdge(f, k);
      for (Index g : topo.EdgeFaces(e))
      {
        if (g == f)
        {
          continue;
        }
        if (band.Depth[g] < 0)
        {
          anchored = anchored || flab[g] == flab[f];
        }
        else if (g > f)
        {
          crossings.push_back({ i, band.Node[g], topo.EdgeLength(e), AngularDistance(topo, V, f, g) });
        }
      }
    }
    if (anchored)
    {
      const bool inA = flab[f] == a;
      graph.AddEdge(inA ? source : sink, i, unlimited);
      (inA ? anchoredA : anchoredB) = true;
    }
  }
  if (!anchoredA || !anchoredB)
  {
    return false;
  }
  double meanD = 0.0;
  for (const Crossing& c : crossings)
  {
    meanD += c.D;
  }
  meanD /= std::max<size_t>(crossings.size(), 1);
  for (const Crossing& c : crossings)
  {
    graph.AddEdge(c.F, c.G, meanD > 0.0 ? c.Length / (1.0 + c.D / meanD) : c.Length);
  }
  const std::vector<char> sideA = graph.MinCut(source, sink);
  for (Index i = 0; i < n; ++i)
  {
    flab[band.Faces[i]] = sideA[i] ? a : b;
  }
  return true;
}

} // namespace

void RefineBoundaries(
  const TriMeshTopology& topo, const Points& V, SegmentLabels& labels, int rings, const ProgressCallback& progress)
{
  if (rings <= 0 || topo.NumFaces() == 0)
  {
    return;
  }
  std::vector<Index>& flab = labels.FaceLabels;
  Band band;
  band.Depth.assign(static_cast<size_t>(topo.NumFaces()), -1);
  band.Node.assign(static_cast<size_t>(topo.NumFaces()), -1);
  // A pair's boundary is where it was before any cut, or next to a face an
  // earlier pair's cut may have relabelled (a face of its band): the faces
  // looked at are those, not every face of the mesh for every pair.
  std::vector<Index> touched, candidates;
  std::vector<char> isTouched(static_cast<size_t>(topo.NumFaces()), 0);
  const auto pairs = BoundaryFacesByPair(topo, flab);
  ReportProgress(progress, 0.1);
  std::size_t done = 0;
  for (const auto& [pair, boundary] : pairs)
  {
    ReportProgress(progress, 0.1 + 0.8 * static_cast<double>(done++) / static_cast<double>(pairs.size()));
    const auto [a, b] = pair;
    candidates = boundary;
    candidates.insert(candidates.end(), touched.begin(), touched.end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    GrowBand(topo, flab, a, b, rings, candidates, band);
    if (!band.Faces.empty())
    {
      CutBand(topo, V, flab, a, b, band);
    }
    for (Index f : band.Faces)
    {
      band.Depth[f] = -1;
      for (int k = 0; k < 3; ++k)
      {
        for (Index g : topo.EdgeFaces(topo.FaceEdge(f, k)))
        {
          if (!isTouched[g])
          {
            isTouched[g] = 1;
            touched.push_back(g);
          }
        }
      }
    }
  }
  ReportProgress(progress, 0.9);
  ConnectFaceSegments(topo, static_cast<Index>(labels.SeedIndex.size()), flab, SubRange(progress, 0.9, 0.97));
  MatchVertexLabels(topo, flab, labels.VertexLabels);
  ReportProgress(progress, 1.0);
}

Index AbsorbSmallSegments(
  const TriMeshTopology& topo, SegmentLabels& labels, double fraction, const ProgressCallback& progress)
{
  const Index n = static_cast<Index>(labels.SeedIndex.size());
  if (!(fraction > 0.0) || n < 2)
  {
    return 0;
  }
  std::vector<Index>& flab = labels.FaceLabels;
  const LabelAreas areas = AreasOfLabels(topo, flab, n);
  ReportProgress(progress, 0.2);
  std::vector<double> area = areas.Area;
  std::vector<double> threshold(static_cast<size_t>(n));
  for (Index l = 0; l < n; ++l)
  {
    threshold[l] = fraction * areas.ComponentArea[l];
  }
  // The small-segment rule of the merge hierarchy, on the refined labels.
  RegionGraph graph(n);
  std::vector<RegionBoundary> boundaries = LabelBoundaries(topo, flab);
  ReportProgress(progress, 0.6);
  graph.Build(boundaries);
  Index removed = 0;
  for (Index small; (small = SmallestRegionBelow(graph, area, threshold)) >= 0; ++removed)
  {
    const Index into = graph.LongestBoundaryNeighbour(small);
    graph.Merge(small, into);
    area[into] += area[small];
    area[small] = 0.0;
  }
  if (removed == 0)
  {
    return 0;
  }
  std::vector<Index> renumber(static_cast<size_t>(n), -1), seedIndex;
  for (Index l = 0, k = 0; l < n; ++l)
  {
    if (graph.Find(l) == l)
    {
      renumber[l] = k++;
      seedIndex.push_back(labels.SeedIndex[l]);
    }
  }
  ReportProgress(progress, 0.8);
  for (Index& l : flab)
  {
    l = renumber[graph.Find(l)];
  }
  for (Index& l : labels.VertexLabels)
  {
    l = l >= 0 ? renumber[graph.Find(l)] : -1; // -1: in no face
  }
  labels.SeedIndex = std::move(seedIndex);
  return removed;
}

} // namespace meshseg
