// SPDX-License-Identifier: BSD-3-Clause
#include "Options.h"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <functional>
#include <map>
#include <utility>

namespace py = pybind11;

namespace meshseg_python
{
namespace
{

using Setter = std::function<void(SegmentRequest&, const py::handle&, const std::string&)>;

bool IsBool(const py::handle& v)
{
  return py::isinstance<py::bool_>(v) || py::str(py::type::of(v).attr("__name__")).cast<std::string>() == "bool_";
}

long long IntegerIn(const py::handle& v, const std::string& name, long long lo, long long hi)
{
  // Integers, numpy's included (operator.index), but neither bools nor floats.
  if (IsBool(v) || !PyIndex_Check(v.ptr()))
  {
    throw py::value_error(name + " must be an integer, got " + py::repr(v).cast<std::string>());
  }
  const long long x = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr())).cast<long long>();
  if (x < lo || x > hi)
  {
    throw py::value_error(
      name + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(x));
  }
  return x;
}

double RealIn(const py::handle& v, const std::string& name, double lo, double hi)
{
  if (IsBool(v) || !(PyFloat_Check(v.ptr()) || PyIndex_Check(v.ptr()) || py::hasattr(v, "__float__")))
  {
    throw py::value_error(name + " must be a number, got " + py::repr(v).cast<std::string>());
  }
  const double x = py::float_(py::reinterpret_borrow<py::object>(v));
  if (!(x >= lo && x <= hi))
  {
    throw py::value_error(name + " must be in [" + py::repr(py::float_(lo)).cast<std::string>() + ", " +
      py::repr(py::float_(hi)).cast<std::string>() + "], got " + py::repr(v).cast<std::string>());
  }
  return x;
}

bool Flag(const py::handle& v, const std::string& name)
{
  if (!IsBool(v) && !(PyLong_Check(v.ptr()) && (v.cast<long long>() == 0 || v.cast<long long>() == 1)))
  {
    throw py::value_error(name + " must be True or False, got " + py::repr(v).cast<std::string>());
  }
  return py::bool_(py::reinterpret_borrow<py::object>(v));
}

/// An enumeration by its snake-case name or by the filters' number.
template <class E>
E Choice(const py::handle& v, const std::string& name, const std::vector<std::pair<const char*, E>>& choices)
{
  std::string known;
  for (std::size_t i = 0; i < choices.size(); ++i)
  {
    known += (i ? ", " : "") + std::string("\"") + choices[i].first + "\"";
  }
  if (py::isinstance<py::str>(v))
  {
    const std::string s = v.cast<std::string>();
    for (const auto& c : choices)
    {
      if (s == c.first)
      {
        return c.second;
      }
    }
    throw py::value_error(name + " must be one of " + known + ", got " + py::repr(v).cast<std::string>());
  }
  if (IsBool(v) || !PyIndex_Check(v.ptr()))
  {
    throw py::value_error(name + " must be one of " + known + ", got " + py::repr(v).cast<std::string>());
  }
  return choices[static_cast<std::size_t>(IntegerIn(v, name, 0, static_cast<long long>(choices.size()) - 1))].second;
}

// The choices in the order of the filters' enumerations (their numbers).
const std::vector<std::pair<const char*, meshseg::GeodesicMethod>> kGeodesicMethods = {
  { "exact", meshseg::GeodesicMethod::Exact }, { "heat", meshseg::GeodesicMethod::Heat },
  { "dijkstra", meshseg::GeodesicMethod::Dijkstra }
};
const std::vector<std::pair<const char*, meshseg::AverageGeodesicMode>> kFeaturePointModes = {
  { "all", meshseg::AverageGeodesicMode::All }, { "sampled", meshseg::AverageGeodesicMode::Sampled }
};
const std::vector<std::pair<const char*, meshseg::PathMode>> kPathModes = {
  { "shortest_path_then_cost", meshseg::PathMode::ShortestPathThenCost },
  { "cost_as_edge_weight", meshseg::PathMode::CostAsEdgeWeight }
};
const std::vector<std::pair<const char*, meshseg::LengthTerm>> kLengthTerms = {
  { "printed", meshseg::LengthTerm::Printed }, { "scaled_edge_length", meshseg::LengthTerm::ScaledEdgeLength }
};
const std::vector<std::pair<const char*, meshseg::ConvexityTest>> kConvexityTests = {
  { "mean_curvature", meshseg::ConvexityTest::MeanCurvature },
  { "shape_index", meshseg::ConvexityTest::ShapeIndex },
  { "dihedral_angle", meshseg::ConvexityTest::DihedralAngle }
};

#define MESHSEG_INT(member, lo, hi)                                                                \
  [](SegmentRequest& r, const py::handle& v, const std::string& n) {                              \
    r.member = static_cast<int>(IntegerIn(v, n, lo, hi));                                          \
  }
#define MESHSEG_REAL(member, lo, hi)                                                               \
  [](SegmentRequest& r, const py::handle& v, const std::string& n) { r.member = RealIn(v, n, lo, hi); }
#define MESHSEG_FLAG(member)                                                                       \
  [](SegmentRequest& r, const py::handle& v, const std::string& n) { r.member = Flag(v, n); }
#define MESHSEG_CHOICE(member, choices)                                                            \
  [](SegmentRequest& r, const py::handle& v, const std::string& n) { r.member = Choice(v, n, choices); }

/// Every option with its range: those of vtkMeshSegPropertyMacros.h (and of
/// vtkMeshSegPointGuidedSegmentation.h for the count and the smoothing, of
/// vtkMeshSegMeshAlgorithm.h for the cleaning).
const std::map<std::string, Setter>& Setters()
{
  static const std::map<std::string, Setter> setters = {
    // Cleaning (vtkMeshSegMeshAlgorithm).
    { "merge_duplicate_points", MESHSEG_FLAG(Clean.MergeDuplicatePoints) },
    { "remove_degenerate_faces", MESHSEG_FLAG(Clean.RemoveDegenerateFaces) },
    // Curvature.
    { "number_of_rings", MESHSEG_INT(Pipeline.Curvature.NumberOfRings, 1, 8) },
    { "fit_linear_terms", MESHSEG_FLAG(Pipeline.Curvature.FitLinearTerms) },
    // Feature points.
    { "feature_point_mode", MESHSEG_CHOICE(Pipeline.FeaturePoints.Mode, kFeaturePointModes) },
    { "number_of_samples", MESHSEG_INT(Pipeline.FeaturePoints.NumberOfSamples, 1, 100000) },
    { "geodesic_method", MESHSEG_CHOICE(Pipeline.FeaturePoints.Method, kGeodesicMethods) },
    { "proxy_faces", MESHSEG_INT(Pipeline.FeaturePoints.ProxyFaces, 0, INT_MAX) },
    { "number_of_threads", MESHSEG_INT(Pipeline.FeaturePoints.NumberOfThreads, 0, 64) },
    // Seeds.
    { "maximum_number_of_seeds", MESHSEG_INT(Pipeline.Seeds.MaximumNumberOfSeeds, 1, 1000) },
    { "radius", MESHSEG_REAL(Pipeline.Seeds.Radius, 0.0, DBL_MAX) },
    { "radius_factor", MESHSEG_REAL(Pipeline.Seeds.RadiusFactor, 0.0, 1.0) },
    { "center_rule", MESHSEG_FLAG(Pipeline.Seeds.CentreRule) },
    { "centre_rule", MESHSEG_FLAG(Pipeline.Seeds.CentreRule) },
    { "number_of_sample_seeds", MESHSEG_INT(Pipeline.Seeds.NumberOfSampleSeeds, 0, 1000) },
    { "small_component_area_fraction", MESHSEG_REAL(Pipeline.Seeds.SmallComponentAreaFraction, 0.0, 0.99) },
    { "seed_ids", [](SegmentRequest& r, const py::handle& v, const std::string&) {
        r.SeedIds = py::reinterpret_borrow<py::object>(v);
      } },
    // Smoothing of noisy meshes.
    { "smoothing_iterations", MESHSEG_INT(Pipeline.SmoothingIterations, -1, 10000) },
    // Segmentation.
    { "number_of_segments", MESHSEG_INT(Pipeline.Segmentation.NumberOfSegments, 0, 10000) },
    { "path_mode", MESHSEG_CHOICE(Pipeline.Segmentation.Path, kPathModes) },
    { "length_term", MESHSEG_CHOICE(Pipeline.Segmentation.Length, kLengthTerms) },
    { "convexity_test", MESHSEG_CHOICE(Pipeline.Segmentation.Convexity, kConvexityTests) },
    { "convex_length_weight", MESHSEG_REAL(Pipeline.Segmentation.ConvexLengthWeight, 0.0, 100.0) },
    { "convex_angle_weight", MESHSEG_REAL(Pipeline.Segmentation.ConvexAngleWeight, 0.0, 100.0) },
    { "concave_length_weight", MESHSEG_REAL(Pipeline.Segmentation.ConcaveLengthWeight, 0.0, 100.0) },
    { "concave_angle_weight", MESHSEG_REAL(Pipeline.Segmentation.ConcaveAngleWeight, 0.0, 100.0) },
    { "curvature_weight", MESHSEG_REAL(Pipeline.Segmentation.CurvatureWeight, 0.0, 100.0) },
    { "minimum_segment_area_fraction",
      MESHSEG_REAL(Pipeline.Segmentation.MinimumSegmentAreaFraction, 0.0, 0.5) },
    { "concave_crease_factor", MESHSEG_REAL(Pipeline.Segmentation.ConcaveCreaseFactor, 0.0, 1000.0) },
    { "merge_concavity_threshold", MESHSEG_REAL(Pipeline.Segmentation.MergeConcavityThreshold, 0.0, 3.2) },
    { "merge_neck_ratio", MESHSEG_REAL(Pipeline.Segmentation.MergeNeckRatio, 0.0, 1000.0) },
    { "merge_bend_radius", MESHSEG_REAL(Pipeline.Segmentation.MergeBendRadius, 0.0, 0.5) },
    { "merge_convex_weight", MESHSEG_REAL(Pipeline.Segmentation.MergeConvexWeight, 0.0, 1.0) },
    { "merge_hollow_convexity", MESHSEG_REAL(Pipeline.Segmentation.MergeHollowConvexity, 0.0, 100.0) },
    { "boundary_refinement_rings", MESHSEG_INT(Pipeline.Segmentation.BoundaryRefinementRings, 0, 100) },
  };
  return setters;
}

#undef MESHSEG_INT
#undef MESHSEG_REAL
#undef MESHSEG_FLAG
#undef MESHSEG_CHOICE

} // namespace

std::vector<std::string> SegmentOptionNames()
{
  std::vector<std::string> names{ "paper" };
  for (const auto& s : Setters())
  {
    names.push_back(s.first);
  }
  std::sort(names.begin(), names.end());
  return names;
}

SegmentRequest ParseSegmentOptions(const py::dict& options)
{
  SegmentRequest request;
  if (options.contains("paper") && Flag(options["paper"], "paper"))
  {
    // vtkMeshSegPointGuidedSegmentation::SetToPaperLiteral.
    request.Pipeline.Segmentation = meshseg::SegmentationOptions::PaperLiteral();
    request.Pipeline.Seeds.NumberOfSampleSeeds = meshseg::SeedOptions::PaperLiteral().NumberOfSampleSeeds;
    request.Pipeline.SmoothingIterations = 0;
  }
  for (const auto& item : options)
  {
    const std::string name = py::str(item.first);
    if (name == "paper")
    {
      continue;
    }
    const auto setter = Setters().find(name);
    if (setter == Setters().end())
    {
      throw py::type_error("unknown option '" + name +
        "': options are the properties of vtkMeshSegPointGuidedSegmentation in snake case "
        "(number_of_segments, maximum_number_of_seeds, ...), seed_ids and paper");
    }
    setter->second(request, item.second, name);
  }
  return request;
}

int CheckNumberOfSegments(const py::handle& value)
{
  return static_cast<int>(IntegerIn(value, "number_of_segments", 0, 10000));
}

meshseg::GeodesicMethod ParseGeodesicMethod(const py::handle& value)
{
  return Choice(value, "method", kGeodesicMethods);
}

} // namespace meshseg_python
