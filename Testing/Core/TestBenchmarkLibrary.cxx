// SPDX-License-Identifier: BSD-3-Clause
// Tests of the benchmark library (meshseg/BenchmarkData.h, BenchmarkScores.h): the manifest and
// `.seg` files, the scoring and its anchors, and agreement with the
// benchmark's own per-model means (reference/segeval_summary.tsv) when the
// shared data is there.
#include "meshseg/BenchmarkData.h"
#include "meshseg/BenchmarkScores.h"

#include "meshseg/SegmentationMetrics.h"

#include "meshseg/testing/TestSupport.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace bench = meshseg::benchmark;
namespace mt = meshseg::testing;

namespace
{
std::string TempPath(const std::string& name)
{
  return (std::filesystem::temp_directory_path() / ("meshseg-bench-" + name)).string();
}

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path) << text;
}

const char* Header =
  "id\tcategory\tn_vertices\tn_faces\tn_human_segs\tk_per_human_seg(_0,_1,...)\tnSeg_ByModel\tnSeg_ByCategory\n";
} // namespace

TEST(BenchmarkLibrary, ReadsTheManifest)
{
  const std::string path = TempPath("manifest.tsv");
  WriteText(path, std::string(Header) + "7\tCup\t100\t196\t3\t2,5,3\t2\t4\n\n12\tFish\t10\t16\t1\t4\t4\t3\n");
  const std::vector<bench::Model> models = bench::ReadManifest(path);
  ASSERT_EQ(models.size(), 2u);
  EXPECT_EQ(models[0].Id, "7");
  EXPECT_EQ(models[0].Category, "Cup");
  EXPECT_EQ(models[0].Vertices, 100);
  EXPECT_EQ(models[0].Faces, 196);
  EXPECT_EQ(models[0].Humans, 3);
  EXPECT_EQ(models[0].HumanSegmentCounts, (std::vector<int>{ 2, 5, 3 }));
  EXPECT_EQ(models[0].MedianHumanSegmentCount(), 3.0);
  EXPECT_EQ(models[0].ByModel, 2);
  EXPECT_EQ(models[0].ByCategory, 4);
  EXPECT_EQ(models[1].MedianHumanSegmentCount(), 4.0);
  EXPECT_EQ(bench::Categories(models), (std::vector<std::string>{ "Cup", "Fish" }));
  EXPECT_EQ(bench::HumanSegmentationPath("d", "7", 2), "d/seg/Benchmark/7/7_2.seg");
  EXPECT_EQ(bench::MeshPath("d", "7"), "d/off/7.off");
  std::remove(path.c_str());
}

TEST(BenchmarkLibrary, RefusesBadManifests)
{
  const std::string path = TempPath("bad-manifest.tsv");
  EXPECT_THROW(bench::ReadManifest(TempPath("no-such-manifest.tsv")), meshseg::Error);
  WriteText(path, "id\tcategory\tn_human_segs\tnSeg_ByModel\n1\tCup\t2\t2\n");
  EXPECT_THROW(bench::ReadManifest(path), meshseg::Error); // no nSeg_ByCategory
  for (const char* row : { "1\tCup\t100\t196\t0\t2\t2\t2\n", "1\t\t100\t196\t2\t2,2\t2\t2\n",
         "a/b\tCup\t100\t196\t2\t2,2\t2\t2\n", "1\tCup\t100\t196\t2\t2,2\tmany\t2\n", "1\tCup\n" })
  {
    WriteText(path, std::string(Header) + row);
    try
    {
      bench::ReadManifest(path);
      ADD_FAILURE() << "accepted: " << row;
    }
    catch (const meshseg::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
  }
  WriteText(path, Header);
  EXPECT_THROW(bench::ReadManifest(path), meshseg::Error); // no model
  std::remove(path.c_str());
}

TEST(BenchmarkLibrary, SegFilesRoundTrip)
{
  const std::string path = TempPath("labels.seg");
  const std::vector<int> labels = { 0, 3, 3, -1, 7 };
  bench::WriteSegFile(path, labels);
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  EXPECT_EQ(bench::ReadSegFile(path), labels);
  EXPECT_EQ(bench::ReadSegFile(path, 5), labels);
  EXPECT_THROW(bench::ReadSegFile(path, 4), meshseg::Error);
  WriteText(path, "1\n\n2\n  3  \n");
  EXPECT_EQ(bench::ReadSegFile(path), (std::vector<int>{ 1, 2, 3 }));
  for (const char* bad : { "1\n2 3\n", "1\nx\n", "1.5\n", "99999999999\n" })
  {
    WriteText(path, bad);
    EXPECT_THROW(bench::ReadSegFile(path), meshseg::Error) << bad;
  }
  EXPECT_THROW(bench::WriteSegFile(TempPath("no-such-folder/x.seg"), labels), meshseg::Error);
  std::remove(path.c_str());
}

TEST(BenchmarkLibrary, MeansAndAnchors)
{
  // Means field by field; the cut discrepancy only over the rows defining it.
  meshseg::SegmentationMetrics a, b;
  a.RandIndexComplement = 0.2;
  b.RandIndexComplement = 0.4;
  a.CD = 1.0;
  a.CDDefined = true;
  const meshseg::SegmentationMetrics mean = bench::MeanMetrics({ a, b });
  EXPECT_DOUBLE_EQ(mean.RandIndexComplement, 0.3);
  EXPECT_TRUE(mean.CDDefined);
  EXPECT_DOUBLE_EQ(mean.CD, 1.0);
  EXPECT_FALSE(bench::MeanMetrics({ b }).CDDefined);

  // A sphere cut in two by a plane, and a second "human" cutting elsewhere.
  const mt::Mesh m = mt::Icosphere(1.0, 3);
  std::vector<int> upper(static_cast<size_t>(m.F.rows())), tilted(upper.size());
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const Eigen::RowVector3d c = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))) / 3.0;
    upper[static_cast<size_t>(f)] = c.z() > 0.0 ? 1 : 0;
    tilted[static_cast<size_t>(f)] = c.z() + 0.5 * c.x() > 0.3 ? 1 : 0;
  }
  const meshseg::SegmentationEvaluator evaluator(m.V, m.F);
  const bench::CompareFunction compare = bench::CompareOn(evaluator);
  const bench::ModelScores s = bench::ScoreModel(compare, upper, { upper, tilted });
  EXPECT_DOUBLE_EQ(s.Predicted.RandIndexComplement, 0.5 * compare(upper, tilted).RandIndexComplement);
  EXPECT_DOUBLE_EQ(s.OneSegment.RandIndexComplement,
    bench::ScoreAgainst(compare, std::vector<int>(upper.size(), 0), { upper, tilted }).RandIndexComplement);
  EXPECT_GT(s.EveryFace.RandIndexComplement, 0.4);
  ASSERT_TRUE(s.HumansDefined);
  // Each pair in both directions: missing and false-alarm rates average out.
  EXPECT_NEAR(s.Humans.Rm, s.Humans.Rf, 1e-15);
  EXPECT_DOUBLE_EQ(s.Humans.RandIndexComplement, compare(upper, tilted).RandIndexComplement);
  EXPECT_FALSE(bench::ScoreModel(compare, upper, { tilted }).HumansDefined);
}

TEST(BenchmarkLibrary, GroupsByCategory)
{
  const auto groups = bench::GroupByCategory({ "Cup", "Fish", "Cup", "Ant" });
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].first, "Cup");
  EXPECT_EQ(groups[0].second, (std::vector<std::size_t>{ 0, 2 }));
  EXPECT_EQ(groups[2].first, "Ant");
  EXPECT_DOUBLE_EQ(bench::MeanOver({ 1.0, 5.0, 3.0, 9.0 }, groups[0].second), 2.0);
}

TEST(BenchmarkLibrary, MatchesTheBenchmarksPerModelMeans)
{
  // The anchors of models 1 and 21 against the benchmark program's own
  // means (segEval's values: MatchReferenceQuirks).
  const std::string data = mt::SharedDataDir() + "/data/psb";
  std::ifstream summary(data + "/reference/segeval_summary.tsv");
  if (!summary)
  {
    GTEST_SKIP() << "benchmark data not found at " << data << " (set MESHSEG_SHARED_DIR)";
  }
  std::map<std::pair<std::string, std::string>, std::pair<double, double>> reference; // RI, HD
  std::string line;
  std::getline(summary, line);
  while (std::getline(summary, line))
  {
    std::stringstream ss(line);
    std::vector<std::string> f;
    std::string x;
    while (std::getline(ss, x, '\t'))
    {
      f.push_back(x);
    }
    if (f.size() == 11)
    {
      reference[{ f[0], f[1] }] = { std::stod(f[10]), std::stod(f[7]) };
    }
  }
  const std::vector<bench::Model> models = bench::ReadManifest(bench::ManifestPath(data));
  int checked = 0;
  for (const bench::Model& model : models)
  {
    if (model.Id != "1" && model.Id != "21")
    {
      continue;
    }
    mt::Mesh m;
    ASSERT_TRUE(mt::LoadOFF(bench::MeshPath(data, model.Id), m));
    const meshseg::SegmentationEvaluator evaluator(m.V, m.F);
    meshseg::MetricsOptions quirks;
    quirks.MatchReferenceQuirks = true;
    const auto truths = bench::ReadHumanSegmentations(data, model, m.F.rows());
    const bench::ModelScores s = bench::ScoreModel(
      bench::CompareOn(evaluator, quirks), std::vector<int>(static_cast<size_t>(m.F.rows()), 0), truths);
    const std::pair<const char*, const meshseg::SegmentationMetrics*> rows[] = {
      { "Human", &s.Humans }, { "None", &s.OneSegment }, { "EveryFace", &s.EveryFace } };
    for (const auto& row : rows)
    {
      const auto it = reference.find({ row.first, model.Id });
      ASSERT_NE(it, reference.end()) << row.first << " " << model.Id;
      EXPECT_NEAR(row.second->RandIndexComplement, it->second.first, 2e-6) << row.first << " " << model.Id;
      EXPECT_NEAR(row.second->HD, it->second.second, 2e-6) << row.first << " " << model.Id;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);
}
