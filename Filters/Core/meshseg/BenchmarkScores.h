// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BenchmarkScores.h
 * @brief Scoring a segmentation against the benchmark's human segmentations,
 *        as the benchmark does (Chen, Golovinskiy, Funkhouser 2009): a
 *        model's value is the mean over its human segmentations, a set of
 *        models' the mean over the models; with the benchmark's anchors
 *        (the humans against each other, one segment, one segment per face)
 *        and means per category.
 */
#ifndef meshseg_BenchmarkScores_h
#define meshseg_BenchmarkScores_h

#include "meshseg/SegmentationMetrics.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace meshseg
{
namespace benchmark
{

/**
 * Compares a computed labelling with a reference on one mesh (the first
 * argument plays S1 of SegmentationEvaluator::Compare); throws
 * meshseg::Error when it cannot. CompareOn gives one for a core evaluator;
 * the tool gives one over vtkMeshSegSegmentationMetrics.
 */
using CompareFunction =
  std::function<SegmentationMetrics(const std::vector<int>&, const std::vector<int>&)>;

/// Compares on `evaluator`'s mesh (which must outlive the function).
CompareFunction CompareOn(const SegmentationEvaluator& evaluator, const MetricsOptions& options = {});

/**
 * The mean of `rows`, field by field; the cut discrepancy over the rows
 * where it is defined (CDDefined false when it is defined in none).
 */
SegmentationMetrics MeanMetrics(const std::vector<SegmentationMetrics>& rows);

/// `labels` against each of `truths`, then the mean (MeanMetrics).
SegmentationMetrics ScoreAgainst(const CompareFunction& compare, const std::vector<int>& labels,
  const std::vector<std::vector<int>>& truths);

/**
 * The human anchor of a model: each human segmentation scored against the
 * others as a prediction would be, then the mean over the humans. The
 * metrics are symmetric but for Rm and Rf, which swap, so each unordered
 * pair is compared once. Needs two or more truths.
 */
SegmentationMetrics ScoreHumans(
  const CompareFunction& compare, const std::vector<std::vector<int>>& truths);

/// A model's prediction and the benchmark's anchors.
struct ModelScores
{
  SegmentationMetrics Predicted;
  SegmentationMetrics OneSegment; ///< every face label 0
  SegmentationMetrics EveryFace;  ///< face i label i
  SegmentationMetrics Humans;     ///< ScoreHumans, when HumansDefined
  bool HumansDefined = false;     ///< false with a single human segmentation
};

/// Scores `labels` and the anchors against `truths`.
ModelScores ScoreModel(const CompareFunction& compare, const std::vector<int>& labels,
  const std::vector<std::vector<int>>& truths);

/**
 * The positions of `categories` (one per model) grouped by category, the
 * categories in order of first appearance: for per-category tables.
 */
std::vector<std::pair<std::string, std::vector<std::size_t>>> GroupByCategory(
  const std::vector<std::string>& categories);

/// The mean of values[i] over the positions `which`.
double MeanOver(const std::vector<double>& values, const std::vector<std::size_t>& which);

} // namespace benchmark
} // namespace meshseg

#endif
