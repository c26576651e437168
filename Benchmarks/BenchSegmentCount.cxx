// SPDX-License-Identifier: BSD-3-Clause
// Re-execution of the one-shot filter when only NumberOfSegments changes, as
// the ParaView slider does: the cached curvature, feature points and seeds
// are reused and only the merge hierarchy is cut again. Timed per Update on
// benchmark mesh 126 (an octopus, 12.6k faces) after one Loop subdivision
// (50.6k faces), and, for comparison, the first (full) execution.
//
//   build/bin/MeshSegBenchSegmentCount --benchmark_repetitions=5 \
//       --benchmark_report_aggregates_only=true
//
// The mesh comes from $MESHSEG_SHARED_DIR/data/psb/off (default ../shared
// next to the repository); without it the benchmarks are skipped.
#include "vtkMeshSegOFFReader.h"
#include "vtkMeshSegPointGuidedSegmentation.h"

#include "meshseg/testing/Data.h"

#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <string>

namespace
{
std::string MeshPath()
{
  return meshseg::testing::SharedDataDir() + "/data/psb/off/126.off";
}

/// Benchmark mesh 126 after one Loop subdivision, or nullptr if absent.
vtkPolyData* Mesh()
{
  static vtkSmartPointer<vtkPolyData> mesh;
  if (!mesh)
  {
    vtkNew<vtkMeshSegOFFReader> reader;
    reader->SetFileName(MeshPath().c_str());
    vtkNew<vtkLoopSubdivisionFilter> loop;
    loop->SetInputConnection(reader->GetOutputPort());
    loop->SetNumberOfSubdivisions(1);
    loop->Update();
    mesh = loop->GetOutput();
  }
  return mesh->GetNumberOfPolys() > 0 ? mesh.Get() : nullptr;
}

/// True when the output says the seeds stage came from the cache.
bool SeedsReused(vtkMeshSegPointGuidedSegmentation* filter)
{
  vtkIntArray* reused =
    vtkIntArray::SafeDownCast(filter->GetOutput()->GetFieldData()->GetArray("StageReused"));
  // Stages: topology, curvature, feature points, seeds, segmentation, total.
  return reused && reused->GetNumberOfValues() > 3 && reused->GetValue(3) == 1;
}

void SegmentCountChange(benchmark::State& state)
{
  vtkPolyData* mesh = Mesh();
  if (!mesh)
  {
    state.SkipWithError("benchmark mesh 126 not found (set MESHSEG_SHARED_DIR)");
    return;
  }
  vtkNew<vtkMeshSegPointGuidedSegmentation> filter;
  filter->SetInputData(mesh);
  filter->Update();
  int k = 2;
  for (auto _ : state)
  {
    k = k == 12 ? 2 : k + 1;
    filter->SetNumberOfSegments(k);
    filter->Update();
  }
  if (!SeedsReused(filter))
  {
    state.SkipWithError("the seeds stage ran again: the cache was not used");
  }
  state.counters["Faces"] = static_cast<double>(mesh->GetNumberOfPolys());
}

void FullExecution(benchmark::State& state)
{
  vtkPolyData* mesh = Mesh();
  if (!mesh)
  {
    state.SkipWithError("benchmark mesh 126 not found (set MESHSEG_SHARED_DIR)");
    return;
  }
  for (auto _ : state)
  {
    vtkNew<vtkMeshSegPointGuidedSegmentation> filter;
    filter->SetInputData(mesh);
    filter->Update();
  }
  state.counters["Faces"] = static_cast<double>(mesh->GetNumberOfPolys());
}
} // namespace

BENCHMARK(SegmentCountChange)->Unit(benchmark::kMillisecond);
BENCHMARK(FullExecution)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
