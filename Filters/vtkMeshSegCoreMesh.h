// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegCoreMesh.h
 * @brief Private to the MeshSeg filters (not wrapped): the conversion of a
 * vtkPolyData surface to the VTK-free core's triangle mesh, and the mesh a
 * vtkMeshSegMeshAlgorithm computes on, with its map to the input's points.
 */
#ifndef vtkMeshSegCoreMesh_h
#define vtkMeshSegCoreMesh_h

#include "meshseg/Types.h"

#include "vtkType.h" // for vtkIdType

#include <string>
#include <vector>

class vtkDataSet;
class vtkPolyData;

/**
 * The mesh a vtkMeshSegMeshAlgorithm computes on (the clean triangle mesh
 * given to ExecuteMesh) and the maps between its points and the input's.
 */
struct vtkMeshSegPreparedMesh
{
  meshseg::Points V;    ///< the mesh's points
  meshseg::Triangles F; ///< the mesh's triangles (cell i of the mesh)
  vtkIdType NumberOfInputPoints = 0;
  std::vector<meshseg::Index> PointToMesh; ///< input point -> mesh point; empty: identity
  std::vector<meshseg::Index> MeshToPoint; ///< mesh point -> input point; empty: identity

  /// The mesh point of input point `id`, or -1 when `id` is out of range.
  vtkIdType ToMeshPoint(vtkIdType id) const
  {
    if (id < 0 || id >= this->NumberOfInputPoints)
    {
      return -1;
    }
    return this->PointToMesh.empty() ? id : this->PointToMesh[static_cast<std::size_t>(id)];
  }
  /// The input point that mesh point `id` is (the first of merged ones).
  vtkIdType ToInputPoint(vtkIdType id) const
  {
    return this->MeshToPoint.empty() ? id : this->MeshToPoint[static_cast<std::size_t>(id)];
  }
};

namespace vtkMeshSegInternal
{
/**
 * Copies the points and the triangles of `input` into the core's arrays.
 * Vertex and line cells are ignored (they do not belong to the surface);
 * polygons other than triangles and triangle strips are refused with a
 * message telling the user to triangulate. `faceCells[i]` is the cell id of
 * triangle i in `input` (cells are numbered verts, lines, polys, strips).
 * @return false, with `error` set, when the input cannot be used.
 */
bool ToCoreMesh(vtkPolyData* input, meshseg::Points& V, meshseg::Triangles& F,
  std::string& error, std::vector<vtkIdType>* faceCells = nullptr);

/// True when every polygon of `input` is a triangle and it has no strips.
bool IsTriangleMesh(vtkPolyData* input);

/**
 * Like ToCoreMesh, but polygons with more than three vertices and triangle
 * strips are triangulated (vtkTriangleFilter, and triangle fans for the
 * polygons it drops) instead of refused. `triangleCell[i]` is the input cell
 * id that triangle i comes from, so that results can be given back in the
 * input's own cells.
 */
bool ToCoreMeshTriangulating(vtkPolyData* input, meshseg::Points& V, meshseg::Triangles& F,
  std::vector<vtkIdType>& triangleCell, std::string& error);

/**
 * Ids of the points of `mesh` nearest to each point of `points` (duplicates
 * removed, order of first appearance kept). Empty when `points` is empty.
 */
void NearestVertices(vtkPolyData* mesh, vtkDataSet* points, std::vector<meshseg::Index>& ids);

/**
 * Points given by the user (sources, seeds) as points of the mesh being
 * computed on: the mesh points of the input point ids `ids`, in their order,
 * then the points of `mesh` nearest to those of `points` (NearestVertices).
 * @return false, with `error` naming the first id out of range, when an id
 * is not an input point.
 */
bool GivenMeshPoints(const vtkMeshSegPreparedMesh& prepared, const std::vector<vtkIdType>& ids,
  vtkPolyData* mesh, vtkDataSet* points, std::vector<meshseg::Index>& out, std::string& error);
}

#endif
