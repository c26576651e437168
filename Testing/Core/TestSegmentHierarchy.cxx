// SPDX-License-Identifier: BSD-3-Clause
// Tests of the merge hierarchy (SegmentHierarchy.h) and of exact segment
// counts (SegmentationOptions::NumberOfSegments, CutSegmentation): exactly
// max(K, components) face-connected segments, every count a cut of the one
// hierarchy, on synthetic shapes and on benchmark meshes.
#include "meshseg/Pipeline.h"
#include "meshseg/SegmentHierarchy.h"
#include "meshseg/SegmentationMetrics.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{

/// The number of face-connected pieces of each label (faces sharing an edge).
std::map<Index, int> PiecesPerLabel(const TriMeshTopology& topo, const std::vector<Index>& labels)
{
  const Index nf = topo.NumFaces();
  std::vector<Index> parent(static_cast<std::size_t>(nf));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](Index x) {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]];
    }
    return x;
  };
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    const IndexRange ef = topo.EdgeFaces(e);
    for (Index k = 1; k < ef.size(); ++k)
    {
      if (labels[ef[0]] == labels[ef[k]])
      {
        parent[find(ef[0])] = find(ef[k]);
      }
    }
  }
  std::map<Index, std::set<Index>> roots;
  for (Index f = 0; f < nf; ++f)
  {
    roots[labels[f]].insert(find(f));
  }
  std::map<Index, int> pieces;
  for (const auto& r : roots)
  {
    pieces[r.first] = static_cast<int>(r.second.size());
  }
  return pieces;
}

/// The fine labels joined by the first `merges` merges, as a partition (each
/// face's label: the smallest fine id of its union).
std::vector<Index> JoinedByMerges(const SegmentationResult& r, Index merges)
{
  const Index n = static_cast<Index>(r.Fine.SeedIndex.size());
  std::vector<Index> root(static_cast<std::size_t>(n));
  std::iota(root.begin(), root.end(), 0);
  auto find = [&root](Index x) {
    while (root[x] != x)
    {
      x = root[x];
    }
    return x;
  };
  for (Index m = 0; m < merges; ++m)
  {
    const Index a = find(r.Merges[m].Into), b = find(r.Merges[m].From);
    root[std::max(a, b)] = std::min(a, b);
  }
  std::vector<Index> out;
  for (Index l : r.Fine.FaceLabels)
  {
    out.push_back(find(l));
  }
  return out;
}

/// True when two labellings are the same partition of the faces.
bool SamePartition(const std::vector<Index>& a, const std::vector<Index>& b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  std::map<Index, Index> ab, ba;
  for (std::size_t f = 0; f < a.size(); ++f)
  {
    if (ab.emplace(a[f], b[f]).first->second != b[f] || ba.emplace(b[f], a[f]).first->second != a[f])
    {
      return false;
    }
  }
  return true;
}

/// For K = 1..12 on `m`: exactly max(K, components) segments (as long as
/// the fine segments suffice), each face-connected, before and after the
/// boundary refinement; the hierarchy's first merges reproduce the
/// unrefined labels, and CutSegmentation (then RefineSegmentation) both.
void CheckExactCounts(const Mesh& m, const std::string& what)
{
  const PipelineResult p = RunPipeline(m.V, m.F);
  const TriMeshTopology topo(m.V, m.F);
  const Index components = topo.NumComponents();
  const Index fine = static_cast<Index>(p.Segmentation.Fine.SeedIndex.size());
  ASSERT_GE(fine, 12) << what << ": the seeds grow at least 12 fine segments";
  ASSERT_EQ(static_cast<Index>(p.Segmentation.Merges.size()), fine - components) << what;
  const int rings = SegmentationOptions().BoundaryRefinementRings;
  ASSERT_GT(rings, 0);
  for (int k = 1; k <= 12; ++k)
  {
    SegmentationOptions o;
    o.NumberOfSegments = k;
    SegmentationOptions unrefinedOptions = o;
    unrefinedOptions.BoundaryRefinementRings = 0;
    const SegmentationResult r = SegmentMesh(topo, m.V, p.Curvature, p.Seeds.Seeds, o);
    const SegmentationResult r0 = SegmentMesh(topo, m.V, p.Curvature, p.Seeds.Seeds, unrefinedOptions);
    const Index expected = std::max<Index>(k, components);
    for (const SegmentationResult* x : { &r, &r0 })
    {
      const char* which = x == &r ? " (refined)" : " (unrefined)";
      EXPECT_EQ(x->NumberOfSegments, expected) << what << ", K = " << k << which;
      std::set<Index> used(x->FaceLabels.begin(), x->FaceLabels.end());
      EXPECT_EQ(static_cast<Index>(used.size()), expected) << what << ", K = " << k << which;
      for (const auto& pieces : PiecesPerLabel(topo, x->FaceLabels))
      {
        EXPECT_EQ(pieces.second, 1) << what << ", K = " << k << which << ": segment " << pieces.first
                                    << " is in pieces";
      }
    }
    // The hierarchy in the automatic result gives this count's labels.
    EXPECT_TRUE(SamePartition(JoinedByMerges(p.Segmentation, fine - expected), r0.FaceLabels))
      << what << ", K = " << k;
    // And CutSegmentation gets them from the automatic result without
    // segmenting again; RefineSegmentation then the refined ones.
    SegmentationResult recut = p.Segmentation;
    CutSegmentation(recut, p.Seeds.Seeds, k);
    EXPECT_EQ(recut.FaceLabels, r0.FaceLabels) << what << ", K = " << k;
    EXPECT_EQ(recut.VertexLabels, r0.VertexLabels) << what << ", K = " << k;
    EXPECT_EQ(recut.SegmentSeed, r0.SegmentSeed) << what << ", K = " << k;
    RefineSegmentation(topo, m.V, recut, rings, 0.0);
    EXPECT_EQ(recut.FaceLabels, r.FaceLabels) << what << ", K = " << k;
    EXPECT_EQ(recut.VertexLabels, r.VertexLabels) << what << ", K = " << k;
  }
  // Back to the automatic cut.
  SegmentationResult again = p.Segmentation;
  CutSegmentation(again, p.Seeds.Seeds, 3);
  CutSegmentation(again, p.Seeds.Seeds, 0);
  RefineSegmentation(topo, m.V, again, rings, SegmentationOptions().MinimumSegmentAreaFraction);
  EXPECT_EQ(again.FaceLabels, p.Segmentation.FaceLabels) << what;
  EXPECT_EQ(again.MergesUsed, p.Segmentation.AutomaticMerges) << what;
  EXPECT_THROW(CutSegmentation(again, p.Seeds.Seeds, -1), Error);
}

} // namespace

TEST(SegmentHierarchy, ExactCountsOnSyntheticShapes)
{
  CheckExactCounts(SphereWithArms(5, 4).M, "sphere with 5 arms");
  CheckExactCounts(SphereWithArms(6, 4, true).M, "star with 6 arms");
  CheckExactCounts(Torus(2.0, 0.5, 96, 32), "torus");
  Mesh animal;
  ASSERT_TRUE(LoadOFF(RepositoryDataFile("animal.off"), animal));
  CheckExactCounts(animal, "toy animal");
}

TEST(SegmentHierarchy, ExactCountsOnBenchmarkMeshes)
{
  const std::string dir = SharedDataDir() + "/data/psb/off";
  int done = 0;
  for (const char* id : { "1", "101", "381" }) // a human, a chair, a four-legged animal
  {
    Mesh m;
    if (!LoadOFF(dir + "/" + id + ".off", m))
    {
      continue;
    }
    CheckExactCounts(m, std::string("benchmark model ") + id);
    ++done;
  }
  if (done == 0)
  {
    GTEST_SKIP() << "benchmark meshes not found under " << dir;
  }
}

// Below the number of connected components, one segment per component.
TEST(SegmentHierarchy, FewerSegmentsThanComponents)
{
  const Mesh m = Concatenate(Concatenate(Icosphere(1.0, 3), Icosphere(0.7, 3, Eigen::Vector3d(3, 0, 0))),
    SphereWithArms(3, 3).M);
  const TriMeshTopology topo(m.V, m.F);
  ASSERT_EQ(topo.NumComponents(), 3);
  const PipelineResult p = RunPipeline(m.V, m.F);
  for (int k : { 1, 2, 3 })
  {
    SegmentationResult r = p.Segmentation;
    CutSegmentation(r, p.Seeds.Seeds, k);
    ASSERT_EQ(r.NumberOfSegments, 3) << "K = " << k;
    // One label per component, each component wholly in it.
    std::map<Index, std::set<Index>> labelsOfComponent;
    for (Index f = 0; f < topo.NumFaces(); ++f)
    {
      labelsOfComponent[topo.FaceComponents()[f]].insert(r.FaceLabels[f]);
    }
    for (const auto& c : labelsOfComponent)
    {
      EXPECT_EQ(c.second.size(), 1u) << "K = " << k << ", component " << c.first;
    }
  }
}

// The merge order is a hierarchy: each merge joins two current segments,
// small segments come first (score -1), the automatic cut is where the
// score first reaches the threshold (later merges may score less: a union's
// boundary is measured anew), and the order ends with one segment per
// component.
TEST(SegmentHierarchy, MergeOrderIsAHierarchy)
{
  const ArmShape s = SphereWithArms(5, 4);
  const PipelineResult p = RunPipeline(s.M.V, s.M.F);
  const SegmentationResult& r = p.Segmentation;
  const Index n = static_cast<Index>(r.Fine.SeedIndex.size());
  std::vector<char> alive(static_cast<std::size_t>(n), 1);
  bool pastSmall = false;
  const SegmentationOptions defaults;
  for (std::size_t m = 0; m < r.Merges.size(); ++m)
  {
    const SegmentMerge& merge = r.Merges[m];
    ASSERT_TRUE(merge.Into >= 0 && merge.Into < n && merge.From >= 0 && merge.From < n);
    EXPECT_NE(merge.Into, merge.From);
    EXPECT_TRUE(alive[merge.Into] && alive[merge.From]) << "merge " << m << " joins a segment merged away";
    alive[merge.From] = 0;
    if (merge.Score >= 0.0)
    {
      pastSmall = true;
    }
    else
    {
      EXPECT_FALSE(pastSmall) << "merge " << m << ": a small segment after the others";
    }
    if (static_cast<Index>(m) < r.AutomaticMerges)
    {
      EXPECT_LT(merge.Score, defaults.MergeConcavityThreshold) << "merge " << m;
    }
    else if (static_cast<Index>(m) == r.AutomaticMerges)
    {
      EXPECT_GE(merge.Score, defaults.MergeConcavityThreshold) << "merge " << m;
    }
  }
  EXPECT_EQ(std::count(alive.begin(), alive.end(), 1), 1);
  EXPECT_EQ(r.NumberOfSegments, n - r.AutomaticMerges);
  EXPECT_EQ(r.MergesUsed, r.AutomaticMerges);
}

TEST(SegmentHierarchy, MoreSegmentsThanFineSegments)
{
  const Mesh m = Icosphere(1.0, 3);
  const PipelineResult p = RunPipeline(m.V, m.F);
  const Index fine = static_cast<Index>(p.Segmentation.Fine.SeedIndex.size());
  SegmentationResult r = p.Segmentation;
  CutSegmentation(r, p.Seeds.Seeds, static_cast<int>(fine) + 10);
  EXPECT_EQ(r.NumberOfSegments, fine); // as many as there are, no more
  EXPECT_EQ(r.MergesUsed, 0);
}

// A segment that only touches another (a contact: one mesh edge) joins the
// neighbour it shares a boundary with first, even where every bend is zero
// and the ids would favour the contact. On a flat 16 x 16 grid: A (id 0)
// is the block of cells [8, 12) x [3, 7), P (id 1) the block [4, 8) x
// [0, 4), so that they share the single edge x = 8, 3 <= y <= 4; B (id 2)
// is the rest and surrounds both.
TEST(SegmentHierarchy, ContactMergesAfterSharedBoundaries)
{
  const int n = 16;
  const Mesh m = PlanarGrid(n, n, 1.0, 1.0);
  const TriMeshTopology topo(m.V, m.F);
  SegmentLabels fine;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const Index label = (i >= 8 && i < 12 && j >= 3 && j < 7) ? 0 : (i >= 4 && i < 8 && j < 4) ? 1 : 2;
      fine.FaceLabels.push_back(label); // PlanarGrid: two triangles per cell, row by row
      fine.FaceLabels.push_back(label);
    }
  }
  fine.VertexLabels.assign(static_cast<std::size_t>(m.V.rows()), -1);
  for (Index f = 0; f < m.F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      Index& v = fine.VertexLabels[m.F(f, k)];
      v = v < 0 ? fine.FaceLabels[f] : std::min(v, fine.FaceLabels[f]);
    }
  }
  fine.SeedIndex = { 0, 1, 2 };
  Index automatic = -1;
  const std::vector<SegmentMerge> order = BuildMergeOrder(topo, m.V, fine, SegmentationOptions(), automatic);
  ASSERT_EQ(order.size(), 2u);
  // First A or P joins B; A and P never merge with each other alone.
  EXPECT_EQ(order[0].Into, 2);
  EXPECT_NE(order[0].From, 2);
  EXPECT_EQ(order[0].Score, 0.0);
  EXPECT_EQ(order[1].Into, 2);
}
