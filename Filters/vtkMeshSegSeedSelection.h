// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegSeedSelection
 * @brief   Seed points of the point-guided segmentation (Jiao et al. 2015, section 3).
 *
 * Picks the seeds that guide the segmentation, one per prominent part:
 * - the centre v_c = argmin of the average geodesic distance A (eq. 3);
 * - the basic point: the feature point farthest (Euclidean) from v_c (eq. 4);
 * - lucky points, one per iteration: the feature points within Radius of the
 *   newest seed are dropped (eq. 6), then the remaining one that maximises
 *   the Hausdorff diversity to the seed set is added (eqs. 5, 7-9), until
 *   MaximumNumberOfSeeds or no candidate is left;
 * - the centre itself when it lies in a part of its own (CentreRule; see
 *   meshseg::SelectSeeds for the test used);
 * - beyond the paper, NumberOfSampleSeeds farthest-point samples over the
 *   whole surface (role "sample"; meshseg::AddSampleSeeds), from which the
 *   segmentation's merge hierarchy starts.
 * Each connected component gets its own centre and seeds. Each property's
 * meaning and default is stated once, at the field of meshseg::SeedOptions
 * (or FeaturePointOptions) it sets (Filters/Core/meshseg/Seeds.h).
 *
 * The input should carry `AverageGeodesicDistance` and `FeaturePoint` (from
 * vtkMeshSegFeaturePoints); when either is absent they are computed with this
 * filter's FeaturePointMode, NumberOfSamples and GeodesicMethod.
 *
 * User seeds: point ids (AddSeedId) and/or the vertices nearest to the points
 * of the optional second input (for instance points picked in ParaView). When
 * any is given, the automatic selection is skipped and these are the seeds
 * (role "user"), in the order given (ids first).
 *
 * Output port 0: the input (shallow copy, every array passed through) with
 * the point array `SeedId` (int: -1 for non-seeds, 0..k-1 in selection
 * order) and the field data `SeedPointIds` (vtkIdType) and `SeedRoles`
 * (strings "centre", "basic", "lucky", "user", "sample"), in seed order.
 * Output port 1: the seeds as vertices, with point arrays `SeedId`,
 * `SeedRole` (int: 0 centre, 1 basic, 2 lucky, 3 user, 4 sample) and
 * `vtkOriginalPointIds`, for glyphs.
 *
 * @sa vtkMeshSegFeaturePoints vtkMeshSegSegmentation
 */
#ifndef vtkMeshSegSeedSelection_h
#define vtkMeshSegSeedSelection_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkMeshSegMeshAlgorithm.h"
#include "vtkMeshSegPropertyMacros.h" // for the properties

#include <vector> // for std::vector

class MESHSEGFILTERS_EXPORT vtkMeshSegSeedSelection : public vtkMeshSegMeshAlgorithm
{
public:
  static vtkMeshSegSeedSelection* New();
  vtkTypeMacro(vtkMeshSegSeedSelection, vtkMeshSegMeshAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Upper limit of the number of automatic seeds (all components together),
   * 1 to 1000. Default 10. Meaning: meshseg::SeedOptions::MaximumNumberOfSeeds.
   */
  vtkMeshSegMaximumNumberOfSeedsProperty();
  ///@}

  ///@{
  /**
   * The filter radius R of eq. 6 as an absolute length; 0: use RadiusFactor.
   * Default 0. Meaning: meshseg::SeedOptions::Radius.
   */
  vtkMeshSegRadiusProperty();
  ///@}

  ///@{
  /**
   * When Radius is 0, R = RadiusFactor times the size of the connected
   * component (twice the largest distance of its vertices from their
   * area-weighted centroid), 0 to 1. Default 0.1. Meaning:
   * meshseg::SeedOptions::RadiusFactor.
   */
  vtkMeshSegRadiusFactorProperty();
  ///@}

  ///@{
  /**
   * Add the center as a seed when it lies in a part of its own. Default on.
   * Meaning: meshseg::SeedOptions::CentreRule. CentreRule is the same
   * property under the name it had first.
   */
  vtkMeshSegCenterRuleProperty();
  ///@}

  ///@{
  /**
   * Beyond the paper: farthest-point samples added after the paper's seeds,
   * 0 (the paper's seeds only) to 1000, so that the segmentation starts from
   * an over-segmentation that its merge hierarchy reduces. Default 32.
   * Meaning: meshseg::SeedOptions::NumberOfSampleSeeds.
   */
  vtkMeshSegNumberOfSampleSeedsProperty();
  ///@}

  ///@{
  /**
   * Meshes of several connected components: each component gets its seeds
   * as if it were alone (MaximumNumberOfSeeds and NumberOfSampleSeeds per
   * component), except that a component with less than this fraction of
   * the mesh's area (the eyes and buttons of a character, the debris of a
   * scan) gets exactly one seed, so one segment. 0 to 0.99; 0: every
   * component is segmented. Default 0.01. Meaning:
   * meshseg::SeedOptions::SmallComponentAreaFraction.
   */
  vtkMeshSegSmallComponentAreaFractionProperty();
  ///@}

  ///@{
  /**
   * How AverageGeodesicDistance / FeaturePoint are computed when the input
   * lacks them (see vtkMeshSegFeaturePoints): FeaturePointMode ALL or
   * SAMPLED, the number of samples, and the geodesic method EXACT, HEAT or
   * DIJKSTRA (the shared enumerations of vtkMeshSegMeshAlgorithm), and the
   * coarse proxy for large meshes (ProxyFaces): the properties of
   * vtkMeshSegFeaturePoints, its Mode named FeaturePointMode here, with
   * their ranges and defaults (SAMPLED, 64, HEAT, 50000).
   */
  vtkMeshSegFeaturePointProperties();
  ///@}

  ///@{
  /**
   * User seeds by point id. When any user seed is given (here or on port 1),
   * the automatic selection is skipped.
   */
  void AddSeedId(vtkIdType id);
  void RemoveAllSeedIds();
  vtkIdType GetNumberOfSeedIds() const { return static_cast<vtkIdType>(this->SeedIds.size()); }
  ///@}

  /**
   * Optional second input: points whose nearest vertices become user seeds.
   */
  void SetSeedPointsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  /// The seeds as vertices (output port 1).
  vtkPolyData* GetSeedsOutput();

protected:
  vtkMeshSegSeedSelection();
  ~vtkMeshSegSeedSelection() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int ExecuteMesh(vtkPolyData* mesh, vtkDataSet* points, vtkPolyData* output,
    vtkPolyData* secondOutput) override;
  const char* GetActionDescription() const override;

  // Zero until the constructor sets the core's defaults (the setters it
  // calls compare with the current value).
  vtkMeshSegSeedMembers();
  vtkMeshSegFeaturePointMembers();
  std::vector<vtkIdType> SeedIds;

private:
  vtkMeshSegSeedSelection(const vtkMeshSegSeedSelection&) = delete;
  void operator=(const vtkMeshSegSeedSelection&) = delete;
};

#endif
