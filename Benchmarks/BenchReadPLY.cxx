// SPDX-License-Identifier: BSD-3-Clause
// Reading a binary PLY file of 2M triangles: the project's reader
// (vtkMeshSegPLYReader, which checks the header, the counts against the
// file's size, every index and every coordinate) against VTK's
// vtkPLYReader (which checks none of them), each Update on a fresh reader.
// The file is a UV sphere written by vtkPLYWriter into the temporary folder
// at the first run.
//
//   build/bin/MeshSegBenchReadPLY --benchmark_repetitions=5 \
//       --benchmark_report_aggregates_only=true
#include "vtkMeshSegPLYReader.h"

#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace
{
/// The binary PLY file, written once per process.
const std::string& File()
{
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() / "meshseg-bench-2m.ply").string();
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(1001);
    sphere->SetPhiResolution(1001);
    vtkNew<vtkPLYWriter> writer;
    writer->SetInputConnection(sphere->GetOutputPort());
    writer->SetFileTypeToBinary();
    writer->SetFileName(p.c_str());
    writer->Write();
    return p;
  }();
  return path;
}

template <class Reader>
void Read(benchmark::State& state)
{
  const std::string& path = File();
  vtkIdType faces = 0;
  for (auto _ : state)
  {
    vtkNew<Reader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    faces = reader->GetOutput()->GetNumberOfPolys();
    benchmark::DoNotOptimize(faces);
  }
  if (faces < 1900000)
  {
    state.SkipWithError("the file did not read as 2M faces");
  }
  state.counters["faces"] = static_cast<double>(faces);
}

void BM_MeshSegPLYReader(benchmark::State& state)
{
  Read<vtkMeshSegPLYReader>(state);
}

void BM_VTKPLYReader(benchmark::State& state)
{
  Read<vtkPLYReader>(state);
}

BENCHMARK(BM_MeshSegPLYReader)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_VTKPLYReader)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
