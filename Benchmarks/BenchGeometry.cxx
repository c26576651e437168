// SPDX-License-Identifier: BSD-3-Clause
// Geodesic and curvature timings per source on benchmark meshes and on
// Loop-subdivided versions of them (vtkLoopSubdivisionFilter, made here, not
// committed): exact, heat (factorisation and per solve separately), Dijkstra,
// and the two-ring curvature fit.
//
//   build/bin/MeshSegBenchGeometry --benchmark_repetitions=3 \
//       --benchmark_report_aggregates_only=true
//
// Meshes come from $MESHSEG_SHARED_DIR/data/psb/off (default ../shared next
// to the repository). Each benchmark reports the faces and the process's
// peak resident memory so far (PeakMB): run one size per process
// (--benchmark_filter) for a per-size memory figure, as
// Benchmarks/run-geometry-benchmarks.sh does.
#include "vtkMeshSegOFFReader.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "meshseg/Curvature.h"
#include "meshseg/DijkstraGeodesic.h"
#include "meshseg/ExactGeodesic.h"
#include "meshseg/HeatGeodesic.h"
#include "meshseg/Topology.h"
#include "meshseg/testing/Data.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace
{
struct Mesh
{
  meshseg::Points V;
  meshseg::Triangles F;
};

/// PSB mesh `id` after `levels` Loop subdivisions (cached), or nullptr.
const Mesh* GetMesh(int id, int levels)
{
  static std::map<std::pair<int, int>, std::unique_ptr<Mesh>> cache;
  auto& slot = cache[{ id, levels }];
  if (slot)
  {
    return slot.get();
  }
  vtkNew<vtkMeshSegOFFReader> reader;
  const std::string path = meshseg::testing::SharedDataDir() + "/data/psb/off/" + std::to_string(id) + ".off";
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
  if (mesh->GetNumberOfPolys() == 0)
  {
    return nullptr;
  }
  if (levels > 0)
  {
    vtkNew<vtkLoopSubdivisionFilter> loop;
    loop->SetInputData(mesh);
    loop->SetNumberOfSubdivisions(levels);
    loop->Update();
    mesh = loop->GetOutput();
  }
  slot = std::make_unique<Mesh>();
  slot->V.resize(mesh->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    slot->V.row(i) << p[0], p[1], p[2];
  }
  slot->F.resize(mesh->GetNumberOfPolys(), 3);
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  meshseg::Index f = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++f)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    slot->F.row(f) << static_cast<meshseg::Index>(ids[0]), static_cast<meshseg::Index>(ids[1]),
      static_cast<meshseg::Index>(ids[2]);
  }
  return slot.get();
}

double PeakMB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

const Mesh* Setup(benchmark::State& state)
{
  const Mesh* mesh = GetMesh(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  if (!mesh)
  {
    state.SkipWithError("benchmark mesh not found (set MESHSEG_SHARED_DIR)");
  }
  return mesh;
}

void Report(benchmark::State& state, const Mesh& mesh)
{
  state.counters["Faces"] = static_cast<double>(mesh.F.rows());
  state.counters["PeakMB"] = PeakMB();
}

void Exact(benchmark::State& state)
{
  const Mesh* mesh = Setup(state);
  if (!mesh)
  {
    return;
  }
  meshseg::TriMeshTopology topo(mesh->V, mesh->F);
  meshseg::ExactGeodesicSolver solver(topo, mesh->V);
  std::vector<double> d;
  for (auto _ : state)
  {
    solver.Compute({ 0 }, std::numeric_limits<double>::infinity(), d);
    benchmark::DoNotOptimize(d.data());
  }
  Report(state, *mesh);
}

void Dijkstra(benchmark::State& state)
{
  const Mesh* mesh = Setup(state);
  if (!mesh)
  {
    return;
  }
  meshseg::TriMeshTopology topo(mesh->V, mesh->F);
  meshseg::DijkstraGeodesicSolver solver(topo, mesh->V);
  std::vector<double> d;
  for (auto _ : state)
  {
    solver.Compute({ 0 }, d);
    benchmark::DoNotOptimize(d.data());
  }
  Report(state, *mesh);
}

void HeatFactorisation(benchmark::State& state)
{
  const Mesh* mesh = Setup(state);
  if (!mesh)
  {
    return;
  }
  for (auto _ : state)
  {
    meshseg::HeatGeodesicSolver solver(mesh->V, mesh->F);
    benchmark::DoNotOptimize(&solver);
  }
  Report(state, *mesh);
}

void HeatSolve(benchmark::State& state)
{
  const Mesh* mesh = Setup(state);
  if (!mesh)
  {
    return;
  }
  meshseg::HeatGeodesicSolver solver(mesh->V, mesh->F);
  std::vector<double> d;
  for (auto _ : state)
  {
    solver.Compute({ 0 }, d);
    benchmark::DoNotOptimize(d.data());
  }
  Report(state, *mesh);
}

void Curvature(benchmark::State& state)
{
  const Mesh* mesh = Setup(state);
  if (!mesh)
  {
    return;
  }
  for (auto _ : state)
  {
    meshseg::TriMeshTopology topo(mesh->V, mesh->F);
    auto result = meshseg::ComputeCurvatures(topo, mesh->V);
    benchmark::DoNotOptimize(result.Mean.data());
  }
  Report(state, *mesh);
}

/// (PSB id, Loop levels): 241 has 6,952 faces (x4 per level); 341 has 3,322.
void Sizes(benchmark::internal::Benchmark* b)
{
  b->Args({ 241, 0 })->Args({ 341, 2 })->Args({ 241, 2 })->Args({ 341, 3 });
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}
} // namespace

BENCHMARK(Dijkstra)->Apply(Sizes);
BENCHMARK(Exact)->Apply(Sizes)->Iterations(1);
BENCHMARK(HeatFactorisation)->Apply(Sizes)->Iterations(1);
BENCHMARK(HeatSolve)->Apply(Sizes);
BENCHMARK(Curvature)->Apply(Sizes)->Iterations(1);
BENCHMARK_MAIN();
