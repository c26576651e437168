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
  /** Curvature (see vtkMeshSegCurvatures; meshseg::CurvatureOptions). */
  vtkSetClampMacro(NumberOfRings, int, 1, 8);
  vtkGetMacro(NumberOfRings, int);
  vtkSetMacro(FitLinearTerms, bool);
  vtkGetMacro(FitLinearTerms, bool);
  vtkBooleanMacro(FitLinearTerms, bool);
  ///@}

  ///@{
  /**
   * Feature points (see vtkMeshSegFeaturePoints; meshseg::FeaturePointOptions):
   * FeaturePointMode ALL or SAMPLED, the number of samples, the threads of the
   * geodesic solver (0 automatic; no effect on the result) and its method
   * EXACT, HEAT or DIJKSTRA.
   */
  vtkSetClampMacro(FeaturePointMode, int, ALL, SAMPLED);
  vtkGetMacro(FeaturePointMode, int);
  void SetFeaturePointModeToAll() { this->SetFeaturePointMode(ALL); }
  void SetFeaturePointModeToSampled() { this->SetFeaturePointMode(SAMPLED); }
  vtkSetClampMacro(NumberOfSamples, int, 1, 100000);
  vtkGetMacro(NumberOfSamples, int);
  vtkSetClampMacro(NumberOfThreads, int, 0, 64);
  vtkGetMacro(NumberOfThreads, int);
  vtkSetClampMacro(GeodesicMethod, int, EXACT, DIJKSTRA);
  vtkGetMacro(GeodesicMethod, int);
  void SetGeodesicMethodToExact() { this->SetGeodesicMethod(EXACT); }
  void SetGeodesicMethodToHeat() { this->SetGeodesicMethod(HEAT); }
  void SetGeodesicMethodToDijkstra() { this->SetGeodesicMethod(DIJKSTRA); }
  /// Coarse proxy for large meshes (see vtkMeshSegFeaturePoints::ProxyFaces).
  vtkSetClampMacro(ProxyFaces, int, 0, VTK_INT_MAX);
  vtkGetMacro(ProxyFaces, int);
  ///@}

  ///@{
  /** Seeds (see vtkMeshSegSeedSelection; meshseg::SeedOptions). */
  vtkSetClampMacro(MaximumNumberOfSeeds, int, 1, 1000);
  vtkGetMacro(MaximumNumberOfSeeds, int);
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  vtkSetClampMacro(RadiusFactor, double, 0.0, 1.0);
  vtkGetMacro(RadiusFactor, double);
  vtkSetMacro(CentreRule, bool);
  vtkGetMacro(CentreRule, bool);
  vtkBooleanMacro(CentreRule, bool);
  vtkSetClampMacro(NumberOfSampleSeeds, int, 0, 1000);
  vtkGetMacro(NumberOfSampleSeeds, int);
  vtkSetClampMacro(SmallComponentAreaFraction, double, 0.0, 0.99);
  vtkGetMacro(SmallComponentAreaFraction, double);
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
  /** Segmentation (see vtkMeshSegSegmentation; meshseg::SegmentationOptions). */
  vtkSetClampMacro(PathMode, int, SHORTEST_PATH_THEN_COST, COST_AS_EDGE_WEIGHT);
  vtkGetMacro(PathMode, int);
  void SetPathModeToShortestPathThenCost() { this->SetPathMode(SHORTEST_PATH_THEN_COST); }
  void SetPathModeToCostAsEdgeWeight() { this->SetPathMode(COST_AS_EDGE_WEIGHT); }
  vtkSetClampMacro(LengthTerm, int, PRINTED, SCALED_EDGE_LENGTH);
  vtkGetMacro(LengthTerm, int);
  void SetLengthTermToPrinted() { this->SetLengthTerm(PRINTED); }
  void SetLengthTermToScaledEdgeLength() { this->SetLengthTerm(SCALED_EDGE_LENGTH); }
  vtkSetClampMacro(ConvexityTest, int, MEAN_CURVATURE, DIHEDRAL_ANGLE);
  vtkGetMacro(ConvexityTest, int);
  void SetConvexityTestToMeanCurvature() { this->SetConvexityTest(MEAN_CURVATURE); }
  void SetConvexityTestToShapeIndex() { this->SetConvexityTest(SHAPE_INDEX); }
  void SetConvexityTestToDihedralAngle() { this->SetConvexityTest(DIHEDRAL_ANGLE); }
  vtkSetClampMacro(ConvexLengthWeight, double, 0.0, 100.0);
  vtkGetMacro(ConvexLengthWeight, double);
  vtkSetClampMacro(ConvexAngleWeight, double, 0.0, 100.0);
  vtkGetMacro(ConvexAngleWeight, double);
  vtkSetClampMacro(ConcaveLengthWeight, double, 0.0, 100.0);
  vtkGetMacro(ConcaveLengthWeight, double);
  vtkSetClampMacro(ConcaveAngleWeight, double, 0.0, 100.0);
  vtkGetMacro(ConcaveAngleWeight, double);
  vtkSetClampMacro(CurvatureWeight, double, 0.0, 100.0);
  vtkGetMacro(CurvatureWeight, double);
  vtkSetClampMacro(MinimumSegmentAreaFraction, double, 0.0, 0.5);
  vtkGetMacro(MinimumSegmentAreaFraction, double);
  vtkSetClampMacro(ConcaveCreaseFactor, double, 0.0, 1000.0);
  vtkGetMacro(ConcaveCreaseFactor, double);
  vtkSetClampMacro(MergeConcavityThreshold, double, 0.0, 3.2);
  vtkGetMacro(MergeConcavityThreshold, double);
  vtkSetClampMacro(MergeNeckRatio, double, 0.0, 1000.0);
  vtkGetMacro(MergeNeckRatio, double);
  ///@}

  ///@{
  /**
   * How far from a boundary its bend is measured in that merge, as a
   * fraction of the square root of the connected component's area (0: the
   * faces around each boundary edge only, whose reach shrinks on finer
   * meshes; up to 0.5). Meaning and default:
   * meshseg::SegmentationOptions::MergeBendRadius.
   */
  vtkSetClampMacro(MergeBendRadius, double, 0.0, 0.5);
  vtkGetMacro(MergeBendRadius, double);
  ///@}

  ///@{
  /**
   * At the automatic cut of that merge, a segment that curves outward less
   * than this times the square root of its area (its convex bend: length
   * times dihedral angle over its convex inner edges) is hollow, no part (a
   * cup's floor, a pocket's bottom), and joins its least concave neighbour
   * first (0: off; up to 100). Meaning and default:
   * meshseg::SegmentationOptions::MergeHollowConvexity.
   */
  vtkSetClampMacro(MergeHollowConvexity, double, 0.0, 100.0);
  vtkGetMacro(MergeHollowConvexity, double);
  ///@}

  ///@{
  /**
   * Beyond the paper: each boundary between two segments moves to the
   * minimum cut (short, along concave creases) of the faces within this
   * many face rings of it; 0 off, up to 100, default 4. Meaning:
   * meshseg::SegmentationOptions::BoundaryRefinementRings.
   */
  vtkSetClampMacro(BoundaryRefinementRings, int, 0, 100);
  vtkGetMacro(BoundaryRefinementRings, int);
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
  int NumberOfRings = 0;
  bool FitLinearTerms = false;
  bool GenerateSegmentBlocks = false;
  int FeaturePointMode = 0;
  int NumberOfSamples = 0;
  int ProxyFaces = 0;
  int NumberOfThreads = 0;
  int GeodesicMethod = 0;
  int MaximumNumberOfSeeds = 0;
  double Radius = 0.0;
  double RadiusFactor = 0.0;
  bool CentreRule = false;
  int NumberOfSampleSeeds = 0;
  double SmallComponentAreaFraction = 0.0;
  int SmoothingIterations = -1;
  std::vector<vtkIdType> SeedIds;
  int PathMode = 0;
  int LengthTerm = 0;
  int ConvexityTest = 0;
  double ConvexLengthWeight = 0.0;
  double ConvexAngleWeight = 0.0;
  double ConcaveLengthWeight = 0.0;
  double ConcaveAngleWeight = 0.0;
  double CurvatureWeight = 0.0;
  double MinimumSegmentAreaFraction = 0.0;
  double ConcaveCreaseFactor = 0.0;
  double MergeConcavityThreshold = 0.0;
  double MergeNeckRatio = 0.0;
  double MergeBendRadius = 0.0;
  double MergeHollowConvexity = 0.0;
  int BoundaryRefinementRings = 0;
  int NumberOfSegments = 0;

private:
  // The stages' results of the last execution, reused when only
  // NumberOfSegments changed since (same input, same other options).
  struct CachedStages;
  std::unique_ptr<CachedStages> Cache;
  vtkMTimeType OptionsTime = 0; // of the last change that invalidates Cache
  bool KeepingCachedStages = false;
  /// Modified() for a change that leaves the cached stages valid
  /// (NumberOfSegments, GenerateSegmentBlocks).
  void ModifiedKeepingCachedStages();

  vtkMeshSegPointGuidedSegmentation(const vtkMeshSegPointGuidedSegmentation&) = delete;
  void operator=(const vtkMeshSegPointGuidedSegmentation&) = delete;
};

#endif
