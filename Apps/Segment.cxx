// SPDX-License-Identifier: BSD-3-Clause
// meshseg seeds   INPUT [options] -o OUT.vtp [--stats]
// meshseg segment INPUT [-o OUT.vtp] [--labels OUT.seg] [options] [--stats]
//
// Both run vtkMeshSegPointGuidedSegmentation (seeds stops after the seed
// step's arrays are in). --stats prints one JSON object to standard output.
#include "CommandLine.h"
#include "Commands.h"
#include "MeshIO.h"
#include "StageMeter.h"
#include "TerminalProgress.h"

#include "vtkMeshSegPointGuidedSegmentation.h"

#include "meshseg/BenchmarkData.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace meshsegapp
{
namespace
{
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}

const OptionTable& SegmentationOptions()
{
  static const OptionTable table = []() {
    // The defaults printed are those of a new filter.
    vtkNew<vtkMeshSegPointGuidedSegmentation> d;
    const char* methods[] = { "exact", "heat", "dijkstra" };
    return OptionTable{
      Integer("--max-seeds", "N", "at most N seeds per connected component", 1, 1000,
        "an integer from 1 to 1000", std::to_string(d->GetMaximumNumberOfSeeds())),
      Number("--radius-factor", "F", "seed radius as a fraction of the largest geodesic distance", 0.0, 1.0, false,
        "a number from 0 to 1", FormatNumber(d->GetRadiusFactor())),
      Number("--radius", "R", "seed radius as a length (instead of --radius-factor)", 0.0, HUGE_VAL, true,
        "a positive number"),
      Integer("--agd-sources", "M", "sources of the average geodesic distance", 1, 100000,
        "an integer from 1 to 100000", std::to_string(d->GetNumberOfSamples())),
      Integer("--proxy-faces", "N",
        "meshes above 2N faces: average geodesic distance on a coarse copy of about N faces", 0, 1 << 30,
        "0 (always full resolution) or an integer of at least 8", std::to_string(d->GetProxyFaces())),
      Flag("--agd-all", "average geodesic distance from every vertex (slow; the paper's reading)"),
      Valued("--geodesic", "exact|heat|dijkstra", "geodesic distance method", methods[d->GetGeodesicMethod()]),
      Integer("--threads", "N", "threads of the stages that share out their work (the result is the same)", 0, 64, "an integer from 0 (automatic) to 64",
        std::to_string(d->GetNumberOfThreads())),
      Integer("--sample-seeds", "N", "farthest-point seeds beside the paper's, merged back by the hierarchy", 0,
        1000, "an integer from 0 to 1000", std::to_string(d->GetNumberOfSampleSeeds())),
      Number("--small-components", "F", "a component below this fraction of the area is one segment", 0.0, 0.99,
        false, "a number from 0 to 0.99", FormatNumber(d->GetSmallComponentAreaFraction())),
      Integer("--smooth", "N", "Taubin smoothing steps before segmenting", -1, 10000,
        "-1 (automatic), 0 (off) or a number of steps up to 10000", std::to_string(d->GetSmoothingIterations())),
      Integer("--boundary-rings", "N", "face rings around each boundary searched for a crease", 0, 100,
        "an integer from 0 (off) to 100", std::to_string(d->GetBoundaryRefinementRings())),
      Valued("--seeds", "ID,...", "your own seed vertices instead of the automatic ones"),
      Flag("--paper", "the paper's literal reading (then refined by the options given)"),
      Flag("--no-centre-rule", "do not force a seed at the centre"),
      Flag("--no-merge-points", "keep duplicate points apart"),
      Flag("--keep-degenerate-faces", "keep faces of zero area"),
      Flag("--no-triangulate", "refuse polygons that are not triangles"),
      Flag("--orient-faces", "make the faces' orientations consistent"),
    };
  }();
  return table;
}

std::vector<std::string> GivenSegmentationOptions(const Options& opt)
{
  std::vector<std::string> given;
  for (const OptionSpec& option : SegmentationOptions())
  {
    if (opt.Has(option.Name))
    {
      given.push_back(option.Name);
      if (!option.Value.empty())
      {
        given.push_back(opt.Get(option.Name));
      }
    }
  }
  return given;
}

OptionSpec SegmentCountOption()
{
  return Integer("--segments", "K", "exactly K segments (one per connected component at least)", 0, 10000,
    "an integer from 0 (automatic) to 10000", "0");
}

namespace
{
const OptionTable& SegmentCommandOptions(bool segment)
{
  static const OptionTable segmentTable = JoinLists(
    OptionTable{
      OutputOption("OUT.vtp", "the segmented mesh (.vtp .vtk .ply .stl .obj .off)"),
      Valued("--labels", "OUT.seg", "one segment label per face, as the benchmark's .seg files"),
      Valued("--split", "DIR", "also write each segment as a mesh of its own into DIR (see meshseg split)"),
      PieceFormatOption("the pieces' format with --split"),
      SegmentCountOption(),
      Flag("--stats", "print counts and per-stage seconds as one JSON object"),
      Flag("--quiet", "no progress on the terminal"),
    },
    SegmentationOptions());
  static const OptionTable seedsTable = JoinLists(
    OptionTable{
      OutputOption("OUT.vtp", "the mesh with the feature points and seeds"),
      Flag("--stats", "print counts and per-stage seconds as one JSON object"),
      Flag("--quiet", "no progress on the terminal"),
    },
    SegmentationOptions());
  return segment ? segmentTable : seedsTable;
}
}

CommandSpec SegmentCommand()
{
  return { "segment", "INPUT [-o OUT.vtp] [--labels OUT.seg] [--split DIR] [options]",
    "segment a mesh into parts (-o OUT.vtp, --labels OUT.seg, --split DIR, --stats)",
    "Runs the point-guided segmentation (vtkMeshSegPointGuidedSegmentation) on INPUT (.off .ply .obj .stl\n"
    ".vtp .vtk). At least one of -o, --labels, --split or --stats is needed.",
    SegmentCommandOptions(true) };
}

CommandSpec SeedsCommand()
{
  return { "seeds", "INPUT -o OUT.vtp [options]",
    "feature points and seeds of the point-guided method (-o OUT.vtp, --stats)",
    "Runs the method up to its seeds: the output has the FeaturePoint and SeedId arrays.",
    SegmentCommandOptions(false) };
}

bool ParseGeodesicMethod(const std::string& option, const std::string& name, int& method, std::string& error)
{
  const std::pair<const char*, int> methods[] = { { "exact", vtkMeshSegMeshAlgorithm::EXACT },
    { "heat", vtkMeshSegMeshAlgorithm::HEAT }, { "dijkstra", vtkMeshSegMeshAlgorithm::DIJKSTRA } };
  for (const auto& m : methods)
  {
    if (name == m.first)
    {
      method = m.second;
      return true;
    }
  }
  error = option + " must be exact, heat or dijkstra, got '" + name + "'";
  return false;
}

bool ConfigureSegmentation(const Options& opt, vtkMeshSegPointGuidedSegmentation* filter, std::string& error)
{
  using Filter = vtkMeshSegPointGuidedSegmentation;
  std::vector<long long> ints;
  if (opt.Has("--paper"))
  {
    filter->SetToPaperLiteral(); // first, so that the options below refine it
  }
  if (opt.Has("--radius-factor") && opt.Has("--radius"))
  {
    error = "give --radius-factor or --radius, not both";
    return false;
  }
  // The numeric options and the property each sets (their ranges are in
  // SegmentationOptions()).
  const std::pair<const char*, void (Filter::*)(int)> integers[] = {
    { "--max-seeds", &Filter::SetMaximumNumberOfSeeds },
    { "--agd-sources", &Filter::SetNumberOfSamples },
    { "--proxy-faces", &Filter::SetProxyFaces },
    { "--threads", &Filter::SetNumberOfThreads },
    { "--sample-seeds", &Filter::SetNumberOfSampleSeeds },
    { "--smooth", &Filter::SetSmoothingIterations },
    { "--boundary-rings", &Filter::SetBoundaryRefinementRings },
  };
  for (const auto& [name, set] : integers)
  {
    std::optional<int> n;
    if (!IntegerOption(opt, name, n, error))
    {
      return false;
    }
    if (n)
    {
      (filter->*set)(*n);
    }
  }
  const std::pair<const char*, void (Filter::*)(double)> numbers[] = {
    { "--radius-factor", &Filter::SetRadiusFactor },
    { "--radius", &Filter::SetRadius },
    { "--small-components", &Filter::SetSmallComponentAreaFraction },
  };
  for (const auto& [name, set] : numbers)
  {
    std::optional<double> v;
    if (!NumberOption(opt, name, v, error))
    {
      return false;
    }
    if (v)
    {
      (filter->*set)(*v);
    }
  }
  if (opt.Has("--agd-all"))
  {
    filter->SetFeaturePointModeToAll();
  }
  if (opt.Has("--geodesic"))
  {
    int method = 0;
    if (!ParseGeodesicMethod("--geodesic", opt.Get("--geodesic"), method, error))
    {
      return false;
    }
    filter->SetGeodesicMethod(method);
  }
  if (opt.Has("--no-centre-rule"))
  {
    filter->SetCentreRule(false);
  }
  // Input cleaning (vtkMeshSegMeshAlgorithm): on by default.
  filter->SetMergeDuplicatePoints(!opt.Has("--no-merge-points"));
  filter->SetRemoveDegenerateFaces(!opt.Has("--keep-degenerate-faces"));
  filter->SetTriangulatePolygons(!opt.Has("--no-triangulate"));
  filter->SetOrientFaces(opt.Has("--orient-faces"));
  if (opt.Has("--seeds"))
  {
    if (!ParseIdList(opt.Get("--seeds"), ints))
    {
      error = "--seeds must be a comma-separated list of point ids, got '" + opt.Get("--seeds") + "'";
      return false;
    }
    for (long long id : ints)
    {
      filter->AddSeedId(static_cast<vtkIdType>(id));
    }
  }
  return true;
}

SegmentationCounts CountSegmentation(vtkPolyData* result)
{
  SegmentationCounts counts;
  vtkDataArray* feature = result->GetPointData()->GetArray("FeaturePoint");
  for (vtkIdType i = 0; feature && i < feature->GetNumberOfTuples(); ++i)
  {
    counts.Candidates += feature->GetTuple1(i) != 0.0 ? 1 : 0;
  }
  vtkDataArray* seedIds = result->GetFieldData()->GetArray("SeedPointIds");
  counts.Seeds = seedIds ? seedIds->GetNumberOfTuples() : 0;
  vtkDataArray* segments = result->GetFieldData()->GetArray("NumberOfSegments");
  counts.Segments =
    segments && segments->GetNumberOfTuples() > 0 ? static_cast<long long>(segments->GetTuple1(0)) : 0;
  return counts;
}

std::vector<std::pair<std::string, double>> StageSeconds(vtkPolyData* result)
{
  std::vector<std::pair<std::string, double>> stages;
  auto* seconds = vtkDoubleArray::SafeDownCast(result->GetFieldData()->GetArray("StageSeconds"));
  auto* names = vtkStringArray::SafeDownCast(result->GetFieldData()->GetAbstractArray("StageNames"));
  // The last stage is the total.
  for (vtkIdType i = 0; seconds && names && i + 1 < seconds->GetNumberOfTuples(); ++i)
  {
    std::string name = names->GetValue(i);
    for (char& c : name)
    {
      c = c == ' ' ? '_' : c;
    }
    stages.emplace_back(name, seconds->GetValue(i));
  }
  return stages;
}

bool FaceLabels(vtkPolyData* input, vtkPolyData* result, std::vector<int>& labels)
{
  vtkDataArray* cellLabels = result->GetCellData()->GetArray("SegmentId");
  const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
  if (!cellLabels || cellLabels->GetNumberOfTuples() != input->GetNumberOfCells())
  {
    return false;
  }
  labels.resize(static_cast<std::size_t>(input->GetNumberOfCells() - first));
  for (vtkIdType c = first; c < input->GetNumberOfCells(); ++c)
  {
    labels[static_cast<std::size_t>(c - first)] = static_cast<int>(cellLabels->GetTuple1(c));
  }
  return true;
}

namespace
{
std::string StatsJson(vtkPolyData* input, vtkPolyData* result, bool segments, double readSeconds,
  double writeSeconds, double totalSeconds, const StageMeter& meter)
{
  std::ostringstream os;
  os.precision(6);
  const SegmentationCounts counts = CountSegmentation(result);
  os << "{\"vertices\": " << input->GetNumberOfPoints() << ", \"faces\": " << input->GetNumberOfPolys()
     << ", \"candidates\": " << counts.Candidates << ", \"seeds\": " << counts.Seeds;
  if (segments)
  {
    os << ", \"segments\": " << counts.Segments;
  }
  if (vtkDataArray* smoothing = result->GetFieldData()->GetArray("SmoothingIterations"))
  {
    os << ", \"smoothing_iterations\": " << smoothing->GetTuple1(0);
  }
  if (vtkDataArray* proxy = result->GetFieldData()->GetArray("ProxyFaces"))
  {
    os << ", \"proxy_faces\": " << proxy->GetTuple1(0);
  }
  os << ", \"seconds\": {\"read\": " << readSeconds;
  for (const auto& stage : StageSeconds(result))
  {
    if (!segments && stage.first == "segmentation")
    {
      continue;
    }
    os << ", \"" << stage.first << "\": " << stage.second;
  }
  os << ", \"write\": " << writeSeconds << ", \"total\": " << totalSeconds << "}";
  // Peak memory per stage (MB), and the longest wait an abort could have.
  os << ", \"peak_mb\": {";
  const char* separator = "";
  for (const auto& [stage, bytes] : meter.PeakBytes())
  {
    std::string key = stage;
    std::replace(key.begin(), key.end(), ' ', '_');
    os << separator << "\"" << key << "\": " << static_cast<long long>(bytes / (1 << 20));
    separator = ", ";
  }
  os << "}, \"longest_progress_gap\": {\"seconds\": " << meter.LongestGapSeconds() << ", \"stage\": \""
     << meter.LongestGapStage() << "\"}}";
  return os.str();
}

int Run(const Args& args, bool segment)
{
  const auto start = Clock::now();
  const CommandSpec command = segment ? SegmentCommand() : SeedsCommand();
  const Options opt = ParseCommand(args, command);
  const std::string out = opt.Get("--output");
  const std::string labels = opt.Get("--labels");
  const std::string splitDir = opt.Get("--split");
  if ((!segment && out.empty()) ||
    (segment && out.empty() && labels.empty() && splitDir.empty() && !opt.Has("--stats")))
  {
    return UsageError(command);
  }
  if (opt.Has("--format") && splitDir.empty())
  {
    return Fail("--format sets the format of the pieces of --split DIR: give --split too");
  }
  std::string format, error;
  if (!PieceFormat(opt, format, error))
  {
    return Fail(error);
  }
  vtkNew<vtkMeshSegPointGuidedSegmentation> filter;
  if (!ConfigureSegmentation(opt, filter, error))
  {
    return Fail(error);
  }
  if (std::optional<int> k; !IntegerOption(opt, "--segments", k, error))
  {
    return Fail(error);
  }
  else if (k)
  {
    filter->SetNumberOfSegments(*k);
  }
  TerminalProgress progress(filter, opt.Has("--quiet"));
  StageMeter meter(filter);
  meter.Begin("read");
  auto mesh = ReadMesh(opt.Positional[0], error);
  if (!mesh)
  {
    return Fail(error);
  }
  const double readSeconds = Since(start);
  filter->SetInputData(mesh);
  if (!RunAlgorithm(filter, error))
  {
    return Fail(error);
  }
  vtkPolyData* result = filter->GetOutput();
  if (result->GetNumberOfPoints() == 0 && mesh->GetNumberOfPoints() > 0)
  {
    return Fail("the segmentation was aborted");
  }
  vtkSmartPointer<vtkPolyData> written = result;
  if (!segment)
  {
    // seeds: drop the segmentation's arrays.
    written = vtkSmartPointer<vtkPolyData>::New();
    written->ShallowCopy(result);
    written->GetPointData()->RemoveArray("SegmentId");
    written->GetPointData()->RemoveArray("SegmentCost");
    written->GetCellData()->RemoveArray("SegmentId");
    written->GetFieldData()->RemoveArray("NumberOfSegments");
  }
  const auto writeStart = Clock::now();
  meter.Begin("write");
  if (!out.empty() && !WriteMesh(written, out, error))
  {
    return Fail(error);
  }
  if (segment && !labels.empty())
  {
    std::vector<int> faceLabels;
    error.clear();
    try
    {
      if (FaceLabels(mesh, result, faceLabels))
      {
        meshseg::benchmark::WriteSegFile(labels, faceLabels);
      }
      else
      {
        error = "cannot write '" + labels + "': the segmentation gave no label per face";
      }
    }
    catch (const meshseg::Error& e)
    {
      error = e.what();
    }
    if (!error.empty())
    {
      if (!out.empty())
      {
        std::remove(out.c_str()); // all outputs or none
      }
      return Fail(error);
    }
  }
  if (segment && !splitDir.empty())
  {
    int pieces = 0;
    if (!WriteSegmentFiles(result, splitDir, format, "SegmentId", pieces, error))
    {
      return Fail(error);
    }
  }
  const double writeSeconds = Since(writeStart);
  meter.End();
  if (opt.Has("--stats"))
  {
    std::cout << StatsJson(mesh, result, segment, readSeconds, writeSeconds, Since(start), meter) << "\n";
  }
  return 0;
}
}

int CmdSeeds(const Args& args)
{
  return Run(args, false);
}

int CmdSegment(const Args& args)
{
  return Run(args, true);
}
}
