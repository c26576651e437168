// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Options.h
 * @brief Keyword options of meshseg_core.segment: the properties of the
 *        one-shot filter vtkMeshSegPointGuidedSegmentation in snake case
 *        (as meshseg.segment takes them), with the ranges its Set methods
 *        clamp to; here a value out of range raises ValueError.
 */
#ifndef meshseg_python_Options_h
#define meshseg_python_Options_h

#include "meshseg/Clean.h"
#include "meshseg/Pipeline.h"

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace meshseg_python
{

/// Everything a segmentation is asked for.
struct SegmentRequest
{
  meshseg::PipelineOptions Pipeline;
  meshseg::CleanOptions Clean;
  /// seed_ids: input point ids given as seeds (mapped to the clean mesh later).
  pybind11::object SeedIds = pybind11::none();
};

/**
 * The request of `options`: the defaults of the filters (the core's), then
 * paper=True's preset (SetToPaperLiteral), then every other option.
 * Throws pybind11::type_error for an unknown option and pybind11::value_error
 * for a value of the wrong kind or out of range.
 */
SegmentRequest ParseSegmentOptions(const pybind11::dict& options);

/// The number of segments a re-cut is asked for (0 to 10000, as the filter).
int CheckNumberOfSegments(const pybind11::handle& value);

/// A geodesic method by name ("exact", "heat", "dijkstra") or by the
/// filters' number (0, 1, 2).
meshseg::GeodesicMethod ParseGeodesicMethod(const pybind11::handle& value);

/// The names segment() accepts, sorted (for messages and the tests).
std::vector<std::string> SegmentOptionNames();

} // namespace meshseg_python

#endif
