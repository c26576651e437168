// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/SegmentationMetrics.h"

#include "meshseg/ShortestPaths.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <string>
#include <utility>

namespace meshseg
{

namespace
{

/// Maps arbitrary int labels to 0..K-1 (ordered by label value). Returns K.
int CompactLabels(const std::vector<int>& labels, std::vector<int>& compact)
{
  std::vector<int> values(labels);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  compact.resize(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    compact[i] = static_cast<int>(
      std::lower_bound(values.begin(), values.end(), labels[i]) - values.begin());
  }
  return static_cast<int>(values.size());
}

/// n choose 2 as a double (exact for n < 2^26, far beyond any mesh here).
inline double Choose2(double n)
{
  return 0.5 * n * (n - 1.0);
}

/// a / b with the convention 0 / 0 = 0 (empty or zero-area regions).
inline double SafeRatio(double a, double b)
{
  return b > 0.0 ? a / b : 0.0;
}

/// The contingency table of two labellings: the overlap (faces, area) of
/// segment i of S1 with segment j of S2, over the non-empty cells, and its
/// row and column sums.
struct Contingency
{
  int K1 = 0, K2 = 0;
  std::vector<int> CellRow, CellCol;
  std::vector<double> CellCount, CellArea;
  std::vector<double> RowCount, RowArea, ColCount, ColArea, RowMaxArea, ColMaxArea;
};

/// `l1`, `l2`: compact labels (0..k-1) of the faces, whose areas are `faceArea`.
Contingency BuildContingency(const std::vector<int>& l1, int k1, const std::vector<int>& l2, int k2,
  const std::vector<double>& faceArea)
{
  const std::size_t nf = faceArea.size();
  Contingency t;
  t.K1 = k1;
  t.K2 = k2;
  std::vector<int>& cellRow = t.CellRow;
  std::vector<int>& cellCol = t.CellCol;
  std::vector<double>& cellCount = t.CellCount;
  std::vector<double>& cellArea = t.CellArea;
  std::vector<std::int64_t> key(nf);
  for (std::size_t f = 0; f < nf; ++f)
  {
    key[f] = static_cast<std::int64_t>(l1[f]) * k2 + l2[f];
  }
  std::vector<Index> order(nf);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&key](Index a, Index b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;
  });
  // Cells: row, column, face count, area.
  std::size_t numCells = 0;
  for (std::size_t i = 0; i < nf; ++i)
  {
    numCells += (i == 0 || key[order[i]] != key[order[i - 1]]) ? 1 : 0;
  }
  cellRow.reserve(numCells);
  cellCol.reserve(numCells);
  cellCount.reserve(numCells);
  cellArea.reserve(numCells);
  for (std::size_t i = 0; i < nf;)
  {
    const std::int64_t kk = key[order[i]];
    double count = 0.0;
    double area = 0.0;
    std::size_t j = i;
    while (j < nf && key[order[j]] == kk)
    {
      count += 1.0;
      area += faceArea[order[j]];
      ++j;
    }
    cellRow.push_back(static_cast<int>(kk / k2));
    cellCol.push_back(static_cast<int>(kk % k2));
    cellCount.push_back(count);
    cellArea.push_back(area);
    i = j;
  }
  const std::size_t nc = cellRow.size();
  std::vector<double>& rowCount = t.RowCount;
  std::vector<double>& rowArea = t.RowArea;
  std::vector<double>& colCount = t.ColCount;
  std::vector<double>& colArea = t.ColArea;
  std::vector<double>& rowMaxArea = t.RowMaxArea;
  std::vector<double>& colMaxArea = t.ColMaxArea;
  rowCount.assign(k1, 0.0);
  rowArea.assign(k1, 0.0);
  colCount.assign(k2, 0.0);
  colArea.assign(k2, 0.0);
  rowMaxArea.assign(k1, 0.0);
  colMaxArea.assign(k2, 0.0);
  for (std::size_t c = 0; c < nc; ++c)
  {
    rowCount[cellRow[c]] += cellCount[c];
    rowArea[cellRow[c]] += cellArea[c];
    colCount[cellCol[c]] += cellCount[c];
    colArea[cellCol[c]] += cellArea[c];
    rowMaxArea[cellRow[c]] = std::max(rowMaxArea[cellRow[c]], cellArea[c]);
    colMaxArea[cellCol[c]] = std::max(colMaxArea[cellCol[c]], cellArea[c]);
  }
  return t;
}

// Hamming distance (area weighted). D_H(S1 => S2) = sum over the
// reference segments R2 of |R2 \ R1*|, R1* = the computed segment with the
// largest overlap area with R2 (which one wins a tie does not change the
// value). This is the missing rate Rm after division by the total area;
// swapping the roles gives the false alarm rate Rf. segEval computes the
// same (its values only differ by rounding, e.g. -4e-15 instead of 0).
void HammingRates(const Contingency& t, double totalArea, SegmentationMetrics& m)
{
  const int k1 = t.K1, k2 = t.K2;
  const std::vector<double>& rowMaxArea = t.RowMaxArea;
  const std::vector<double>& colMaxArea = t.ColMaxArea;
  double sumColMax = 0.0;
  for (int j = 0; j < k2; ++j)
  {
    sumColMax += colMaxArea[j];
  }
  double sumRowMax = 0.0;
  for (int i = 0; i < k1; ++i)
  {
    sumRowMax += rowMaxArea[i];
  }
  m.Rm = std::max(0.0, (totalArea - sumColMax) / totalArea);
  m.Rf = std::max(0.0, (totalArea - sumRowMax) / totalArea);
  m.HD = 0.5 * (m.Rm + m.Rf);
}

// 1 - Rand index over face pairs (face counts).
// Number of discordant pairs = sum_i C(a_i,2) + sum_j C(b_j,2)
//                              - 2 sum_ij C(n_ij,2).
void RandIndex(const Contingency& t, std::size_t nf, const MetricsOptions& options, SegmentationMetrics& m)
{
  const int k1 = t.K1, k2 = t.K2;
  const std::size_t nc = t.CellRow.size();
  const std::vector<double>& rowCount = t.RowCount;
  const std::vector<double>& colCount = t.ColCount;
  const std::vector<double>& cellCount = t.CellCount;
  const double n = static_cast<double>(nf);
  double s1 = 0.0, s2 = 0.0, s12 = 0.0;
  for (int i = 0; i < k1; ++i)
  {
    s1 += Choose2(rowCount[i]);
  }
  for (int j = 0; j < k2; ++j)
  {
    s2 += Choose2(colCount[j]);
  }
  for (std::size_t c = 0; c < nc; ++c)
  {
    s12 += Choose2(cellCount[c]);
  }
  const double discordant = std::max(0.0, s1 + s2 - 2.0 * s12);
  if (nf >= 2)
  {
    if (options.MatchReferenceQuirks)
    {
      // Quirk: segEval's 1 - RI is larger than the exact pair fraction by
      // the factor N/(N-1) (relative 1e-4 on a 10k-face mesh, up to 3e-4
      // absolute on the PSB), i.e. it divides by (N-1)^2/2 instead of
      // N(N-1)/2. Candidate denominators that differ by O(N) pairs, e.g.
      // N(N-2)/2, give the same values to the 6 digits segEval prints;
      // this one fits all 3,467 reference rows within 6e-7.
      m.RandIndexComplement = std::min(1.0, 2.0 * discordant / ((n - 1.0) * (n - 1.0)));
    }
    else
    {
      m.RandIndexComplement = std::min(1.0, discordant / Choose2(n));
    }
  }
}

// Consistency errors (Martin et al. 2001, as in Chen et al. 2009).
// For a face f in cell (i, j): E(S1,S2,f) = |R1(f) \ R2(f)| / |R1(f)| =
// (|row i| - |cell|) / |row i|, E(S2,S1,f) likewise with column j.
// GCE = min(sum_f E12, sum_f E21) / n, LCE = sum_f min(E12, E21) / n.
// Face-count variant: |.| = number of faces, each face weighs 1.
// Area variant (exact): |.| = area and the sums are surface integrals, i.e.
// each face weighs its area and the total is divided by the total area
// (E at a uniformly random point of the surface).
// Quirk (segEval): region sizes are areas, but each face weighs 1 and the
// total is divided by the number of faces (a uniformly random *face*); this
// reproduces segEval's area GCE/LCE exactly, the exact version differs by up
// to ~1e-3 on the PSB.
void ConsistencyErrors(const Contingency& t, std::size_t nf, double totalArea,
  const MetricsOptions& options, SegmentationMetrics& m)
{
  const std::size_t nc = t.CellRow.size();
  const std::vector<int>& cellRow = t.CellRow;
  const std::vector<int>& cellCol = t.CellCol;
  const std::vector<double>& cellCount = t.CellCount;
  const std::vector<double>& cellArea = t.CellArea;
  const std::vector<double>& rowCount = t.RowCount;
  const std::vector<double>& rowArea = t.RowArea;
  const std::vector<double>& colCount = t.ColCount;
  const std::vector<double>& colArea = t.ColArea;
  const double n = static_cast<double>(nf);
  const bool quirks = options.MatchReferenceQuirks;
  double g12f = 0.0, g21f = 0.0, lf = 0.0;
  double g12a = 0.0, g21a = 0.0, la = 0.0;
  for (std::size_t c = 0; c < nc; ++c)
  {
    const double e12f = SafeRatio(rowCount[cellRow[c]] - cellCount[c], rowCount[cellRow[c]]);
    const double e21f = SafeRatio(colCount[cellCol[c]] - cellCount[c], colCount[cellCol[c]]);
    g12f += cellCount[c] * e12f;
    g21f += cellCount[c] * e21f;
    lf += cellCount[c] * std::min(e12f, e21f);
    const double e12a =
      std::max(0.0, SafeRatio(rowArea[cellRow[c]] - cellArea[c], rowArea[cellRow[c]]));
    const double e21a =
      std::max(0.0, SafeRatio(colArea[cellCol[c]] - cellArea[c], colArea[cellCol[c]]));
    const double w = quirks ? cellCount[c] : cellArea[c];
    g12a += w * e12a;
    g21a += w * e21a;
    la += w * std::min(e12a, e21a);
  }
  m.GCEFaces = std::min(g12f, g21f) / n;
  m.LCEFaces = lf / n;
  const double total = quirks ? n : totalArea;
  m.GCE = std::min(g12a, g21a) / total;
  m.LCE = la / total;
}

} // namespace

SegmentationEvaluator::SegmentationEvaluator(const Points& V, const Triangles& F)
{
  const Index nv = static_cast<Index>(V.rows());
  const Index nf = static_cast<Index>(F.rows());
  if (nf < 1)
  {
    throw Error("SegmentationEvaluator: the mesh has no faces");
  }
  if (!V.allFinite())
  {
    throw Error("SegmentationEvaluator: vertex coordinates contain NaN or infinity");
  }
  for (Index f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (F(f, k) < 0 || F(f, k) >= nv)
      {
        throw Error("SegmentationEvaluator: face " + std::to_string(f) +
          " has vertex index " + std::to_string(F(f, k)) + " outside [0, " +
          std::to_string(nv) + ")");
      }
    }
  }
  this->NumVertices = nv;

  // Face areas, area-weighted centroid of the surface.
  this->FaceArea.resize(nf);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (Index f = 0; f < nf; ++f)
  {
    const Eigen::Vector3d a = V.row(F(f, 0)).transpose();
    const Eigen::Vector3d b = V.row(F(f, 1)).transpose();
    const Eigen::Vector3d c = V.row(F(f, 2)).transpose();
    const double af = 0.5 * (b - a).cross(c - a).norm();
    this->FaceArea[f] = af;
    area += af;
    centroid += af * (a + b + c) / 3.0;
  }
  if (!(area > 0.0) || !std::isfinite(area))
  {
    throw Error("SegmentationEvaluator: the mesh has zero (or non-finite) total area");
  }
  this->Area = area;
  centroid /= area;

  // Average radius: area-weighted mean distance from the face centroids to
  // the surface centroid. This is the "average Euclidean distance from a point
  // on the surface to the centroid of the entire surface" of Chen et al.,
  // discretised the way segEval does it (one sample per face, weighted by
  // area); verified against the segEval CD values.
  double radius = 0.0;
  for (Index f = 0; f < nf; ++f)
  {
    const Eigen::Vector3d fc =
      (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))).transpose() / 3.0;
    radius += this->FaceArea[f] * (fc - centroid).norm();
  }
  this->AvgRadius = radius / area;

  // Unique undirected edges with their incident faces: sort the 3F half-edges
  // by (min vertex, max vertex, face).
  struct HalfEdge
  {
    Index a, b, f;
  };
  std::vector<HalfEdge> he;
  he.reserve(3 * static_cast<std::size_t>(nf));
  for (Index f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index u = F(f, k);
      const Index w = F(f, (k + 1) % 3);
      if (u == w)
      {
        continue; // degenerate face side: not an edge
      }
      he.push_back({ std::min(u, w), std::max(u, w), f });
    }
  }
  std::sort(he.begin(), he.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.a != y.a ? x.a < y.a : (x.b != y.b ? x.b < y.b : x.f < y.f);
  });
  this->EdgeFaceOffset.push_back(0);
  for (std::size_t i = 0; i < he.size();)
  {
    std::size_t j = i;
    this->EdgeV0.push_back(he[i].a);
    this->EdgeV1.push_back(he[i].b);
    while (j < he.size() && he[j].a == he[i].a && he[j].b == he[i].b)
    {
      // The same face twice on one edge only happens for degenerate faces.
      if (j == i || he[j].f != he[j - 1].f)
      {
        this->EdgeFaces.push_back(he[j].f);
      }
      ++j;
    }
    this->EdgeFaceOffset.push_back(static_cast<Index>(this->EdgeFaces.size()));
    i = j;
  }

  // Vertex graph in CSR form with Euclidean edge lengths.
  const std::size_t ne = this->EdgeV0.size();
  this->GraphOffset.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (std::size_t e = 0; e < ne; ++e)
  {
    ++this->GraphOffset[this->EdgeV0[e] + 1];
    ++this->GraphOffset[this->EdgeV1[e] + 1];
  }
  std::partial_sum(this->GraphOffset.begin(), this->GraphOffset.end(), this->GraphOffset.begin());
  this->GraphNeighbor.resize(2 * ne);
  this->GraphLength.resize(2 * ne);
  std::vector<Index> fill(this->GraphOffset.begin(), this->GraphOffset.end() - 1);
  for (std::size_t e = 0; e < ne; ++e)
  {
    const Index a = this->EdgeV0[e];
    const Index b = this->EdgeV1[e];
    const double len = (V.row(a) - V.row(b)).norm();
    this->GraphNeighbor[fill[a]] = b;
    this->GraphLength[fill[a]++] = len;
    this->GraphNeighbor[fill[b]] = a;
    this->GraphLength[fill[b]++] = len;
  }
}

void SegmentationEvaluator::CutVertices(
  const std::vector<int>& labels, std::vector<char>& isCut) const
{
  // A cut edge is an edge whose incident faces do not all carry the same
  // label (for a manifold interior edge: its two faces differ). Boundary
  // edges (one face) are never cut edges.
  isCut.assign(static_cast<std::size_t>(this->NumVertices), 0);
  const std::size_t ne = this->EdgeV0.size();
  for (std::size_t e = 0; e < ne; ++e)
  {
    const Index begin = this->EdgeFaceOffset[e];
    const Index end = this->EdgeFaceOffset[e + 1];
    const int l0 = labels[this->EdgeFaces[begin]];
    for (Index k = begin + 1; k < end; ++k)
    {
      if (labels[this->EdgeFaces[k]] != l0)
      {
        isCut[this->EdgeV0[e]] = 1;
        isCut[this->EdgeV1[e]] = 1;
        break;
      }
    }
  }
}

void SegmentationEvaluator::DistanceToSet(
  const std::vector<char>& sources, const std::vector<char>& targets, std::vector<double>& dist) const
{
  // Multi-source Dijkstra along mesh edges (shortest edge paths approximate
  // geodesic distances, as in segEval). Only the distances of the target
  // vertices are needed: the search stops once all of them are settled
  // (other vertices may keep tentative distances).
  ShortestPathSearch search(this->NumVertices);
  Index remaining = 0;
  for (Index v = 0; v < this->NumVertices; ++v)
  {
    remaining += targets[v] ? 1 : 0;
    if (sources[v])
    {
      search.AddSource(v);
    }
  }
  if (remaining > 0)
  {
    search.Run(
      ArcGraph::FromArrays(this->GraphOffset, this->GraphNeighbor),
      [this](Index, Index arc) { return this->GraphLength[arc]; },
      [&](Index v, const PathCost&) { return !targets[v] || --remaining > 0; });
  }
  dist = search.Costs();
}

//------------------------------------------------------------------------------
void SegmentationEvaluator::CutDiscrepancy(const std::vector<int>& l1, const std::vector<int>& l2,
  const MetricsOptions& options, SegmentationMetrics& m) const
{
  std::vector<char> cut1, cut2;
  this->CutVertices(l1, cut1);
  this->CutVertices(l2, cut2);
  const bool any1 = std::find(cut1.begin(), cut1.end(), 1) != cut1.end();
  const bool any2 = std::find(cut2.begin(), cut2.end(), 1) != cut2.end();
  if (any1 && any2 && this->AvgRadius > 0.0)
  {
    std::vector<double> distTo2, distTo1;
    this->DistanceToSet(cut2, cut1, distTo2);
    this->DistanceToSet(cut1, cut2, distTo1);
    double sum12 = 0.0, sum21 = 0.0;
    double cnt12 = 0.0, cnt21 = 0.0;
    for (Index v = 0; v < this->NumVertices; ++v)
    {
      // Vertices that cannot reach the other cut are left out (see header).
      if (cut1[v] && std::isfinite(distTo2[v]))
      {
        sum12 += distTo2[v];
        cnt12 += 1.0;
      }
      if (cut2[v] && std::isfinite(distTo1[v]))
      {
        sum21 += distTo1[v];
        cnt21 += 1.0;
      }
    }
    if (options.MatchReferenceQuirks)
    {
      // Quirk: segEval pools both directions into a single mean, i.e.
      // (sum12 + sum21) / (|C1| + |C2|), instead of the paper's
      // DCD(S1=>S2) + DCD(S2=>S1). It matches all 3,017 defined PSB rows.
      if (cnt12 + cnt21 > 0.0)
      {
        m.CD = (sum12 + sum21) / (cnt12 + cnt21) / this->AvgRadius;
        m.CDDefined = true;
      }
    }
    else if (cnt12 > 0.0 || cnt21 > 0.0)
    {
      // Chen et al. 2009: CD = (DCD(S1=>S2) + DCD(S2=>S1)) / avgRadius with
      // DCD(S1=>S2) = mean over cut points of S1 of the distance to the cut
      // of S2.
      m.CD = (SafeRatio(sum12, cnt12) + SafeRatio(sum21, cnt21)) / this->AvgRadius;
      m.CDDefined = true;
    }
  }
}

SegmentationMetrics SegmentationEvaluator::Compare(const std::vector<int>& computed,
  const std::vector<int>& reference, const MetricsOptions& options) const
{
  const std::size_t nf = this->FaceArea.size();
  if (computed.size() != nf || reference.size() != nf)
  {
    throw Error("CompareSegmentations: the computed segmentation has " +
      std::to_string(computed.size()) + " labels and the reference " +
      std::to_string(reference.size()) + ", but the mesh has " + std::to_string(nf) + " faces");
  }
  std::vector<int> l1, l2;
  const int k1 = CompactLabels(computed, l1);
  const int k2 = CompactLabels(reference, l2);
  const Contingency table = BuildContingency(l1, k1, l2, k2, this->FaceArea);
  SegmentationMetrics m;
  HammingRates(table, this->Area, m);
  RandIndex(table, nf, options, m);
  ConsistencyErrors(table, nf, this->Area, options, m);
  this->CutDiscrepancy(l1, l2, options, m);
  return m;
}

SegmentationMetrics CompareSegmentations(const Points& V, const Triangles& F,
  const std::vector<int>& computed, const std::vector<int>& reference,
  const MetricsOptions& options)
{
  const SegmentationEvaluator evaluator(V, F);
  return evaluator.Compare(computed, reference, options);
}

} // namespace meshseg
