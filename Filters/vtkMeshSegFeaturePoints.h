// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegFeaturePoints
 * @brief   Average geodesic distance and feature-point candidates (Jiao et al. 2015, section 3.1).
 *
 * For every vertex p, the average geodesic distance
 * A(p) = (1/area) * integral of geod(p, q) dq over its connected component
 * (paper eq. 1, as an area-weighted sum over vertices), and the candidate
 * feature points T: the vertices whose A exceeds A of every one-ring
 * neighbour (eq. 2). Feature points sit at the tips of protrusions.
 *
 * Modes:
 * - SAMPLED (default): the integral is taken over a set of source vertices
 *   chosen by farthest-point sampling along the edges (NumberOfSamples),
 *   each weighted by the area of its geodesic Voronoi cell.
 * - ALL: every vertex is a source, as in the paper (O(n^2): small meshes).
 * GeodesicMethod selects the distance (EXACT, HEAT, DIJKSTRA; see
 * vtkMeshSegGeodesicDistance). Each property's meaning and default is
 * stated once, at the field of meshseg::FeaturePointOptions it sets
 * (Filters/Core/meshseg/FeaturePoints.h).
 *
 * Output: the input (shallow copy, every array passed through) with the point
 * arrays `AverageGeodesicDistance` (double), `NormalizedAverageGeodesicDistance`
 * (double, scaled to [0, 1] per connected component) and `FeaturePoint`
 * (unsigned char, 1 for candidates). The input is cleaned and triangulated
 * first (see vtkMeshSegMeshAlgorithm).
 *
 * @sa vtkMeshSegSeedSelection vtkMeshSegGeodesicDistance
 */
#ifndef vtkMeshSegFeaturePoints_h
#define vtkMeshSegFeaturePoints_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkMeshSegMeshAlgorithm.h"
#include "vtkMeshSegPropertyMacros.h" // for the properties

class MESHSEGFILTERS_EXPORT vtkMeshSegFeaturePoints : public vtkMeshSegMeshAlgorithm
{
public:
  static vtkMeshSegFeaturePoints* New();
  vtkTypeMacro(vtkMeshSegFeaturePoints, vtkMeshSegMeshAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * ALL or SAMPLED sources for the average geodesic distance (shared
   * enumeration FeaturePointModes). Default SAMPLED. Meaning:
   * meshseg::FeaturePointOptions::Mode. (The filters that find feature
   * points on the way to seeds call it FeaturePointMode.)
   */
  vtkMeshSegFeaturePointModeProperty(Mode);
  ///@}

  ///@{
  /**
   * Number of farthest-point samples in SAMPLED mode, 1 to 100000 (capped at
   * the number of vertices). Default 64. Meaning:
   * meshseg::FeaturePointOptions::NumberOfSamples.
   */
  vtkMeshSegNumberOfSamplesProperty();
  ///@}

  ///@{
  /**
   * Geodesic method: EXACT, HEAT or DIJKSTRA (shared enumeration
   * GeodesicMethods). Default HEAT. Meaning:
   * meshseg::FeaturePointOptions::Method.
   */
  vtkMeshSegGeodesicMethodProperty();
  ///@}

  ///@{
  /**
   * Threads of the geodesic solver, 0 to 64: 0 automatic (two on a machine
   * with two cores or more), 1 none. HEAT factorises its systems and solves
   * blocks of sample fields concurrently. The result does not depend on it.
   * Default 0. Meaning: meshseg::FeaturePointOptions::NumberOfThreads.
   */
  vtkMeshSegNumberOfThreadsProperty();
  ///@}

  ///@{
  /**
   * Large meshes: a mesh of more than twice ProxyFaces faces has the average
   * geodesic distance computed on a coarse copy of about ProxyFaces faces and
   * carried back to every point (Filters/Core/meshseg/CoarseProxy.h); 0
   * always computes it at full resolution. 0 or at least 8. Default 50000.
   * Meaning: meshseg::FeaturePointOptions::ProxyFaces.
   */
  vtkMeshSegProxyFacesProperty();
  ///@}

protected:
  vtkMeshSegFeaturePoints();
  ~vtkMeshSegFeaturePoints() override = default;

  int ExecuteMesh(vtkPolyData* mesh, vtkDataSet* points, vtkPolyData* output,
    vtkPolyData* secondOutput) override;
  const char* GetActionDescription() const override;

  // Zero until the constructor sets the core's defaults (the setters it
  // calls compare with the current value).
  int Mode = 0;
  int NumberOfSamples = 0;
  int GeodesicMethod = 0;
  int NumberOfThreads = 0;
  int ProxyFaces = 0;

private:
  vtkMeshSegFeaturePoints(const vtkMeshSegFeaturePoints&) = delete;
  void operator=(const vtkMeshSegFeaturePoints&) = delete;
};

#endif
