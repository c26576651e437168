// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegOutputArrays.h
 * @brief Private to the MeshSeg filters (not wrapped): the arrays the filters
 * add to their outputs, written in one place for the step filters and the
 * one-shot filter alike.
 *
 * Every function adds to `output`, a shallow copy of the (clean, all
 * triangles) mesh a filter computes on, so cell i is triangle i of the core
 * mesh; vtkMeshSegMeshAlgorithm maps the arrays back to the input's cells.
 */
#ifndef vtkMeshSegOutputArrays_h
#define vtkMeshSegOutputArrays_h

#include "meshseg/Curvature.h"
#include "meshseg/FeaturePoints.h"
#include "meshseg/Seeds.h"
#include "meshseg/Segmentation.h"

#include <string>
#include <utility>
#include <vector>

class vtkPolyData;

namespace vtkMeshSegInternal
{
/**
 * Point arrays MinimumCurvature, MaximumCurvature, MeanCurvature,
 * GaussCurvature, AbsoluteCurvature, ShapeIndex and, with `directions`,
 * MinimumCurvatureDirection and MaximumCurvatureDirection; MeanCurvature
 * becomes the active scalars. NaN at points no face uses.
 */
void AddCurvatureArrays(vtkPolyData* output, const meshseg::CurvatureResult& result, bool directions);

/// Point arrays AverageGeodesicDistance, NormalizedAverageGeodesicDistance
/// (the active scalars; NaN at points no face uses) and FeaturePoint.
void AddFeaturePointArrays(vtkPolyData* output, const meshseg::FeaturePointResult& result);

/**
 * Point array SeedId (-1, or the seed's position in the list), field arrays
 * SeedPointIds and SeedRoles ("centre", "basic", "lucky", "user", "sample"), and in
 * `seedsOutput` the seeds as vertices with point arrays SeedId, SeedRole
 * (the meshseg::SeedRole value, active scalars) and vtkOriginalPointIds.
 */
void AddSeedArrays(vtkPolyData* output, vtkPolyData* seedsOutput, const meshseg::SeedResult& seeds);

/**
 * Point and cell arrays SegmentId (the cell array is the active scalars and
 * no point array is, so that viewers such as ParaView colour the faces by
 * label by default), point array SegmentCost (NaN where no seed reaches)
 * and field array NumberOfSegments; and the hierarchy: cell array
 * FineSegmentId (the fine segments before merging), field arrays
 * SegmentMerges (2 components Into, From: fine segment ids, in merge
 * order), SegmentMergeScores and AutomaticNumberOfSegments.
 */
void AddSegmentArrays(vtkPolyData* output, const meshseg::SegmentationResult& result);

/**
 * Field arrays StageSeconds and StageNames: one tuple per (name, seconds);
 * with `reused` (one flag per stage), StageReused too: 1 for a stage whose
 * result was reused from an earlier execution.
 */
void AddStageSeconds(vtkPolyData* output, const std::vector<std::pair<std::string, double>>& stages,
  const std::vector<int>& reused = {});
}

#endif
