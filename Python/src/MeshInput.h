// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MeshInput.h
 * @brief numpy arrays to the core's mesh, checked, and the mesh cleaned as
 *        the VTK filters clean theirs (vtkMeshSegMeshAlgorithm), with the
 *        maps that give results back in the input's points and faces.
 */
#ifndef meshseg_python_MeshInput_h
#define meshseg_python_MeshInput_h

#include "meshseg/Clean.h"
#include "meshseg/Types.h"

#include <pybind11/numpy.h>

#include <vector>

namespace meshseg_python
{

/// The mesh a function computes on: the input cleaned, and the sizes of the
/// input itself (the results are given per input point and face).
struct PreparedMesh
{
  meshseg::CleanMeshResult Clean;
  meshseg::Index InputPoints = 0;
  meshseg::Index InputFaces = 0;
};

/**
 * The (n, 3) points: float32 and float64 arrays are read in place (any
 * strides), other real or integer arrays converted. Throws
 * pybind11::value_error for another shape, no points, or values that are
 * not numbers.
 */
meshseg::Points ToPoints(const pybind11::handle& points);

/**
 * The (m, 3) faces: int32 and int64 arrays are read in place, other integer
 * arrays converted. Throws pybind11::value_error for another shape, no
 * faces, non-integer values or a vertex id outside [0, numberOfPoints).
 */
meshseg::Triangles ToTriangles(const pybind11::handle& faces, meshseg::Index numberOfPoints);

/// Vertex ids (a sequence or 1-d array of integers in [0, numberOfPoints)).
std::vector<meshseg::Index> ToVertexIds(
  const pybind11::handle& ids, meshseg::Index numberOfPoints, const char* what);

/**
 * Converts and cleans the mesh (CleanMesh). To be called with the GIL held:
 * the conversion reads the arrays; the cleaning itself runs without it.
 * Throws pybind11::value_error on bad input, and when every face is
 * degenerate.
 */
PreparedMesh PrepareMesh(
  const pybind11::handle& points, const pybind11::handle& faces, const meshseg::CleanOptions& options);

/// Per input point, the value of its clean vertex (merged duplicates share it).
template <class T>
pybind11::array_t<T> PerInputPoint(const PreparedMesh& mesh, const std::vector<T>& perVertex)
{
  pybind11::array_t<T> out(mesh.InputPoints);
  auto o = out.template mutable_unchecked<1>();
  for (meshseg::Index p = 0; p < mesh.InputPoints; ++p)
  {
    o(p) = perVertex[static_cast<std::size_t>(mesh.Clean.PointToClean[static_cast<std::size_t>(p)])];
  }
  return out;
}

/// Per input face, the label of its clean face (a removed face takes the
/// one CleanMeshResult::FaceToClean names), as int64.
pybind11::array_t<std::int64_t> PerInputFace(const PreparedMesh& mesh, const std::vector<meshseg::Index>& perFace);

/// Clean vertex ids as input point ids (int64).
pybind11::array_t<std::int64_t> ToInputPointIds(const PreparedMesh& mesh, const std::vector<meshseg::Index>& ids);

} // namespace meshseg_python

#endif
