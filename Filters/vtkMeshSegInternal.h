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

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkType.h"         // for vtkIdType

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataSet;
class vtkIdList;
class vtkInformation;
class vtkInformationVector;
class vtkPolyData;
namespace meshseg
{
struct FeaturePointResult;
}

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

/**
 * @name Distributed (MPI) execution
 * The filters' results depend on the whole mesh (geodesics, curvature fits
 * across piece boundaries, feature points, seeds, segments), so a mesh
 * spread over the processes of a parallel run (pvbatch or pvserver under
 * mpiexec) is gathered to rank 0 and computed there once; each rank gets
 * back its own piece with the arrays the filter added.
 */
///@{
/**
 * Call at the start of RequestData, on every rank. When the pipeline asks
 * `self` for piece p of n, n > 1 being the number of processes of the global
 * controller (vtkMultiProcessController::GetGlobalController()) and p this
 * process' rank: gathers the input pieces of port 0, and the points of
 * port 1 when it is connected, to rank 0 (MergePieces); runs `self`'s
 * RequestData there on the gathered mesh as a single piece; sends each rank
 * the arrays the filter added for its own points and cells (PieceArrays) and
 * makes each rank's output its input piece plus these arrays
 * (AddPieceArrays). Field data (for instance NumberOfSegments) reaches every
 * rank; further output ports (the seed points) are filled on rank 0 only.
 * Point ids given to the filter (source or seed ids) and those in its
 * outputs refer to the gathered mesh, whose point order is that of the
 * global point ids when the pieces have them.
 * @return false, having done nothing, when the run is not distributed (one
 * process, or one piece asked for): the caller computes as usual. true
 * otherwise, with `status` what RequestData must return (the same on every
 * rank).
 */
bool RunOnGatheredMesh(vtkAlgorithm* self, vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, int& status);

/// Where the points and cells of one input piece are in the gathered mesh
/// (-1: nowhere, for a ghost cell whose owner is missing).
struct PieceMap
{
  std::vector<vtkIdType> Points;
  std::vector<vtkIdType> Cells;
};

/**
 * Merges the pieces of a distributed mesh (null or empty pieces allowed)
 * into one vtkPolyData, as rank 0 does in RunOnGatheredMesh. Points are
 * merged by global id when every non-empty piece has global point ids (the
 * GlobalIds attribute, else an array named GlobalPointIds, as made by
 * vtkGenerateGlobalIds), and then ordered by that id; otherwise points with
 * exactly the same coordinates are merged, in order of first appearance.
 * Cells with the vtkGhostType flag DUPLICATECELL are left out (they map to
 * their owner); with global cell ids (GlobalIds attribute or GlobalCellIds)
 * a cell is kept once and cells are ordered by id within verts, lines,
 * polygons and strips. So when the ids number the points and cells of the
 * undistributed mesh, the result is that mesh. The result has the points,
 * the cells and the point arrays common to all non-empty pieces (not the
 * cell or field data). `maps[r]` tells where piece r went.
 */
vtkSmartPointer<vtkPolyData> MergePieces(
  const std::vector<vtkPolyData*>& pieces, std::vector<PieceMap>& maps);

/**
 * Collects into the field data of `carrier` the arrays of `result` (the
 * filter's output on the gathered mesh `merged`) that are not the arrays of
 * `merged` itself, restricted to one piece through `map`: point arrays
 * prefixed "P", cell arrays "C", field arrays "F" (whole), and in the
 * string array "A" the names of the active point and cell scalars. Values
 * for cells mapped to -1 are -1 (NaN for floating-point arrays).
 */
void PieceArrays(
  vtkPolyData* merged, vtkPolyData* result, const PieceMap& map, vtkPolyData* carrier);

/// `output` becomes `piece` (shallow copy) plus the arrays of `carrier`
/// (which are renamed and moved, not copied).
void AddPieceArrays(vtkPolyData* carrier, vtkPolyData* piece, vtkPolyData* output);
///@}
}

#endif
