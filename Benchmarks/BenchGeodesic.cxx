// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of the geodesic distance methods (Google Benchmark).
//
// Meshes: PSB 241 (bird, 6952 faces) and PSB 341 (bearing, 3322 faces) from
// $MESHSEG_SHARED_DIR/data/psb/off (default ../shared), refined by 1-to-4
// midpoint subdivision (meshseg/testing/Meshes.h; the product benchmark will use
// vtkLoopSubdivisionFilter later):
//   0: bird      6952 faces      1: bearing  x16 =  53152 faces
//   2: bird x16 111232 faces     3: bearing  x64 = 212608 faces
// Without the shared data, icospheres of similar sizes are used instead.
//
// Every benchmark reports the peak resident set size of the process
// (getrusage ru_maxrss) as the counter peak_rss_MB; run one process per
// benchmark and size to get per-size memory, e.g.
//   for s in 0 1 2 3; do ./bench --benchmark_filter="Exact/$s\$"; done
//
// Build: g++ -std=c++17 -O2 -DNDEBUG -I Filters/Core -I Testing/Core
//   -I/usr/include/eigen3 Benchmarks/BenchGeodesic.cxx Filters/Core/*.cxx
//   -lbenchmark -lpthread
#include "meshseg/DijkstraGeodesic.h"
#include "meshseg/ExactGeodesic.h"
#include "meshseg/Topology.h"
#if __has_include("meshseg/HeatGeodesic.h")
#include "meshseg/HeatGeodesic.h"
#define BENCH_HAVE_HEAT 1
#endif

#include "meshseg/testing/TestSupport.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <map>
#include <memory>
#include <string>

using namespace meshseg;
using namespace meshseg::testing;

namespace
{
const Mesh& GetMesh(int which)
{
  static std::map<int, std::unique_ptr<Mesh>> cache;
  auto it = cache.find(which);
  if (it != cache.end())
  {
    return *it->second;
  }
  const std::string dir = SharedDataDir() + "/data/psb/off/";
  auto m = std::make_unique<Mesh>();
  const bool bird = which == 0 || which == 2;
  const int subdiv = which == 0 ? 0 : (which == 3 ? 3 : 2);
  if (!LoadOFF(dir + (bird ? "241.off" : "341.off"), *m))
  {
    // Fallback: icospheres with 5120, 81920, 81920, 327680 faces.
    *m = Icosphere(1.0, which == 0 ? 4 : (which == 3 ? 7 : 6));
  }
  else
  {
    for (int i = 0; i < subdiv; ++i)
    {
      *m = SubdivideMidpoint(*m);
    }
  }
  return *(cache[which] = std::move(m));
}

void SetCounters(benchmark::State& state, const Mesh& m)
{
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  state.counters["faces"] = static_cast<double>(m.F.rows());
  state.counters["peak_rss_MB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
}

// Per-source times: the source changes each iteration (deterministically).
Index SourceFor(int64_t iteration, Index nv)
{
  return static_cast<Index>((iteration * 7919 + 13) % nv);
}

void BM_Exact(benchmark::State& state)
{
  const Mesh& m = GetMesh(static_cast<int>(state.range(0)));
  TriMeshTopology topo(m.V, m.F);
  ExactGeodesicSolver solver(topo, m.V);
  std::vector<double> d;
  int64_t it = 0;
  double windows = 0, peak = 0;
  for (auto _ : state)
  {
    solver.Compute({ SourceFor(it++, topo.NumVertices()) }, std::numeric_limits<double>::infinity(), d);
    benchmark::DoNotOptimize(d.data());
    windows += static_cast<double>(solver.LastWindowCount());
    peak = std::max(peak, static_cast<double>(solver.LastPeakWindows()));
  }
  state.counters["windows"] = windows / std::max<int64_t>(it, 1);
  state.counters["peak_live_windows"] = peak;
  SetCounters(state, m);
}

void BM_Dijkstra(benchmark::State& state)
{
  const Mesh& m = GetMesh(static_cast<int>(state.range(0)));
  TriMeshTopology topo(m.V, m.F);
  DijkstraGeodesicSolver solver(topo, m.V);
  std::vector<double> d;
  int64_t it = 0;
  for (auto _ : state)
  {
    solver.Compute({ SourceFor(it++, topo.NumVertices()) }, d);
    benchmark::DoNotOptimize(d.data());
  }
  SetCounters(state, m);
}

void BM_Topology(benchmark::State& state)
{
  const Mesh& m = GetMesh(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    TriMeshTopology topo(m.V, m.F);
    benchmark::DoNotOptimize(topo.NumEdges());
  }
  SetCounters(state, m);
}

#ifdef BENCH_HAVE_HEAT
void BM_HeatFactorisation(benchmark::State& state)
{
  const Mesh& m = GetMesh(static_cast<int>(state.range(0)));
  for (auto _ : state)
  {
    try
    {
      HeatGeodesicSolver solver(m.V, m.F);
      benchmark::DoNotOptimize(solver.TimeStep());
    }
    catch (const std::exception& e)
    {
      state.SkipWithError(e.what());
      break;
    }
  }
  SetCounters(state, m);
}

void BM_HeatSolve(benchmark::State& state)
{
  const Mesh& m = GetMesh(static_cast<int>(state.range(0)));
  std::unique_ptr<HeatGeodesicSolver> solver;
  try
  {
    solver = std::make_unique<HeatGeodesicSolver>(m.V, m.F);
  }
  catch (const std::exception& e)
  {
    state.SkipWithError(e.what());
    return;
  }
  std::vector<double> d;
  int64_t it = 0;
  for (auto _ : state)
  {
    solver->Compute({ SourceFor(it++, static_cast<Index>(m.V.rows())) }, d);
    benchmark::DoNotOptimize(d.data());
  }
  SetCounters(state, m);
}
#endif
} // namespace

BENCHMARK(BM_Topology)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Dijkstra)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Exact)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
#ifdef BENCH_HAVE_HEAT
BENCHMARK(BM_HeatFactorisation)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HeatSolve)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

BENCHMARK_MAIN();
