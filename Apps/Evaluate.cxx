// SPDX-License-Identifier: BSD-3-Clause
// meshseg evaluate MESH PRED.seg TRUTH.seg [TRUTH.seg ...] [--json] [--match-segeval]
//
// The Princeton benchmark's metrics of a predicted face labelling against one
// or more human ones: each truth's values and their means. Keys: CD (cut
// discrepancy, mean over the truths where it is defined), HD, Rm, Rf, RI
// (1 - Rand index, as the benchmark reports it), GCE, LCE (area based, as the
// benchmark's scripts report them).
#include "Commands.h"
#include "CommandLine.h"
#include "MeshIO.h"

#include "vtkMeshSegSegmentationMetrics.h"

#include "meshseg/BenchmarkData.h"
#include "meshseg/BenchmarkScores.h"

#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace meshsegapp
{
meshseg::benchmark::CompareFunction CompareWith(vtkMeshSegSegmentationMetrics* metrics)
{
  return [metrics](const std::vector<int>& computed, const std::vector<int>& reference) {
    vtkNew<vtkIntArray> a, b;
    a->SetNumberOfValues(static_cast<vtkIdType>(computed.size()));
    b->SetNumberOfValues(static_cast<vtkIdType>(reference.size()));
    std::copy(computed.begin(), computed.end(), a->GetPointer(0));
    std::copy(reference.begin(), reference.end(), b->GetPointer(0));
    std::string error;
    if (!RunQuietly([&]() { return metrics->Compare(a, b); }, metrics, error))
    {
      throw meshseg::Error(error);
    }
    meshseg::SegmentationMetrics m;
    m.CDDefined = metrics->GetCutDiscrepancyDefined();
    m.CD = metrics->GetCutDiscrepancy();
    m.HD = metrics->GetHammingDistance();
    m.Rm = metrics->GetHammingMissingRate();
    m.Rf = metrics->GetHammingFalseAlarmRate();
    m.RandIndexComplement = metrics->GetRandIndexComplement();
    m.GCE = metrics->GetGlobalConsistencyError();
    m.LCE = metrics->GetLocalConsistencyError();
    return m;
  };
}

namespace
{
std::string Number(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string Json(const std::string& name, const meshseg::SegmentationMetrics& r)
{
  std::ostringstream os;
  os << "{";
  if (!name.empty())
  {
    os << "\"truth\": \"" << JsonEscape(name) << "\", ";
  }
  os << "\"CD\": " << (r.CDDefined ? Number(r.CD) : std::string("null")) << ", \"HD\": " << Number(r.HD)
     << ", \"Rm\": " << Number(r.Rm) << ", \"Rf\": " << Number(r.Rf) << ", \"RI\": " << Number(r.RandIndexComplement)
     << ", \"GCE\": " << Number(r.GCE) << ", \"LCE\": " << Number(r.LCE);
  return os.str();
}
}

CommandSpec EvaluateCommand()
{
  return { "evaluate", "MESH PRED.seg TRUTH.seg [TRUTH.seg ...] [--json] [--match-segeval]",
    "benchmark metrics of a .seg labelling against human ones (--json)",
    "Cut discrepancy, Hamming distance, 1 - Rand index and the consistency errors of PRED against\n"
    "each TRUTH, averaged over them (Chen, Golovinskiy and Funkhouser 2009).",
    {
      Flag("--json", "print one JSON object"),
      Flag("--match-segeval", "reproduce the benchmark's segEval program, quirks included"),
    } };
}

int CmdEvaluate(const Args& args)
{
  const CommandSpec command = EvaluateCommand();
  const Options opt = ParseCommand(args, command, { 3, CommandNeeds::AnyNumber, {} });
  std::string error;
  auto mesh = ReadMesh(opt.Positional[0], error);
  if (!mesh)
  {
    return Fail(error);
  }
  vtkNew<vtkMeshSegSegmentationMetrics> metrics;
  metrics->SetMatchReferenceQuirks(opt.Has("--match-segeval"));
  std::string setupError;
  if (!RunQuietly([&]() { return metrics->SetMesh(mesh); }, metrics, setupError))
  {
    return Fail("cannot evaluate on '" + opt.Positional[0] + "': " + setupError);
  }
  const vtkIdType faces = mesh->GetNumberOfCells();
  const meshseg::benchmark::CompareFunction compare = CompareWith(metrics);
  std::vector<meshseg::SegmentationMetrics> rows;
  try
  {
    const std::vector<int> predicted = meshseg::benchmark::ReadSegFile(opt.Positional[1], faces);
    for (std::size_t t = 2; t < opt.Positional.size(); ++t)
    {
      rows.push_back(compare(predicted, meshseg::benchmark::ReadSegFile(opt.Positional[t], faces)));
    }
  }
  catch (const meshseg::Error& e)
  {
    return Fail(e.what());
  }
  const meshseg::SegmentationMetrics mean = meshseg::benchmark::MeanMetrics(rows);

  if (opt.Has("--json"))
  {
    std::cout << Json(std::string(), mean) << ", \"truths\": [";
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
      std::cout << (i ? ", " : "") << Json(opt.Positional[i + 2], rows[i]) << "}";
    }
    std::cout << "], \"faces\": " << faces << ", \"segeval_quirks\": "
              << (opt.Has("--match-segeval") ? "true" : "false") << "}\n";
    return 0;
  }
  std::printf("%-40s %9s %9s %9s %9s %9s %9s %9s\n", "truth", "CD", "HD", "Rm", "Rf", "RI", "GCE", "LCE");
  auto print = [](const std::string& name, const meshseg::SegmentationMetrics& r) {
    std::printf("%-40s %9s %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f\n", name.c_str(),
      r.CDDefined ? Number(r.CD).c_str() : "-", r.HD, r.Rm, r.Rf, r.RandIndexComplement, r.GCE,
      r.LCE);
  };
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    const std::string& name = opt.Positional[i + 2];
    const auto slash = name.find_last_of('/');
    print(slash == std::string::npos ? name : name.substr(slash + 1), rows[i]);
  }
  print("mean", mean);
  return 0;
}
}
