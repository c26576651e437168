// SPDX-License-Identifier: BSD-3-Clause
#include "BenchmarkReport.h"

#include "Render.h"

#include "meshseg/BenchmarkScores.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkColorSeries.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlotBar.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <thread>

namespace meshsegapp
{
namespace
{
constexpr int ChartWidth = 960;
constexpr int ChartHeight = 480;
constexpr int SheetColumns = 10;

std::string CD(const meshseg::SegmentationMetrics& v)
{
  return v.CDDefined ? Fixed(v.CD) : std::string("–");
}

/// Means over models of the four rows (prediction and anchors).
struct Means
{
  int Models = 0;
  int HumanModels = 0; ///< models with two or more human segmentations
  meshseg::SegmentationMetrics Predicted, Humans, OneSegment, EveryFace, Automatic, ByModelK;
  double Segments = 0, ByModel = 0, AutomaticSegments = 0, ByModelKSegments = 0;
  int ExactK = 0; ///< models where the k by model run has exactly k segments
};

Means Average(const std::vector<const BenchmarkResult*>& results)
{
  std::vector<meshseg::SegmentationMetrics> p, h, o, e, a, k;
  Means means;
  for (const BenchmarkResult* r : results)
  {
    p.push_back(r->Predicted);
    a.push_back(r->Automatic.Metrics);
    k.push_back(r->ByModelK.Metrics);
    means.AutomaticSegments += static_cast<double>(r->Automatic.Segments) / results.size();
    means.ByModelKSegments += static_cast<double>(r->ByModelK.Segments) / results.size();
    means.ExactK += r->ByModelK.Segments == r->ByModelK.Requested ? 1 : 0;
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
  means.Predicted = meshseg::benchmark::MeanMetrics(p);
  means.Automatic = meshseg::benchmark::MeanMetrics(a);
  means.ByModelK = meshseg::benchmark::MeanMetrics(k);
  means.OneSegment = meshseg::benchmark::MeanMetrics(o);
  means.EveryFace = meshseg::benchmark::MeanMetrics(e);
  means.Humans = h.empty() ? meshseg::SegmentationMetrics() : meshseg::benchmark::MeanMetrics(h);
  return means;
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

} // namespace

std::string Fixed(double v, int digits)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

bool WriteCsv(const std::string& path, const std::vector<BenchmarkResult>& results, std::string& error)
{
  std::ofstream out(path);
  const BenchmarkResult* first = nullptr;
  for (const BenchmarkResult& r : results)
  {
    first = first ? first : (r.Ok ? &r : nullptr);
  }
  out << "id,category,faces,vertices,humans,seed_limit,candidates,seeds,segments,segments_by_model,"
         "segments_by_category,CD,HD,Rm,Rf,RI,GCE,LCE,humans_RI,one_segment_RI,every_face_RI,"
         "segments_automatic,CD_automatic,RI_automatic,segments_k_by_model,CD_k_by_model,RI_k_by_model";
  for (const auto& stage : first ? first->Stages : std::vector<std::pair<std::string, double>>())
  {
    out << ",seconds_" << stage.first;
  }
  out << ",seconds_total\n";
  for (const BenchmarkResult& r : results)
  {
    if (!r.Ok)
    {
      continue;
    }
    const meshseg::SegmentationMetrics& v = r.Predicted;
    out << r.Entry.Id << "," << r.Entry.Category << "," << r.Faces << "," << r.Vertices << "," << r.Entry.Humans
        << "," << (r.SeedLimit > 0 ? std::to_string(r.SeedLimit) : std::string("auto")) << ","
        << r.Counts.Candidates << "," << r.Counts.Seeds << "," << r.Counts.Segments << "," << r.Entry.ByModel << ","
        << r.Entry.ByCategory << "," << (v.CDDefined ? Fixed(v.CD, 6) : std::string()) << "," << Fixed(v.HD, 6)
        << "," << Fixed(v.Rm, 6) << "," << Fixed(v.Rf, 6) << "," << Fixed(v.RandIndexComplement, 6) << "," << Fixed(v.GCE, 6) << ","
        << Fixed(v.LCE, 6) << "," << (r.HumansDefined ? Fixed(r.Humans.RandIndexComplement, 6) : std::string()) << ","
        << Fixed(r.OneSegment.RandIndexComplement, 6) << "," << Fixed(r.EveryFace.RandIndexComplement, 6);
    for (const ProtocolScore* p : { &r.Automatic, &r.ByModelK })
    {
      out << "," << p->Segments << "," << (p->Metrics.CDDefined ? Fixed(p->Metrics.CD, 6) : std::string()) << ","
          << Fixed(p->Metrics.RandIndexComplement, 6);
    }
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

bool WriteSummary(const std::string& path, const std::vector<BenchmarkResult>& results,
  const std::vector<std::string>& categories, const BenchmarkSettings& s, std::string& error)
{
  std::vector<const BenchmarkResult*> ok;
  long long humans = 0;
  for (const BenchmarkResult& r : results)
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
      << "). Segment count (the *meshseg* columns): **" << s.Segments << "** ("
      << (s.Segments == "by-model"   ? "k = nSeg_ByModel, the humans' most common count for the model"
           : s.Segments == "by-category" ? "k = nSeg_ByCategory, the humans' most common count in the category"
                                         : "automatic")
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
      << "| category | models | meshseg | automatic | k by model | humans | one segment | every face | segments "
         "(humans by model) |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& c : categories)
  {
    std::vector<const BenchmarkResult*> in;
    std::string counts;
    for (const BenchmarkResult* r : ok)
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
    out << "| " << c << " | " << m.Models << " | " << Fixed(m.Predicted.RandIndexComplement) << " | "
        << Fixed(m.Automatic.RandIndexComplement) << " | " << Fixed(m.ByModelK.RandIndexComplement) << " | "
        << (m.HumanModels > 0 ? Fixed(m.Humans.RandIndexComplement) : std::string("–")) << " | "
        << Fixed(m.OneSegment.RandIndexComplement) << " | " << Fixed(m.EveryFace.RandIndexComplement) << " | " << counts << " |\n";
  }
  if (ok.empty())
  {
    out << "\nNo model could be scored.\n";
    return static_cast<bool>(out);
  }
  const Means all = Average(ok);
  out << "| **all** | " << all.Models << " | **" << Fixed(all.Predicted.RandIndexComplement) << "** | "
      << Fixed(all.Automatic.RandIndexComplement) << " | " << Fixed(all.ByModelK.RandIndexComplement) << " | "
      << (all.HumanModels > 0 ? Fixed(all.Humans.RandIndexComplement) : std::string("–"))
      << " | " << Fixed(all.OneSegment.RandIndexComplement) << " | " << Fixed(all.EveryFace.RandIndexComplement) << " | mean "
      << Fixed(all.Segments, 1) << " (" << Fixed(all.ByModel, 1) << ") |\n\n";

  out << "## Both protocols\n\n"
      << "The benchmark's two ways of running a method, from the same run per model (the merge hierarchy cut "
         "at either count): *automatic*, the method's own count, and *k by model*, exactly the humans' most "
         "common count for the model (nSeg_ByModel; a model with more connected components than k gets one "
         "segment per component).\n\n"
      << "| protocol | 1 − RI | CD | segments (mean) | models with exactly k |\n|---|---|---|---|---|\n"
      << "| automatic | " << Fixed(all.Automatic.RandIndexComplement) << " | " << CD(all.Automatic) << " | "
      << Fixed(all.AutomaticSegments, 1) << " | – |\n"
      << "| k by model | " << Fixed(all.ByModelK.RandIndexComplement) << " | " << CD(all.ByModelK) << " | "
      << Fixed(all.ByModelKSegments, 1) << " (" << Fixed(all.ByModel, 1) << " requested) | " << all.ExactK << " of " << all.Models << " |\n\n";

  out << "## All metrics, mean over models\n\n"
      << "| | CD | HD | Rm | Rf | RI | GCE | LCE |\n|---|---|---|---|---|---|---|---|\n";
  const std::pair<const char*, const meshseg::SegmentationMetrics*> rows[] = { { "meshseg", &all.Predicted },
    { "humans", &all.Humans }, { "one segment", &all.OneSegment }, { "every face", &all.EveryFace } };
  for (const auto& row : rows)
  {
    if (row.second == &all.Humans && all.HumanModels == 0)
    {
      continue;
    }
    const meshseg::SegmentationMetrics& v = *row.second;
    out << "| " << row.first << " | " << CD(v) << " | " << Fixed(v.HD) << " | " << Fixed(v.Rm) << " | "
        << Fixed(v.Rf) << " | " << Fixed(v.RandIndexComplement) << " | " << Fixed(v.GCE) << " | " << Fixed(v.LCE) << " |\n";
  }

  std::vector<double> seconds;
  double slowest = -1.0;
  vtkIdType slowestFaces = 0;
  std::map<std::string, double> stageTotals;
  std::vector<std::string> stageOrder;
  for (const BenchmarkResult* r : ok)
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

/// Tiles the images (all BenchmarkTileSize square, RGB) row by row, from the top left.
vtkSmartPointer<vtkImageData> ContactSheet(const std::vector<vtkSmartPointer<vtkImageData>>& tiles)
{
  const int columns = std::max(1, std::min(SheetColumns, static_cast<int>(tiles.size())));
  const int rows = std::max(1, static_cast<int>((tiles.size() + columns - 1) / columns));
  auto sheet = vtkSmartPointer<vtkImageData>::New();
  sheet->SetDimensions(columns * BenchmarkTileSize, rows * BenchmarkTileSize, 1);
  sheet->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(sheet->GetScalarPointer());
  std::fill(out, out + static_cast<std::size_t>(columns) * rows * BenchmarkTileSize * BenchmarkTileSize * 3, 255);
  for (std::size_t k = 0; k < tiles.size(); ++k)
  {
    vtkImageData* tile = tiles[k];
    int dims[3];
    tile->GetDimensions(dims);
    if (dims[0] != BenchmarkTileSize || dims[1] != BenchmarkTileSize || tile->GetNumberOfScalarComponents() != 3)
    {
      continue;
    }
    const auto* in = static_cast<const unsigned char*>(tile->GetScalarPointer());
    const int x0 = static_cast<int>(k % columns) * BenchmarkTileSize;
    const int y0 = (rows - 1 - static_cast<int>(k / columns)) * BenchmarkTileSize; // VTK images start at the bottom
    for (int y = 0; y < BenchmarkTileSize; ++y)
    {
      std::copy(in + static_cast<std::size_t>(y) * BenchmarkTileSize * 3, in + static_cast<std::size_t>(y + 1) * BenchmarkTileSize * 3,
        out + (static_cast<std::size_t>(y0 + y) * columns * BenchmarkTileSize + x0) * 3);
    }
  }
  return sheet;
}

bool WriteCharts(const std::string& outDir, const std::vector<BenchmarkResult>& results,
  const std::vector<std::string>& categories, const BenchmarkSettings& s, std::string& error)
{
  std::vector<std::string> ticks;
  std::vector<std::pair<std::string, std::vector<double>>> ri = { { "meshseg (" + s.SeedLimit + ")", {} },
    { "humans", {} }, { "one segment", {} } };
  for (const std::string& c : categories)
  {
    std::vector<const BenchmarkResult*> in;
    for (const BenchmarkResult& r : results)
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
    ri[0].second.push_back(m.Predicted.RandIndexComplement);
    ri[1].second.push_back(m.Humans.RandIndexComplement);
    ri[2].second.push_back(m.OneSegment.RandIndexComplement);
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
  std::vector<const BenchmarkResult*> byFaces;
  for (const BenchmarkResult& r : results)
  {
    if (r.Ok)
    {
      byFaces.push_back(&r);
    }
  }
  std::stable_sort(
    byFaces.begin(), byFaces.end(), [](const BenchmarkResult* a, const BenchmarkResult* b) { return a->Faces < b->Faces; });
  std::vector<std::pair<std::string, std::vector<double>>> stages;
  for (const auto& stage : byFaces.front()->Stages)
  {
    if (stage.first != "metrics")
    {
      stages.push_back({ stage.first, {} });
    }
  }
  ticks.clear();
  // At most about 30 face counts written under the bars, so that they stay
  // readable with a hundred models or more.
  const std::size_t labelEvery = (byFaces.size() + 29) / 30;
  for (std::size_t k = 0; k < byFaces.size(); ++k)
  {
    const BenchmarkResult* r = byFaces[k];
    const std::string faces =
      r->Faces >= 10000 ? std::to_string((r->Faces + 500) / 1000) + "k" : std::to_string(r->Faces);
    ticks.push_back(k % labelEvery == 0 ? faces : std::string());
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
}}
