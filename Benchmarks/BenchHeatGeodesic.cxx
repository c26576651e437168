// SPDX-License-Identifier: BSD-3-Clause
// Google Benchmark of meshseg::HeatGeodesicSolver: setup (refinement, flips,
// assembly, factorisations) and per-solve time, on PSB meshes and their
// 1-to-4 midpoint subdivisions (about 7k, 28k, 50k, 111k and 200k faces).
// Meshes come from $MESHSEG_SHARED_DIR/data/psb/off (default ../shared);
// missing meshes are reported as skipped.
#include "meshseg/HeatGeodesic.h"

#include "meshseg/testing/TestSupport.h"

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <utility>

namespace
{
using meshseg::testing::Mesh;

// PSB mesh `id` subdivided `levels` times (cached).
const Mesh* GetMesh(const std::string& id, int levels)
{
  static std::map<std::pair<std::string, int>, Mesh> cache;
  const auto key = std::make_pair(id, levels);
  auto it = cache.find(key);
  if (it == cache.end())
  {
    Mesh m;
    if (!meshseg::testing::LoadOFF(meshseg::testing::SharedDataDir() + "/data/psb/off/" + id + ".off", m))
    {
      return nullptr;
    }
    for (int l = 0; l < levels; ++l)
    {
      m = meshseg::testing::SubdivideMidpoint(m);
    }
    it = cache.emplace(key, std::move(m)).first;
  }
  return &it->second;
}

void BM_HeatSetup(benchmark::State& state, std::string id, int levels)
{
  const Mesh* m = GetMesh(id, levels);
  if (!m)
  {
    state.SkipWithError("PSB mesh not found (set MESHSEG_SHARED_DIR)");
    return;
  }
  double factor = 0.0, delaunay = 0.0;
  long flips = 0, added = 0;
  for (auto _ : state)
  {
    meshseg::HeatGeodesicSolver solver(m->V, m->F);
    factor = solver.FactorizationSeconds();
    delaunay = solver.DelaunaySeconds();
    flips = solver.NumberOfFlips();
    added = solver.NumberOfAddedVertices();
  }
  state.counters["faces"] = static_cast<double>(m->F.rows());
  state.counters["factor_ms"] = 1e3 * factor;
  state.counters["idt_ms"] = 1e3 * delaunay;
  state.counters["flips"] = static_cast<double>(flips);
  state.counters["added_v"] = static_cast<double>(added);
}

void BM_HeatSolve(benchmark::State& state, std::string id, int levels)
{
  const Mesh* m = GetMesh(id, levels);
  if (!m)
  {
    state.SkipWithError("PSB mesh not found (set MESHSEG_SHARED_DIR)");
    return;
  }
  const meshseg::HeatGeodesicSolver solver(m->V, m->F);
  std::vector<double> d;
  meshseg::Index source = 0;
  const meshseg::Index nv = static_cast<meshseg::Index>(m->V.rows());
  for (auto _ : state)
  {
    solver.Compute({ source }, d);
    source = (source + 7919) % nv; // vary the source
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["faces"] = static_cast<double>(m->F.rows());
}

// 241 (Bird, 6952 faces) -> 27.8k -> 111k; 302 (Bust, 50k faces) -> 201k.
BENCHMARK_CAPTURE(BM_HeatSetup, psb241_7k, std::string("241"), 0)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_HeatSetup, psb241_28k, std::string("241"), 1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_HeatSetup, psb302_50k, std::string("302"), 0)->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_HeatSetup, psb241_111k, std::string("241"), 2)->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_HeatSetup, psb302_201k, std::string("302"), 1)->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_HeatSolve, psb241_7k, std::string("241"), 0)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_HeatSolve, psb241_28k, std::string("241"), 1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_HeatSolve, psb302_50k, std::string("302"), 0)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_HeatSolve, psb241_111k, std::string("241"), 2)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_CAPTURE(BM_HeatSolve, psb302_201k, std::string("302"), 1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
} // namespace

BENCHMARK_MAIN();
