// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegMeshAlgorithm
 * @brief   Superclass of the MeshSeg filters that compute on a triangle mesh:
 * input checks, input cleaning and the map back to the input.
 *
 * vtkMeshSegMeshAlgorithm is abstract. Its RequestData checks the input
 * mesh on port 0, cleans it, lets the subclass compute on the clean
 * triangle mesh (ExecuteMesh) and gives the results back in the input's own
 * points and cells:
 * - the output is the input (shallow copy) plus the arrays the subclass
 *   added; point arrays are given to every input point (merged duplicates
 *   get the values of the point they were merged into), cell arrays to every
 *   input cell;
 * - a polygon or strip that was triangulated takes, for integer arrays with
 *   one component (labels such as SegmentId), the value covering most of its
 *   area, for other arrays the value of its first triangle;
 * - a removed degenerate face takes the values of the face it repeats, else
 *   of a face at one of its points, else of a face at the point nearest to
 *   it; vertex and line cells (which are not surface) get -1 in integer
 *   arrays and NaN in real ones;
 * - a point no face uses (unreferenced points are common in scans) is in
 *   no segment: its SegmentId is -1, and it counts in no NumberOfSegments;
 * - point ids in the outputs (field array SeedPointIds, point array
 *   vtkOriginalPointIds of a second output) are input point ids.
 * A mesh that needs none of this (triangles only, nothing to merge or
 * remove) is given to the subclass as it is.
 *
 * The cleaning (all on by default except OrientFaces; see the properties):
 * merge points with the same coordinates, remove degenerate faces,
 * triangulate polygons and strips. The computation itself always uses
 * consistently oriented faces; OrientFaces also writes them to the output.
 *
 * Rejected with an error (vtkErrorMacro) and an empty output: NaN or
 * infinite coordinates, cell point ids out of range, no triangle (only
 * vertices or lines, a point cloud), every face degenerate, polygons when
 * TriangulatePolygons is off, and a face using a point twice when
 * RemoveDegenerateFaces is off. An input with no points gives a warning and
 * an empty output. Meshes of several connected components, with boundaries
 * or non-manifold edges and vertices are valid.
 *
 * @sa vtkCleanPolyData vtkTriangleFilter vtkPolyDataNormals
 */
#ifndef vtkMeshSegMeshAlgorithm_h
#define vtkMeshSegMeshAlgorithm_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::shared_ptr

class vtkDataSet;
class vtkPolyData;
struct vtkMeshSegPreparedMesh;

class MESHSEGFILTERS_EXPORT vtkMeshSegMeshAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkMeshSegMeshAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The method choices of the MeshSeg filters, one enumeration per concept,
   * shared by every filter with such a property (as vtkAlgorithm's
   * DesiredOutputPrecision is shared by VTK's filters). Each property also
   * has SetXToY() helpers, e.g. SetGeodesicMethodToHeat(). The meaning of
   * each choice is documented in the core (meshseg::GeodesicMethod,
   * meshseg::AverageGeodesicMode, meshseg::PathMode, meshseg::LengthTerm,
   * meshseg::ConvexityTest).
   */
  enum GeodesicMethods
  {
    EXACT = 0,   ///< exact polyhedral geodesics (window propagation)
    HEAT = 1,    ///< the heat method on the intrinsic Delaunay triangulation
    DIJKSTRA = 2 ///< shortest paths along edges
  };
  enum FeaturePointModes
  {
    ALL = 0,    ///< every vertex a source of the average geodesic distance
    SAMPLED = 1 ///< farthest-point samples weighted by Voronoi areas
  };
  enum PathModes
  {
    SHORTEST_PATH_THEN_COST = 0, ///< the paper: Dijkstra by length, then D along that path
    COST_AS_EDGE_WEIGHT = 1      ///< Dijkstra with D's edge cost as weight
  };
  enum LengthTerms
  {
    PRINTED = 0,           ///< eq. 11 as printed: (1 + |lp - lq|) ||np - nq||
    SCALED_EDGE_LENGTH = 1 ///< the edge length, stretched by the normal change
  };
  enum ConvexityTests
  {
    MEAN_CURVATURE = 0, ///< both vertices of non-negative mean curvature
    SHAPE_INDEX = 1,    ///< both vertices of non-negative shape index
    DIHEDRAL_ANGLE = 2  ///< the normals diverge along the edge
  };

  /// The names of the choices ("Exact", "Sampled", ...), for PrintSelf.
  static const char* GetGeodesicMethodName(int method);
  static const char* GetFeaturePointModeName(int mode);
  static const char* GetPathModeName(int mode);
  static const char* GetLengthTermName(int term);
  static const char* GetConvexityTestName(int test);

  ///@{
  /**
   * Merge points with exactly the same coordinates before computing, so
   * that faces that meet there are neighbours (triangle soups such as STL
   * files repeat each vertex once per face). Default: on.
   */
  vtkSetMacro(MergeDuplicatePoints, bool);
  vtkGetMacro(MergeDuplicatePoints, bool);
  vtkBooleanMacro(MergeDuplicatePoints, bool);
  ///@}

  ///@{
  /**
   * Leave out degenerate faces: faces using a point twice (after merging),
   * faces of zero area (smallest angle below about 1e-12 rad) and faces
   * repeating another face's points. They still get results (see the class
   * description). When off, a face using a point twice is an error and
   * the others are kept. Default: on.
   */
  vtkSetMacro(RemoveDegenerateFaces, bool);
  vtkGetMacro(RemoveDegenerateFaces, bool);
  vtkBooleanMacro(RemoveDegenerateFaces, bool);
  ///@}

  ///@{
  /**
   * Triangulate polygons with more than three points and triangle strips
   * (vtkTriangleFilter) before computing; results are given per input cell.
   * When off, such cells are an error. Default: on.
   */
  vtkSetMacro(TriangulatePolygons, bool);
  vtkGetMacro(TriangulatePolygons, bool);
  vtkBooleanMacro(TriangulatePolygons, bool);
  ///@}

  ///@{
  /**
   * Write the faces consistently oriented (outward on closed parts; the
   * computation always orients them this way) instead of as in the input.
   * Only the order of each polygon's points changes, never the order of the
   * cells. Default: off (the input's cells are passed through untouched).
   */
  vtkSetMacro(OrientFaces, bool);
  vtkGetMacro(OrientFaces, bool);
  vtkBooleanMacro(OrientFaces, bool);
  ///@}

protected:
  vtkMeshSegMeshAlgorithm();
  ~vtkMeshSegMeshAlgorithm() override;

  /**
   * Checks and cleans the input, calls ExecuteMesh, maps its results back
   * (see the class description). Under MPI, first gathers the distributed
   * mesh to rank 0. Subclasses implement ExecuteMesh instead.
   */
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * Computes on `mesh`, a triangle mesh (polygons only, all triangles) that
   * is clean, with the input's point arrays (those of the first of merged
   * points) and cell arrays, and `points`, the input on port 1 (null when
   * absent). `output` (and `secondOutput`, null unless the filter has two
   * output ports) start empty; on success the subclass makes `output` a
   * copy of `mesh` plus its arrays. The core mesh of `mesh` and the map from
   * input point ids to its point ids are in PreparedMesh(). Return 1 on
   * success or abort (then leaving the outputs empty), 0 after an error
   * (vtkErrorMacro).
   */
  virtual int ExecuteMesh(
    vtkPolyData* mesh, vtkDataSet* points, vtkPolyData* output, vtkPolyData* secondOutput) = 0;

  /// What the filter does, for error messages ("Cannot <Action>: ...").
  virtual const char* GetActionDescription() const = 0;

  /// The mesh being computed on (valid during ExecuteMesh).
  const vtkMeshSegPreparedMesh& PreparedMesh() const { return *this->Prepared; }
#ifndef __VTK_WRAP__
  /// The same, to share: each execution prepares a new one, so a shared
  /// one stays as it was.
  std::shared_ptr<const vtkMeshSegPreparedMesh> SharedPreparedMesh() const { return this->Prepared; }
#endif

  bool MergeDuplicatePoints = true;
  bool RemoveDegenerateFaces = true;
  bool TriangulatePolygons = true;
  bool OrientFaces = false;

private:
  vtkMeshSegMeshAlgorithm(const vtkMeshSegMeshAlgorithm&) = delete;
  void operator=(const vtkMeshSegMeshAlgorithm&) = delete;

  std::shared_ptr<vtkMeshSegPreparedMesh> Prepared;
};

#endif
