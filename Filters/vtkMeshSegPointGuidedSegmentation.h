// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegPointGuidedSegmentation
 * @brief   The whole point-guided segmentation in one filter (Jiao, Zhang, Wu 2015).
 *
 * Runs the whole method on a surface mesh, once per execution: one cleaning
 * of the input (vtkMeshSegMeshAlgorithm), one topology, then the stages of
 * meshseg::RunPipeline (Filters/Core/meshseg/Pipeline.h): two-ring
 * curvatures, average geodesic distance and feature points, seed selection
 * and the seed-guided segmentation. The step filters (vtkMeshSegCurvatures,
 * vtkMeshSegFeaturePoints, vtkMeshSegSeedSelection, vtkMeshSegSegmentation)
 * compute the same stages one by one, for pipelines that chain them; their
 * properties are properties here, with the same names and ranges. Each
 * property's meaning and default is stated once, at the field of the core's
 * option struct it sets (meshseg::CurvatureOptions, FeaturePointOptions,
 * SeedOptions, SegmentationOptions); the defaults are the best setting
 * measured on the Princeton benchmark.
 *
 * Seeds can be given instead of selected: point ids (AddSeedId) or the
 * vertices nearest to the points on input port 1 (for instance points picked
 * in ParaView).
 *
 * Polygons are triangulated internally; the output keeps the input's points
 * and cells (a polygon takes the label covering most of its area).
 *
 * Output port 0: the input (shallow copy, every array passed through) with
 * point and cell arrays `SegmentId` (int, 0..k-1; the cell array is the active
 * scalars), the point arrays of the steps (curvatures,
 * `AverageGeodesicDistance`, `FeaturePoint`, `SeedId`, `SegmentCost`), and
 * field data `NumberOfSegments`, `SeedPointIds`, `SeedRoles`, and
 * `StageSeconds` (one tuple per stage, named by `StageNames`: topology,
 * curvature, feature points (with the geodesic solver's set-up), seeds,
 * segmentation, total) with `StageReused` (1 for a stage taken from the
 * previous execution, 0 for one computed). With given seeds the
 * feature-point arrays are absent and those two stages take no time.
 * The merge hierarchy the segments are cut from is in the output too (cell
 * array `FineSegmentId`, field arrays `SegmentMerges`, `SegmentMergeScores`,
 * `AutomaticNumberOfSegments`; see vtkMeshSegSegmentation), so that any
 * count of segments can be had from one run.
 *
 * NumberOfSegments is cheap to change: when it is the only change since the
 * last execution (same input, same other properties), the filter cuts the
 * hierarchy it kept at the new count instead of running the stages again
 * (a ParaView slider re-executes at once; StageReused says which stages were
 * reused). ReleaseCachedStages frees what it keeps.
 *
 * Output port 1: the seeds as vertices (`SeedId`, `SeedRole`), for glyphs.
 *
 * @sa vtkMeshSegCurvatures vtkMeshSegFeaturePoints vtkMeshSegSeedSelection
 * vtkMeshSegSegmentation
 */
#ifndef vtkMeshSegPointGuidedSegmentation_h
#define vtkMeshSegPointGuidedSegmentation_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkMeshSegMeshAlgorithm.h"
#include "vtkMeshSegPropertyMacros.h" // for the properties

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

class vtkPartitionedDataSetCollection;

class MESHSEGFILTERS_EXPORT vtkMeshSegPointGuidedSegmentation : public vtkMeshSegMeshAlgorithm
{
public:
  static vtkMeshSegPointGuidedSegmentation* New();
  vtkTypeMacro(vtkMeshSegPointGuidedSegmentation, vtkMeshSegMeshAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Curvature: NumberOfRings and FitLinearTerms, the properties of
   * vtkMeshSegCurvatures (its ComputePrincipalDirections aside: the
   * directions are not part of this output).
   */
  vtkMeshSegCurvatureProperties();
  ///@}

  ///@{
  /**
   * Feature points: FeaturePointMode (vtkMeshSegFeaturePoints' Mode),
   * NumberOfSamples, GeodesicMethod, ProxyFaces and NumberOfThreads, the
   * properties of vtkMeshSegFeaturePoints. NumberOfThreads also sets the
   * threads of the topology, the curvature fits and the segment
   * boundaries' measurements; no result depends on it.
   */
  vtkMeshSegFeaturePointProperties();
  vtkMeshSegNumberOfThreadsProperty();
  ///@}

  ///@{
  /**
   * Seeds: MaximumNumberOfSeeds, Radius, RadiusFactor, CenterRule (also
   * CentreRule), NumberOfSampleSeeds and SmallComponentAreaFraction, the
   * properties of vtkMeshSegSeedSelection.
   */
  vtkMeshSegSeedProperties();
  /** Seeds given by point id instead of selected (with those of port 1). */
  void AddSeedId(vtkIdType id);
  void RemoveAllSeedIds();
  ///@}

  ///@{
  /**
   * Beyond the paper, for noisy meshes (scans): every stage measures the
   * geometry after this many Taubin smoothing steps; the output keeps the
   * input's points, and its faces carry the labels. -1 (the default):
   * automatic, steps only when the mesh measures as noisy (see
   * meshseg::PipelineOptions::SmoothingIterations and Smoothing.h; clean
   * meshes get none, so their results do not change); 0: off; 1 to 10000
   * steps. The point arrays (curvatures, SegmentCost, ...) describe the
   * smoothed geometry. Field array SmoothingIterations holds the steps
   * applied.
   */
  vtkSetClampMacro(SmoothingIterations, int, -1, 10000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * Segmentation: PathMode, LengthTerm, ConvexityTest, the five weights,
   * MinimumSegmentAreaFraction, ConcaveCreaseFactor, the merge hierarchy's
   * MergeConcavityThreshold, MergeNeckRatio, MergeBendRadius,
   * MergeConvexWeight and MergeHollowConvexity, and BoundaryRefinementRings: the properties of
   * vtkMeshSegSegmentation, with their ranges and defaults.
   */
  vtkMeshSegSegmentationProperties();
  ///@}

  ///@{
  /**
   * The number of segments: 0 (default) automatic, K > 0 exactly
   * max(K, number of connected components) segments, cut from the merge
   * hierarchy (see vtkMeshSegSegmentation::SetNumberOfSegments). Changing
   * only this re-executes from cached stages: curvature, geodesics, seeds
   * and the assignment are not computed again.
   */
  void SetNumberOfSegments(int count);
  int GetNumberOfSegmentsMinValue() { return 0; }
  int GetNumberOfSegmentsMaxValue() { return 10000; }
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  /**
   * Frees what the filter keeps from its last execution for a change of
   * NumberOfSegments alone (the stages' results, about the size of the
   * output's arrays). The next execution computes every stage.
   */
  void ReleaseCachedStages();

  /// Every change but one of NumberOfSegments also invalidates the cache.
  void Modified() override;

  /**
   * Sets the seeds (no sample seeds) and the segmentation step to the
   * paper's literal reading; NumberOfSegments is kept.
   */
  void SetToPaperLiteral();

  /** Optional second input: points whose nearest vertices become the seeds. */
  void SetSeedPointsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  /// The seeds as vertices (output port 1).
  vtkPolyData* GetSeedsOutput();

  ///@{
  /**
   * Also output each segment as a mesh of its own, on output port 2: a
   * vtkPartitionedDataSetCollection with one block per segment, as
   * vtkMeshSegSplitSegments makes from output 0 (blocks "Segment 0", ...,
   * with their cells, arrays and original ids). Default off: port 2 is an
   * empty collection. Like NumberOfSegments, changing it alone does not
   * recompute the stages. Under MPI each rank's blocks hold its own piece.
   */
  void SetGenerateSegmentBlocks(bool generate);
  vtkGetMacro(GenerateSegmentBlocks, bool);
  vtkBooleanMacro(GenerateSegmentBlocks, bool);
  ///@}

  /// The segments as blocks (output port 2; see GenerateSegmentBlocks).
  vtkPartitionedDataSetCollection* GetSegmentBlocksOutput();

protected:
  vtkMeshSegPointGuidedSegmentation();
  ~vtkMeshSegPointGuidedSegmentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int ExecuteMesh(vtkPolyData* mesh, vtkDataSet* points, vtkPolyData* output,
    vtkPolyData* secondOutput) override;
  const char* GetActionDescription() const override;

  // Zero until the constructor sets the core's defaults (the setters it
  // calls compare with the current value).
  vtkMeshSegCurvatureMembers();
  bool GenerateSegmentBlocks = false;
  vtkMeshSegFeaturePointMembers();
  int NumberOfThreads = 0;
  vtkMeshSegSeedMembers();
  int SmoothingIterations = -1;
  std::vector<vtkIdType> SeedIds;
  vtkMeshSegSegmentationMembers();
  int NumberOfSegments = 0;

private:
  // The stages' results of the last execution, reused when only
  // NumberOfSegments changed since (same input, same other options).
  struct CachedStages;
  std::unique_ptr<CachedStages> Cache;
  vtkMTimeType OptionsTime = 0; // of the last change that invalidates Cache
  bool KeepingCachedStages = false;
  int RequestDepth = 0; // RequestData calls under way (nested on rank 0 under MPI)
  /// Modified() for a change that leaves the cached stages valid
  /// (NumberOfSegments, GenerateSegmentBlocks).
  void ModifiedKeepingCachedStages();

  vtkMeshSegPointGuidedSegmentation(const vtkMeshSegPointGuidedSegmentation&) = delete;
  void operator=(const vtkMeshSegPointGuidedSegmentation&) = delete;
};

#endif
