// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegDistributedMesh
 * @brief   Private to the MeshSeg filters (not wrapped): runs a filter on a
 * mesh distributed over the processes of a parallel run (MPI).
 *
 * The filters' results depend on the whole mesh (geodesics, curvature fits
 * across piece boundaries, feature points, seeds, segments), so a mesh
 * spread over the processes of a parallel run (pvbatch or pvserver under
 * mpiexec) is gathered to rank 0 and computed there once; each rank gets
 * back its own piece with the arrays the filter added.
 *
 * Execute is the whole of it; MergePieces, PieceArrays and AddPieceArrays
 * are its steps, public so that they can be tested without MPI
 * (vtkMeshSegDistributedMeshMerge.cxx holds MergePieces).
 */
#ifndef vtkMeshSegDistributedMesh_h
#define vtkMeshSegDistributedMesh_h

#include "vtkSmartPointer.h" // for vtkSmartPointer
#include "vtkType.h"         // for vtkIdType

#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDataSetAttributes;
class vtkInformation;
class vtkInformationVector;
class vtkPolyData;

class vtkMeshSegDistributedMesh
{
public:
  /**
   * Call at the start of RequestData, on every rank. When the pipeline asks
   * `self` for piece p of n, n > 1 being the number of processes of the
   * global controller (vtkMultiProcessController::GetGlobalController()) and
   * p this process' rank: gathers the input pieces of port 0, and the points
   * of port 1 when it is connected, to rank 0 (MergePieces); runs `self`'s
   * RequestData there on the gathered mesh as a single piece; sends each rank
   * the arrays the filter added for its own points and cells (PieceArrays)
   * and makes each rank's output its input piece plus these arrays
   * (AddPieceArrays). Field data (for instance NumberOfSegments) reaches
   * every rank; further output ports (the seed points) are filled on rank 0
   * only. Point ids given to the filter (source or seed ids) and those in its
   * outputs refer to the gathered mesh, whose point order is that of the
   * global point ids when the pieces have them.
   * @return false, having done nothing, when the run is not distributed (one
   * process, or one piece asked for): the caller computes as usual. true
   * otherwise, with `status` what RequestData must return (the same on every
   * rank).
   */
  static bool Execute(vtkAlgorithm* self, vtkInformation* request,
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
   * into one vtkPolyData, as rank 0 does in Execute. Points are merged by
   * global id when every non-empty piece has global point ids (the GlobalIds
   * attribute, else an array named GlobalPointIds, as made by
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
  static vtkSmartPointer<vtkPolyData> MergePieces(
    const std::vector<vtkPolyData*>& pieces, std::vector<PieceMap>& maps);

  /**
   * Collects into the field data of `carrier` the arrays of `result` (the
   * filter's output on the gathered mesh `merged`) that are not the arrays
   * of `merged` itself, restricted to one piece through `map`: point arrays
   * prefixed "P", cell arrays "C", field arrays "F" (whole), and in the
   * string array "A" the names of the active point and cell scalars. Values
   * for cells mapped to -1 are -1 (NaN for floating-point arrays).
   */
  static void PieceArrays(
    vtkPolyData* merged, vtkPolyData* result, const PieceMap& map, vtkPolyData* carrier);

  /// `output` becomes `piece` (shallow copy) plus the arrays of `carrier`
  /// (which are renamed and moved, not copied).
  static void AddPieceArrays(vtkPolyData* carrier, vtkPolyData* piece, vtkPolyData* output);

  /// The global ids of `data`: its GlobalIds attribute, else the array
  /// `name`; null when neither is there (or has several components).
  static vtkDataArray* GlobalIds(vtkDataSetAttributes* data, const char* name);
};

#endif
