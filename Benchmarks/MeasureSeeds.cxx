// SPDX-License-Identifier: BSD-3-Clause
// Measurements for FeaturePoints.h / Seeds.h on the PSB meshes (plain main,
// prints tab-separated tables). Not a unit test; used to choose the defaults.
//
//   MeasureSeeds seeds    [ids...]  default seeds vs human part counts, sweeps
//                                   of RadiusFactor / MaximumNumberOfSeeds /
//                                   centre rule, seconds per mesh
//   MeasureSeeds samples  [ids...]  Sampled (k = 8..128) against All (Heat):
//                                   Pearson r of A, candidate precision/recall,
//                                   same seeds
//   MeasureSeeds exact    [ids...]  Heat against Exact (Sampled 64 on every
//                                   given mesh; All on meshes < 4000 faces)
//
// Meshes: $MESHSEG_SHARED_DIR/data/psb/{off,manifest.tsv} (default
// ../shared). Without ids: all meshes of the manifest. All-mode results are
// cached in $MESHSEG_MEASURE_CACHE (default /tmp) as <id>_<method>_all.bin.
//
// Built as MeshSegMeasureSeeds with the benchmark programs.
#include "meshseg/FeaturePoints.h"
#include "meshseg/Seeds.h"

#include "meshseg/BenchmarkData.h"

#include "meshseg/testing/TestSupport.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{

using Model = meshseg::benchmark::Model;

double Seconds(std::chrono::steady_clock::time_point a)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

double Pearson(const std::vector<double>& a, const std::vector<double>& b)
{
  const size_t n = a.size();
  double ma = 0, mb = 0;
  for (size_t i = 0; i < n; ++i)
  {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < n; ++i)
  {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

double MeshSize(const Points& V)
{
  // Same size measure as Seeds.h (vertex mean instead of area centroid is
  // close enough for a matching tolerance).
  const Eigen::RowVector3d g = V.colwise().mean();
  return 2.0 * std::sqrt((V.rowwise() - g).rowwise().squaredNorm().maxCoeff());
}

/// Fraction of the points of X that have a point of Y within tol.
double Matched(const Points& V, const std::vector<Index>& X, const std::vector<Index>& Y, double tol)
{
  if (X.empty())
  {
    return 1.0;
  }
  size_t hit = 0;
  for (Index x : X)
  {
    for (Index y : Y)
    {
      if ((V.row(x) - V.row(y)).norm() <= tol)
      {
        ++hit;
        break;
      }
    }
  }
  return static_cast<double>(hit) / X.size();
}

std::vector<Index> Flagged(const std::vector<unsigned char>& f)
{
  std::vector<Index> out;
  for (size_t i = 0; i < f.size(); ++i)
  {
    if (f[i])
    {
      out.push_back(static_cast<Index>(i));
    }
  }
  return out;
}

/// Same seed sets (as vertex sets), or matched one-to-one within tol.
bool SameSeeds(const Points& V, std::vector<Index> a, std::vector<Index> b, double tol)
{
  if (a.size() != b.size())
  {
    return false;
  }
  return Matched(V, a, b, tol) == 1.0 && Matched(V, b, a, tol) == 1.0;
}

std::string CacheDir()
{
  const char* c = std::getenv("MESHSEG_MEASURE_CACHE");
  return c ? c : "/tmp";
}

/// A in mode All, cached on disk.
std::vector<double> AllA(const std::string& id, const Mesh& m, GeodesicMethod method)
{
  const std::string path = CacheDir() + "/" + id + (method == GeodesicMethod::Exact ? "_exact" : "_heat") + "_all.bin";
  std::vector<double> A(static_cast<size_t>(m.V.rows()));
  {
    std::ifstream in(path, std::ios::binary);
    if (in && in.read(reinterpret_cast<char*>(A.data()), static_cast<std::streamsize>(A.size() * sizeof(double))))
    {
      return A;
    }
  }
  FeaturePointOptions o;
  o.Mode = AverageGeodesicMode::All;
  o.Method = method;
  const auto t0 = std::chrono::steady_clock::now();
  A = ComputeFeaturePoints(m.V, m.F, o).AverageGeodesicDistance;
  std::fprintf(stderr, "  [All %s on %s: %.1f s]\n", method == GeodesicMethod::Exact ? "Exact" : "Heat",
    id.c_str(), Seconds(t0));
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(A.data()), static_cast<std::streamsize>(A.size() * sizeof(double)));
  return A;
}

/// Candidates of eq. (2) from A (same rule as ComputeFeaturePoints).
std::vector<unsigned char> Candidates(const TriMeshTopology& topo, const std::vector<double>& A)
{
  std::vector<unsigned char> f(A.size(), 0);
  for (Index v = 0; v < topo.NumVertices(); ++v)
  {
    if (topo.IsIsolated(v))
    {
      continue;
    }
    bool ok = true;
    for (Index u : topo.OneRing(v))
    {
      ok = ok && A[v] > A[u];
    }
    f[v] = ok;
  }
  return f;
}

std::vector<Model> Select(const std::vector<Model>& all, int argc, char** argv)
{
  if (argc <= 2)
  {
    return all;
  }
  std::vector<Model> out;
  for (int i = 2; i < argc; ++i)
  {
    for (const Model& m : all)
    {
      if (m.Id == argv[i])
      {
        out.push_back(m);
      }
    }
  }
  return out;
}

bool Load(const std::string& dir, const Model& md, Mesh& m)
{
  if (!LoadOFF(dir + "/off/" + md.Id + ".off", m))
  {
    std::fprintf(stderr, "cannot read %s\n", (dir + "/off/" + md.Id + ".off").c_str());
    return false;
  }
  return true;
}

int CountLuckyBasic(const SeedResult& r)
{
  int n = 0;
  for (SeedRole x : r.Roles)
  {
    n += x != SeedRole::Centre;
  }
  return n;
}

void RunSeeds(const std::string& dir, const std::vector<Model>& models)
{
  const SeedOptions def;
  std::printf("# defaults: NumberOfSamples=%d Method=%d MaximumNumberOfSeeds=%d RadiusFactor=%g "
              "CentreConcavity=%g CentreCurvatureFloor=%g\n",
    FeaturePointOptions{}.NumberOfSamples, static_cast<int>(FeaturePointOptions{}.Method),
    def.MaximumNumberOfSeeds, def.RadiusFactor, def.CentreConcavity, def.CentreCurvatureFloor);
  std::printf("model\tcategory\tfaces\tcandidates\tseeds\tcentre_added\tnSeg_ByModel\tmedian_human_k\t"
              "sec_features\tsec_seeds\tsec_total\n");
  const std::vector<double> factors = { 0.05, 0.1, 0.15, 0.2, 0.25, 0.3 };
  const std::vector<int> maxima = { 5, 10, 15, 20, 30 };
  const std::vector<double> concav = { 0.25, 0.5, 1.0, 1.5 };
  const std::vector<double> floors = { 0.0, 2.0, 5.0 };
  // sums of |seeds - median human k| and |seeds - nSeg_ByModel|
  std::map<std::string, std::pair<double, double>> err;
  std::map<std::string, double> signedErr;
  double madDef = 0, madDefBy = 0;
  int n = 0;
  for (const Model& md : models)
  {
    Mesh m;
    if (!Load(dir, md, m))
    {
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    GeodesicSolver solver(m.V, m.F, FeaturePointOptions{}.Method);
    const FeaturePointResult fp = ComputeFeaturePoints(solver, m.V);
    const double tf = Seconds(t0);
    const auto t1 = std::chrono::steady_clock::now();
    const SeedResult sr = SelectSeeds(solver.Topology(), m.V, fp.AverageGeodesicDistance, fp.FeaturePoint);
    const double ts = Seconds(t1);
    const int centre = static_cast<int>(sr.Seeds.size()) - CountLuckyBasic(sr);
    std::printf("%s\t%s\t%lld\t%d\t%zu\t%d\t%d\t%g\t%.3f\t%.3f\t%.3f\n", md.Id.c_str(), md.Category.c_str(),
      md.Faces, sr.NumberOfCandidates, sr.Seeds.size(), centre, md.ByModel, md.MedianHumanSegmentCount(), tf, ts,
      tf + ts);
    std::fflush(stdout);
    madDef += std::abs(static_cast<double>(sr.Seeds.size()) - md.MedianHumanSegmentCount());
    madDefBy += std::abs(static_cast<double>(sr.Seeds.size()) - md.ByModel);
    ++n;
    auto acc = [&](const std::string& key, const SeedOptions& o) {
      const SeedResult r = SelectSeeds(solver.Topology(), m.V, fp.AverageGeodesicDistance, fp.FeaturePoint, o);
      const double k = static_cast<double>(r.Seeds.size());
      err[key].first += std::abs(k - md.MedianHumanSegmentCount());
      err[key].second += std::abs(k - md.ByModel);
      signedErr[key] += k - md.MedianHumanSegmentCount();
    };
    for (double f : factors)
    {
      for (int mx : maxima)
      {
        for (int rule = 0; rule < 2; ++rule)
        {
          SeedOptions o;
          o.RadiusFactor = f;
          o.MaximumNumberOfSeeds = mx;
          o.CentreRule = rule != 0;
          char key[96];
          std::snprintf(key, sizeof key, "R=%.2f\tM=%d\tcentre=%d\t-\t-", f, mx, rule);
          acc(key, o);
        }
      }
    }
    for (double c : concav)
    {
      for (double fl : floors)
      {
        SeedOptions o;
        o.CentreConcavity = c;
        o.CentreCurvatureFloor = fl;
        char key[96];
        std::snprintf(key, sizeof key, "R=%.2f\tM=%d\tcentre=1\t%.2f\t%.1f", def.RadiusFactor,
          def.MaximumNumberOfSeeds, c, fl);
        acc(key, o);
      }
    }
  }
  std::printf("\n# %d meshes; defaults: mean |seeds - median human k| = %.3f, mean |seeds - nSeg_ByModel| = %.3f\n",
    n, madDef / n, madDefBy / n);
  std::printf("\nRadiusFactor\tMaxSeeds\tcentre\tCentreConcavity\tCurvFloor\tMAD_vs_median_k\tMAD_vs_nSeg_ByModel\tmean_signed_vs_median_k\n");
  for (const auto& [key, v] : err)
  {
    std::printf("%s\t%.3f\t%.3f\t%+.3f\n", key.c_str(), v.first / n, v.second / n, signedErr[key] / n);
  }
}

void RunSamples(const std::string& dir, const std::vector<Model>& models)
{
  const std::vector<int> ks = { 8, 16, 32, 64, 128 };
  std::printf("model\tfaces\tk\tpearson_A\tmax_rel_err_A\tcand_All\tcand_S\tcand_prec_exact\tcand_rec_exact\t"
              "cand_prec_2pct\tcand_rec_2pct\tseeds_All\tseeds_S\tsame_seed_vertices\tsame_seeds_2pct\tsec_S\n");
  std::map<int, std::vector<double>> agg; // k -> sums
  int n = 0;
  for (const Model& md : models)
  {
    Mesh m;
    if (!Load(dir, md, m))
    {
      continue;
    }
    ++n;
    GeodesicSolver solver(m.V, m.F, GeodesicMethod::Heat);
    const TriMeshTopology& topo = solver.Topology();
    const std::vector<double> Aall = AllA(md.Id, m, GeodesicMethod::Heat);
    const std::vector<unsigned char> fAll = Candidates(topo, Aall);
    const std::vector<Index> cAll = Flagged(fAll);
    const SeedResult sAll = SelectSeeds(topo, m.V, Aall, fAll);
    const double tol = 0.02 * MeshSize(m.V);
    for (int k : ks)
    {
      FeaturePointOptions o;
      o.NumberOfSamples = k;
      const auto t0 = std::chrono::steady_clock::now();
      const FeaturePointResult fp = ComputeFeaturePoints(solver, m.V, o);
      const double t = Seconds(t0);
      const std::vector<Index> cS = Flagged(fp.FeaturePoint);
      size_t common = 0;
      for (Index v : cS)
      {
        common += fAll[v] != 0;
      }
      double maxRel = 0.0;
      for (size_t v = 0; v < Aall.size(); ++v)
      {
        if (Aall[v] > 0)
        {
          maxRel = std::max(maxRel, std::abs(fp.AverageGeodesicDistance[v] - Aall[v]) / Aall[v]);
        }
      }
      const SeedResult sS = SelectSeeds(topo, m.V, fp.AverageGeodesicDistance, fp.FeaturePoint);
      std::vector<Index> a = sAll.Seeds, b = sS.Seeds;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      const double r = Pearson(Aall, fp.AverageGeodesicDistance);
      const double pe = cS.empty() ? 1.0 : static_cast<double>(common) / cS.size();
      const double re = cAll.empty() ? 1.0 : static_cast<double>(common) / cAll.size();
      const double p2 = Matched(m.V, cS, cAll, tol), r2 = Matched(m.V, cAll, cS, tol);
      const bool same = a == b, same2 = SameSeeds(m.V, a, b, tol);
      std::printf("%s\t%lld\t%d\t%.5f\t%.4f\t%zu\t%zu\t%.3f\t%.3f\t%.3f\t%.3f\t%zu\t%zu\t%d\t%d\t%.3f\n",
        md.Id.c_str(), md.Faces, k, r, maxRel, cAll.size(), cS.size(), pe, re, p2, r2, sAll.Seeds.size(),
        sS.Seeds.size(), same ? 1 : 0, same2 ? 1 : 0, t);
      std::fflush(stdout);
      std::vector<double>& s = agg[k];
      s.resize(9, 0.0);
      s[0] += r;
      s[1] = n == 1 ? r : std::min(s[1], r);
      s[2] += pe;
      s[3] += re;
      s[4] += p2;
      s[5] += r2;
      s[6] += same;
      s[7] += same2;
      s[8] += t;
    }
  }
  std::printf("\n# summary over %d meshes (All = Heat, every vertex a source)\n", n);
  std::printf("k\tmean_r\tmin_r\tprec_exact\trec_exact\tprec_2pct\trec_2pct\tsame_seed_vertices\tsame_seeds_2pct\tmean_sec\n");
  for (const auto& [k, s] : agg)
  {
    std::printf("%d\t%.5f\t%.5f\t%.3f\t%.3f\t%.3f\t%.3f\t%d/%d\t%d/%d\t%.3f\n", k, s[0] / n, s[1], s[2] / n, s[3] / n,
      s[4] / n, s[5] / n, static_cast<int>(s[6]), n, static_cast<int>(s[7]), n, s[8] / n);
  }
}

void RunExact(const std::string& dir, const std::vector<Model>& models)
{
  std::printf("model\tfaces\tmode\tpearson_A_heat_exact\tmean_rel_diff\tcand_heat\tcand_exact\tcand_prec_2pct\t"
              "cand_rec_2pct\tseeds_heat\tseeds_exact\tsame_seeds_2pct\tsec_heat\tsec_exact\n");
  for (const Model& md : models)
  {
    Mesh m;
    if (!Load(dir, md, m))
    {
      continue;
    }
    const double tol = 0.02 * MeshSize(m.V);
    TriMeshTopology topo(m.V, m.F);
    for (int all = 0; all < 2; ++all)
    {
      if (all && md.Faces >= 4000)
      {
        continue; // All with Exact: #V exact solves, only on the small meshes
      }
      std::vector<double> A[2];
      double sec[2] = { 0, 0 };
      for (int e = 0; e < 2; ++e)
      {
        const GeodesicMethod method = e ? GeodesicMethod::Exact : GeodesicMethod::Heat;
        const auto t0 = std::chrono::steady_clock::now();
        if (all)
        {
          A[e] = AllA(md.Id, m, method);
        }
        else
        {
          FeaturePointOptions o;
          o.Method = method;
          A[e] = ComputeFeaturePoints(m.V, m.F, o).AverageGeodesicDistance;
        }
        sec[e] = Seconds(t0);
      }
      double rel = 0.0;
      for (size_t v = 0; v < A[0].size(); ++v)
      {
        rel += A[1][v] > 0 ? std::abs(A[0][v] - A[1][v]) / A[1][v] : 0.0;
      }
      rel /= A[0].size();
      const auto f0 = Candidates(topo, A[0]), f1 = Candidates(topo, A[1]);
      const auto c0 = Flagged(f0), c1 = Flagged(f1);
      const SeedResult s0 = SelectSeeds(topo, m.V, A[0], f0), s1 = SelectSeeds(topo, m.V, A[1], f1);
      std::printf("%s\t%lld\t%s\t%.5f\t%.4f\t%zu\t%zu\t%.3f\t%.3f\t%zu\t%zu\t%d\t%.2f\t%.2f\n", md.Id.c_str(),
        md.Faces, all ? "All" : "Sampled64", Pearson(A[0], A[1]), rel, c0.size(), c1.size(),
        Matched(m.V, c0, c1, tol), Matched(m.V, c1, c0, tol), s0.Seeds.size(), s1.Seeds.size(),
        SameSeeds(m.V, s0.Seeds, s1.Seeds, tol) ? 1 : 0, sec[0], sec[1]);
      std::fflush(stdout);
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s seeds|samples|exact [ids...]\n", argv[0]);
    return 2;
  }
  const std::string dir = SharedDataDir() + "/data/psb";
  const std::vector<Model> models = Select(meshseg::benchmark::ReadManifest(dir + "/manifest.tsv"), argc, argv);
  if (models.empty())
  {
    std::fprintf(stderr, "no models (manifest %s/manifest.tsv)\n", dir.c_str());
    return 1;
  }
  const std::string what = argv[1];
  if (what == "seeds")
  {
    RunSeeds(dir, models);
  }
  else if (what == "samples")
  {
    RunSamples(dir, models);
  }
  else if (what == "exact")
  {
    RunExact(dir, models);
  }
  else
  {
    std::fprintf(stderr, "unknown command %s\n", what.c_str());
    return 2;
  }
  return 0;
}
