// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/BenchmarkData.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

namespace meshseg
{
namespace benchmark
{

namespace
{
std::vector<std::string> SplitTabs(const std::string& line)
{
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, '\t'))
  {
    fields.push_back(field);
  }
  return fields;
}

/// A whole-string integer; false on anything else.
bool ParseInteger(const std::string& text, long long& value)
{
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(text.c_str(), &end, 10);
  return !text.empty() && errno == 0 && end && *end == '\0';
}
}

double Model::MedianHumanSegmentCount() const
{
  std::vector<int> k = this->HumanSegmentCounts;
  if (k.empty())
  {
    return 0.0;
  }
  std::sort(k.begin(), k.end());
  const std::size_t n = k.size();
  return n % 2 ? k[n / 2] : 0.5 * (k[n / 2 - 1] + k[n / 2]);
}

std::vector<Model> ReadManifest(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw Error("cannot open '" + path + "'");
  }
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = SplitTabs(line);
  std::map<std::string, std::size_t> column;
  std::size_t countsColumn = header.size();
  for (std::size_t c = 0; c < header.size(); ++c)
  {
    column[header[c]] = c;
    if (header[c].rfind("k_per_human_seg", 0) == 0)
    {
      countsColumn = c;
    }
  }
  for (const char* name : { "id", "category", "n_human_segs", "nSeg_ByModel", "nSeg_ByCategory" })
  {
    if (!column.count(name))
    {
      throw Error("'" + path + "' has no column '" + name + "'");
    }
  }
  std::vector<Model> models;
  long long lineNumber = 1;
  while (std::getline(in, line))
  {
    ++lineNumber;
    if (line.empty())
    {
      continue;
    }
    const std::vector<std::string> fields = SplitTabs(line);
    const auto bad = [&]() {
      return Error("'" + path + "' line " + std::to_string(lineNumber) +
        ": expected an id, a category and segment counts from 1 to 1000");
    };
    if (fields.size() < header.size())
    {
      throw bad();
    }
    Model m;
    m.Id = fields[column["id"]];
    m.Category = fields[column["category"]];
    if (m.Id.empty() || m.Id.find_first_of("/\\") != std::string::npos || m.Category.empty())
    {
      throw bad();
    }
    int* counts[] = { &m.Humans, &m.ByModel, &m.ByCategory };
    const char* names[] = { "n_human_segs", "nSeg_ByModel", "nSeg_ByCategory" };
    for (int k = 0; k < 3; ++k)
    {
      long long v = 0;
      if (!ParseInteger(fields[column[names[k]]], v) || v < 1 || v > 1000)
      {
        throw bad();
      }
      *counts[k] = static_cast<int>(v);
    }
    long long v = 0;
    if (column.count("n_vertices") && ParseInteger(fields[column["n_vertices"]], v))
    {
      m.Vertices = v;
    }
    if (column.count("n_faces") && ParseInteger(fields[column["n_faces"]], v))
    {
      m.Faces = v;
    }
    if (countsColumn < fields.size())
    {
      std::stringstream ks(fields[countsColumn]);
      std::string k;
      while (std::getline(ks, k, ','))
      {
        if (ParseInteger(k, v))
        {
          m.HumanSegmentCounts.push_back(static_cast<int>(v));
        }
      }
    }
    models.push_back(m);
  }
  if (models.empty())
  {
    throw Error("'" + path + "' lists no model");
  }
  return models;
}

std::string ManifestPath(const std::string& data)
{
  return data + "/manifest.tsv";
}

std::string MeshPath(const std::string& data, const std::string& id)
{
  return data + "/off/" + id + ".off";
}

std::string HumanSegmentationPath(const std::string& data, const std::string& id, int k)
{
  return data + "/seg/Benchmark/" + id + "/" + id + "_" + std::to_string(k) + ".seg";
}

std::vector<int> ReadSegFile(const std::string& path, long long expectedLabels)
{
  std::ifstream in(path);
  if (!in)
  {
    throw Error("cannot open '" + path + "'");
  }
  std::vector<int> labels;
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
    long long v = 0;
    if (!ParseInteger(token, v) || (ss >> extra) || v < -2147483647LL || v > 2147483647LL)
    {
      throw Error("'" + path + "' line " + std::to_string(lineNumber) + ": expected one integer label");
    }
    labels.push_back(static_cast<int>(v));
  }
  if (expectedLabels >= 0 && static_cast<long long>(labels.size()) != expectedLabels)
  {
    throw Error("'" + path + "' has " + std::to_string(labels.size()) + " labels but the mesh has " +
      std::to_string(expectedLabels) + " faces");
  }
  return labels;
}

void WriteSegFile(const std::string& path, const std::vector<int>& labels)
{
  const std::string partial = path + ".partial";
  bool ok = false;
  {
    std::ofstream out(partial);
    for (std::size_t i = 0; out && i < labels.size(); ++i)
    {
      out << labels[i] << "\n";
    }
    out.close();
    ok = static_cast<bool>(out);
  }
  if (!ok || std::rename(partial.c_str(), path.c_str()) != 0)
  {
    std::remove(partial.c_str());
    throw Error("cannot write '" + path + "'");
  }
}

std::vector<std::vector<int>> ReadHumanSegmentations(
  const std::string& data, const Model& model, long long faces)
{
  std::vector<std::vector<int>> truths;
  for (int k = 0; k < model.Humans; ++k)
  {
    truths.push_back(ReadSegFile(HumanSegmentationPath(data, model.Id, k), faces));
  }
  return truths;
}

std::vector<std::string> Categories(const std::vector<Model>& models)
{
  std::vector<std::string> out;
  for (const Model& m : models)
  {
    if (std::find(out.begin(), out.end(), m.Category) == out.end())
    {
      out.push_back(m.Category);
    }
  }
  return out;
}

} // namespace benchmark
} // namespace meshseg
