// SPDX-License-Identifier: BSD-3-Clause
// Tests of meshseg/SegmentationMetrics.h: analytic cases, invariants, and the
// Princeton Segmentation Benchmark's own segEval values (if the data exists).
#include "meshseg/SegmentationMetrics.h"

#include "meshseg/BenchmarkData.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <cstdio>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

using meshseg::CompareSegmentations;
using meshseg::MetricsOptions;
using meshseg::SegmentationEvaluator;
using meshseg::SegmentationMetrics;
namespace mt = meshseg::testing;

namespace
{

MetricsOptions Quirks()
{
  MetricsOptions o;
  o.MatchReferenceQuirks = true;
  return o;
}

/// Face centroid x coordinate.
double CentroidX(const mt::Mesh& m, Eigen::Index f)
{
  return (m.V(m.F(f, 0), 0) + m.V(m.F(f, 1), 0) + m.V(m.F(f, 2), 0)) / 3.0;
}

/// Labels faces of a planar grid by vertical strips: label = #cuts left of it.
std::vector<int> Strips(const mt::Mesh& m, const std::vector<double>& cuts)
{
  std::vector<int> l(static_cast<size_t>(m.F.rows()));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const double x = CentroidX(m, f);
    l[f] = static_cast<int>(std::count_if(cuts.begin(), cuts.end(), [x](double c) { return x > c; }));
  }
  return l;
}

/// Some deterministic multi-segment labeling of any mesh (by octant of the
/// face centroid) with non-contiguous label values.
std::vector<int> Octants(const mt::Mesh& m, const Eigen::RowVector3d& c)
{
  std::vector<int> l(static_cast<size_t>(m.F.rows()));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const Eigen::RowVector3d p = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))) / 3.0;
    l[f] = 7 * ((p(0) > c(0)) + 2 * (p(1) > c(1)) + 4 * (p(2) > c(2))) - 3;
  }
  return l;
}

void ExpectAllZero(const SegmentationMetrics& r)
{
  EXPECT_NEAR(r.HD, 0.0, 1e-14);
  EXPECT_NEAR(r.Rm, 0.0, 1e-14);
  EXPECT_NEAR(r.Rf, 0.0, 1e-14);
  EXPECT_NEAR(r.RandIndexComplement, 0.0, 1e-14);
  EXPECT_NEAR(r.GCE, 0.0, 1e-14);
  EXPECT_NEAR(r.LCE, 0.0, 1e-14);
  EXPECT_NEAR(r.GCEFaces, 0.0, 1e-14);
  EXPECT_NEAR(r.LCEFaces, 0.0, 1e-14);
  if (r.CDDefined)
  {
    EXPECT_NEAR(r.CD, 0.0, 1e-14);
  }
}

void ExpectSame(const SegmentationMetrics& a, const SegmentationMetrics& b, double tol)
{
  EXPECT_EQ(a.CDDefined, b.CDDefined);
  EXPECT_NEAR(a.CD, b.CD, tol);
  EXPECT_NEAR(a.HD, b.HD, tol);
  EXPECT_NEAR(a.Rm, b.Rm, tol);
  EXPECT_NEAR(a.Rf, b.Rf, tol);
  EXPECT_NEAR(a.RandIndexComplement, b.RandIndexComplement, tol);
  EXPECT_NEAR(a.GCE, b.GCE, tol);
  EXPECT_NEAR(a.LCE, b.LCE, tol);
  EXPECT_NEAR(a.GCEFaces, b.GCEFaces, tol);
  EXPECT_NEAR(a.LCEFaces, b.LCEFaces, tol);
}

} // namespace

TEST(SegmentationMetrics, SelfComparisonIsZero)
{
  const mt::Mesh m = mt::Icosphere(1.0, 3);
  const std::vector<int> l = Octants(m, Eigen::RowVector3d(0.1, -0.2, 0.05));
  for (bool quirks : { false, true })
  {
    MetricsOptions o;
    o.MatchReferenceQuirks = quirks;
    const SegmentationMetrics r = CompareSegmentations(m.V, m.F, l, l, o);
    EXPECT_TRUE(r.CDDefined);
    ExpectAllZero(r);
  }
}

TEST(SegmentationMetrics, LabelPermutationChangesNothing)
{
  const mt::Mesh m = mt::Torus(2.0, 0.7, 40, 16);
  const std::vector<int> a = Octants(m, Eigen::RowVector3d(0.3, 0.1, 0.0));
  const std::vector<int> b = Octants(m, Eigen::RowVector3d(-0.5, 0.4, 0.2));
  // Relabel with a non-monotone, non-contiguous map (including negatives and
  // large values).
  auto relabel = [](std::vector<int> l, int mul, int add) {
    for (int& x : l)
    {
      x = (x * mul) ^ add;
    }
    return l;
  };
  const std::vector<int> a2 = relabel(a, -1000003, 0x5a5a5a);
  const std::vector<int> b2 = relabel(b, 7919, -12345);
  const SegmentationEvaluator ev(m.V, m.F);
  for (bool quirks : { false, true })
  {
    MetricsOptions o;
    o.MatchReferenceQuirks = quirks;
    const SegmentationMetrics r1 = ev.Compare(a, b, o);
    const SegmentationMetrics r2 = ev.Compare(a2, b2, o);
    ExpectSame(r1, r2, 1e-14);
    EXPECT_GT(r1.HD, 0.01); // the two labelings really differ
    EXPECT_TRUE(r1.CDDefined);
    EXPECT_GT(r1.CD, 0.0);
  }
}

TEST(SegmentationMetrics, SwappingArgumentsSwapsRmRf)
{
  const mt::Mesh m = mt::Icosphere(1.0, 3);
  const std::vector<int> a = Octants(m, Eigen::RowVector3d(0.2, 0.0, -0.3));
  std::vector<int> b(a.size());
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    b[f] = m.V(m.F(f, 0), 2) > 0.4 ? 1 : 0; // a polar cap vs the rest
  }
  const SegmentationEvaluator ev(m.V, m.F);
  for (bool quirks : { false, true })
  {
    MetricsOptions o;
    o.MatchReferenceQuirks = quirks;
    const SegmentationMetrics ab = ev.Compare(a, b, o);
    const SegmentationMetrics ba = ev.Compare(b, a, o);
    EXPECT_NEAR(ab.Rm, ba.Rf, 1e-14);
    EXPECT_NEAR(ab.Rf, ba.Rm, 1e-14);
    EXPECT_GT(std::abs(ab.Rm - ab.Rf), 1e-3); // not trivially equal
    EXPECT_NEAR(ab.HD, ba.HD, 1e-14);
    EXPECT_NEAR(ab.RandIndexComplement, ba.RandIndexComplement, 1e-14);
    EXPECT_NEAR(ab.GCE, ba.GCE, 1e-14);
    EXPECT_NEAR(ab.LCE, ba.LCE, 1e-14);
    EXPECT_NEAR(ab.GCEFaces, ba.GCEFaces, 1e-14);
    EXPECT_NEAR(ab.LCEFaces, ba.LCEFaces, 1e-14);
    EXPECT_NEAR(ab.CD, ba.CD, 1e-12);
    // LCE <= GCE always (min of sums >= sum of mins).
    EXPECT_LE(ab.LCE, ab.GCE + 1e-15);
    EXPECT_LE(ab.LCEFaces, ab.GCEFaces + 1e-15);
  }
}

TEST(SegmentationMetrics, OneSegmentVersusKSegmentsClosedForm)
{
  // Grid with equal-area strips: the overlap of "everything" with k strips of
  // face counts b_j gives 1 - RI = 1 - sum_j C(b_j,2) / C(N,2) exactly.
  const mt::Mesh m = mt::PlanarGrid(30, 10, 3.0, 1.0);
  const std::vector<double> cuts = { 0.5, 1.2, 2.0 }; // strip widths 0.5 0.7 0.8 1.0
  const std::vector<int> strips = Strips(m, cuts);
  const std::vector<int> one(strips.size(), 42);
  std::map<int, double> count;
  for (int l : strips)
  {
    count[l] += 1.0;
  }
  const double n = static_cast<double>(strips.size());
  double same = 0.0;
  for (const auto& kv : count)
  {
    same += kv.second * (kv.second - 1) / 2;
  }
  const double pairs = n * (n - 1) / 2;
  const SegmentationMetrics r = CompareSegmentations(m.V, m.F, one, strips);
  EXPECT_NEAR(r.RandIndexComplement, 1.0 - same / pairs, 1e-14);
  // segEval's value: N/(N-1) times the exact one.
  const SegmentationMetrics q = CompareSegmentations(m.V, m.F, one, strips, Quirks());
  EXPECT_NEAR(q.RandIndexComplement, (1.0 - same / pairs) * n / (n - 1), 1e-14);

  // Hamming: S1 = one segment covers every reference segment: Rm = 0;
  // Rf = 1 - (largest strip area) / area = 1 - 1.0 / 3.0.
  EXPECT_NEAR(r.Rm, 0.0, 1e-14);
  EXPECT_NEAR(r.Rf, 1.0 - 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.HD, 0.5 * (1.0 - 1.0 / 3.0), 1e-12);
  // S1 is coarser everywhere, the errors of one direction vanish.
  EXPECT_NEAR(r.GCE, 0.0, 1e-14);
  EXPECT_NEAR(r.LCE, 0.0, 1e-14);
  EXPECT_NEAR(r.GCEFaces, 0.0, 1e-14);
  EXPECT_FALSE(r.CDDefined); // one side has no cut
  EXPECT_FALSE(q.CDDefined);
}

TEST(SegmentationMetrics, ConsistencyErrorsClosedForm)
{
  // Two crossing binary splits of a unit square grid: S1 splits at x = 0.3,
  // S2 at y = 0.6. Area-weighted E(S1,S2,p) for a face in cell (i,j) is
  // 1 - |cell| / |row|, so
  //   sum_p E12 = sum_cells |cell| (1 - |cell| / |row|), etc.
  const mt::Mesh m = mt::PlanarGrid(20, 20, 1.0, 1.0);
  std::vector<int> s1(m.F.rows()), s2(m.F.rows());
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const double x = CentroidX(m, f);
    const double y = (m.V(m.F(f, 0), 1) + m.V(m.F(f, 1), 1) + m.V(m.F(f, 2), 1)) / 3.0;
    s1[f] = x > 0.3;
    s2[f] = y > 0.6;
  }
  const double xs[2] = { 0.3, 0.7 }, ys[2] = { 0.6, 0.4 };
  double e12 = 0.0, e21 = 0.0, lce = 0.0;
  for (double x : xs)
  {
    for (double y : ys)
    {
      const double cell = x * y;
      const double a = 1.0 - cell / x; // row = x (S1 segment area)
      const double b = 1.0 - cell / y; // column = y
      e12 += cell * a;
      e21 += cell * b;
      lce += cell * std::min(a, b);
    }
  }
  const SegmentationMetrics r = CompareSegmentations(m.V, m.F, s1, s2);
  EXPECT_NEAR(r.GCE, std::min(e12, e21), 1e-12);
  EXPECT_NEAR(r.LCE, lce, 1e-12);
  // Uniform grid: every face has the same area, so face-count = area variant.
  EXPECT_NEAR(r.GCEFaces, r.GCE, 1e-12);
  EXPECT_NEAR(r.LCEFaces, r.LCE, 1e-12);
  // Hamming: each S2 segment's best S1 match is the x > 0.3 half (0.7 wide).
  EXPECT_NEAR(r.Rm, 0.3, 1e-12);
  EXPECT_NEAR(r.Rf, 0.4, 1e-12);
}

TEST(SegmentationMetrics, AreaConsistencyErrorsOnNonUniformFaces)
{
  // Grid stretched in x (x_i = (i/20)^2), so face areas vary. S1 splits at
  // x = x_6 = 0.09, S2 at y = 0.6 (both on grid lines). For a face in block
  // (a, b) (a = width, b = height of its S1 / S2 part) the area errors are
  // E12 = 1 - b and E21 = 1 - a.
  mt::Mesh m = mt::PlanarGrid(20, 10, 1.0, 1.0);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
  {
    m.V(i, 0) = m.V(i, 0) * m.V(i, 0);
  }
  std::vector<int> s1(m.F.rows()), s2(m.F.rows());
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const double y = (m.V(m.F(f, 0), 1) + m.V(m.F(f, 1), 1) + m.V(m.F(f, 2), 1)) / 3.0;
    s1[f] = CentroidX(m, f) > 0.09;
    s2[f] = y > 0.6;
  }
  const double a[2] = { 0.09, 0.91 }, b[2] = { 0.6, 0.4 };
  const double cellsA[2] = { 6, 14 }, cellsB[2] = { 6, 4 }; // grid cells per part
  double i12 = 0, i21 = 0, il = 0, c12 = 0, c21 = 0, cl = 0;
  for (int p = 0; p < 2; ++p)
  {
    for (int q = 0; q < 2; ++q)
    {
      const double e12 = 1.0 - b[q], e21 = 1.0 - a[p];
      const double area = a[p] * b[q], faces = 2.0 * cellsA[p] * cellsB[q];
      i12 += area * e12;
      i21 += area * e21;
      il += area * std::min(e12, e21);
      c12 += faces * e12;
      c21 += faces * e21;
      cl += faces * std::min(e12, e21);
    }
  }
  const double n = static_cast<double>(m.F.rows());
  const SegmentationEvaluator ev(m.V, m.F);
  const SegmentationMetrics exact = ev.Compare(s1, s2);
  const SegmentationMetrics q = ev.Compare(s1, s2, Quirks());
  EXPECT_NEAR(exact.GCE, std::min(i12, i21), 1e-12);
  EXPECT_NEAR(exact.LCE, il, 1e-12);
  EXPECT_NEAR(q.GCE, std::min(c12, c21) / n, 1e-12);
  EXPECT_NEAR(q.LCE, cl / n, 1e-12);
  EXPECT_GT(std::abs(exact.GCE - q.GCE), 1e-3); // the test separates the two
}

TEST(SegmentationMetrics, CutDiscrepancyOfParallelCuts)
{
  // Vertical cuts at x = 1.0 (S1) and x = 1.5 (S2) on a 3 x 1 grid with cell
  // 0.1: every cut vertex is 0.5 from the other cut along a grid row, which is
  // also the shortest edge path. Exact (paper): (0.5 + 0.5) / avgRadius;
  // segEval: pooled mean 0.5 / avgRadius.
  const mt::Mesh m = mt::PlanarGrid(30, 10, 3.0, 1.0);
  const std::vector<int> s1 = Strips(m, { 1.0 });
  const std::vector<int> s2 = Strips(m, { 1.5 });
  const SegmentationEvaluator ev(m.V, m.F);
  // Average radius by independent numerical integration over the face
  // centroids of a uniform grid: mean distance of the face centroids to (1.5, 0.5).
  double rad = 0.0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const Eigen::RowVector3d p = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))) / 3.0;
    rad += (p - Eigen::RowVector3d(1.5, 0.5, 0.0)).norm();
  }
  rad /= static_cast<double>(m.F.rows());
  EXPECT_NEAR(ev.AverageRadius(), rad, 1e-12);
  EXPECT_NEAR(ev.TotalArea(), 3.0, 1e-12);
  const SegmentationMetrics exact = ev.Compare(s1, s2);
  const SegmentationMetrics q = ev.Compare(s1, s2, Quirks());
  ASSERT_TRUE(exact.CDDefined);
  ASSERT_TRUE(q.CDDefined);
  EXPECT_NEAR(exact.CD * rad, 1.0, 1e-12);
  EXPECT_NEAR(q.CD * rad, 0.5, 1e-12);

  // Unequal cut lengths: S2 has two cuts (x = 1.5 and x = 2.5), S1 one. From
  // S1's cut (11 vertices) the distance is 0.5; from S2's 22 vertices it is
  // 0.5 (x = 1.5) and 1.5 (x = 2.5). Exact: 0.5 + 1.0; pooled: (11*0.5 + 11*0.5
  // + 11*1.5) / 33.
  const std::vector<int> s3 = Strips(m, { 1.5, 2.5 });
  const SegmentationMetrics e3 = ev.Compare(s1, s3);
  const SegmentationMetrics q3 = ev.Compare(s1, s3, Quirks());
  EXPECT_NEAR(e3.CD * rad, 1.5, 1e-12);
  EXPECT_NEAR(q3.CD * rad, (11 * 0.5 + 11 * 0.5 + 11 * 1.5) / 33.0, 1e-12);
}

TEST(SegmentationMetrics, EveryFaceBaseline)
{
  // S1 = one segment per face: Rf = 0 (each face lies in one reference
  // segment), Rm = 1 - sum_j max face area in R2_j / area; GCE = LCE = 0.
  const mt::Mesh m = mt::PlanarGrid(10, 10, 1.0, 1.0, 0.3, true, 5); // jittered
  std::vector<int> every(m.F.rows());
  std::iota(every.begin(), every.end(), 0);
  const std::vector<int> strips = Strips(m, { 0.45 });
  const SegmentationEvaluator ev(m.V, m.F);
  const SegmentationMetrics r = ev.Compare(every, strips);
  EXPECT_NEAR(r.Rf, 0.0, 1e-14);
  double maxArea[2] = { 0.0, 0.0 };
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const Eigen::RowVector3d p0 = m.V.row(m.F(f, 0));
    const double a = 0.5 * (m.V.row(m.F(f, 1)) - p0).cross(m.V.row(m.F(f, 2)) - p0).norm();
    maxArea[strips[f]] = std::max(maxArea[strips[f]], a);
  }
  EXPECT_NEAR(r.Rm, 1.0 - (maxArea[0] + maxArea[1]) / ev.TotalArea(), 1e-12);
  EXPECT_NEAR(r.GCE, 0.0, 1e-14);
  EXPECT_NEAR(r.LCEFaces, 0.0, 1e-14);
  EXPECT_TRUE(r.CDDefined);
}

TEST(SegmentationMetrics, DisconnectedMeshAndUnreachableCuts)
{
  // Two spheres; S1 cuts only sphere A, S2 only sphere B: no cut vertex can
  // reach the other cut, CD is undefined (and never inf / NaN).
  const mt::Mesh m = mt::TwoDisjointSpheres(2);
  const int nA = 20 * 16;
  std::vector<int> s1(m.F.rows(), 0), s2(m.F.rows(), 0);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const bool top = m.V(m.F(f, 0), 2) > 0.0;
    if (f < nA)
    {
      s1[f] = top;
    }
    else
    {
      s2[f] = top;
    }
  }
  const SegmentationMetrics r = CompareSegmentations(m.V, m.F, s1, s2);
  EXPECT_FALSE(r.CDDefined);
  EXPECT_TRUE(std::isfinite(r.CD));
  EXPECT_TRUE(std::isfinite(r.HD));
}

TEST(SegmentationMetrics, InvalidInputThrows)
{
  const mt::Mesh m = mt::Icosphere(1.0, 1);
  std::vector<int> l(m.F.rows(), 0);
  std::vector<int> shorter(m.F.rows() - 1, 0);
  EXPECT_THROW(CompareSegmentations(m.V, m.F, l, shorter), meshseg::Error);
  EXPECT_THROW(CompareSegmentations(m.V, m.F, shorter, l), meshseg::Error);
  meshseg::Triangles bad = m.F;
  bad(3, 1) = static_cast<meshseg::Index>(m.V.rows());
  EXPECT_THROW(CompareSegmentations(m.V, bad, l, l), meshseg::Error);
  meshseg::Points nanV = m.V;
  nanV(2, 0) = std::nan("");
  EXPECT_THROW(CompareSegmentations(nanV, m.F, l, l), meshseg::Error);
  EXPECT_THROW(SegmentationEvaluator(m.V, meshseg::Triangles(0, 3)), meshseg::Error);
  meshseg::Points flat = meshseg::Points::Zero(m.V.rows(), 3);
  EXPECT_THROW(SegmentationEvaluator(flat, m.F), meshseg::Error);
}

// ---------------------------------------------------------------------------
// Princeton Segmentation Benchmark: every row of the segEval reference.

namespace
{

std::vector<int> PsbLabels(const std::string& dir, const std::string& model, const std::string& name,
  Eigen::Index nf)
{
  std::vector<int> l;
  if (name == "None")
  {
    l.assign(static_cast<size_t>(nf), 0);
  }
  else if (name == "EveryFace")
  {
    l.resize(static_cast<size_t>(nf));
    std::iota(l.begin(), l.end(), 0);
  }
  else
  {
    l = meshseg::benchmark::ReadSegFile(dir + "/seg/Benchmark/" + model + "/" + name + ".seg");
  }
  return l;
}

} // namespace

TEST(SegmentationMetrics, MatchesSegEvalOnPSB)
{
  const std::string dir = mt::SharedDataDir() + "/data/psb";
  std::ifstream tsv(dir + "/reference/segeval_pairs.tsv");
  if (!tsv)
  {
    GTEST_SKIP() << "PSB reference data not found at " << dir
                 << " (set MESHSEG_SHARED_DIR to the folder holding data/psb)";
  }
  std::string line;
  std::getline(tsv, line); // header
  std::string currentModel;
  std::unique_ptr<SegmentationEvaluator> ev;
  std::map<std::string, std::vector<int>> labelCache; // labelings of the current model
  Eigen::Index nf = 0;
  int rows = 0, cdRows = 0;
  double maxErr = 0.0;
  double maxExactRIDiff = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::getline(tsv, line))
  {
    if (line.empty())
    {
      continue;
    }
    std::istringstream ss(line);
    std::vector<std::string> c;
    std::string tok;
    while (std::getline(ss, tok, '\t'))
    {
      c.push_back(tok);
    }
    ASSERT_EQ(c.size(), 12u) << line;
    if (c[0] != currentModel)
    {
      mt::Mesh m;
      ASSERT_TRUE(mt::LoadOFF(dir + "/off/" + c[0] + ".off", m)) << c[0];
      ev = std::make_unique<SegmentationEvaluator>(m.V, m.F);
      nf = m.F.rows();
      currentModel = c[0];
      labelCache.clear();
    }
    auto labels = [&](const std::string& name) -> const std::vector<int>& {
      auto it = labelCache.find(name);
      if (it == labelCache.end())
      {
        it = labelCache.emplace(name, PsbLabels(dir, c[0], name, nf)).first;
      }
      return it->second;
    };
    const std::vector<int>& s1 = labels(c[1]);
    const std::vector<int>& s2 = labels(c[2]);
    ASSERT_EQ(static_cast<Eigen::Index>(s1.size()), nf) << c[1];
    ASSERT_EQ(static_cast<Eigen::Index>(s2.size()), nf) << c[2];
    const SegmentationMetrics r = ev->Compare(s1, s2, Quirks());
    const std::string what = "model " + c[0] + " " + c[1] + " vs " + c[2];
    auto check = [&](double mine, const std::string& ref, const char* name) {
      const double v = std::stod(ref);
      EXPECT_NEAR(mine, v, 1e-4) << name << " " << what;
      maxErr = std::max(maxErr, std::abs(mine - v));
    };
    if (c[3] == "NA")
    {
      EXPECT_FALSE(r.CDDefined) << what;
    }
    else
    {
      EXPECT_TRUE(r.CDDefined) << what;
      check(r.CD, c[3], "CD");
      ++cdRows;
    }
    check(r.GCEFaces, c[4], "GCEf");
    check(r.LCEFaces, c[5], "LCEf");
    check(r.GCE, c[6], "GCEa");
    check(r.LCE, c[7], "LCEa");
    check(r.HD, c[8], "HD");
    check(r.Rm, c[9], "HD_Rm");
    check(r.Rf, c[10], "HD_Rf");
    check(r.RandIndexComplement, c[11], "RI_complement");
    // The exact mode differs only in CD, RI and the area GCE / LCE (checked
    // on every 4th row to keep the test short).
    if (rows % 4 == 0)
    {
      const SegmentationMetrics e = ev->Compare(s1, s2);
      EXPECT_EQ(e.HD, r.HD);
      EXPECT_EQ(e.GCEFaces, r.GCEFaces);
      EXPECT_EQ(e.LCEFaces, r.LCEFaces);
      EXPECT_EQ(e.CDDefined, r.CDDefined);
      const double n = static_cast<double>(nf);
      EXPECT_NEAR(e.RandIndexComplement * n / (n - 1), r.RandIndexComplement, 1e-12);
      maxExactRIDiff =
        std::max(maxExactRIDiff, std::abs(e.RandIndexComplement - r.RandIndexComplement));
    }
    ++rows;
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(rows, 3467);
  EXPECT_EQ(cdRows, 3017);
  std::printf("[ info ] %d PSB rows (%d with CD): max |mine - segEval| = %.3g; "
              "max |exact RI - segEval RI| = %.3g; %.2f s\n",
    rows, cdRows, maxErr, maxExactRIDiff, seconds);
}
