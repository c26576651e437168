// SPDX-License-Identifier: BSD-3-Clause
// meshseg benchmark DATADIR [--out DIR] [--segments auto|by-model|by-category]
//                  [--seed-limit auto|by-model|by-category]
//                  [--match-segeval] [--labels] [segment options]
//
// Runs the segmentation of `meshseg segment` on every model of a folder laid
// out as the Princeton Segmentation Benchmark (off/<id>.off,
// seg/Benchmark/<id>/<id>_<k>.seg, manifest.tsv), scores each against its
// human segmentations as `meshseg evaluate` does, and writes to DIR:
//   models.csv            one row per model: counts, metrics, seconds per stage
//   summary.md            per-category and overall means with the anchors
//   ri_by_category.png    bar chart of the per-category 1 - Rand index
//   seconds_by_faces.png  stacked bars of seconds per stage, models by faces
//   segmentations.png     contact sheet of the segmentations
//   labels/<id>.seg       the predicted labels (with --labels)
// Anchors, scored by the same code: each human segmentation against the other
// humans of its model, one segment (every face label 0) and one segment per
// face (face i label i). Both protocols of the benchmark are scored from the
// one run per model: the automatic count and k = the humans' most common
// count for the model (the hierarchy cut again, without computing the stages
// again); --segments chooses which one the labels, the contact sheet and the
// main columns are (by-category: k = the category's count, in the main
// columns only). A progress line per model goes to standard error.
#include "BenchmarkReport.h"
#include "CommandLine.h"
#include "Commands.h"
#include "MeshIO.h"
#include "Display.h"
#include "Render.h"

#include "vtkMeshSegPointGuidedSegmentation.h"
#include "vtkMeshSegSegmentationMetrics.h"

#include "meshseg/BenchmarkData.h"
#include "meshseg/BenchmarkScores.h"

#include "vtkCellData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace meshsegapp
{
namespace
{
using Clock = std::chrono::steady_clock;
namespace bench = meshseg::benchmark;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The face labels of the filter's output at `count` segments (0:
/// automatic), re-executing it; the segment count in `segments`.
bool LabelsAt(vtkMeshSegPointGuidedSegmentation* filter, vtkPolyData* mesh, int count,
  std::vector<int>& labels, long long& segments, std::string& error)
{
  filter->SetNumberOfSegments(count);
  if (!RunAlgorithm(filter, error))
  {
    return false;
  }
  if (!FaceLabels(mesh, filter->GetOutput(), labels) ||
    static_cast<vtkIdType>(labels.size()) != mesh->GetNumberOfCells())
  {
    error = "the segmentation gave no label per face";
    return false;
  }
  segments = CountSegmentation(filter->GetOutput()).Segments;
  return true;
}

/// Segments and scores one model, and renders its tile of the contact sheet
/// into `tile` (left null, with a warning, when rendering fails).
bool RunModel(const std::string& dataDir, const Options& opt, const BenchmarkSettings& settings,
  const std::string& labelsDir, BenchmarkResult& r, vtkSmartPointer<vtkImageData>& tile, std::string& error)
{
  const std::string& seedLimit = settings.SeedLimit;
  const bool quirks = settings.Quirks;
  const auto start = Clock::now();
  const bench::Model& m = r.Entry;
  auto mesh = ReadMesh(bench::MeshPath(dataDir, m.Id), error);
  if (!mesh)
  {
    return false;
  }
  r.Faces = mesh->GetNumberOfCells();
  r.Vertices = mesh->GetNumberOfPoints();
  r.Stages.emplace_back("read", Since(start));

  vtkNew<vtkMeshSegPointGuidedSegmentation> filter;
  if (!ConfigureSegmentation(opt, filter, error))
  {
    return false;
  }
  r.SeedLimit = seedLimit == "by-model" ? m.ByModel : seedLimit == "by-category" ? m.ByCategory : 0;
  if (r.SeedLimit > 0)
  {
    filter->SetMaximumNumberOfSeeds(r.SeedLimit);
  }
  filter->SetInputData(mesh);
  // The main protocol first: its run computes the stages, whose seconds are
  // reported; the other protocols cut the same hierarchy again.
  const int mainCount = settings.Segments == "by-model" ? m.ByModel
    : settings.Segments == "by-category"              ? m.ByCategory
                                                      : 0;
  std::vector<int> labels, automaticLabels, byModelLabels;
  long long segments = 0;
  if (!LabelsAt(filter, mesh, mainCount, labels, segments, error))
  {
    return false;
  }
  vtkPolyData* result = filter->GetOutput();
  r.Counts = CountSegmentation(result);
  for (const auto& stage : StageSeconds(result))
  {
    r.Stages.push_back(stage);
  }
  r.Automatic.Requested = 0;
  r.ByModelK.Requested = m.ByModel;
  if (mainCount == 0)
  {
    automaticLabels = labels;
    r.Automatic.Segments = segments;
  }
  else if (!LabelsAt(filter, mesh, 0, automaticLabels, r.Automatic.Segments, error))
  {
    return false;
  }
  if (mainCount == m.ByModel)
  {
    byModelLabels = labels;
    r.ByModelK.Segments = segments;
  }
  else if (!LabelsAt(filter, mesh, m.ByModel, byModelLabels, r.ByModelK.Segments, error))
  {
    return false;
  }

  try
  {
    if (!labelsDir.empty())
    {
      bench::WriteSegFile(labelsDir + "/" + m.Id + ".seg", labels);
    }
  }
  catch (const meshseg::Error& e)
  {
    error = e.what();
    return false;
  }

  // Metrics, with the reading of the human segmentations.
  const auto metricsStart = Clock::now();
  vtkNew<vtkMeshSegSegmentationMetrics> metrics;
  metrics->SetMatchReferenceQuirks(quirks);
  if (!RunQuietly([&]() { return metrics->SetMesh(mesh); }, metrics, error))
  {
    return false;
  }
  try
  {
    const std::vector<std::vector<int>> truths = bench::ReadHumanSegmentations(dataDir, m, r.Faces);
    const bench::CompareFunction compare = CompareWith(metrics);
    const bench::ModelScores scores = bench::ScoreModel(compare, labels, truths);
    r.Automatic.Metrics = mainCount == 0 ? scores.Predicted : bench::ScoreAgainst(compare, automaticLabels, truths);
    r.ByModelK.Metrics =
      mainCount == m.ByModel ? scores.Predicted : bench::ScoreAgainst(compare, byModelLabels, truths);
    r.Predicted = scores.Predicted;
    r.OneSegment = scores.OneSegment;
    r.EveryFace = scores.EveryFace;
    r.Humans = scores.Humans;
    r.HumansDefined = scores.HumansDefined;
  }
  catch (const meshseg::Error& e)
  {
    error = e.what();
    return false;
  }
  r.Stages.emplace_back("metrics", Since(metricsStart));
  r.Seconds = Since(start);

  // The tile of the contact sheet.
  vtkNew<vtkPolyData> coloured;
  coloured->CopyStructure(mesh);
  vtkNew<vtkIntArray> labelArray;
  labelArray->SetName("SegmentId");
  labelArray->SetNumberOfValues(static_cast<vtkIdType>(labels.size()));
  std::copy(labels.begin(), labels.end(), labelArray->GetPointer(0));
  if (coloured->GetNumberOfCells() == labelArray->GetNumberOfValues())
  {
    coloured->GetCellData()->AddArray(labelArray);
  }
  RenderOptions ro;
  ro.Width = ro.Height = BenchmarkTileSize;
  ro.ArrayName = coloured->GetCellData()->GetArray("SegmentId") ? "SegmentId" : "";
  ro.Categorical = true;
  char caption[96];
  std::snprintf(caption, sizeof(caption), "%s %s\n1-RI %.3f", m.Id.c_str(), m.Category.c_str(), r.Predicted.RandIndexComplement);
  ro.Caption = caption;
  std::string renderError;
  tile = settings.Render ? RenderToImage(coloured, ro, renderError) : nullptr;
  if (!tile && settings.Render)
  {
    std::cerr << "meshseg benchmark: warning: model " << m.Id << " is left out of the contact sheet: "
              << renderError << "\n";
  }
  return true;
}

}

CommandSpec BenchmarkCommand()
{
  return { "benchmark", "DATADIR [--out DIR] [--segments auto|by-model|by-category] [segment options]",
    "segment and score every model of a benchmark folder (--out DIR: CSV, summary, PNGs)",
    "DATADIR is a Princeton Segmentation Benchmark folder (manifest.tsv, off/, seg/). Each model is\n"
    "segmented and scored against its human segmentations, under both protocols (automatic count,\n"
    "and K from the humans); DIR gets results.csv, summary.md, charts and a contact sheet.",
    JoinLists(
      OptionTable{
        Valued("--out", "DIR", "the folder of the results", "benchmark"),
        Valued("--segments", "auto|by-model|by-category",
          "the segment count of the main protocol (by-model, by-category: the humans' most common)", "auto"),
        Valued("--seed-limit", "auto|by-model|by-category", "cap the seeds at the humans' count", "auto"),
        Flag("--match-segeval", "score as the benchmark's own segEval program does (its quirks)"),
        Flag("--labels", "also write each model's labels as DIR/labels/<id>.seg"),
      },
      SegmentationOptions()) };
}

int CmdBenchmark(const Args& args)
{
  const auto start = Clock::now();
  const CommandSpec command = BenchmarkCommand();
  const Options opt = ParseCommand(args, command);
  if (opt.Has("--seeds"))
  {
    return Fail("--seeds names vertices of one mesh: it cannot be used with benchmark");
  }
  BenchmarkSettings settings;
  settings.DataDir = opt.Positional[0];
  settings.SeedLimit = opt.Get("--seed-limit", "auto");
  settings.Quirks = opt.Has("--match-segeval");
  if (settings.SeedLimit != "auto" && settings.SeedLimit != "by-model" && settings.SeedLimit != "by-category")
  {
    return Fail("--seed-limit must be auto, by-model or by-category, got '" + settings.SeedLimit + "'");
  }
  settings.Segments = opt.Get("--segments", "auto");
  if (settings.Segments != "auto" && settings.Segments != "by-model" && settings.Segments != "by-category")
  {
    return Fail("--segments must be auto, by-model or by-category, got '" + settings.Segments + "'");
  }
  if (settings.SeedLimit != "auto" && opt.Has("--max-seeds"))
  {
    return Fail("give --max-seeds or --seed-limit " + settings.SeedLimit + ", not both");
  }
  for (const std::string& arg : GivenSegmentationOptions(opt))
  {
    settings.SegmentOptions += (settings.SegmentOptions.empty() ? "" : " ") + arg;
  }
  std::string error;
  {
    // Check the segment options once, before the first model.
    vtkNew<vtkMeshSegPointGuidedSegmentation> probe;
    if (!ConfigureSegmentation(opt, probe, error))
    {
      return Fail(error);
    }
  }
  std::vector<bench::Model> models;
  try
  {
    models = bench::ReadManifest(bench::ManifestPath(settings.DataDir));
  }
  catch (const meshseg::Error& e)
  {
    return Fail(e.what());
  }
  const std::string outDir = opt.Get("--out", "benchmark");
  const std::string labelsDir = opt.Has("--labels") ? outDir + "/labels" : std::string();
  std::error_code ec;
  std::filesystem::create_directories(labelsDir.empty() ? outDir : labelsDir, ec);
  if (ec || !std::filesystem::is_directory(outDir))
  {
    return Fail("cannot create the folder '" + outDir + "'");
  }

  // Without a display the scores are still written, then the run fails.
  std::string displayError;
  settings.Render = EnsureDisplay(displayError);
  if (!settings.Render)
  {
    std::cerr << "meshseg benchmark: warning: " << displayError
              << ": no contact sheet and no charts; the scores are written\n";
  }

  const std::vector<std::string> categories = bench::Categories(models);
  std::vector<BenchmarkResult> results(models.size());
  std::vector<vtkSmartPointer<vtkImageData>> tiles;
  int failed = 0;
  for (std::size_t i = 0; i < models.size(); ++i)
  {
    BenchmarkResult& r = results[i];
    r.Entry = models[i];
    vtkSmartPointer<vtkImageData> tile;
    error.clear();
    r.Ok = RunModel(settings.DataDir, opt, settings, labelsDir, r, tile, error);
    char prefix[64];
    std::snprintf(prefix, sizeof(prefix), "[%*zu/%zu] ", static_cast<int>(std::to_string(models.size()).size()),
      i + 1, models.size());
    if (!r.Ok)
    {
      ++failed;
      std::cerr << "meshseg benchmark: " << prefix << r.Entry.Id << " " << r.Entry.Category
                << ": error: " << error << "\n";
      continue;
    }
    if (tile)
    {
      tiles.push_back(tile);
    }
    double metricsSeconds = 0.0;
    for (const auto& stage : r.Stages)
    {
      metricsSeconds = stage.first == "metrics" ? stage.second : metricsSeconds;
    }
    std::fprintf(stderr,
      "meshseg benchmark: %s%s %s: %lld faces, %lld seeds, %lld segments (humans %d), 1-RI %.3f "
      "(humans %s; automatic %.3f, k by model %.3f), %.2f s segment, %.2f s metrics\n",
      prefix, r.Entry.Id.c_str(), r.Entry.Category.c_str(), static_cast<long long>(r.Faces), r.Counts.Seeds,
      r.Counts.Segments, r.Entry.ByModel, r.Predicted.RandIndexComplement,
      r.HumansDefined ? Fixed(r.Humans.RandIndexComplement).c_str() : "-",
      r.Automatic.Metrics.RandIndexComplement, r.ByModelK.Metrics.RandIndexComplement,
      r.Seconds - metricsSeconds, metricsSeconds);
  }

  if (!WriteCsv(outDir + "/models.csv", results, error) ||
    (settings.Render && !WriteCharts(outDir, results, categories, settings, error)))
  {
    return Fail(error);
  }
  if (!tiles.empty() && !WritePNG(ContactSheet(tiles), outDir + "/segmentations.png", error))
  {
    return Fail(error);
  }
  settings.WallSeconds = Since(start);
  if (!WriteSummary(outDir + "/summary.md", results, categories, settings, error))
  {
    return Fail(error);
  }
  std::cerr << "meshseg benchmark: wrote " << outDir << "/summary.md, models.csv and PNGs in "
            << Fixed(settings.WallSeconds, 1) << " s\n";
  if (failed > 0)
  {
    return Fail(std::to_string(failed) + " of " + std::to_string(models.size()) + " models failed");
  }
  if (!settings.Render)
  {
    return Fail(displayError + " (models.csv and summary.md are written, the PNGs are not)");
  }
  return 0;
}
}
