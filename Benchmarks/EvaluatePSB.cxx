// SPDX-License-Identifier: BSD-3-Clause
// EvaluatePSB: the core pipeline (meshseg::RunPipeline) on every model of a
// benchmark data folder, scored with 1 - Rand index over face pairs (the
// exact definition), as the mean over each model's human segmentations,
// then over models and per category; for choosing the segmentation's
// defaults: several configurations of SegmentMesh are scored on the same
// curvature and seeds, computed once per model.
//
// Usage:
//   MeshSegEvaluatePSB [--data DIR] [--ids 1,2,...] [--quiet]
//                      [--max-seeds N] [--seed-radius R] [--sample-seeds N]
//                      [--subdivide K] [--noise S] [--smooth N] [--config SPEC]...
// DIR defaults to $MESHSEG_SHARED_DIR/data/psb (else ../shared/data/psb).
// SPEC is "base[,key=value]...", base = default | paper, keys:
//   path=sp|cw  length=printed|scaled  convexity=mean|si|dihedral
//   w1c= w2c= (convex weights) w1v= w2v= (concave weights) w3=
//   minarea= merge= neck= crease= bendr= (MergeBendRadius) hollow= (MergeHollowConvexity)
//   convexw= (MergeConvexWeight)
//   rings=N (BoundaryRefinementRings)
//   samples=N  the paper's seeds and the first N sample seeds of the
//              pipeline's (paper: 0; a prefix of the farthest-point order,
//              exact on one-component meshes)
//   k=model|category  NumberOfSegments from the manifest (the humans' most
//              common count per model or per category)
// Without --config, "default" and "paper" are evaluated. The first config
// runs in the pipeline (its timing is the segmentation stage); the others
// reuse the pipeline's curvature and seeds.
// --subdivide K: every mesh is refined K times by 1-to-4 midpoint subdivision
// first (x 4^K faces; the human labels are copied to the child faces), for
// timing at large sizes and as a resolution check.
// --noise S: Gaussian noise of S mean edge lengths added to every vertex
// coordinate first (seeded by the model id: the same noise on every run).
// --smooth N: PipelineOptions::SmoothingIterations (default -1: automatic,
// with --noise-threshold T and --noise-smoothing S for its threshold and
// steps per squared noise estimate).
#include "meshseg/Pipeline.h"
#include "meshseg/SegmentationMetrics.h"
#include "meshseg/Topology.h"

#include "meshseg/BenchmarkData.h"
#include "meshseg/BenchmarkScores.h"

#include "meshseg/testing/TestSupport.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace meshseg;
namespace bench = meshseg::benchmark;

namespace
{

struct Config
{
  std::string Spec;
  SegmentationOptions Options;
  int SampleSeeds = -1; ///< -1: all of the pipeline's
  std::string SegmentsFrom; ///< "", "model" or "category"
};

Config ParseConfig(const std::string& spec)
{
  Config c;
  c.Spec = spec;
  std::stringstream ss(spec);
  std::string tok;
  bool first = true;
  while (std::getline(ss, tok, ','))
  {
    if (first)
    {
      first = false;
      if (tok == "paper")
      {
        c.Options = SegmentationOptions::PaperLiteral();
        c.SampleSeeds = 0;
        continue;
      }
      if (tok == "default")
      {
        continue;
      }
    }
    const auto eq = tok.find('=');
    if (eq == std::string::npos)
    {
      throw std::runtime_error("bad config token: " + tok);
    }
    const std::string k = tok.substr(0, eq), v = tok.substr(eq + 1);
    SegmentationOptions& o = c.Options;
    if (k == "path")
    {
      o.Path = v == "sp" ? PathMode::ShortestPathThenCost : PathMode::CostAsEdgeWeight;
    }
    else if (k == "length")
    {
      o.Length = v == "printed" ? LengthTerm::Printed : LengthTerm::ScaledEdgeLength;
    }
    else if (k == "convexity")
    {
      o.Convexity = v == "mean" ? ConvexityTest::MeanCurvature
        : v == "si"             ? ConvexityTest::ShapeIndex
                                : ConvexityTest::DihedralAngle;
    }
    else if (k == "samples")
    {
      c.SampleSeeds = std::stoi(v);
    }
    else if (k == "rings")
    {
      o.BoundaryRefinementRings = std::stoi(v);
    }
    else if (k == "k")
    {
      if (v != "model" && v != "category")
      {
        throw std::runtime_error("k must be model or category: " + v);
      }
      c.SegmentsFrom = v;
    }
    else
    {
      double* fields[] = { &o.ConvexLengthWeight, &o.ConvexAngleWeight, &o.ConcaveLengthWeight,
        &o.ConcaveAngleWeight, &o.CurvatureWeight, &o.MinimumSegmentAreaFraction,
        &o.ConcaveCreaseFactor, &o.MergeNeckRatio, &o.MergeConcavityThreshold, &o.MergeBendRadius,
        &o.MergeHollowConvexity, &o.MergeConvexWeight };
      const char* keys[] = { "w1c", "w2c", "w1v", "w2v", "w3", "minarea", "crease", "neck", "merge", "bendr",
        "hollow", "convexw" };
      const auto it = std::find(std::begin(keys), std::end(keys), k);
      if (it == std::end(keys))
      {
        throw std::runtime_error("unknown config key: " + k);
      }
      *fields[it - std::begin(keys)] = std::stod(v);
    }
  }
  return c;
}

double Median(std::vector<double> x)
{
  if (x.empty())
  {
    return 0.0;
  }
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

/// The labels of each face copied to its 4 children (SubdivideMidpoint).
std::vector<int> Subdivided(std::vector<int> labels, int times)
{
  for (int s = 0; s < times; ++s)
  {
    std::vector<int> fine(4 * labels.size());
    for (size_t f = 0; f < fine.size(); ++f)
    {
      fine[f] = labels[f / 4];
    }
    labels.swap(fine);
  }
  return labels;
}

/// Gaussian noise of `sigma` mean edge lengths on each coordinate of every
/// vertex, the same for a model on every run (seeded by its id).
void AddNoise(testing::Mesh& mesh, double sigma, const std::string& id)
{
  const TriMeshTopology topo(mesh.V, mesh.F);
  double h = 0.0;
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    h += topo.EdgeLength(e);
  }
  h /= std::max<Index>(topo.NumEdges(), 1);
  std::mt19937 rng(static_cast<unsigned>(std::stoul(id)) * 2654435761u);
  std::normal_distribution<double> noise(0.0, sigma * h);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      mesh.V(v, k) += noise(rng);
    }
  }
}

struct Arguments
{
  std::string DataDir = testing::SharedDataDir() + "/data/psb";
  std::vector<std::string> Specs;
  std::vector<std::string> Ids;
  bool Quiet = false;
  int Subdivide = 0;
  double Noise = 0.0;
  PipelineOptions Pipeline;
};

Arguments ParseArguments(int argc, char** argv)
{
  Arguments a;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "missing value after %s\n", arg.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--data")
    {
      a.DataDir = next();
    }
    else if (arg == "--config")
    {
      a.Specs.push_back(next());
    }
    else if (arg == "--ids")
    {
      std::stringstream ss(next());
      std::string t;
      while (std::getline(ss, t, ','))
      {
        a.Ids.push_back(t);
      }
    }
    else if (arg == "--max-seeds")
    {
      a.Pipeline.Seeds.MaximumNumberOfSeeds = std::stoi(next());
    }
    else if (arg == "--seed-radius")
    {
      a.Pipeline.Seeds.RadiusFactor = std::stod(next());
    }
    else if (arg == "--sample-seeds")
    {
      a.Pipeline.Seeds.NumberOfSampleSeeds = std::stoi(next());
    }
    else if (arg == "--subdivide")
    {
      a.Subdivide = std::stoi(next());
    }
    else if (arg == "--noise")
    {
      a.Noise = std::stod(next());
    }
    else if (arg == "--smooth")
    {
      a.Pipeline.SmoothingIterations = std::stoi(next());
    }
    else if (arg == "--noise-threshold")
    {
      a.Pipeline.NoiseThreshold = std::stod(next());
    }
    else if (arg == "--noise-smoothing")
    {
      a.Pipeline.NoiseSmoothingScale = std::stod(next());
    }
    else if (arg == "--quiet")
    {
      a.Quiet = true;
    }
    else
    {
      std::fprintf(stderr, "unknown argument %s (see the comment at the top of EvaluatePSB.cxx)\n", arg.c_str());
      std::exit(2);
    }
  }
  if (a.Specs.empty())
  {
    a.Specs = { "default", "paper" };
  }
  return a;
}

} // namespace

int main(int argc, char** argv)
{
  const Arguments args = ParseArguments(argc, argv);
  std::vector<Config> configs;
  for (const auto& s : args.Specs)
  {
    configs.push_back(ParseConfig(s));
  }
  std::vector<bench::Model> models;
  try
  {
    models = bench::ReadManifest(bench::ManifestPath(args.DataDir));
  }
  catch (const Error& e)
  {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  if (!args.Ids.empty())
  {
    models.erase(std::remove_if(models.begin(), models.end(),
                   [&](const bench::Model& m) {
                     return std::find(args.Ids.begin(), args.Ids.end(), m.Id) == args.Ids.end();
                   }),
      models.end());
  }

  const size_t nc = configs.size();
  std::vector<std::vector<double>> score(nc, std::vector<double>(models.size(), 0.0));
  std::vector<std::vector<int>> nseg(nc, std::vector<int>(models.size(), 0));
  std::vector<std::vector<double>> cd(nc, std::vector<double>(models.size(), 0.0));
  std::vector<std::vector<int>> kMiss(nc, std::vector<int>(models.size(), 0));
  std::vector<double> tTopo(models.size()), tCurv(models.size()), tFeat(models.size()),
    tSeeds(models.size()), tSeg(models.size()), tTotal(models.size());
  std::vector<int> nSeeds(models.size()), nFaces(models.size());
  for (size_t mi = 0; mi < models.size(); ++mi)
  {
    const bench::Model& m = models[mi];
    testing::Mesh mesh;
    if (!testing::LoadOFF(bench::MeshPath(args.DataDir, m.Id), mesh))
    {
      std::fprintf(stderr, "cannot read mesh %s\n", m.Id.c_str());
      return 1;
    }
    for (int k = 0; k < args.Subdivide; ++k)
    {
      mesh = testing::SubdivideMidpoint(mesh); // face f -> faces 4f .. 4f+3
    }
    if (args.Noise > 0.0)
    {
      AddNoise(mesh, args.Noise, m.Id);
    }
    nFaces[mi] = static_cast<int>(mesh.F.rows());
    PipelineOptions po = args.Pipeline;
    po.Segmentation = configs[0].Options;
    const PipelineResult pipe = RunPipeline(mesh.V, mesh.F, po);
    tTopo[mi] = pipe.SecondsTopology;
    tCurv[mi] = pipe.SecondsCurvature;
    tFeat[mi] = pipe.SecondsFeaturePoints;
    tSeeds[mi] = pipe.SecondsSeeds;
    tSeg[mi] = pipe.SecondsSegmentation;
    tTotal[mi] = pipe.SecondsTotal;
    nSeeds[mi] = static_cast<int>(pipe.Seeds.Seeds.size());

    std::vector<std::vector<int>> humans;
    try
    {
      for (std::vector<int>& h :
        bench::ReadHumanSegmentations(args.DataDir, m, m.Faces > 0 ? m.Faces : -1))
      {
        humans.push_back(Subdivided(std::move(h), args.Subdivide));
      }
    }
    catch (const Error& e)
    {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
    const TriMeshTopology topo(mesh.V, mesh.F); // for the configs after the first
    const SegmentationEvaluator evaluator(mesh.V, mesh.F);
    const bench::CompareFunction compare = bench::CompareOn(evaluator);
    for (size_t ci = 0; ci < nc; ++ci)
    {
      const Config& c = configs[ci];
      std::vector<Index> seeds;
      int samples = 0;
      for (size_t s = 0; s < pipe.Seeds.Seeds.size(); ++s)
      {
        const bool sample = pipe.Seeds.Roles[s] == SeedRole::Sample;
        if (!sample || c.SampleSeeds < 0 || samples++ < c.SampleSeeds)
        {
          seeds.push_back(pipe.Seeds.Seeds[s]);
        }
      }
      SegmentationOptions o = c.Options;
      o.NumberOfSegments = c.SegmentsFrom == "model" ? m.ByModel
        : c.SegmentsFrom == "category"               ? m.ByCategory
                                                     : o.NumberOfSegments;
      const bool asPipeline = ci == 0 && seeds.size() == pipe.Seeds.Seeds.size() &&
        o.NumberOfSegments == configs[0].Options.NumberOfSegments;
      const SegmentationResult seg =
        asPipeline ? pipe.Segmentation : SegmentMesh(topo, mesh.V, pipe.Curvature, seeds, o);
      const std::vector<int> labels(seg.FaceLabels.begin(), seg.FaceLabels.end());
      const SegmentationMetrics metrics = bench::ScoreAgainst(compare, labels, humans);
      score[ci][mi] = metrics.RandIndexComplement;
      cd[ci][mi] = metrics.CDDefined ? metrics.CD : -1.0;
      nseg[ci][mi] = seg.NumberOfSegments;
      kMiss[ci][mi] = o.NumberOfSegments > 0 && seg.NumberOfSegments != o.NumberOfSegments;
    }
  }

  if (!args.Quiet)
  {
    std::printf("\n%-5s %-10s %6s %5s", "id", "category", "faces", "seeds");
    for (size_t ci = 0; ci < nc; ++ci)
    {
      std::printf(" | c%zu:k  1-RI ", ci);
    }
    std::printf("| t_topo t_curv t_feat t_seed t_seg  total\n");
    for (size_t mi = 0; mi < models.size(); ++mi)
    {
      std::printf("%-5s %-10s %6d %5d", models[mi].Id.c_str(), models[mi].Category.c_str(),
        nFaces[mi], nSeeds[mi]);
      for (size_t ci = 0; ci < nc; ++ci)
      {
        std::printf(" | %4d %6.3f ", nseg[ci][mi], score[ci][mi]);
      }
      std::printf("| %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f\n", tTopo[mi], tCurv[mi], tFeat[mi],
        tSeeds[mi], tSeg[mi], tTotal[mi]);
    }
  }
  std::vector<std::string> categories;
  std::vector<std::size_t> all;
  for (std::size_t mi = 0; mi < models.size(); ++mi)
  {
    categories.push_back(models[mi].Category);
    all.push_back(mi);
  }
  std::printf("\n%-10s", "category");
  for (size_t ci = 0; ci < nc; ++ci)
  {
    std::printf("   c%zu", ci);
  }
  std::printf("\n");
  for (const auto& group : bench::GroupByCategory(categories))
  {
    std::printf("%-10s", group.first.c_str());
    for (size_t ci = 0; ci < nc; ++ci)
    {
      std::printf(" %5.3f", bench::MeanOver(score[ci], group.second));
    }
    std::printf("\n");
  }
  std::printf("%-10s", "MEAN");
  for (size_t ci = 0; ci < nc; ++ci)
  {
    std::printf(" %5.3f", bench::MeanOver(score[ci], all));
  }
  std::printf("\n\nconfigs:\n");
  // The models with ids 1-2 of their category (the first 38 of the data
  // folder, on which the earlier defaults were chosen) and the others.
  std::vector<std::size_t> first, others;
  for (std::size_t mi = 0; mi < models.size(); ++mi)
  {
    const int within = (std::stoi(models[mi].Id) - 1) % 20 + 1;
    (within <= 2 ? first : others).push_back(mi);
  }
  for (size_t ci = 0; ci < nc; ++ci)
  {
    std::vector<double> segs(nseg[ci].begin(), nseg[ci].end()), miss(kMiss[ci].begin(), kMiss[ci].end());
    std::vector<std::size_t> cdDefined;
    for (std::size_t mi = 0; mi < models.size(); ++mi)
    {
      if (cd[ci][mi] >= 0.0)
      {
        cdDefined.push_back(mi);
      }
    }
    double worst = 0.0;
    for (const auto& group : bench::GroupByCategory(categories))
    {
      worst = std::max(worst, bench::MeanOver(score[ci], group.second));
    }
    std::printf("  c%zu = %-48s 1-RI %.4f (ids 1-2: %.4f, others: %.4f) worst category %.3f "
                "CD %.3f segments %.2f wrong k %d\n",
      ci, configs[ci].Spec.c_str(), bench::MeanOver(score[ci], all), bench::MeanOver(score[ci], first),
      bench::MeanOver(score[ci], others), worst, bench::MeanOver(cd[ci], cdDefined), bench::MeanOver(segs, all),
      static_cast<int>(bench::MeanOver(miss, all) * models.size() + 0.5));
  }
  if (!models.empty())
  {
    std::printf("\nseconds (median over %zu meshes): topology %.4f curvature %.4f feature points %.4f "
                "seeds %.4f segmentation(c0) %.4f total %.4f; max total %.4f\n",
      models.size(), Median(tTopo), Median(tCurv), Median(tFeat), Median(tSeeds), Median(tSeg),
      Median(tTotal), *std::max_element(tTotal.begin(), tTotal.end()));
  }
  return 0;
}
