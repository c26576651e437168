// SPDX-License-Identifier: BSD-3-Clause
// Runs the filters in two std::threads at once, each thread on its own mesh
// (reader, curvatures, geodesic distance, feature points, one-shot
// segmentation), and checks that every output array is bitwise equal to the
// one of the same filters run sequentially: the filters share no mutable
// state across instances.
#include "vtkMeshSegCurvatures.h"
#include "vtkMeshSegFeaturePoints.h"
#include "vtkMeshSegGeodesicDistance.h"
#include "vtkMeshSegOFFReader.h"
#include "vtkMeshSegPointGuidedSegmentation.h"

#include "MeshSegTestCheck.h"
#include "MeshSegTestRender.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace
{
/// The numeric arrays of one filter output, by "<P|C|F>:<name>", as the bit
/// patterns of their values read as doubles (exact for every type used).
struct Snapshot
{
  vtkIdType Points = -1;
  vtkIdType Cells = -1;
  std::map<std::string, std::vector<std::uint64_t>> Arrays;
};

void Collect(vtkFieldData* data, const char* prefix, Snapshot& s)
{
  for (int i = 0; i < data->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = data->GetArray(i);
    if (!a || !a->GetName() || std::string(a->GetName()).find("Seconds") != std::string::npos)
    {
      continue; // non-numeric, unnamed, or timings (StageSeconds)
    }
    std::vector<std::uint64_t>& bits = s.Arrays[std::string(prefix) + ":" + a->GetName()];
    const vtkIdType n = a->GetNumberOfTuples() * a->GetNumberOfComponents();
    bits.resize(static_cast<std::size_t>(n));
    for (vtkIdType k = 0; k < n; ++k)
    {
      const double v = a->GetComponent(k / a->GetNumberOfComponents(), static_cast<int>(k % a->GetNumberOfComponents()));
      std::memcpy(&bits[static_cast<std::size_t>(k)], &v, sizeof v);
    }
  }
}

Snapshot Take(vtkPolyData* out)
{
  Snapshot s;
  s.Points = out->GetNumberOfPoints();
  s.Cells = out->GetNumberOfCells();
  Collect(out->GetPointData(), "P", s);
  Collect(out->GetCellData(), "C", s);
  Collect(out->GetFieldData(), "F", s);
  return s;
}

/// A synthetic mesh built without any file: a sphere with three fingers.
vtkSmartPointer<vtkPolyData> Blob()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(sphere->GetOutput());
  const double tips[3][3] = { { 0.5, 0.0, 0.0 }, { -0.25, 0.433, 0.0 }, { 0.0, 0.0, 0.5 } };
  vtkPoints* pts = mesh->GetPoints();
  for (vtkIdType i = 0; i < pts->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    double scale = 1.0;
    for (const auto& t : tips)
    {
      const double d2 = vtkMath::Distance2BetweenPoints(p, t);
      scale += 1.5 * std::exp(-40.0 * d2);
    }
    pts->SetPoint(i, scale * p[0], scale * p[1], scale * p[2]);
  }
  return mesh;
}

/// One thread's work: read (or take) its mesh, then run each filter on it.
/// Returns the outputs' snapshots in a fixed order.
using MeshSource = std::function<vtkSmartPointer<vtkPolyData>()>;

std::vector<Snapshot> RunFilters(const MeshSource& source)
{
  std::vector<Snapshot> out;
  vtkSmartPointer<vtkPolyData> mesh = source();
  out.push_back(Take(mesh));

  vtkNew<vtkMeshSegCurvatures> curvatures;
  curvatures->SetInputData(mesh);
  curvatures->Update();
  out.push_back(Take(curvatures->GetOutput()));

  for (int method : { vtkMeshSegGeodesicDistance::EXACT, vtkMeshSegGeodesicDistance::HEAT })
  {
    vtkNew<vtkMeshSegGeodesicDistance> geodesic;
    geodesic->SetInputData(mesh);
    geodesic->SetMethod(method);
    geodesic->AddSourceId(0);
    geodesic->AddSourceId(mesh->GetNumberOfPoints() / 2);
    geodesic->ComputeNearestSourceOn();
    geodesic->Update();
    out.push_back(Take(geodesic->GetOutput()));
  }

  vtkNew<vtkMeshSegFeaturePoints> features;
  features->SetInputData(mesh);
  features->Update();
  out.push_back(Take(features->GetOutput()));

  vtkNew<vtkMeshSegPointGuidedSegmentation> segmentation;
  segmentation->SetInputData(mesh);
  segmentation->Update();
  out.push_back(Take(segmentation->GetOutput()));
  return out;
}

const char* const kStep[] = { "input", "curvatures", "exact geodesic", "heat geodesic",
  "feature points", "segmentation" };

/// Same outputs, bit for bit; `what` names the run.
void Compare(const std::vector<Snapshot>& ref, const std::vector<Snapshot>& got, const std::string& what)
{
  CHECK(ref.size() == got.size(), what << ": number of outputs");
  for (std::size_t i = 0; i < ref.size() && i < got.size(); ++i)
  {
    const std::string step = what + ", " + kStep[i];
    CHECK(ref[i].Points == got[i].Points && ref[i].Cells == got[i].Cells, step << ": points and cells");
    CHECK(ref[i].Arrays.size() == got[i].Arrays.size(), step << ": number of arrays");
    for (const auto& a : ref[i].Arrays)
    {
      auto it = got[i].Arrays.find(a.first);
      CHECK(it != got[i].Arrays.end(), step << ": array " << a.first);
      if (it != got[i].Arrays.end())
      {
        CHECK(it->second == a.second, step << ": array " << a.first << " is bitwise equal");
      }
    }
  }
}

MeshSource FromFile(const char* name)
{
  return [name]() {
    vtkNew<vtkMeshSegOFFReader> reader;
    reader->SetFileName(MeshSegTestRender::DataFile(name).c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
    return mesh;
  };
}
} // namespace

int TestConcurrentFilters(int, char*[])
{
  // The synthetic mesh is built once; each thread only reads it (the filters
  // do not modify their input) and runs on its own pipeline.
  vtkSmartPointer<vtkPolyData> blob = Blob();
  const std::vector<std::pair<std::string, MeshSource>> meshes = {
    { "animal.off", FromFile("animal.off") },
    { "cup.off", FromFile("cup.off") },
    { "blob", [blob]() { return blob; } },
  };

  // Sequential reference.
  std::vector<std::vector<Snapshot>> ref;
  for (const auto& m : meshes)
  {
    ref.push_back(RunFilters(m.second));
    const Snapshot& seg = ref.back().back();
    double segments = -1.0;
    const auto n = seg.Arrays.find("F:NumberOfSegments");
    if (n != seg.Arrays.end() && !n->second.empty())
    {
      std::memcpy(&segments, n->second.data(), sizeof segments);
    }
    std::cout << m.first << ": " << seg.Cells << " faces, " << segments << " segments\n";
    CHECK(segments >= 1.0, m.first << ": NumberOfSegments");
    CHECK(seg.Arrays.count("C:SegmentId") == 1, m.first << ": SegmentId");
    CHECK(ref.back()[4].Arrays.count("P:AverageGeodesicDistance") == 1, m.first << ": feature arrays");
  }

  // Two threads at once, each on a different mesh, every pair, a few rounds.
  const int rounds = 3;
  for (int round = 0; round < rounds; ++round)
  {
    for (std::size_t a = 0; a < meshes.size(); ++a)
    {
      const std::size_t b = (a + 1 + static_cast<std::size_t>(round) % (meshes.size() - 1)) % meshes.size();
      std::vector<Snapshot> outA, outB;
      std::thread ta([&] { outA = RunFilters(meshes[a].second); });
      std::thread tb([&] { outB = RunFilters(meshes[b].second); });
      ta.join();
      tb.join();
      const std::string what = "round " + std::to_string(round) + ", " + meshes[a].first + " with " + meshes[b].first;
      Compare(ref[a], outA, what + " (thread 1)");
      Compare(ref[b], outB, what + " (thread 2)");
    }
  }
  std::cout << rounds * meshes.size() << " concurrent pairs compared\n";

  if (MeshSegTestCheck::Failures())
  {
    std::cerr << MeshSegTestCheck::Failures() << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
