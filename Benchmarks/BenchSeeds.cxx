// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of feature points + seed selection (FeaturePoints.h, Seeds.h;
// Jiao, Zhang, Wu 2015 section 3), Google Benchmark.
//
// Meshes: PSB 341 (bearing, 3322 faces), 42 (glasses, 8324 faces, the "8k"
// size of the paper's timing), 1 (human, 9408 faces) and 281 (armadillo,
// 50542 faces) from $MESHSEG_SHARED_DIR/data/psb/off (default ../shared), and
// 1-to-4 midpoint subdivisions of 42 (33296, 133184 faces) and of 341
// (53152, 212608 faces). Without the shared data the benchmarks are skipped.
//
//   FeaturesAndSeeds/i  everything of issue 4 from (V, F): solver setup (heat
//                       factorisation), 64-sample A, candidates, seeds with
//                       the centre rule (default options)
//   Features/i          ComputeFeaturePoints with a prebuilt solver
//   Seeds/i             SelectSeeds only (A and candidates precomputed)
//
// Build: g++ -std=c++17 -O2 -DNDEBUG -I Filters/Core -I Testing/Core
//   -I/usr/include/eigen3 Benchmarks/BenchSeeds.cxx Filters/Core/*.cxx
//   -lbenchmark -lpthread
#include "meshseg/FeaturePoints.h"
#include "meshseg/Seeds.h"

#include "meshseg/testing/TestSupport.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{

struct Case
{
  const char* Id;
  int Subdivisions;
};
const Case kCases[] = { { "341", 0 }, { "42", 0 }, { "1", 0 }, { "281", 0 }, { "42", 1 }, { "341", 2 },
  { "42", 2 }, { "341", 3 } };

const Mesh* GetMesh(int which)
{
  static std::map<int, std::unique_ptr<Mesh>> cache;
  auto it = cache.find(which);
  if (it != cache.end())
  {
    return it->second.get();
  }
  auto m = std::make_unique<Mesh>();
  const Case& c = kCases[which];
  if (!LoadOFF(SharedDataDir() + "/data/psb/off/" + c.Id + ".off", *m))
  {
    cache[which] = nullptr;
    return nullptr;
  }
  for (int i = 0; i < c.Subdivisions; ++i)
  {
    *m = SubdivideMidpoint(*m);
  }
  return (cache[which] = std::move(m)).get();
}

void Label(benchmark::State& state, const Mesh& m)
{
  const Case& c = kCases[state.range(0)];
  state.SetLabel(std::string("psb") + c.Id + (c.Subdivisions ? " x4^" + std::to_string(c.Subdivisions) : ""));
  state.counters["faces"] = static_cast<double>(m.F.rows());
}

void FeaturesAndSeeds(benchmark::State& state)
{
  const Mesh* m = GetMesh(static_cast<int>(state.range(0)));
  if (!m)
  {
    state.SkipWithError("PSB data not found (set MESHSEG_SHARED_DIR)");
    return;
  }
  Index seeds = 0;
  for (auto _ : state)
  {
    GeodesicSolver solver(m->V, m->F, FeaturePointOptions{}.Method);
    const FeaturePointResult fp = ComputeFeaturePoints(solver, m->V);
    const SeedResult s = SelectSeeds(solver.Topology(), m->V, fp.AverageGeodesicDistance, fp.FeaturePoint);
    seeds = static_cast<Index>(s.Seeds.size());
    benchmark::DoNotOptimize(s.Seeds.data());
  }
  Label(state, *m);
  state.counters["seeds"] = seeds;
}

void Features(benchmark::State& state)
{
  const Mesh* m = GetMesh(static_cast<int>(state.range(0)));
  if (!m)
  {
    state.SkipWithError("PSB data not found (set MESHSEG_SHARED_DIR)");
    return;
  }
  GeodesicSolver solver(m->V, m->F, FeaturePointOptions{}.Method);
  for (auto _ : state)
  {
    const FeaturePointResult fp = ComputeFeaturePoints(solver, m->V);
    benchmark::DoNotOptimize(fp.AverageGeodesicDistance.data());
  }
  Label(state, *m);
}

void Seeds(benchmark::State& state)
{
  const Mesh* m = GetMesh(static_cast<int>(state.range(0)));
  if (!m)
  {
    state.SkipWithError("PSB data not found (set MESHSEG_SHARED_DIR)");
    return;
  }
  GeodesicSolver solver(m->V, m->F, FeaturePointOptions{}.Method);
  const FeaturePointResult fp = ComputeFeaturePoints(solver, m->V);
  for (auto _ : state)
  {
    const SeedResult s = SelectSeeds(solver.Topology(), m->V, fp.AverageGeodesicDistance, fp.FeaturePoint);
    benchmark::DoNotOptimize(s.Seeds.data());
  }
  Label(state, *m);
}

} // namespace

BENCHMARK(FeaturesAndSeeds)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);
BENCHMARK(Features)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);
BENCHMARK(Seeds)->DenseRange(0, 7)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
