// SPDX-License-Identifier: BSD-3-Clause
// Abort from another thread during each stage of the one-shot filter on a
// mesh of about a million faces: the filter returns, without an error, with
// an empty output. (How quickly is measured by the tool's --stats, the
// longest wait between progress reports; see Benchmarks/run-segment-benchmarks.sh.)
#include "vtkMeshSegPointGuidedSegmentation.h"

#include "MeshSegTestCheck.h"

#include "meshseg/Pipeline.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace
{
/// Runs the filter on `mesh`, aborting from a second thread once its progress
/// passes `at` (a negative `at`: once it has started, while it prepares the
/// mesh). Returns the seconds from the abort to the filter's return.
double RunAborting(vtkPolyData* mesh, double at, bool& aborted, int& points)
{
  vtkNew<vtkMeshSegPointGuidedSegmentation> filter;
  filter->SetInputData(mesh);
  std::atomic<bool> started(false), done(false), fired(false);
  std::chrono::steady_clock::time_point firedAt;
  vtkNew<vtkCallbackCommand> onStart;
  onStart->SetClientData(&started);
  onStart->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    static_cast<std::atomic<bool>*>(client)->store(true);
  });
  filter->AddObserver(vtkCommand::StartEvent, onStart);
  std::thread watcher([&]() {
    while (!done.load())
    {
      if (started.load() && (at < 0.0 || filter->GetProgress() > at))
      {
        firedAt = std::chrono::steady_clock::now();
        fired.store(true);
        filter->SetAbortExecute(1);
        return;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  const bool error = MeshSegTestCheck::RunExpectingError(filter);
  done.store(true);
  watcher.join();
  aborted = fired.load() && !error;
  points = static_cast<int>(filter->GetOutput()->GetNumberOfPoints());
  return fired.load()
    ? std::chrono::duration<double>(std::chrono::steady_clock::now() - firedAt).count()
    : -1.0;
}
} // namespace

int TestLargeMeshAbort(int, char*[])
{
  // A UV sphere of 1000 x 502 quads, as 1,000,000 triangles.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(1000);
  sphere->SetPhiResolution(502);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  triangles->Update();
  vtkPolyData* mesh = triangles->GetOutput();
  CHECK(mesh->GetNumberOfCells() >= 1000000, "a million faces (" << mesh->GetNumberOfCells() << ")");

  // Just inside each stage's progress range, and before the first report.
  std::vector<std::pair<std::string, double>> stages = { { "prepare", -1.0 } };
  for (const auto& stage : meshseg::kPipelineStages)
  {
    stages.emplace_back(stage.Name, stage.ProgressStart + 0.001);
  }
  for (const auto& [name, at] : stages)
  {
    bool aborted = false;
    int points = -1;
    const double seconds = RunAborting(mesh, at, aborted, points);
    std::printf("abort in %s: returned %.3f s after the abort\n", name.c_str(), seconds);
    CHECK(aborted, "abort in " << name << ": fired, no error");
    CHECK(points == 0, "abort in " << name << ": empty output (" << points << " points)");
  }
  return MeshSegTestCheck::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
