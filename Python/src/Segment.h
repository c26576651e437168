// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Segment.h
 * @brief meshseg_core.segment and recut: a meshseg::Segmenter over the
 *        cleaned mesh (as vtkMeshSegPointGuidedSegmentation runs it), its
 *        results given per input face and point, and the Segmenter kept
 *        with the result so that any count can be cut from its hierarchy.
 */
#ifndef meshseg_python_Segment_h
#define meshseg_python_Segment_h

#include "MeshInput.h"
#include "Options.h"

#include "meshseg/Segmenter.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <mutex>

namespace meshseg_python
{

/// What the results of one segment() call share: the cleaned mesh and the
/// Segmenter with its hierarchy (re-cut under Lock, without the GIL).
struct SegmentationStages
{
  PreparedMesh Mesh;
  meshseg::PipelineOptions Options;
  std::mutex Lock;
  meshseg::Segmenter Stages;
};

/// The result of segment() or recut(): the arrays of one cut.
struct Segmentation
{
  std::shared_ptr<SegmentationStages> Shared;
  pybind11::array_t<std::int64_t> Labels;      ///< per input face
  pybind11::array_t<std::int64_t> Seeds;       ///< input point ids
  pybind11::list SeedRoles;                    ///< per seed, its role's name
  pybind11::array_t<std::int64_t> FineLabels;  ///< per input face, its fine segment
  pybind11::array_t<std::int64_t> Merges;      ///< (k, 2): fine segment From joins Into
  pybind11::array_t<double> MergeScores;       ///< per merge
  int AutomaticMerges = 0;
  int MergesUsed = 0;
  int NumberOfSegments = 0;
  pybind11::dict Stats;
};

/// segment(points, faces, progress=None, **options).
Segmentation Segment(
  const pybind11::handle& points, const pybind11::handle& faces, pybind11::object progress, const pybind11::dict& options);

/// recut(result, number_of_segments): a new result, cut from the same hierarchy.
Segmentation Recut(const Segmentation& result, const pybind11::handle& numberOfSegments);

} // namespace meshseg_python

#endif
