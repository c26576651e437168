// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BenchmarkData.h
 * @brief The Princeton Segmentation Benchmark's data layout (Chen,
 *        Golovinskiy, Funkhouser 2009) as MeshSeg reads it: the manifest of
 *        models, the `.seg` label files, and where the files of a model are.
 *
 * Layout of a data folder (as ../shared/data/psb and the benchmark package):
 *   manifest.tsv                      one row per model (columns below)
 *   off/<id>.off                      the mesh
 *   seg/Benchmark/<id>/<id>_<k>.seg   human segmentation k (k = 0..n-1)
 * A `.seg` file holds one integer label per line, line i for face i.
 *
 * Used by `meshseg benchmark` and `meshseg evaluate`, the measurement
 * programs of Benchmarks/ and the tests. VTK-free (the standard library and
 * the core's types only).
 */
#ifndef meshseg_BenchmarkData_h
#define meshseg_BenchmarkData_h

#include "meshseg/Types.h"

#include <string>
#include <vector>

namespace meshseg
{
namespace benchmark
{

/// One row of manifest.tsv.
struct Model
{
  std::string Id;
  std::string Category;
  long long Vertices = 0;
  long long Faces = 0;
  /// The number of human segmentations (n_human_segs).
  int Humans = 0;
  /// The segment count of each human segmentation (k_per_human_seg...).
  std::vector<int> HumanSegmentCounts;
  /// The humans' most common segment count for the model (nSeg_ByModel) and
  /// in its category (nSeg_ByCategory), as the benchmark defines them.
  int ByModel = 0;
  int ByCategory = 0;

  /// The median of HumanSegmentCounts (0 when there are none).
  double MedianHumanSegmentCount() const;
};

/**
 * Reads manifest.tsv: a header row naming the columns (tab separated), then
 * one row per model. The columns id, category, n_human_segs, nSeg_ByModel and
 * nSeg_ByCategory are required (counts from 1 to 1000); n_vertices, n_faces
 * and the per-human counts (a column starting with k_per_human_seg) are read
 * when present. Blank lines are skipped.
 * @throws meshseg::Error naming the file and the line when it cannot be used
 *         (missing, no such column, a malformed row, no model).
 */
std::vector<Model> ReadManifest(const std::string& path);

/// `data`/manifest.tsv, `data`/off/<id>.off and the human segmentation k.
std::string ManifestPath(const std::string& data);
std::string MeshPath(const std::string& data, const std::string& id);
std::string HumanSegmentationPath(const std::string& data, const std::string& id, int k);

/**
 * Reads a `.seg` file: one integer per line (blank lines skipped).
 * @param expectedLabels  when >= 0, the number of labels the file must hold
 *                        (the mesh's face count).
 * @throws meshseg::Error naming the file (and the line) when it cannot be
 *         opened, a line is not one integer, or the count differs.
 */
std::vector<int> ReadSegFile(const std::string& path, long long expectedLabels = -1);

/**
 * Writes `labels` as a `.seg` file, under a temporary name first that is
 * renamed when complete (a failed write leaves no partial file).
 * @throws meshseg::Error when the file cannot be written.
 */
void WriteSegFile(const std::string& path, const std::vector<int>& labels);

/// The human segmentations of `model` (each checked to hold `faces` labels).
std::vector<std::vector<int>> ReadHumanSegmentations(
  const std::string& data, const Model& model, long long faces);

/// The categories of `models` in order of first appearance.
std::vector<std::string> Categories(const std::vector<Model>& models);

} // namespace benchmark
} // namespace meshseg

#endif
