// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegInputMapping.h
 * @brief Private to the MeshSeg filters (not wrapped): between a filter's
 * input and the clean triangle mesh it computes on (vtkMeshSegMeshAlgorithm):
 * the clean mesh with the input's arrays, and the results given back in the
 * input's own points and cells (the rules are those of the class description
 * of vtkMeshSegMeshAlgorithm).
 */
#ifndef vtkMeshSegInputMapping_h
#define vtkMeshSegInputMapping_h

#include "vtkMeshSegCoreMesh.h"

#include "meshseg/Clean.h"

#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string>
#include <vector>

class vtkPolyData;

namespace vtkMeshSegInternal
{
/**
 * The clean mesh as a vtkPolyData: the points and triangles of `clean`, with
 * the point arrays of the first of merged input points and the cell arrays
 * of each triangle's input cell (`triangleCell`, before cleaning), and the
 * input's field data.
 */
vtkSmartPointer<vtkPolyData> CleanMeshData(vtkPolyData* input,
  const meshseg::CleanMeshResult& clean, const std::vector<vtkIdType>& triangleCell);

/**
 * `output` becomes `input` (shallow copy) plus the arrays that `result` (the
 * filter's output on `mesh`, from CleanMeshData) added: point arrays for
 * every input point, cell arrays for every input cell (a triangulated cell's
 * label by area majority, a removed face the values of the face cleaning
 * gave it), field arrays (SeedPointIds as input point ids).
 * @param V, F          the triangles before cleaning (`triangleCell` maps them
 *                      to the input's cells).
 */
void MapToInput(vtkPolyData* input, vtkPolyData* mesh, vtkPolyData* result,
  const meshseg::CleanMeshResult& clean, const vtkMeshSegPreparedMesh& prepared,
  const meshseg::Points& V, const meshseg::Triangles& F,
  const std::vector<vtkIdType>& triangleCell, vtkPolyData* output);

/// `output` becomes `result` with its vtkOriginalPointIds as input point ids.
void MapSecondOutputToInput(
  vtkPolyData* result, const vtkMeshSegPreparedMesh& prepared, vtkPolyData* output);

/**
 * OrientFaces: reverses the polygons of `output` (a copy of `input`) whose
 * triangles the computation's consistent orientation flipped (a triangulated
 * cell follows its first triangle).
 * @param clean  the cleaning's result, or null when the mesh was used as it is.
 * @return false, with `error`, when the orientation fails.
 */
bool OrientInputFaces(vtkPolyData* input, const vtkMeshSegPreparedMesh& prepared,
  const meshseg::CleanMeshResult* clean, const std::vector<vtkIdType>& triangleCell,
  vtkPolyData* output, std::string& error);
}

#endif
