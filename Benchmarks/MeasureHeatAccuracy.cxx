// SPDX-License-Identifier: BSD-3-Clause
// MeasureHeatAccuracy: the heat method against exact polyhedral geodesics on
// every model of the benchmark data folder (the test
// HeatGeodesic.BenchmarkMeshesAgainstExactGeodesics checks the 38 models of
// SlowTestModelIds against a 3% bound; this prints every model's figure).
//
// Usage: MeshSegMeasureHeatAccuracy [--data DIR]   (default
// $MESHSEG_SHARED_DIR/data/psb, else ../shared/data/psb)
// Prints one row per model (faces, flips, added vertices, mean relative
// error with and without the intrinsic Delaunay triangulation), then the
// mean, the largest error and the models above 3%.
#include "meshseg/testing/HeatAccuracy.h"
#include "meshseg/testing/TestSupport.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  std::string dir = meshseg::testing::SharedDataDir() + "/data/psb";
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc)
    {
      dir = argv[++i];
    }
    else
    {
      std::fprintf(stderr, "usage: MeshSegMeasureHeatAccuracy [--data DIR]\n");
      return 2;
    }
  }
  std::vector<int> ids;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/off", ec))
  {
    if (entry.path().extension() == ".off")
    {
      ids.push_back(std::stoi(entry.path().stem().string()));
    }
  }
  if (ids.empty())
  {
    std::fprintf(stderr, "no .off files in %s/off\n", dir.c_str());
    return 1;
  }
  std::sort(ids.begin(), ids.end());
  std::printf("%-6s %8s %7s %7s %10s %10s\n", "model", "faces", "flips", "added", "mean rel", "no iDT");
  double sum = 0.0, worst = 0.0;
  std::vector<std::string> above;
  for (int id : ids)
  {
    meshseg::testing::Mesh m;
    if (!meshseg::testing::LoadOFF(dir + "/off/" + std::to_string(id) + ".off", m))
    {
      std::fprintf(stderr, "cannot read model %d\n", id);
      return 1;
    }
    const meshseg::testing::HeatAccuracy a = meshseg::testing::MeasureHeatAccuracy(m);
    std::printf("%-6d %8d %7d %7d %10.4f %10.4f\n", id, static_cast<int>(m.F.rows()),
      static_cast<int>(a.Flips), static_cast<int>(a.AddedVertices), a.MeanRelativeError,
      a.MeanRelativeErrorPlain);
    std::fflush(stdout);
    sum += a.MeanRelativeError;
    worst = std::max(worst, a.MeanRelativeError);
    if (a.MeanRelativeError >= 0.03)
    {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%d (%.1f%%)", id, 100.0 * a.MeanRelativeError);
      above.push_back(buf);
    }
  }
  std::printf("\n%zu models: mean %.2f%%, largest %.2f%%; at or above 3%%:", ids.size(),
    100.0 * sum / ids.size(), 100.0 * worst);
  for (const std::string& s : above)
  {
    std::printf(" %s", s.c_str());
  }
  std::printf("%s\n", above.empty() ? " none" : "");
  return 0;
}
