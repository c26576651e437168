// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Data.h
 * @brief The data the tests and the benchmarks read: OFF files, the
 *        benchmark data folder (../shared beside the repository, or
 *        $MESHSEG_SHARED_DIR), the repository's Data/ folder, and the fixed
 *        list of models the slow tests loop over.
 */
#ifndef meshseg_testing_Data_h
#define meshseg_testing_Data_h

#include "meshseg/OFFFile.h"
#include "meshseg/testing/Meshes.h"

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace meshseg
{
namespace testing
{

/**
 * Reads an OFF file with the product's parser (meshseg/OFFFile.h) into a
 * triangle mesh: polygons with more sides are fan-triangulated. Returns
 * false when the file cannot be opened or parsed.
 */
inline bool LoadOFF(const std::string& path, Mesh& out)
{
  std::ifstream file(path);
  if (!file)
  {
    return false;
  }
  OFFMesh off;
  ParseOFF(file, off);
  if (!off.Error.empty())
  {
    return false;
  }
  const Eigen::Index nv = static_cast<Eigen::Index>(off.Points.size() / 3);
  out.V.resize(nv, 3);
  for (Eigen::Index v = 0; v < nv; ++v)
  {
    out.V.row(v) << off.Points[3 * v], off.Points[3 * v + 1], off.Points[3 * v + 2];
  }
  std::vector<Eigen::Vector3i> tris;
  for (std::size_t f = 0; f + 1 < off.Offsets.size(); ++f)
  {
    const std::int64_t* ids = off.Connectivity.data() + off.Offsets[f];
    const std::int64_t n = off.Offsets[f + 1] - off.Offsets[f];
    for (std::int64_t j = 1; j + 1 < n; ++j)
    {
      tris.emplace_back(static_cast<int>(ids[0]), static_cast<int>(ids[j]), static_cast<int>(ids[j + 1]));
    }
  }
  out.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t t = 0; t < tris.size(); ++t)
  {
    out.F.row(static_cast<Eigen::Index>(t)) = tris[t].transpose();
  }
  return true;
}

/// Directory with shared data: $MESHSEG_SHARED_DIR, else "../shared"
/// relative to the repository root, i.e. "/work/shared" layout.
inline std::string SharedDataDir()
{
  if (const char* env = std::getenv("MESHSEG_SHARED_DIR"))
  {
    return env;
  }
#ifdef MESHSEG_SOURCE_DIR
  return std::string(MESHSEG_SOURCE_DIR) + "/../shared";
#else
  return "../shared";
#endif
}

/// A file of the repository's Data/ folder (the toy animal, the cup).
inline std::string RepositoryDataFile(const std::string& name)
{
#ifdef MESHSEG_SOURCE_DIR
  return std::string(MESHSEG_SOURCE_DIR) + "/Data/" + name;
#else
  return "Data/" + name;
#endif
}

/**
 * Ids of the benchmark models that the slow tests (exact geodesics, heat
 * against exact, curvature) loop over: ids 1 and 2 of each of the 19
 * categories, the 38 models the data folder first held and on which those
 * tests' bounds were set. A fixed list, so that the tests' time does not grow
 * with the data folder (Benchmarks/MeasureHeatAccuracy.cxx measures every
 * model of the folder).
 */
inline std::vector<std::string> SlowTestModelIds()
{
  std::vector<std::string> ids;
  for (int first = 1; first <= 381; first += 20)
  {
    if (first == 261)
    {
      continue; // 261-280 (Spring) is not in the benchmark
    }
    ids.push_back(std::to_string(first));
    ids.push_back(std::to_string(first + 1));
  }
  return ids;
}

} // namespace testing
} // namespace meshseg

#endif
