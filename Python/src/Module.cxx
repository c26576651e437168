// SPDX-License-Identifier: BSD-3-Clause
// The extension meshseg_core._core: the functions of Segment.h and
// Geometry.h, the Segmentation result, and the core's errors as ValueError.
#include "Geometry.h"
#include "Options.h"
#include "Segment.h"

#include "meshseg/Types.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

namespace py = pybind11;
using meshseg_python::Segmentation;

PYBIND11_MODULE(_core, m)
{
  m.doc() = "MeshSeg's VTK-free core over numpy arrays (see the meshseg_core package).";
  m.attr("__version__") = MESHSEG_VERSION;

  // The core reports invalid input (a NaN coordinate, a seed out of range)
  // with meshseg::Error, whose message is meant for the user.
  py::register_exception_translator([](std::exception_ptr p) {
    try
    {
      if (p)
      {
        std::rethrow_exception(p);
      }
    }
    catch (const meshseg::Error& e)
    {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<Segmentation>(m, "Segmentation",
    "The result of segment() or recut(): one cut of the merge hierarchy.")
    .def_readonly("labels", &Segmentation::Labels, "Segment label per input face (int64, 0..k-1).")
    .def_readonly("seeds", &Segmentation::Seeds, "The seed vertices (input point ids, int64).")
    .def_readonly("seed_roles", &Segmentation::SeedRoles, "Per seed, how it was chosen.")
    .def_readonly("fine_labels", &Segmentation::FineLabels, "Fine segment per input face (int64).")
    .def_readonly("merges", &Segmentation::Merges,
      "(n, 2) int64: in order, fine segment merges[i, 1] joins fine segment merges[i, 0].")
    .def_readonly("merge_scores", &Segmentation::MergeScores, "Per merge, its score (float64).")
    .def_readonly("automatic_merges", &Segmentation::AutomaticMerges, "Merges of the automatic cut.")
    .def_readonly("merges_used", &Segmentation::MergesUsed, "Merges of this cut.")
    .def_readonly("number_of_segments", &Segmentation::NumberOfSegments, "Segments of this cut.")
    .def_readonly("stats", &Segmentation::Stats, "Counts, and seconds per stage.")
    .def("recut", &meshseg_python::Recut, py::arg("number_of_segments"),
      "The same segmentation cut at another count (0: automatic), without computing it again.")
    .def("__repr__", [](const Segmentation& s) {
      return "<meshseg_core.Segmentation: " + std::to_string(s.NumberOfSegments) + " segments, " +
        std::to_string(s.Labels.size()) + " faces>";
    });

  m.def(
    "segment",
    [](const py::handle& points, const py::handle& faces, py::object progress, const py::kwargs& options) {
      return meshseg_python::Segment(points, faces, std::move(progress), options);
    },
    py::arg("points"), py::arg("faces"), py::kw_only(), py::arg("progress") = py::none(),
    "Segments a triangle mesh; see the package's documentation.");
  m.def("recut", &meshseg_python::Recut, py::arg("result"), py::arg("number_of_segments"),
    "The segmentation `result` cut at another count (0: automatic).");
  m.def("geodesic", &meshseg_python::Geodesic, py::arg("points"), py::arg("faces"), py::arg("sources"),
    py::kw_only(), py::arg("method") = "exact", py::arg("max_distance") = 0.0,
    py::arg("number_of_threads") = 0, py::arg("progress") = py::none(),
    "Geodesic distance from the nearest source, per input point.");
  m.def("curvature", &meshseg_python::Curvature, py::arg("points"), py::arg("faces"), py::kw_only(),
    py::arg("number_of_rings") = 2, py::arg("fit_linear_terms") = true, py::arg("progress") = py::none(),
    "Principal curvatures and derived quantities, per input point.");
  m.def("segment_option_names", &meshseg_python::SegmentOptionNames,
    "The keyword options segment() accepts.");
}
