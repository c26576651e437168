// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegGeodesicDistance
 * @brief   Geodesic distance on a triangle mesh from one or several sources.
 *
 * The output is the input mesh (shallow copy, every array passed through)
 * with the point array `GeodesicDistance` (double): the length of the
 * shortest path on the surface from each vertex to the nearest source.
 * Optionally the point array `NearestSource` (int) gives, per vertex, the
 * index in the source list of that nearest source (a geodesic Voronoi
 * partition).
 *
 * Three methods (property Method):
 * - Exact: exact polyhedral geodesics by window propagation (the improved
 *   Chen-Han algorithm, Xin and Wang 2009; the same distance as the MMP
 *   algorithm of Surazhsky et al. 2005). The default.
 * - Heat: the heat method (Crane, Weischedel, Wardetzky 2013) on an intrinsic
 *   Delaunay triangulation, with a cotangent Laplacian factorised once per
 *   mesh. Approximate (about 1% mean error) and fast for many queries.
 * - Dijkstra: shortest paths along mesh edges (an upper bound of the exact
 *   distance).
 *
 * Sources are point ids (AddSourceId) and, optionally, the vertices nearest
 * to the points of the second input (for instance points picked in ParaView).
 * MaximumDistance > 0 stops the propagation early: vertices farther than it,
 * and vertices in components without a source, get NaN.
 *
 * The input is cleaned and triangulated first (see vtkMeshSegMeshAlgorithm).
 * Errors (non-triangle input, NaN coordinates, source ids out of range, no
 * source) are reported with vtkErrorMacro and give an empty output.
 *
 * @sa vtkDijkstraGraphGeodesicPath vtkMeshSegCurvatures
 */
#ifndef vtkMeshSegGeodesicDistance_h
#define vtkMeshSegGeodesicDistance_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkMeshSegMeshAlgorithm.h"

#include <vector> // for std::vector

class MESHSEGFILTERS_EXPORT vtkMeshSegGeodesicDistance : public vtkMeshSegMeshAlgorithm
{
public:
  static vtkMeshSegGeodesicDistance* New();
  vtkTypeMacro(vtkMeshSegGeodesicDistance, vtkMeshSegMeshAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The geodesic method: EXACT (default), HEAT or DIJKSTRA (the shared
   * enumeration GeodesicMethods of vtkMeshSegMeshAlgorithm).
   */
  vtkSetClampMacro(Method, int, EXACT, DIJKSTRA);
  vtkGetMacro(Method, int);
  void SetMethodToExact() { this->SetMethod(EXACT); }
  void SetMethodToHeat() { this->SetMethod(HEAT); }
  void SetMethodToDijkstra() { this->SetMethod(DIJKSTRA); }
  ///@}

  ///@{
  /**
   * Source point ids. Default: none (then the second input must give some).
   */
  void AddSourceId(vtkIdType id);
  void RemoveAllSourceIds();
  vtkIdType GetNumberOfSourceIds() const { return static_cast<vtkIdType>(this->SourceIds.size()); }
  vtkIdType GetSourceId(vtkIdType i) const { return this->SourceIds.at(static_cast<std::size_t>(i)); }
  ///@}

  /**
   * Optional second input: points whose nearest mesh vertices become sources
   * (in addition to the ids).
   */
  void SetSourcePointsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /**
   * Stop the propagation at this distance (> 0); vertices beyond get NaN.
   * 0 (the default) means no limit.
   */
  vtkSetClampMacro(MaximumDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumDistance, double);
  ///@}

  ///@{
  /**
   * Also output the point array `NearestSource` (index of the nearest source
   * in the source list: the ids first, then the picked points). Default off.
   */
  vtkSetMacro(ComputeNearestSource, bool);
  vtkGetMacro(ComputeNearestSource, bool);
  vtkBooleanMacro(ComputeNearestSource, bool);
  ///@}

  ///@{
  /**
   * Name of the output distance array. Default "GeodesicDistance".
   */
  vtkSetStringMacro(DistanceArrayName);
  vtkGetStringMacro(DistanceArrayName);
  ///@}

protected:
  vtkMeshSegGeodesicDistance();
  ~vtkMeshSegGeodesicDistance() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int ExecuteMesh(vtkPolyData* mesh, vtkDataSet* points, vtkPolyData* output,
    vtkPolyData* secondOutput) override;
  const char* GetActionDescription() const override;

  int Method = EXACT;
  std::vector<vtkIdType> SourceIds;
  double MaximumDistance = 0.0;
  bool ComputeNearestSource = false;
  char* DistanceArrayName = nullptr;

private:
  vtkMeshSegGeodesicDistance(const vtkMeshSegGeodesicDistance&) = delete;
  void operator=(const vtkMeshSegGeodesicDistance&) = delete;
};

#endif
