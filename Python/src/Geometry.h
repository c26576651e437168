// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Geometry.h
 * @brief meshseg_core.geodesic and meshseg_core.curvature: the core's
 *        GeodesicSolver and ComputeCurvatures on the cleaned mesh, as the
 *        filters vtkMeshSegGeodesicDistance and vtkMeshSegCurvatures run
 *        them, with one value per input point.
 */
#ifndef meshseg_python_Geometry_h
#define meshseg_python_Geometry_h

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace meshseg_python
{

/// geodesic(points, faces, sources, method="exact", max_distance=0,
/// number_of_threads=0, progress=None): distances per input point.
pybind11::array_t<double> Geodesic(const pybind11::handle& points, const pybind11::handle& faces,
  const pybind11::handle& sources, const pybind11::handle& method, double maxDistance, int threads,
  pybind11::object progress);

/// curvature(points, faces, number_of_rings=2, fit_linear_terms=True,
/// progress=None): a dict of arrays per input point.
pybind11::dict Curvature(const pybind11::handle& points, const pybind11::handle& faces, int rings,
  bool fitLinearTerms, pybind11::object progress);

} // namespace meshseg_python

#endif
