// SPDX-License-Identifier: BSD-3-Clause
#include "Geometry.h"

#include "MeshInput.h"
#include "Options.h"
#include "Progress.h"

#include "meshseg/Curvature.h"
#include "meshseg/Geodesic.h"
#include "meshseg/Topology.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace py = pybind11;

namespace meshseg_python
{
namespace
{

void CheckProgress(const py::object& progress)
{
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
  {
    throw py::type_error("progress must be a callable taking the fraction done, or None");
  }
}

/// Per input point, the rows of a #clean-vertices by 3 matrix.
py::array_t<double> RowsPerInputPoint(const PreparedMesh& mesh, const meshseg::Points& rows)
{
  py::array_t<double> out({ static_cast<py::ssize_t>(mesh.InputPoints), py::ssize_t{ 3 } });
  auto o = out.mutable_unchecked<2>();
  for (meshseg::Index p = 0; p < mesh.InputPoints; ++p)
  {
    const meshseg::Index v = mesh.Clean.PointToClean[static_cast<std::size_t>(p)];
    for (int j = 0; j < 3; ++j)
    {
      o(p, j) = rows(v, j);
    }
  }
  return out;
}

} // namespace

py::array_t<double> Geodesic(const py::handle& points, const py::handle& faces, const py::handle& sources,
  const py::handle& method, double maxDistance, int threads, py::object progress)
{
  CheckProgress(progress);
  const meshseg::GeodesicMethod kind = ParseGeodesicMethod(method);
  if (!(maxDistance >= 0.0))
  {
    throw py::value_error("max_distance must be >= 0 (0: no limit), got " + std::to_string(maxDistance));
  }
  if (threads < 0 || threads > 64)
  {
    throw py::value_error("number_of_threads must be in [0, 64], got " + std::to_string(threads));
  }
  const PreparedMesh mesh = PrepareMesh(points, faces, meshseg::CleanOptions{});
  std::vector<meshseg::Index> ids;
  for (meshseg::Index id : ToVertexIds(sources, mesh.InputPoints, "sources"))
  {
    ids.push_back(mesh.Clean.PointToClean[static_cast<std::size_t>(id)]);
  }
  if (ids.empty())
  {
    throw py::value_error("sources must hold at least one vertex id");
  }
  std::vector<double> distance;
  PythonProgress reporter(std::move(progress));
  try
  {
    py::gil_scoped_release release;
    const meshseg::ProgressCallback report = reporter.Callback();
    // The solver's set-up (for the heat method, its factorisations) is the
    // first half of the progress range, the query the second.
    meshseg::GeodesicSolver solver(
      mesh.Clean.V, mesh.Clean.F, kind, threads, meshseg::SubRange(report, 0.0, 0.5));
    solver.Compute(ids, distance, nullptr,
      maxDistance > 0.0 ? maxDistance : std::numeric_limits<double>::infinity(),
      meshseg::SubRange(report, 0.5, 1.0));
  }
  catch (const meshseg::Aborted&)
  {
    reporter.Rethrow();
  }
  return PerInputPoint(mesh, distance);
}

py::dict Curvature(
  const py::handle& points, const py::handle& faces, int rings, bool fitLinearTerms, py::object progress)
{
  CheckProgress(progress);
  if (rings < 1 || rings > 8)
  {
    throw py::value_error("number_of_rings must be in [1, 8], got " + std::to_string(rings));
  }
  const PreparedMesh mesh = PrepareMesh(points, faces, meshseg::CleanOptions{});
  meshseg::CurvatureOptions options;
  options.NumberOfRings = rings;
  options.FitLinearTerms = fitLinearTerms;
  meshseg::CurvatureResult c;
  PythonProgress reporter(std::move(progress));
  try
  {
    py::gil_scoped_release release;
    const meshseg::ProgressCallback report = reporter.Callback();
    const meshseg::TriMeshTopology topology(mesh.Clean.V, mesh.Clean.F, meshseg::SubRange(report, 0.0, 0.2));
    c = meshseg::ComputeCurvatures(topology, mesh.Clean.V, options, meshseg::SubRange(report, 0.2, 1.0));
  }
  catch (const meshseg::Aborted&)
  {
    reporter.Rethrow();
  }
  py::dict out;
  out["min_curvature"] = PerInputPoint(mesh, c.MinCurvature);
  out["max_curvature"] = PerInputPoint(mesh, c.MaxCurvature);
  out["mean"] = PerInputPoint(mesh, c.Mean);
  out["gauss"] = PerInputPoint(mesh, c.Gauss);
  out["absolute"] = PerInputPoint(mesh, c.Absolute);
  out["shape_index"] = PerInputPoint(mesh, c.ShapeIndex);
  out["min_direction"] = RowsPerInputPoint(mesh, c.MinDirection);
  out["max_direction"] = RowsPerInputPoint(mesh, c.MaxDirection);
  return out;
}

} // namespace meshseg_python
