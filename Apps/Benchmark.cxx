// SPDX-License-Identifier: BSD-3-Clause
// meshseg benchmark DATADIR [--out DIR] [--seed-limit auto|by-model|by-category]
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
// face (face i label i). A progress line per model goes to standard error.
#include "CommandLine.h"
#include "Commands.h"
#include "MeshIO.h"
#include "Render.h"

#include "vtkMeshSegPointGuidedSegmentation.h"
#include "vtkMeshSegSegmentationMetrics.h"

#include "vtkAxis.h"
#include "vtkCellData.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkColorSeries.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPlotBar.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

namespace meshsegapp
{
namespace
{
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

constexpr int ChartWidth = 960;
constexpr int ChartHeight = 480;
constexpr int TileSize = 128;
constexpr int SheetColumns = 10;

/// One line of manifest.tsv.
struct Model
{
  std::string Id;
  std::string Category;
  int Humans = 0;
  int ByModel = 0;
  int ByCategory = 0;
};

/// What the benchmark measures on one model.
struct Result
{
  Model Entry;
  bool Ok = false;
  vtkIdType Faces = 0;
  vtkIdType Vertices = 0;
  int SeedLimit = 0; ///< 0: the method's own
  SegmentationCounts Counts;
  std::vector<std::pair<std::string, double>> Stages; ///< read, the filter's stages, metrics
  double Seconds = 0; ///< read + segmentation + metrics
  MetricValues Predicted, Humans, OneSegment, EveryFace;
  bool HumansDefined = false; ///< false with a single human segmentation
};

bool ReadManifest(const std::string& path, std::vector<Model>& models, std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = "cannot open '" + path + "'";
    return false;
  }
  auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, '\t'))
    {
      fields.push_back(field);
    }
    return fields;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t c = 0; c < header.size(); ++c)
  {
    column[header[c]] = c;
  }
  for (const char* name : { "id", "category", "n_human_segs", "nSeg_ByModel", "nSeg_ByCategory" })
  {
    if (!column.count(name))
    {
      error = "'" + path + "' has no column '" + name + "'";
      return false;
    }
  }
  long long lineNumber = 1;
  while (std::getline(in, line))
  {
    ++lineNumber;
    if (line.empty())
    {
      continue;
    }
    const std::vector<std::string> fields = split(line);
    Model m;
    std::vector<long long> numbers;
    bool ok = fields.size() >= header.size();
    int* targets[] = { &m.Humans, &m.ByModel, &m.ByCategory };
    const char* names[] = { "n_human_segs", "nSeg_ByModel", "nSeg_ByCategory" };
    for (int k = 0; ok && k < 3; ++k)
    {
      ok = ParseIdList(fields[column[names[k]]], numbers) && numbers.size() == 1 && numbers[0] >= 1 &&
        numbers[0] <= 1000;
      *targets[k] = ok ? static_cast<int>(numbers[0]) : 0;
    }
    if (ok)
    {
      m.Id = fields[column["id"]];
      m.Category = fields[column["category"]];
      ok = !m.Id.empty() && m.Id.find_first_of("/\\") == std::string::npos && !m.Category.empty();
    }
    if (!ok)
    {
      error = "'" + path + "' line " + std::to_string(lineNumber) +
        ": expected an id, a category and segment counts from 1 to 1000";
      return false;
    }
    models.push_back(m);
  }
  if (models.empty())
  {
    error = "'" + path + "' lists no model";
    return false;
  }
  return true;
}

/// Human anchor of one model: each human segmentation scored against the
/// others (mean as for a prediction), then the mean over the humans. The
/// metrics are symmetric but for Rm and Rf, which swap, so each unordered
/// pair is compared once.
bool ScoreHumans(vtkMeshSegSegmentationMetrics* metrics, const std::vector<vtkSmartPointer<vtkIntArray>>& truths,
  MetricValues& mean, std::string& error)
{
  const std::size_t n = truths.size();
  std::vector<std::vector<MetricValues>> against(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      MetricValues v;
      if (!CompareLabels(metrics, truths[i], truths[j], v, error))
      {
        return false;
      }
      against[i].push_back(v);
      std::swap(v.Rm, v.Rf);
      against[j].push_back(v);
    }
  }
  std::vector<MetricValues> perHuman;
  for (const auto& rows : against)
  {
    perHuman.push_back(MeanMetrics(rows));
  }
  mean = MeanMetrics(perHuman);
  return true;
}

bool ScoreAgainst(vtkMeshSegSegmentationMetrics* metrics, vtkDataArray* labels,
  const std::vector<vtkSmartPointer<vtkIntArray>>& truths, MetricValues& mean, std::string& error)
{
  std::vector<MetricValues> rows(truths.size());
  for (std::size_t t = 0; t < truths.size(); ++t)
  {
    if (!CompareLabels(metrics, labels, truths[t], rows[t], error))
    {
      return false;
    }
  }
  mean = MeanMetrics(rows);
  return true;
}

/// Segments and scores one model, and renders its tile of the contact sheet
/// into `tile` (left null, with a warning, when rendering fails).
bool RunModel(const std::string& dataDir, const Options& opt, const std::string& seedLimit, bool quirks,
  const std::string& labelsDir, Result& r, vtkSmartPointer<vtkImageData>& tile, std::string& error)
{
  const auto start = Clock::now();
  const Model& m = r.Entry;
  auto mesh = ReadMesh(dataDir + "/off/" + m.Id + ".off", error);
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
  if (!RunAlgorithm(filter, error))
  {
    return false;
  }
  vtkPolyData* result = filter->GetOutput();
  vtkNew<vtkIntArray> labels;
  if (!FaceLabels(mesh, result, labels) || labels->GetNumberOfValues() != r.Faces)
  {
    error = "the segmentation gave no label per face";
    return false;
  }
  r.Counts = CountSegmentation(result);
  for (const auto& stage : StageSeconds(result))
  {
    r.Stages.push_back(stage);
  }
  if (!labelsDir.empty() && !WriteSegFile(labelsDir + "/" + m.Id + ".seg", labels, error))
  {
    return false;
  }

  // Metrics, with the reading of the human segmentations.
  const auto metricsStart = Clock::now();
  std::vector<vtkSmartPointer<vtkIntArray>> truths;
  for (int k = 0; k < m.Humans; ++k)
  {
    auto truth = vtkSmartPointer<vtkIntArray>::New();
    if (!ReadSegFile(dataDir + "/seg/Benchmark/" + m.Id + "/" + m.Id + "_" + std::to_string(k) + ".seg", r.Faces,
          truth, error))
    {
      return false;
    }
    truths.push_back(truth);
  }
  vtkNew<vtkMeshSegSegmentationMetrics> metrics;
  metrics->SetMatchReferenceQuirks(quirks);
  if (!RunQuietly([&]() { return metrics->SetMesh(mesh); }, metrics, error))
  {
    return false;
  }
  vtkNew<vtkIntArray> one, every;
  one->SetNumberOfValues(r.Faces);
  every->SetNumberOfValues(r.Faces);
  for (vtkIdType f = 0; f < r.Faces; ++f)
  {
    one->SetValue(f, 0);
    every->SetValue(f, static_cast<int>(f));
  }
  if (!ScoreAgainst(metrics, labels, truths, r.Predicted, error) ||
    !ScoreAgainst(metrics, one, truths, r.OneSegment, error) ||
    !ScoreAgainst(metrics, every, truths, r.EveryFace, error))
  {
    return false;
  }
  r.HumansDefined = truths.size() > 1;
  if (r.HumansDefined && !ScoreHumans(metrics, truths, r.Humans, error))
  {
    return false;
  }
  r.Stages.emplace_back("metrics", Since(metricsStart));
  r.Seconds = Since(start);

  // The tile of the contact sheet.
  vtkNew<vtkPolyData> coloured;
  coloured->CopyStructure(mesh);
  labels->SetName("SegmentId");
  if (coloured->GetNumberOfCells() == labels->GetNumberOfValues())
  {
    coloured->GetCellData()->AddArray(labels);
  }
  RenderOptions ro;
  ro.Width = ro.Height = TileSize;
  ro.ArrayName = coloured->GetCellData()->GetArray("SegmentId") ? "SegmentId" : "";
  ro.Categorical = true;
  char caption[96];
  std::snprintf(caption, sizeof(caption), "%s %s\n1-RI %.3f", m.Id.c_str(), m.Category.c_str(), r.Predicted.RI);
  ro.Caption = caption;
  std::string renderError;
  tile = RenderToImage(coloured, ro, renderError);
  if (!tile)
  {
    std::cerr << "meshseg benchmark: warning: model " << m.Id << " is left out of the contact sheet: "
              << renderError << "\n";
  }
  return true;
}

std::string Fixed(double v, int digits = 3)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string CD(const MetricValues& v)
{
  return v.CDDefined ? Fixed(v.CD) : std::string("–");
}

/// Means over models of the four rows (prediction and anchors).
struct Means
{
  int Models = 0;
  int HumanModels = 0; ///< models with two or more human segmentations
  MetricValues Predicted, Humans, OneSegment, EveryFace;
  double Segments = 0, ByModel = 0;
};

Means Average(const std::vector<const Result*>& results)
{
  std::vector<MetricValues> p, h, o, e;
  Means means;
  for (const Result* r : results)
  {
    p.push_back(r->Predicted);
    o.push_back(r->OneSegment);
    e.push_back(r->EveryFace);
    if (r->HumansDefined)
    {
      h.push_back(r->Humans);
    }
    means.Segments += static_cast<double>(r->Counts.Segments) / results.size();
    means.ByModel += static_cast<double>(r->Entry.ByModel) / results.size();
  }
  means.Models = static_cast<int>(results.size());
  means.HumanModels = static_cast<int>(h.size());
  means.Predicted = MeanMetrics(p);
  means.OneSegment = MeanMetrics(o);
  means.EveryFace = MeanMetrics(e);
  means.Humans = h.empty() ? MetricValues() : MeanMetrics(h);
  return means;
}

bool WriteCsv(const std::string& path, const std::vector<Result>& results, std::string& error)
{
  std::ofstream out(path);
  const Result* first = nullptr;
  for (const Result& r : results)
  {
    first = first ? first : (r.Ok ? &r : nullptr);
  }
  out << "id,category,faces,vertices,humans,seed_limit,candidates,seeds,segments,segments_by_model,"
         "segments_by_category,CD,HD,Rm,Rf,RI,GCE,LCE,humans_RI,one_segment_RI,every_face_RI";
  for (const auto& stage : first ? first->Stages : std::vector<std::pair<std::string, double>>())
  {
    out << ",seconds_" << stage.first;
  }
  out << ",seconds_total\n";
  for (const Result& r : results)
  {
    if (!r.Ok)
    {
      continue;
    }
    const MetricValues& v = r.Predicted;
    out << r.Entry.Id << "," << r.Entry.Category << "," << r.Faces << "," << r.Vertices << "," << r.Entry.Humans
        << "," << (r.SeedLimit > 0 ? std::to_string(r.SeedLimit) : std::string("auto")) << ","
        << r.Counts.Candidates << "," << r.Counts.Seeds << "," << r.Counts.Segments << "," << r.Entry.ByModel << ","
        << r.Entry.ByCategory << "," << (v.CDDefined ? Fixed(v.CD, 6) : std::string()) << "," << Fixed(v.HD, 6)
        << "," << Fixed(v.Rm, 6) << "," << Fixed(v.Rf, 6) << "," << Fixed(v.RI, 6) << "," << Fixed(v.GCE, 6) << ","
        << Fixed(v.LCE, 6) << "," << (r.HumansDefined ? Fixed(r.Humans.RI, 6) : std::string()) << ","
        << Fixed(r.OneSegment.RI, 6) << "," << Fixed(r.EveryFace.RI, 6);
    for (const auto& stage : r.Stages)
    {
      out << "," << Fixed(stage.second, 4);
    }
    out << "," << Fixed(r.Seconds, 4) << "\n";
  }
  if (!out)
  {
    error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

/// "model name" of the first processor in /proc/cpuinfo, and the thread count.
std::string MachineDescription()
{
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, name = "unknown processor";
  while (std::getline(cpuinfo, line))
  {
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
    {
      name = line.substr(line.find(':') + 2);
      break;
    }
  }
  return name + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

struct RunSettings
{
  std::string DataDir;
  std::string SeedLimit;
  std::string SegmentOptions;
  bool Quirks = false;
  double WallSeconds = 0;
};

bool WriteSummary(const std::string& path, const std::vector<Result>& results,
  const std::vector<std::string>& categories, const RunSettings& s, std::string& error)
{
  std::vector<const Result*> ok;
  long long humans = 0;
  for (const Result& r : results)
  {
    if (r.Ok)
    {
      ok.push_back(&r);
      humans += r.Entry.Humans;
    }
  }
  std::ofstream out(path);
  out << "# meshseg benchmark\n\n"
      << "Data: `" << s.DataDir << "`, " << ok.size() << " models scored";
  if (ok.size() != results.size())
  {
    out << " (" << results.size() - ok.size() << " failed)";
  }
  out << ", " << humans << " human segmentations.\n\n"
      << "Seed limit: **" << s.SeedLimit << "** ("
      << (s.SeedLimit == "by-model"
             ? "at most nSeg_ByModel seeds, the humans' most common segment count for the model"
             : s.SeedLimit == "by-category"
             ? "at most nSeg_ByCategory seeds, the humans' most common segment count in the category"
             : "fully automatic, the method picks the number of seeds")
      << "). Segment options: " << (s.SegmentOptions.empty() ? "the defaults" : "`" + s.SegmentOptions + "`")
      << ".\n\n"
      << "Metrics: "
      << (s.Quirks ? "the values of the benchmark's own segEval program, quirks included (`meshseg evaluate "
                     "--match-segeval`)"
                   : "the exact definitions of Chen et al. 2009 (as `meshseg evaluate` without "
                     "`--match-segeval`)")
      << "; RI = 1 − Rand index over face pairs, GCE and LCE area based. A model's value is the mean over its "
         "human segmentations; the tables give means over models (CD over those where it is defined, – where "
         "none is).\n\n"
      << "Anchors, scored by the same code: *humans* = each human segmentation against the other humans of "
         "its model, *one segment* = every face label 0, *every face* = face i label i.\n\n";

  out << "## 1 − Rand index per category\n\n"
      << "| category | models | meshseg | humans | one segment | every face | segments (humans by model) |\n"
      << "|---|---|---|---|---|---|---|\n";
  for (const std::string& c : categories)
  {
    std::vector<const Result*> in;
    std::string counts;
    for (const Result* r : ok)
    {
      if (r->Entry.Category == c)
      {
        in.push_back(r);
        counts += (counts.empty() ? "" : ", ") + std::to_string(r->Counts.Segments) + " (" +
          std::to_string(r->Entry.ByModel) + ")";
      }
    }
    if (in.empty())
    {
      continue;
    }
    const Means m = Average(in);
    out << "| " << c << " | " << m.Models << " | " << Fixed(m.Predicted.RI) << " | "
        << (m.HumanModels > 0 ? Fixed(m.Humans.RI) : std::string("–")) << " | "
        << Fixed(m.OneSegment.RI) << " | " << Fixed(m.EveryFace.RI) << " | " << counts << " |\n";
  }
  if (ok.empty())
  {
    out << "\nNo model could be scored.\n";
    return static_cast<bool>(out);
  }
  const Means all = Average(ok);
  out << "| **all** | " << all.Models << " | **" << Fixed(all.Predicted.RI) << "** | "
      << (all.HumanModels > 0 ? Fixed(all.Humans.RI) : std::string("–"))
      << " | " << Fixed(all.OneSegment.RI) << " | " << Fixed(all.EveryFace.RI) << " | mean "
      << Fixed(all.Segments, 1) << " (" << Fixed(all.ByModel, 1) << ") |\n\n";

  out << "## All metrics, mean over models\n\n"
      << "| | CD | HD | Rm | Rf | RI | GCE | LCE |\n|---|---|---|---|---|---|---|---|\n";
  const std::pair<const char*, const MetricValues*> rows[] = { { "meshseg", &all.Predicted },
    { "humans", &all.Humans }, { "one segment", &all.OneSegment }, { "every face", &all.EveryFace } };
  for (const auto& row : rows)
  {
    if (row.second == &all.Humans && all.HumanModels == 0)
    {
      continue;
    }
    const MetricValues& v = *row.second;
    out << "| " << row.first << " | " << CD(v) << " | " << Fixed(v.HD) << " | " << Fixed(v.Rm) << " | "
        << Fixed(v.Rf) << " | " << Fixed(v.RI) << " | " << Fixed(v.GCE) << " | " << Fixed(v.LCE) << " |\n";
  }

  std::vector<double> seconds;
  double slowest = -1.0;
  vtkIdType slowestFaces = 0;
  std::map<std::string, double> stageTotals;
  std::vector<std::string> stageOrder;
  for (const Result* r : ok)
  {
    double segment = 0;
    for (const auto& stage : r->Stages)
    {
      if (!stageTotals.count(stage.first))
      {
        stageOrder.push_back(stage.first);
      }
      stageTotals[stage.first] += stage.second;
      segment += stage.first == "metrics" ? 0.0 : stage.second;
    }
    seconds.push_back(segment);
    if (segment > slowest)
    {
      slowest = segment;
      slowestFaces = r->Faces;
    }
  }
  std::vector<double> sorted = seconds;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  out << "\n## Time\n\n"
      << "Seconds per model, reading the mesh and segmenting: median " << Fixed(median, 2) << ", at most "
      << Fixed(slowest, 2) << " (" << slowestFaces << " faces). Totals over the models, seconds:";
  for (const std::string& name : stageOrder)
  {
    out << " " << name << " " << Fixed(stageTotals[name], 1) << ",";
  }
  out << " the whole run " << Fixed(s.WallSeconds, 1) << " s (" << MachineDescription()
      << "). The metrics include reading the human segmentations.\n";
  if (!out)
  {
    error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

/// A bar chart: one bar plot per series (side by side) or one stacked plot.
/// The y axis runs from 0 to `yMax`, or with room for the legend if 0.
bool WriteBarChart(const std::string& path, const std::string& title, const std::string& xTitle,
  const std::string& yTitle, const std::vector<std::string>& ticks,
  const std::vector<std::pair<std::string, std::vector<double>>>& series, bool stacked, double yMax,
  std::string& error)
{
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> x;
  x->SetName("x");
  table->AddColumn(x);
  for (const auto& s : series)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(s.first.c_str());
    table->AddColumn(column);
  }
  table->SetNumberOfRows(static_cast<vtkIdType>(ticks.size()));
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> labels;
  double top = 0.0;
  for (std::size_t i = 0; i < ticks.size(); ++i)
  {
    table->SetValue(static_cast<vtkIdType>(i), 0, static_cast<double>(i));
    positions->InsertNextValue(static_cast<double>(i));
    labels->InsertNextValue(ticks[i]);
    double sum = 0.0;
    for (std::size_t k = 0; k < series.size(); ++k)
    {
      table->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(k + 1), series[k].second[i]);
      sum = stacked ? sum + series[k].second[i] : std::max(sum, series[k].second[i]);
    }
    top = std::max(top, sum);
  }

  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(ChartWidth, ChartHeight);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetShowLegend(true);
  // Stacked bars (seconds by faces) grow to the right: legend on the left.
  chart->GetLegend()->SetHorizontalAlignment(stacked ? vtkChartLegend::LEFT : vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  chart->SetBarWidthFraction(0.8f);
  vtkNew<vtkColorSeries> colours;
  colours->SetColorScheme(vtkColorSeries::BREWER_QUALITATIVE_SET1);
  if (stacked)
  {
    auto* bar = vtkPlotBar::SafeDownCast(chart->AddPlot(vtkChart::BAR));
    bar->SetInputData(table, 0, 1);
    vtkNew<vtkStringArray> names;
    names->InsertNextValue(series[0].first);
    for (std::size_t k = 1; k < series.size(); ++k)
    {
      bar->SetInputArray(static_cast<int>(k + 1), series[k].first);
      names->InsertNextValue(series[k].first);
    }
    bar->SetColorSeries(colours);
    bar->SetLabels(names);
  }
  else
  {
    for (std::size_t k = 0; k < series.size(); ++k)
    {
      auto* bar = vtkPlotBar::SafeDownCast(chart->AddPlot(vtkChart::BAR));
      bar->SetInputData(table, 0, static_cast<vtkIdType>(k + 1));
      const vtkColor3ub c = colours->GetColorRepeating(static_cast<int>(k));
      bar->SetColor(c[0], c[1], c[2], 255);
    }
  }
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetTitle(xTitle);
  bottom->SetCustomTickPositions(positions, labels);
  bottom->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(-0.6, static_cast<double>(ticks.size()) - 0.4);
  bottom->GetLabelProperties()->SetOrientation(ticks.size() > 12 ? 60.0 : 0.0);
  bottom->GetLabelProperties()->SetJustificationToRight();
  bottom->GetLabelProperties()->SetFontSize(11);
  bottom->SetGridVisible(false);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  left->SetTitle(yTitle);
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(0.0, yMax > 0.0 ? yMax : top > 0.0 ? 1.3 * top : 1.0);

  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(view->GetRenderWindow());
  grab->ReadFrontBufferOff();
  grab->Update();
  return WritePNG(grab->GetOutput(), path, error);
}

/// Tiles the images (all TileSize square, RGB) row by row, from the top left.
vtkSmartPointer<vtkImageData> ContactSheet(const std::vector<vtkSmartPointer<vtkImageData>>& tiles)
{
  const int columns = std::max(1, std::min(SheetColumns, static_cast<int>(tiles.size())));
  const int rows = std::max(1, static_cast<int>((tiles.size() + columns - 1) / columns));
  auto sheet = vtkSmartPointer<vtkImageData>::New();
  sheet->SetDimensions(columns * TileSize, rows * TileSize, 1);
  sheet->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(sheet->GetScalarPointer());
  std::fill(out, out + static_cast<std::size_t>(columns) * rows * TileSize * TileSize * 3, 255);
  for (std::size_t k = 0; k < tiles.size(); ++k)
  {
    vtkImageData* tile = tiles[k];
    int dims[3];
    tile->GetDimensions(dims);
    if (dims[0] != TileSize || dims[1] != TileSize || tile->GetNumberOfScalarComponents() != 3)
    {
      continue;
    }
    const auto* in = static_cast<const unsigned char*>(tile->GetScalarPointer());
    const int x0 = static_cast<int>(k % columns) * TileSize;
    const int y0 = (rows - 1 - static_cast<int>(k / columns)) * TileSize; // VTK images start at the bottom
    for (int y = 0; y < TileSize; ++y)
    {
      std::copy(in + static_cast<std::size_t>(y) * TileSize * 3, in + static_cast<std::size_t>(y + 1) * TileSize * 3,
        out + (static_cast<std::size_t>(y0 + y) * columns * TileSize + x0) * 3);
    }
  }
  return sheet;
}

bool WriteCharts(const std::string& outDir, const std::vector<Result>& results,
  const std::vector<std::string>& categories, const RunSettings& s, std::string& error)
{
  std::vector<std::string> ticks;
  std::vector<std::pair<std::string, std::vector<double>>> ri = { { "meshseg (" + s.SeedLimit + ")", {} },
    { "humans", {} }, { "one segment", {} } };
  for (const std::string& c : categories)
  {
    std::vector<const Result*> in;
    for (const Result& r : results)
    {
      if (r.Ok && r.Entry.Category == c)
      {
        in.push_back(&r);
      }
    }
    if (in.empty())
    {
      continue;
    }
    const Means m = Average(in);
    ticks.push_back(c);
    ri[0].second.push_back(m.Predicted.RI);
    ri[1].second.push_back(m.Humans.RI);
    ri[2].second.push_back(m.OneSegment.RI);
  }
  if (ticks.empty())
  {
    return true;
  }
  if (!WriteBarChart(outDir + "/ri_by_category.png", "1 - Rand index per category (lower is better)", "",
        "1 - Rand index", ticks, ri, false, 1.0, error))
  {
    return false;
  }

  // Seconds per stage, models in order of face count.
  std::vector<const Result*> byFaces;
  for (const Result& r : results)
  {
    if (r.Ok)
    {
      byFaces.push_back(&r);
    }
  }
  std::stable_sort(
    byFaces.begin(), byFaces.end(), [](const Result* a, const Result* b) { return a->Faces < b->Faces; });
  std::vector<std::pair<std::string, std::vector<double>>> stages;
  for (const auto& stage : byFaces.front()->Stages)
  {
    if (stage.first != "metrics")
    {
      stages.push_back({ stage.first, {} });
    }
  }
  ticks.clear();
  for (const Result* r : byFaces)
  {
    ticks.push_back(r->Faces >= 10000 ? std::to_string((r->Faces + 500) / 1000) + "k" : std::to_string(r->Faces));
    for (auto& stage : stages)
    {
      double v = 0.0;
      for (const auto& measured : r->Stages)
      {
        v = measured.first == stage.first ? measured.second : v;
      }
      stage.second.push_back(v);
    }
  }
  return WriteBarChart(outDir + "/seconds_by_faces.png", "Seconds of meshseg segment per model, by stage",
    "faces of the model", "seconds", ticks, stages, true, 0.0, error);
}

const char* Usage = "usage: meshseg benchmark DATADIR [--out DIR (default: benchmark)] "
                    "[--seed-limit auto|by-model|by-category] "
                    "[--match-segeval] [--labels] [--max-seeds N] [--radius-factor F | --radius R] "
                    "[--agd-sources M] [--agd-all] [--geodesic exact|heat|dijkstra] [--no-centre-rule] [--paper]";
}

int CmdBenchmark(const Args& args)
{
  const auto start = Clock::now();
  Options opt(args, JoinLists({ "--out", "--seed-limit" }, SegmentationValuedOptions()),
    JoinLists({ "--match-segeval", "--labels" }, SegmentationFlagOptions()));
  if (!opt.Error.empty())
  {
    return Fail(opt.Error);
  }
  if (opt.Positional.size() != 1)
  {
    return Fail(Usage);
  }
  if (opt.Has("--seeds"))
  {
    return Fail("--seeds names vertices of one mesh: it cannot be used with benchmark");
  }
  RunSettings settings;
  settings.DataDir = opt.Positional[0];
  settings.SeedLimit = opt.Get("--seed-limit", "auto");
  settings.Quirks = opt.Has("--match-segeval");
  if (settings.SeedLimit != "auto" && settings.SeedLimit != "by-model" && settings.SeedLimit != "by-category")
  {
    return Fail("--seed-limit must be auto, by-model or by-category, got '" + settings.SeedLimit + "'");
  }
  if (settings.SeedLimit != "auto" && opt.Has("--max-seeds"))
  {
    return Fail("give --max-seeds or --seed-limit " + settings.SeedLimit + ", not both");
  }
  for (const std::string& name : SegmentationValuedOptions())
  {
    if (opt.Has(name))
    {
      settings.SegmentOptions += (settings.SegmentOptions.empty() ? "" : " ") + name + " " + opt.Get(name);
    }
  }
  for (const std::string& name : SegmentationFlagOptions())
  {
    if (opt.Has(name))
    {
      settings.SegmentOptions += (settings.SegmentOptions.empty() ? "" : " ") + name;
    }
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
  std::vector<Model> models;
  if (!ReadManifest(settings.DataDir + "/manifest.tsv", models, error))
  {
    return Fail(error);
  }
  const std::string outDir = opt.Get("--out", "benchmark");
  const std::string labelsDir = opt.Has("--labels") ? outDir + "/labels" : std::string();
  std::error_code ec;
  std::filesystem::create_directories(labelsDir.empty() ? outDir : labelsDir, ec);
  if (ec || !std::filesystem::is_directory(outDir))
  {
    return Fail("cannot create the folder '" + outDir + "'");
  }

  std::vector<std::string> categories;
  std::vector<Result> results(models.size());
  std::vector<vtkSmartPointer<vtkImageData>> tiles;
  int failed = 0;
  for (std::size_t i = 0; i < models.size(); ++i)
  {
    Result& r = results[i];
    r.Entry = models[i];
    if (std::find(categories.begin(), categories.end(), r.Entry.Category) == categories.end())
    {
      categories.push_back(r.Entry.Category);
    }
    vtkSmartPointer<vtkImageData> tile;
    error.clear();
    r.Ok = RunModel(settings.DataDir, opt, settings.SeedLimit, settings.Quirks, labelsDir, r, tile, error);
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
      "(humans %s), %.2f s segment, %.2f s metrics\n",
      prefix, r.Entry.Id.c_str(), r.Entry.Category.c_str(), static_cast<long long>(r.Faces), r.Counts.Seeds,
      r.Counts.Segments, r.Entry.ByModel, r.Predicted.RI, r.HumansDefined ? Fixed(r.Humans.RI).c_str() : "-",
      r.Seconds - metricsSeconds, metricsSeconds);
  }

  if (!WriteCsv(outDir + "/models.csv", results, error) || !WriteCharts(outDir, results, categories, settings, error))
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
  return 0;
}
}
