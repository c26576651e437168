// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/BenchmarkScores.h"

#include <algorithm>
#include <numeric>

namespace meshseg
{
namespace benchmark
{

CompareFunction CompareOn(const SegmentationEvaluator& evaluator, const MetricsOptions& options)
{
  return [&evaluator, options](const std::vector<int>& a, const std::vector<int>& b) {
    return evaluator.Compare(a, b, options);
  };
}

SegmentationMetrics MeanMetrics(const std::vector<SegmentationMetrics>& rows)
{
  SegmentationMetrics mean;
  int cdCount = 0;
  const double n = static_cast<double>(rows.size());
  for (const SegmentationMetrics& r : rows)
  {
    if (r.CDDefined)
    {
      mean.CD += r.CD;
      ++cdCount;
    }
    mean.HD += r.HD / n;
    mean.Rm += r.Rm / n;
    mean.Rf += r.Rf / n;
    mean.RandIndexComplement += r.RandIndexComplement / n;
    mean.GCE += r.GCE / n;
    mean.LCE += r.LCE / n;
    mean.GCEFaces += r.GCEFaces / n;
    mean.LCEFaces += r.LCEFaces / n;
  }
  mean.CDDefined = cdCount > 0;
  mean.CD = cdCount > 0 ? mean.CD / cdCount : 0.0;
  return mean;
}

SegmentationMetrics ScoreAgainst(const CompareFunction& compare, const std::vector<int>& labels,
  const std::vector<std::vector<int>>& truths)
{
  std::vector<SegmentationMetrics> rows;
  for (const std::vector<int>& truth : truths)
  {
    rows.push_back(compare(labels, truth));
  }
  return MeanMetrics(rows);
}

SegmentationMetrics ScoreHumans(
  const CompareFunction& compare, const std::vector<std::vector<int>>& truths)
{
  const std::size_t n = truths.size();
  std::vector<std::vector<SegmentationMetrics>> against(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = i + 1; j < n; ++j)
    {
      SegmentationMetrics v = compare(truths[i], truths[j]);
      against[i].push_back(v);
      std::swap(v.Rm, v.Rf);
      against[j].push_back(v);
    }
  }
  std::vector<SegmentationMetrics> perHuman;
  for (const auto& rows : against)
  {
    perHuman.push_back(MeanMetrics(rows));
  }
  return MeanMetrics(perHuman);
}

ModelScores ScoreModel(const CompareFunction& compare, const std::vector<int>& labels,
  const std::vector<std::vector<int>>& truths)
{
  const std::size_t faces = labels.size();
  std::vector<int> one(faces, 0), every(faces);
  std::iota(every.begin(), every.end(), 0);
  ModelScores s;
  s.Predicted = ScoreAgainst(compare, labels, truths);
  s.OneSegment = ScoreAgainst(compare, one, truths);
  s.EveryFace = ScoreAgainst(compare, every, truths);
  s.HumansDefined = truths.size() > 1;
  if (s.HumansDefined)
  {
    s.Humans = ScoreHumans(compare, truths);
  }
  return s;
}

std::vector<std::pair<std::string, std::vector<std::size_t>>> GroupByCategory(
  const std::vector<std::string>& categories)
{
  std::vector<std::pair<std::string, std::vector<std::size_t>>> groups;
  for (std::size_t i = 0; i < categories.size(); ++i)
  {
    auto it = std::find_if(groups.begin(), groups.end(),
      [&](const auto& g) { return g.first == categories[i]; });
    if (it == groups.end())
    {
      groups.emplace_back(categories[i], std::vector<std::size_t>());
      it = groups.end() - 1;
    }
    it->second.push_back(i);
  }
  return groups;
}

double MeanOver(const std::vector<double>& values, const std::vector<std::size_t>& which)
{
  double sum = 0.0;
  for (std::size_t i : which)
  {
    sum += values[i];
  }
  return which.empty() ? 0.0 : sum / static_cast<double>(which.size());
}

} // namespace benchmark
} // namespace meshseg
