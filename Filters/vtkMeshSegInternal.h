// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegInternal.h
 * @brief Private helpers shared by the MeshSeg filters (not wrapped): the
 * conversion of vtkPolyData to the VTK-free core's mesh, and the bridge from
 * the core's progress callback to UpdateProgress / abort.
 */
#ifndef vtkMeshSegInternal_h
#define vtkMeshSegInternal_h

#include "meshseg/Geodesic.h"
#include "meshseg/Types.h"

#include "vtkType.h" // for vtkIdType

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataSet;
class vtkIdList;
class vtkInformation;
class vtkPolyData;
namespace meshseg
{
struct FeaturePointResult;
}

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
 * strips are triangulated (vtkTriangleFilter) instead of refused.
 * `triangleCell[i]` is the input cell id that triangle i comes from, so that
 * results can be given back in the input's own cells (see CellLabels).
 */
bool ToCoreMeshTriangulating(vtkPolyData* input, meshseg::Points& V, meshseg::Triangles& F,
  std::vector<vtkIdType>& triangleCell, std::string& error);

/**
 * Per-cell labels of `input` from per-triangle labels: a cell made of several
 * triangles takes the label covering most of its area (ties: the smaller
 * label); vertex and line cells get -1.
 */
void CellLabels(vtkPolyData* input, const meshseg::Points& V, const meshseg::Triangles& F,
  const std::vector<vtkIdType>& triangleCell, const std::vector<meshseg::Index>& faceLabels,
  std::vector<int>& cellLabels);

/**
 * Adds the point and cell arrays `SegmentId` (the cell array is the active
 * scalars and no point array is, so that viewers such as ParaView colour the
 * faces by label by default; cells that are not surface cells get -1),
 * optionally the point array `SegmentCost`,
 * and field data `NumberOfSegments` to `output` (a copy of the input whose
 * cells `triangleCell` maps the triangles to).
 */
void AddSegmentArrays(vtkPolyData* output, const meshseg::Points& V, const meshseg::Triangles& F,
  const std::vector<vtkIdType>& triangleCell, const std::vector<meshseg::Index>& vertexLabels,
  const std::vector<meshseg::Index>& faceLabels, meshseg::Index numberOfSegments,
  const std::vector<double>* cost = nullptr);

/**
 * FillInputPortInformation of the filters with a mesh on port 0 (vtkPolyData)
 * and optional points on port 1 (any vtkDataSet, e.g. picked points).
 */
int FillMeshAndPointsPorts(int port, vtkInformation* info);

/// Outcome of PrepareInput.
enum class InputStatus
{
  Ready, ///< V and F hold the mesh: compute
  Empty, ///< empty input: the output is a pass-through copy, a warning was given
  Error  ///< unusable input: `error` says why, the output is empty
};

/**
 * The common start of the filters' RequestData: empties `output`, passes an
 * empty input through with a warning, converts a triangle mesh (ToCoreMesh).
 */
InputStatus PrepareInput(vtkAlgorithm* self, vtkPolyData* input, vtkPolyData* output,
  meshseg::Points& V, meshseg::Triangles& F, std::string& error);

/**
 * A progress callback for the core that maps [0, 1] to [begin, end] of the
 * algorithm's progress and returns false when the algorithm was asked to
 * abort (GetAbortExecute(), or CheckAbort() from VTK 9.3 on).
 */
meshseg::ProgressCallback MakeProgress(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0);

/// VTK-side method codes (0 Exact, 1 Heat, 2 Dijkstra) to the core's and back.
meshseg::GeodesicMethod ToCoreMethod(int method);
int ToVTKMethod(meshseg::GeodesicMethod method);

/**
 * Ids of the input points nearest to each point of `points` (duplicates
 * removed, order of first appearance kept). Empty when `points` is empty.
 */
void NearestVertices(vtkPolyData* mesh, vtkDataSet* points, std::vector<meshseg::Index>& ids);

/// Adds AverageGeodesicDistance, NormalizedAverageGeodesicDistance and
/// FeaturePoint to the point data of `output`.
void AddFeaturePointArrays(vtkPolyData* output, const meshseg::FeaturePointResult& result);
}

#endif
