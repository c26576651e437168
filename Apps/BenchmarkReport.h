// SPDX-License-Identifier: BSD-3-Clause
// The report of `meshseg benchmark`: what it measured per model, and the
// files it writes from that (models.csv, summary.md, the charts and the
// contact sheet of the segmentations).
#ifndef meshseg_apps_BenchmarkReport_h
#define meshseg_apps_BenchmarkReport_h

#include "Commands.h"

#include "meshseg/BenchmarkData.h"
#include "meshseg/SegmentationMetrics.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <utility>
#include <vector>

class vtkImageData;

namespace meshsegapp
{
/// Side of a contact sheet tile, in pixels.
constexpr int BenchmarkTileSize = 128;

/// One protocol of the benchmark on one model: a requested segment count
/// (0: the method's own), what came out and its scores.
struct ProtocolScore
{
  int Requested = 0;
  long long Segments = 0;
  meshseg::SegmentationMetrics Metrics;
};

/// What the benchmark measures on one model.
struct BenchmarkResult
{
  meshseg::benchmark::Model Entry;
  bool Ok = false;
  vtkIdType Faces = 0;
  vtkIdType Vertices = 0;
  int SeedLimit = 0; ///< 0: the method's own
  SegmentationCounts Counts;
  std::vector<std::pair<std::string, double>> Stages; ///< read, the filter's stages, metrics
  double Seconds = 0; ///< read + segmentation + metrics
  /// Each the mean over the model's human segmentations (Scores.h).
  meshseg::SegmentationMetrics Predicted, Humans, OneSegment, EveryFace;
  bool HumansDefined = false; ///< false with a single human segmentation
  /// Both protocols of the benchmark from the same run (the merge hierarchy
  /// cut at the other count): the automatic count and k = nSeg_ByModel.
  /// Predicted is one of them, or the by-category count's.
  ProtocolScore Automatic, ByModelK;
};

/// How the benchmark was run, for the summary.
struct BenchmarkSettings
{
  std::string DataDir;
  std::string SeedLimit;
  std::string Segments = "auto"; ///< --segments: auto, by-model or by-category
  std::string SegmentOptions;
  bool Quirks = false;
  double WallSeconds = 0;
  bool Render = true; ///< false without a display: no contact sheet, no charts
};

/// models.csv: one row per scored model (counts, metrics, seconds per stage).
bool WriteCsv(const std::string& path, const std::vector<BenchmarkResult>& results, std::string& error);

/// summary.md: per-category and overall means with the anchors, and times.
bool WriteSummary(const std::string& path, const std::vector<BenchmarkResult>& results,
  const std::vector<std::string>& categories, const BenchmarkSettings& s, std::string& error);

/// ri_by_category.png and seconds_by_faces.png in `outDir`.
bool WriteCharts(const std::string& outDir, const std::vector<BenchmarkResult>& results,
  const std::vector<std::string>& categories, const BenchmarkSettings& s, std::string& error);

/// The tiles (BenchmarkTileSize square, RGB) row by row, from the top left.
vtkSmartPointer<vtkImageData> ContactSheet(const std::vector<vtkSmartPointer<vtkImageData>>& tiles);

/// "%.*f" of `v`.
std::string Fixed(double v, int digits = 3);
}

#endif
