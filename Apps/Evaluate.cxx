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

#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace meshsegapp
{
bool ReadSegFile(const std::string& path, vtkIdType faces, vtkIntArray* labels, std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = "cannot open '" + path + "'";
    return false;
  }
  labels->Initialize();
  std::string line;
  long long lineNumber = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    std::istringstream ss(line);
    std::string token, extra;
    if (!(ss >> token))
    {
      continue; // blank line
    }
    char* end = nullptr;
    const long long v = std::strtoll(token.c_str(), &end, 10);
    if (*end != '\0' || (ss >> extra) || v < -2147483647LL || v > 2147483647LL)
    {
      error = "'" + path + "' line " + std::to_string(lineNumber) + ": expected one integer label";
      return false;
    }
    labels->InsertNextValue(static_cast<int>(v));
  }
  if (labels->GetNumberOfTuples() != faces)
  {
    error = "'" + path + "' has " + std::to_string(labels->GetNumberOfTuples()) +
      " labels but the mesh has " + std::to_string(faces) + " faces";
    return false;
  }
  return true;
}

bool WriteSegFile(const std::string& path, vtkIntArray* labels, std::string& error)
{
  // Written under another name and renamed when complete, so that a failed
  // write leaves no partial file behind.
  const std::string partial = path + ".partial";
  bool ok = false;
  {
    std::ofstream out(partial);
    for (vtkIdType i = 0; out && i < labels->GetNumberOfValues(); ++i)
    {
      out << labels->GetValue(i) << "\n";
    }
    out.close();
    ok = static_cast<bool>(out);
  }
  if (!ok || std::rename(partial.c_str(), path.c_str()) != 0)
  {
    std::remove(partial.c_str());
    error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

bool CompareLabels(vtkMeshSegSegmentationMetrics* metrics, vtkDataArray* predicted, vtkDataArray* truth,
  MetricValues& values, std::string& error)
{
  if (!RunQuietly([&]() { return metrics->Compare(predicted, truth); }, metrics, error))
  {
    return false;
  }
  values.CDDefined = metrics->GetCutDiscrepancyDefined();
  values.CD = metrics->GetCutDiscrepancy();
  values.HD = metrics->GetHammingDistance();
  values.Rm = metrics->GetHammingMissingRate();
  values.Rf = metrics->GetHammingFalseAlarmRate();
  values.RI = metrics->GetRandIndexComplement();
  values.GCE = metrics->GetGlobalConsistencyError();
  values.LCE = metrics->GetLocalConsistencyError();
  return true;
}

MetricValues MeanMetrics(const std::vector<MetricValues>& rows)
{
  MetricValues mean;
  int cdCount = 0;
  const double n = static_cast<double>(rows.size());
  for (const MetricValues& r : rows)
  {
    if (r.CDDefined)
    {
      mean.CD += r.CD;
      ++cdCount;
    }
    mean.HD += r.HD / n;
    mean.Rm += r.Rm / n;
    mean.Rf += r.Rf / n;
    mean.RI += r.RI / n;
    mean.GCE += r.GCE / n;
    mean.LCE += r.LCE / n;
  }
  mean.CDDefined = cdCount > 0;
  mean.CD = cdCount > 0 ? mean.CD / cdCount : 0.0;
  return mean;
}

namespace
{
std::string Number(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string Json(const std::string& name, const MetricValues& r)
{
  std::ostringstream os;
  os << "{";
  if (!name.empty())
  {
    os << "\"truth\": \"" << JsonEscape(name) << "\", ";
  }
  os << "\"CD\": " << (r.CDDefined ? Number(r.CD) : std::string("null")) << ", \"HD\": " << Number(r.HD)
     << ", \"Rm\": " << Number(r.Rm) << ", \"Rf\": " << Number(r.Rf) << ", \"RI\": " << Number(r.RI)
     << ", \"GCE\": " << Number(r.GCE) << ", \"LCE\": " << Number(r.LCE);
  return os.str();
}
}

int CmdEvaluate(const Args& args)
{
  Options opt(args, {}, { "--json", "--match-segeval" });
  if (!opt.Error.empty())
  {
    return Fail(opt.Error);
  }
  if (opt.Positional.size() < 3)
  {
    return Fail("usage: meshseg evaluate MESH PRED.seg TRUTH.seg [TRUTH.seg ...] [--json] [--match-segeval]");
  }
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
  vtkNew<vtkIntArray> predicted;
  if (!ReadSegFile(opt.Positional[1], faces, predicted, error))
  {
    return Fail(error);
  }
  std::vector<MetricValues> rows;
  for (std::size_t t = 2; t < opt.Positional.size(); ++t)
  {
    vtkNew<vtkIntArray> truth;
    MetricValues r;
    if (!ReadSegFile(opt.Positional[t], faces, truth, error) || !CompareLabels(metrics, predicted, truth, r, error))
    {
      return Fail(error);
    }
    rows.push_back(r);
  }
  const MetricValues mean = MeanMetrics(rows);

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
  auto print = [](const std::string& name, const MetricValues& r) {
    std::printf("%-40s %9s %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f\n", name.c_str(),
      r.CDDefined ? Number(r.CD).c_str() : "-", r.HD, r.Rm, r.Rf, r.RI, r.GCE, r.LCE);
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
