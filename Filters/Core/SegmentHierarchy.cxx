// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/SegmentHierarchy.h"

#include "meshseg/BoundaryWidening.h"
#include "meshseg/FaceLabels.h"
#include "meshseg/Parallel.h"
#include "meshseg/RegionGraph.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace meshseg
{

namespace
{

/// Face centroids, computed where they are needed: an array of them was the
/// largest of the merge order's on millions of faces.
struct FaceCentroids
{
  const Points& V;
  const Triangles& F;

  Eigen::RowVector3d operator()(Index f) const
  {
    return (this->V.row(this->F(f, 0)) + this->V.row(this->F(f, 1)) + this->V.row(this->F(f, 2))) / 3.0;
  }
};

/**
 * The faces around mesh edge `e` whose bend is measured: the faces with a
 * vertex of e, and with `radius` > 0 also the faces of fine segments a and b
 * reached from those through faces of the same segment whose centroids lie
 * within `radius` of e's midpoint and whose normals are within
 * BendReachMinCosine of the normal of that segment's face at e. `stamp` (one
 * entry per face, none equal to `mark` on entry) marks the faces taken.
 */
void FacesAroundEdge(const TriMeshTopology& topo, const Points& V, const FaceCentroids& centroids,
  const std::vector<Index>& faceLabels, Index e, Index a, Index b, double radius, std::vector<Index>& stamp,
  Index mark, std::vector<Index>& faces)
{
  faces.clear();
  for (Index v : topo.EdgeVertices(e))
  {
    for (Index f : topo.VertexFaces(v))
    {
      if (stamp[f] != mark)
      {
        stamp[f] = mark;
        faces.push_back(f);
      }
    }
  }
  if (!(radius > 0.0))
  {
    return;
  }
  const Eigen::RowVector3d middle = 0.5 * (V.row(topo.EdgeVertices(e)[0]) + V.row(topo.EdgeVertices(e)[1]));
  const double r2 = radius * radius;
  Eigen::RowVector3d sideNormal[2] = { Eigen::RowVector3d::Zero(), Eigen::RowVector3d::Zero() };
  for (Index f : topo.EdgeFaces(e))
  {
    if (faceLabels[f] == a || faceLabels[f] == b)
    {
      sideNormal[faceLabels[f] == a ? 0 : 1] = topo.FaceNormals().row(f);
    }
  }
  for (std::size_t next = 0; next < faces.size(); ++next)
  {
    const Index f = faces[next];
    if (faceLabels[f] != a && faceLabels[f] != b)
    {
      continue; // taken as a face around the edge, but not walked through
    }
    for (int k = 0; k < 3; ++k)
    {
      for (Index g : topo.EdgeFaces(topo.FaceEdge(f, k)))
      {
        if (stamp[g] != mark && faceLabels[g] == faceLabels[f] && (centroids(g) - middle).squaredNorm() <= r2 &&
          topo.FaceNormals().row(g).dot(sideNormal[faceLabels[g] == a ? 0 : 1]) >= BendReachMinCosine)
        {
          stamp[g] = mark;
          faces.push_back(g);
        }
      }
    }
  }
}

/**
 * The bend across mesh edge `e`, a cut between the faces of fine segments a
 * and b: the angle between the area-weighted normals of a's and of b's faces
 * among `faces` (FacesAroundEdge), positive when the two sides fold towards
 * each other (concave), (n_b - n_a).(c_b - c_a) < 0 with c the sides' area
 * centroids, negative when they fold away. Each side's normal is its own
 * faces' only, so that a crease that the cut touches at one end (where the
 * pieces of a flat disc meet its rim) does not bend the cut.
 */
double BendAcross(const TriMeshTopology& topo, const FaceCentroids& centroids, const std::vector<Index>& faceLabels,
  Index a, Index b, const std::vector<Index>& faces)
{
  Eigen::RowVector3d normal[2] = { Eigen::RowVector3d::Zero(), Eigen::RowVector3d::Zero() };
  Eigen::RowVector3d centroid[2] = { Eigen::RowVector3d::Zero(), Eigen::RowVector3d::Zero() };
  double area[2] = { 0.0, 0.0 };
  for (Index f : faces)
  {
    const int side = faceLabels[f] == a ? 0 : faceLabels[f] == b ? 1 : -1;
    const double A = topo.FaceAreas()[f];
    if (side < 0 || !(A > 0.0))
    {
      continue;
    }
    normal[side] += A * topo.FaceNormals().row(f);
    centroid[side] += A * centroids(f);
    area[side] += A;
  }
  const double na = normal[0].norm(), nb = normal[1].norm();
  if (!(area[0] > 0.0 && area[1] > 0.0 && na > 0.0 && nb > 0.0))
  {
    return 0.0;
  }
  const Eigen::RowVector3d ua = normal[0] / na, ub = normal[1] / nb;
  const Eigen::RowVector3d towards = centroid[1] / area[1] - centroid[0] / area[0];
  const double angle = std::acos(std::clamp(ua.dot(ub), -1.0, 1.0));
  return (ub - ua).dot(towards) < 0.0 ? angle : -angle;
}

/// The bends across a boundary edge at the merge score's reach and at the
/// neck test's (BendAcross, signed: concave positive).
struct EdgeBends
{
  double Reach = 0.0;
  double Local = 0.0;
};

/// A mesh edge between faces of two fine segments, as FineBoundaries
/// measures it: its segments, and for each of the two reaches the boundary
/// edge whose walk gives its bend (itself, or a sample near it).
struct BoundaryEdge
{
  Index Edge;
  Index A, B;
  std::size_t ReachFrom, LocalFrom;
  EdgeBends Bends;
};

/// The edges walked at each reach between one pair of fine segments, in
/// edge order (indices into FineBoundaries' boundary edges).
struct PairSamples
{
  std::vector<std::size_t> Reach, Local;
};

/// The boundaries between fine segments, one entry per mesh edge between
/// faces of two segments: its length, length times its concave bend and
/// length times its bend either way (BendAcross, over the faces within
/// `radiusFraction` times the square root of the segments' component area;
/// the same within NeckBendRadius for the Local terms). `convexBend` gets,
/// per fine segment, the sum over its inner mesh edges of length times the
/// dihedral angle, positive where convex and negative where concave. The
/// walks, the bulk of the work, are shared out among `threads`; which edges
/// are sampled depends on the edges' positions only, so the result does not
/// depend on the thread count.
std::vector<RegionBoundary> FineBoundaries(const TriMeshTopology& topo, const Points& V, const SegmentLabels& fine,
  const std::vector<double>& componentArea, double radiusFraction, int threads, const ProgressCallback& progress,
  std::vector<double>& convexBend)
{
  const Triangles& F = topo.OrientedFaces();
  const FaceCentroids centroids{ V, F };
  const auto middleOf = [&](Index e) {
    return Eigen::RowVector3d(0.5 * (V.row(topo.EdgeVertices(e)[0]) + V.row(topo.EdgeVertices(e)[1])));
  };
  // The boundary edges in edge order, and which of them are walked at each
  // reach: on a mesh whose edges are much shorter than a reach, an edge
  // takes the bend of one measured within BendSampleSpacing of it.
  std::vector<BoundaryEdge> edges;
  std::map<std::pair<Index, Index>, PairSamples> samples;
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    if (e % 65536 == 0)
    {
      ReportProgress(progress, 0.1 * static_cast<double>(e) / static_cast<double>(topo.NumEdges()));
    }
    const IndexRange ef = topo.EdgeFaces(e);
    if (ef.size() == 2 && fine.FaceLabels[ef[0]] == fine.FaceLabels[ef[1]])
    {
      const Eigen::RowVector3d nf = topo.FaceNormals().row(ef[0]), ng = topo.FaceNormals().row(ef[1]);
      const double turn = topo.EdgeLength(e) * std::acos(std::clamp(nf.dot(ng), -1.0, 1.0));
      // Convex when the normals turn away from each other, as in BendAcross.
      const bool convex = (ng - nf).dot(centroids(ef[1]) - centroids(ef[0])) >= 0.0;
      convexBend[fine.FaceLabels[ef[0]]] += convex ? turn : -turn;
    }
    for (Index k = 1; k < ef.size(); ++k)
    {
      const Index a = fine.FaceLabels[ef[0]], b = fine.FaceLabels[ef[k]];
      if (a == b)
      {
        continue;
      }
      const std::size_t self = edges.size();
      edges.push_back({ e, a, b, self, self, {} });
      const double scale = std::sqrt(componentArea[a]);
      PairSamples* pair = nullptr;
      const Eigen::RowVector3d middle = middleOf(e);
      // On edges as long as the spacing each edge is measured: there the
      // faces around the edge weigh in the bend, and they differ from edge
      // to edge.
      const auto sample = [&](double radius, std::vector<std::size_t> PairSamples::*list, std::size_t& from) {
        const double spacing = BendSampleSpacing * radius * scale;
        if (!(topo.EdgeLength(e) < 0.5 * spacing))
        {
          return;
        }
        if (!pair)
        {
          pair = &samples[std::minmax(a, b)];
        }
        std::vector<std::size_t>& taken = pair->*list;
        const auto near = std::find_if(taken.begin(), taken.end(), [&](std::size_t i) {
          return (middleOf(edges[i].Edge) - middle).squaredNorm() <= spacing * spacing;
        });
        if (near != taken.end())
        {
          from = *near;
        }
        else
        {
          taken.push_back(self);
        }
      };
      sample(radiusFraction, &PairSamples::Reach, edges.back().ReachFrom);
      sample(NeckBendRadius, &PairSamples::Local, edges.back().LocalFrom);
    }
  }
  ReportProgress(progress, 0.1);

  struct Scratch
  {
    std::vector<Index> Stamp, Faces;
    Index Mark = 0;
  };
  std::vector<Scratch> scratch(static_cast<std::size_t>(ResolveThreadCount(threads)));
  const Index count = static_cast<Index>(edges.size());
  ParallelFor(count, 256, threads, [&](const ParallelChunk& chunk) {
    Scratch& s = scratch[static_cast<std::size_t>(chunk.Worker)];
    if (s.Stamp.empty())
    {
      s.Stamp.assign(static_cast<std::size_t>(topo.NumFaces()), -1);
    }
    const auto bendWithin = [&](const BoundaryEdge& b, double radius) {
      FacesAroundEdge(topo, V, centroids, fine.FaceLabels, b.Edge, b.A, b.B, radius, s.Stamp, s.Mark++, s.Faces);
      return BendAcross(topo, centroids, fine.FaceLabels, b.A, b.B, s.Faces);
    };
    for (Index i = chunk.Begin; i < chunk.End; ++i)
    {
      BoundaryEdge& b = edges[static_cast<std::size_t>(i)];
      const double scale = std::sqrt(componentArea[b.A]);
      const bool local = b.LocalFrom == static_cast<std::size_t>(i);
      if (local)
      {
        b.Bends.Local = bendWithin(b, NeckBendRadius * scale);
      }
      if (b.ReachFrom == static_cast<std::size_t>(i))
      {
        b.Bends.Reach =
          local && radiusFraction == NeckBendRadius ? b.Bends.Local : bendWithin(b, radiusFraction * scale);
      }
    }
  }, SubRange(progress, 0.1, 1.0));

  std::vector<RegionBoundary> boundaries;
  boundaries.reserve(edges.size());
  for (const BoundaryEdge& b : edges)
  {
    const double length = topo.EdgeLength(b.Edge);
    const double reach = edges[b.ReachFrom].Bends.Reach, local = edges[b.LocalFrom].Bends.Local;
    boundaries.push_back({ b.A, b.B, length, length * std::max(reach, 0.0), length * std::abs(reach),
      length * std::max(local, 0.0), length * std::abs(local) });
  }
  return boundaries;
}

/**
 * The neighbouring pair of least score (see SegmentHierarchy.h); false when
 * no pair is left. With `widening` (past the automatic cut), the pair of
 * least score times the square root of the smaller segment's share of its
 * component's area instead, and a cut across a thin part is no neck.
 */
bool LeastScorePair(RegionGraph& graph, const std::vector<double>& area,
  const std::vector<double>& componentArea, double neckRatio, double convexWeight, BoundaryWidening* widening,
  Index& a, Index& b, double& score)
{
  const bool bySize = widening != nullptr;
  const BoundaryWidening::RegionOf region = [&graph](Index x) { return graph.Find(x); };
  a = -1;
  double least = 0.0;
  for (Index p = 0; p < static_cast<Index>(area.size()); ++p)
  {
    if (graph.Find(p) != p)
    {
      continue;
    }
    for (const RegionGraph::Link& l : graph.Neighbours(p))
    {
      if (l.To < p || l.Length <= 0.0)
      {
        continue;
      }
      const double smaller = std::min(area[p], area[l.To]);
      // No concave edge, or concave edges of at most a small share of the
      // bend both next to the boundary and at the reach (NeckConcaveShare):
      // on flat faces the bends are rounding noise of either sign, about
      // half of it concave, and which of those boundaries count as necks
      // decides the merge order there. An absolute tolerance (1e-3 rad)
      // left ties between zero-score pairs to the region ids, which cut CAD
      // boxes arbitrarily (Mech 0.089 -> 0.170 on the benchmark). With the
      // share next to the boundary alone, a teddy's limbs, slightly concave
      // at their junctions, merged into its body (Teddy 0.040 -> 0.058).
      const bool fewConcave = l.LocalConcavity <= 0.0 ||
        (l.LocalConcavity <= NeckConcaveShare * l.LocalBend && l.Concavity <= NeckConcaveShare * l.Bend);
      const bool smoothConvex = fewConcave && l.LocalBend <= NeckSmoothBend * l.Length;
      const bool narrow = l.Length < neckRatio * std::sqrt(smaller) && !smoothConvex;
      // The convex offset (MergeConvexWeight) is for bends that are
      // smooth, concave at the reach but not next to the boundary (across a
      // curved handle); a crease, as concave next to the boundary as at the
      // reach, keeps its whole concavity. It cancels concavity and no more:
      // a convex fold is no part boundary, but no better reason to merge
      // than a flat one. Past that, the convex half of a mitre crease
      // merged a tube's pieces across the mitre before the tube's own.
      const double convex = std::min(l.Bend - l.Concavity, l.Concavity);
      const double sharpness = l.Concavity > 0.0 ? std::clamp(l.LocalConcavity / l.Concavity, 0.0, 1.0) : 0.0;
      const double concavity = (l.Concavity - convexWeight * (1.0 - sharpness) * convex) / l.Length;
      const bool contact = l.Length < ContactRatio * std::sqrt(smaller);
      const auto keyOf = [&](double value) {
        return bySize && componentArea[p] > 0.0 ? value * std::sqrt(smaller / componentArea[p]) : value;
      };
      double value = narrow ? concavity + NeckPenalty : concavity + (contact ? ContactPenalty : 0.0);
      if (narrow && widening)
      {
        // Whether the surface widens is asked only where the answer can
        // make this pair the least: a walk per pair and merge was a few
        // percent of the time on millions of faces.
        const double thin = concavity + (contact ? ContactPenalty : 0.0);
        if ((a < 0 || keyOf(thin) <= least) && widening->Thin(p, l.To, l.Length, region))
        {
          value = thin;
        }
      }
      const double key = keyOf(value);
      // Ties by region ids, not by the order of the links (which follows
      // the edge numbering, and so the vertex order of the faces).
      if (a < 0 || key < least || (key == least && p == a && l.To < b))
      {
        least = key;
        score = value;
        a = p;
        b = l.To;
      }
    }
  }
  return a >= 0;
}

/**
 * The smallest segment that is hollow (see
 * SegmentationOptions::MergeHollowConvexity: its convex bend at most
 * `factor` times the square root of its area) and has a neighbour, and that
 * neighbour: the one across the least concave boundary (ties: smaller id);
 * false when there is none (or `factor` is 0).
 */
bool HollowSegment(RegionGraph& graph, const std::vector<double>& area, const std::vector<double>& convexBend,
  double factor, Index& hollow, Index& neighbour, double& concavity)
{
  hollow = -1;
  if (!(factor > 0.0))
  {
    return false;
  }
  for (Index p = 0; p < static_cast<Index>(area.size()); ++p)
  {
    if (graph.Find(p) == p && !graph.Neighbours(p).empty() && convexBend[p] <= factor * std::sqrt(area[p]) &&
      (hollow < 0 || area[p] < area[hollow]))
    {
      hollow = p;
    }
  }
  if (hollow < 0)
  {
    return false;
  }
  neighbour = -1;
  for (const RegionGraph::Link& l : graph.Neighbours(hollow))
  {
    const double c = l.Length > 0.0 ? l.Concavity / l.Length : 0.0;
    if (neighbour < 0 || c < concavity || (c == concavity && l.To < neighbour))
    {
      neighbour = l.To;
      concavity = c;
    }
  }
  return true;
}

} // namespace

std::vector<SegmentMerge> BuildMergeOrder(const TriMeshTopology& topo, const Points& V,
  const SegmentLabels& fine, const SegmentationOptions& options, Index& automaticMerges,
  const ProgressCallback& progress)
{
  const Index n = static_cast<Index>(fine.SeedIndex.size());
  LabelAreas areas = AreasOfLabels(topo, fine.FaceLabels, n);
  std::vector<double>& area = areas.Area;
  const std::vector<double>& segmentComponentArea = areas.ComponentArea;
  std::vector<double> threshold(static_cast<std::size_t>(n));
  for (Index p = 0; p < n; ++p)
  {
    threshold[p] = options.MinimumSegmentAreaFraction * segmentComponentArea[p];
  }
  RegionGraph graph(n);
  std::vector<double> convexBend(static_cast<std::size_t>(n), 0.0);
  std::vector<RegionBoundary> boundaries =
    FineBoundaries(topo, V, fine, segmentComponentArea, options.MergeBendRadius, options.NumberOfThreads,
      SubRange(progress, 0.0, 0.8), convexBend);
  graph.Build(boundaries);
  BoundaryWidening widening(topo, V, fine.FaceLabels, n, ThinPartWidening);
  ReportProgress(progress, 0.85);

  std::vector<SegmentMerge> order;
  automaticMerges = -1;
  for (;;)
  {
    ReportProgress(progress, 0.85 + 0.15 * static_cast<double>(order.size()) / static_cast<double>(std::max<Index>(n, 1)));
    SegmentMerge m;
    const Index small = SmallestRegionBelow(graph, area, threshold);
    if (small >= 0)
    {
      m = { graph.LongestBoundaryNeighbour(small), small, -1.0 };
    }
    else
    {
      Index a = -1, b = -1;
      double score = 0.0;
      // Past the automatic cut, small parts merge first (see the header).
      const bool pastAutomatic = automaticMerges >= 0;
      if (!LeastScorePair(graph, area, segmentComponentArea, options.MergeNeckRatio, options.MergeConvexWeight,
            pastAutomatic ? &widening : nullptr, a, b, score))
      {
        break;
      }
      if (!pastAutomatic && !(score < options.MergeConcavityThreshold))
      {
        // At the automatic cut, hollow segments are no parts: they join
        // their neighbours first (see the header), unless merging is off.
        const double hollow = options.MergeConcavityThreshold > 0.0 ? options.MergeHollowConvexity : 0.0;
        if (!HollowSegment(graph, area, convexBend, hollow, a, b, score))
        {
          automaticMerges = static_cast<Index>(order.size());
          LeastScorePair(graph, area, segmentComponentArea, options.MergeNeckRatio, options.MergeConvexWeight,
            &widening, a, b, score);
        }
      }
      // The larger segment absorbs the smaller (ties: the smaller id stays).
      if (area[b] > area[a])
      {
        std::swap(a, b);
      }
      m = { a, b, score };
    }
    convexBend[m.Into] += convexBend[m.From];
    for (const RegionGraph::Link& l : graph.Neighbours(m.From))
    {
      if (l.To == m.Into)
      {
        convexBend[m.Into] += l.Bend - 2.0 * l.Concavity; // their boundary's convex part less its concave part
      }
    }
    graph.Merge(m.From, m.Into);
    widening.Forget(m.Into);
    widening.Forget(m.From);
    area[m.Into] += area[m.From];
    area[m.From] = 0.0;
    order.push_back(m);
  }
  if (automaticMerges < 0)
  {
    automaticMerges = static_cast<Index>(order.size());
  }
  return order;
}

SegmentLabels CutMergeOrder(
  const SegmentLabels& fine, const std::vector<SegmentMerge>& order, Index merges)
{
  const Index n = static_cast<Index>(fine.SeedIndex.size());
  // Which element represents a set does not matter: the labels below are
  // ordered by seed and vertex.
  UnionFind sets(n);
  const auto find = [&sets](Index x) { return sets.Find(x); };
  for (Index k = 0; k < merges && k < static_cast<Index>(order.size()); ++k)
  {
    sets.Unite(order[k].From, order[k].Into);
  }
  // Each segment: its smallest seed index and smallest vertex id.
  std::vector<Index> seedIndex(static_cast<std::size_t>(n), -1);
  std::vector<Index> minVertex(static_cast<std::size_t>(n), -1);
  for (Index p = 0; p < n; ++p)
  {
    const Index r = find(p);
    const Index s = fine.SeedIndex[p];
    if (s >= 0 && (seedIndex[r] < 0 || s < seedIndex[r]))
    {
      seedIndex[r] = s;
    }
  }
  for (Index v = 0; v < static_cast<Index>(fine.VertexLabels.size()); ++v)
  {
    if (fine.VertexLabels[v] < 0)
    {
      continue; // a vertex in no face
    }
    const Index r = find(fine.VertexLabels[v]);
    if (minVertex[r] < 0)
    {
      minVertex[r] = v;
    }
  }
  std::vector<Index> roots;
  for (Index p = 0; p < n; ++p)
  {
    if (find(p) == p)
    {
      roots.push_back(p);
    }
  }
  // Segments with seeds by their first seed, then seedless ones by their
  // smallest vertex id.
  std::sort(roots.begin(), roots.end(), [&](Index a, Index b) {
    const bool sa = seedIndex[a] >= 0, sb = seedIndex[b] >= 0;
    if (sa != sb)
    {
      return sa;
    }
    return sa ? seedIndex[a] < seedIndex[b] : minVertex[a] < minVertex[b];
  });
  std::vector<Index> label(static_cast<std::size_t>(n), -1);
  SegmentLabels out;
  for (std::size_t i = 0; i < roots.size(); ++i)
  {
    label[roots[i]] = static_cast<Index>(i);
    out.SeedIndex.push_back(seedIndex[roots[i]]);
  }
  out.VertexLabels.reserve(fine.VertexLabels.size());
  for (Index l : fine.VertexLabels)
  {
    out.VertexLabels.push_back(l >= 0 ? label[find(l)] : -1);
  }
  out.FaceLabels.reserve(fine.FaceLabels.size());
  for (Index l : fine.FaceLabels)
  {
    out.FaceLabels.push_back(label[find(l)]);
  }
  return out;
}

Index MergesForSegments(Index fineSegments, const std::vector<SegmentMerge>& order, Index segments)
{
  const Index wanted = fineSegments - segments;
  return std::max<Index>(0, std::min<Index>(wanted, static_cast<Index>(order.size())));
}

} // namespace meshseg
