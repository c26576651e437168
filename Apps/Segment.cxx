// SPDX-License-Identifier: BSD-3-Clause
// meshseg seeds   INPUT [options] -o OUT.vtp [--stats]
// meshseg segment INPUT [-o OUT.vtp] [--labels OUT.seg] [options] [--stats]
//
// Both run vtkMeshSegPointGuidedSegmentation (seeds stops after the seed
// step's arrays are in). --stats prints one JSON object to standard output.
#include "CommandLine.h"
#include "Commands.h"
#include "MeshIO.h"

#include "vtkMeshSegPointGuidedSegmentation.h"

#include "meshsegbench/Data.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkStringArray.h"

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

const std::vector<std::string> ValuedOptions =
  JoinLists({ "-o", "--output", "--labels", "--segments" }, SegmentationValuedOptions());
const std::vector<std::string> FlagOptions = JoinLists({ "--stats" }, SegmentationFlagOptions());
}

const std::vector<std::string>& SegmentationValuedOptions()
{
  static const std::vector<std::string> names = { "--max-seeds", "--radius-factor", "--radius",
    "--agd-sources", "--geodesic", "--seeds", "--threads", "--sample-seeds", "--boundary-rings", "--small-components", "--smooth" };
  return names;
}

const std::vector<std::string>& SegmentationFlagOptions()
{
  static const std::vector<std::string> names = { "--paper", "--agd-all", "--no-centre-rule",
    "--no-merge-points", "--keep-degenerate-faces", "--no-triangulate", "--orient-faces" };
  return names;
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
  std::vector<long long> ints;
  double value = 0.0;
  if (opt.Has("--paper"))
  {
    filter->SetToPaperLiteral(); // first, so that the options below refine it
  }
  if (std::optional<int> n; !IntegerOption(opt, "--max-seeds", 1, 1000, "an integer from 1 to 1000", n, error))
  {
    return false;
  }
  else if (n)
  {
    filter->SetMaximumNumberOfSeeds(*n);
  }
  if (opt.Has("--radius-factor") && opt.Has("--radius"))
  {
    error = "give --radius-factor or --radius, not both";
    return false;
  }
  if (opt.Has("--radius-factor"))
  {
    if (!ParseNumber(opt.Get("--radius-factor"), value) || value < 0.0 || value > 1.0)
    {
      error = "--radius-factor must be a number from 0 to 1, got '" + opt.Get("--radius-factor") + "'";
      return false;
    }
    filter->SetRadiusFactor(value);
  }
  if (opt.Has("--radius"))
  {
    if (!ParseNumber(opt.Get("--radius"), value) || value <= 0.0)
    {
      error = "--radius must be a positive number, got '" + opt.Get("--radius") + "'";
      return false;
    }
    filter->SetRadius(value);
  }
  if (std::optional<int> n; !IntegerOption(opt, "--agd-sources", 1, 100000, "an integer from 1 to 100000", n, error))
  {
    return false;
  }
  else if (n)
  {
    filter->SetNumberOfSamples(*n);
  }
  if (std::optional<int> n; !IntegerOption(opt, "--threads", 0, 64, "an integer from 0 (automatic) to 64", n, error))
  {
    return false;
  }
  else if (n)
  {
    filter->SetNumberOfThreads(*n);
  }
  if (std::optional<int> n; !IntegerOption(opt, "--sample-seeds", 0, 1000, "an integer from 0 to 1000", n, error))
  {
    return false;
  }
  else if (n)
  {
    filter->SetNumberOfSampleSeeds(*n);
  }
  if (std::optional<int> n; !IntegerOption(opt, "--smooth", -1, 10000, "-1 (automatic), 0 (off) or a number of steps up to 10000", n, error))
  {
    return false;
  }
  else if (n)
  {
    filter->SetSmoothingIterations(*n);
  }
  if (opt.Has("--small-components"))
  {
    if (!ParseNumber(opt.Get("--small-components"), value) || value < 0.0 || value > 0.99)
    {
      error = "--small-components must be a number from 0 to 0.99, got '" + opt.Get("--small-components") + "'";
      return false;
    }
    filter->SetSmallComponentAreaFraction(value);
  }
  if (std::optional<int> n; !IntegerOption(opt, "--boundary-rings", 0, 100, "an integer from 0 (off) to 100", n, error))
  {
    return false;
  }
  else if (n)
  {
    filter->SetBoundaryRefinementRings(*n);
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
  double writeSeconds, double totalSeconds)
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
  os << ", \"seconds\": {\"read\": " << readSeconds;
  for (const auto& stage : StageSeconds(result))
  {
    if (!segments && stage.first == "segmentation")
    {
      continue;
    }
    os << ", \"" << stage.first << "\": " << stage.second;
  }
  os << ", \"write\": " << writeSeconds << ", \"total\": " << totalSeconds << "}}";
  return os.str();
}

int Run(const Args& args, bool segment)
{
  const auto start = Clock::now();
  Options opt(args, ValuedOptions, FlagOptions);
  if (!opt.Error.empty())
  {
    return Fail(opt.Error);
  }
  const std::string out = opt.Get("-o", opt.Get("--output"));
  const std::string labels = opt.Get("--labels");
  if (opt.Positional.size() != 1 || (!segment && out.empty()) || (segment && out.empty() && labels.empty() && !opt.Has("--stats")))
  {
    return Fail(segment ? "usage: meshseg segment INPUT [-o OUT.vtp] [--labels OUT.seg] [--max-seeds N] "
                          "[--radius-factor F | --radius R] [--agd-sources M] [--threads N] [--geodesic exact|heat|dijkstra] "
                          "[--sample-seeds N] [--small-components F] [--smooth N] [--segments K] [--boundary-rings N] [--seeds ID,...] [--paper] [--no-merge-points] [--keep-degenerate-faces] "
                          "[--no-triangulate] [--orient-faces] [--stats]"
                        : "usage: meshseg seeds INPUT [--max-seeds N] [--radius-factor F | --radius R] "
                          "[--sample-seeds N] [--small-components F] [--agd-sources M] [--geodesic exact|heat|dijkstra] -o OUT.vtp [--stats]");
  }
  vtkNew<vtkMeshSegPointGuidedSegmentation> filter;
  std::string error;
  if (!ConfigureSegmentation(opt, filter, error))
  {
    return Fail(error);
  }
  if (opt.Has("--segments"))
  {
    std::vector<long long> k;
    if (!segment || !ParseIdList(opt.Get("--segments"), k) || k.size() != 1 || k[0] < 0 || k[0] > 10000)
    {
      return Fail(segment ? "--segments must be an integer from 0 (automatic) to 10000, got '" +
            opt.Get("--segments") + "'"
                          : "--segments is an option of meshseg segment");
    }
    filter->SetNumberOfSegments(static_cast<int>(k[0]));
  }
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
  const double writeSeconds = Since(writeStart);
  if (opt.Has("--stats"))
  {
    std::cout << StatsJson(mesh, result, segment, readSeconds, writeSeconds, Since(start)) << "\n";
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
