// SPDX-License-Identifier: BSD-3-Clause
#include "MeshInput.h"

#include <pybind11/pybind11.h>

#include <cstdint>
#include <limits>
#include <string>

namespace py = pybind11;

namespace meshseg_python
{
namespace
{

constexpr py::ssize_t kMaxCount = std::numeric_limits<meshseg::Index>::max();

std::string ShapeOf(const py::array& a)
{
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d)
  {
    s += (d ? ", " : "") + std::to_string(a.shape(d));
  }
  return s + (a.ndim() == 1 ? ",)" : ")");
}

py::array AsArray(const py::handle& obj, const char* what)
{
  py::array a = py::array::ensure(obj);
  if (!a)
  {
    throw py::value_error(std::string(what) + " must be an array of numbers");
  }
  return a;
}

template <class T, class Matrix>
void CopyRows(const py::array& a, Matrix& m)
{
  const auto r = a.unchecked<T, 2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i)
  {
    for (py::ssize_t j = 0; j < 3; ++j)
    {
      m(i, j) = static_cast<typename Matrix::Scalar>(r(i, j));
    }
  }
}

} // namespace

meshseg::Points ToPoints(const py::handle& points)
{
  py::array a = AsArray(points, "points");
  if (a.ndim() != 2 || a.shape(1) != 3)
  {
    throw py::value_error("points must be an (n, 3) array, got shape " + ShapeOf(a));
  }
  if (a.shape(0) == 0)
  {
    throw py::value_error("the mesh has no points");
  }
  if (a.shape(0) > kMaxCount)
  {
    throw py::value_error("the mesh has more than 2^31 - 1 points");
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
  {
    throw py::value_error("points must be real numbers, got dtype " + py::str(a.dtype()).cast<std::string>());
  }
  meshseg::Points V(a.shape(0), 3);
  if (py::isinstance<py::array_t<double>>(a))
  {
    CopyRows<double>(a, V);
  }
  else if (py::isinstance<py::array_t<float>>(a))
  {
    CopyRows<float>(a, V);
  }
  else
  {
    CopyRows<double>(py::array_t<double>::ensure(a), V);
  }
  return V;
}

meshseg::Triangles ToTriangles(const py::handle& faces, meshseg::Index numberOfPoints)
{
  py::array a = AsArray(faces, "faces");
  if (a.ndim() != 2 || a.shape(1) != 3)
  {
    throw py::value_error("faces must be an (m, 3) array of vertex ids (triangles), got shape " + ShapeOf(a) +
      "; pyvista's flat array of a triangle mesh is faces.reshape(-1, 4)[:, 1:]");
  }
  if (a.shape(0) == 0)
  {
    throw py::value_error("the mesh has no faces");
  }
  if (a.shape(0) > kMaxCount)
  {
    throw py::value_error("the mesh has more than 2^31 - 1 faces");
  }
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
  {
    throw py::value_error("faces must be integer vertex ids, got dtype " + py::str(a.dtype()).cast<std::string>());
  }
  // Read as 64-bit first, so that an id beyond the core's 32-bit range is
  // reported rather than wrapped.
  Eigen::Matrix<std::int64_t, Eigen::Dynamic, 3, Eigen::RowMajor> ids(a.shape(0), 3);
  if (py::isinstance<py::array_t<std::int64_t>>(a))
  {
    CopyRows<std::int64_t>(a, ids);
  }
  else if (py::isinstance<py::array_t<std::int32_t>>(a))
  {
    CopyRows<std::int32_t>(a, ids);
  }
  else if (kind == 'u' && a.itemsize() == 8)
  {
    // uint64 beyond int64's range would wrap negative: caught as out of range.
    CopyRows<std::uint64_t>(a, ids);
  }
  else
  {
    CopyRows<std::int64_t>(py::array_t<std::int64_t>::ensure(a), ids);
  }
  meshseg::Triangles F(ids.rows(), 3);
  for (Eigen::Index f = 0; f < ids.rows(); ++f)
  {
    for (int j = 0; j < 3; ++j)
    {
      const std::int64_t v = ids(f, j);
      if (v < 0 || v >= numberOfPoints)
      {
        throw py::value_error("face " + std::to_string(f) + " uses vertex id " + std::to_string(v) +
          ", outside [0, " + std::to_string(numberOfPoints) + ")");
      }
      F(f, j) = static_cast<meshseg::Index>(v);
    }
  }
  return F;
}

std::vector<meshseg::Index> ToVertexIds(const py::handle& ids, meshseg::Index numberOfPoints, const char* what)
{
  py::array a = AsArray(ids, what);
  const char kind = a.dtype().kind();
  if (a.ndim() > 1 || (a.size() > 0 && kind != 'i' && kind != 'u'))
  {
    throw py::value_error(std::string(what) + " must be a sequence of integer vertex ids");
  }
  const auto values = py::array_t<std::int64_t>::ensure(a.ndim() == 0 ? a.attr("reshape")(1) : a);
  std::vector<meshseg::Index> out;
  const auto r = values.unchecked<1>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i)
  {
    if (r(i) < 0 || r(i) >= numberOfPoints)
    {
      throw py::value_error(std::string(what) + ": vertex id " + std::to_string(r(i)) + " is outside [0, " +
        std::to_string(numberOfPoints) + ")");
    }
    out.push_back(static_cast<meshseg::Index>(r(i)));
  }
  return out;
}

PreparedMesh PrepareMesh(const py::handle& points, const py::handle& faces, const meshseg::CleanOptions& options)
{
  meshseg::Points V = ToPoints(points);
  meshseg::Triangles F = ToTriangles(faces, static_cast<meshseg::Index>(V.rows()));
  PreparedMesh mesh;
  mesh.InputPoints = static_cast<meshseg::Index>(V.rows());
  mesh.InputFaces = static_cast<meshseg::Index>(F.rows());
  {
    py::gil_scoped_release release;
    mesh.Clean = meshseg::CleanMesh(V, F, options);
  }
  if (mesh.Clean.F.rows() == 0)
  {
    throw py::value_error("all " + std::to_string(F.rows()) + " faces of the mesh are degenerate (" +
      mesh.Clean.Summary() + ")");
  }
  return mesh;
}

py::array_t<std::int64_t> PerInputFace(const PreparedMesh& mesh, const std::vector<meshseg::Index>& perFace)
{
  py::array_t<std::int64_t> out(mesh.InputFaces);
  auto o = out.mutable_unchecked<1>();
  for (meshseg::Index f = 0; f < mesh.InputFaces; ++f)
  {
    const meshseg::Index clean = mesh.Clean.FaceToClean[static_cast<std::size_t>(f)];
    o(f) = clean < 0 ? -1 : perFace[static_cast<std::size_t>(clean)];
  }
  return out;
}

py::array_t<std::int64_t> ToInputPointIds(const PreparedMesh& mesh, const std::vector<meshseg::Index>& ids)
{
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(ids.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    o(static_cast<py::ssize_t>(i)) = mesh.Clean.CleanToPoint[static_cast<std::size_t>(ids[i])];
  }
  return out;
}

} // namespace meshseg_python
