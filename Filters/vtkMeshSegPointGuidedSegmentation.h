// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegPointGuidedSegmentation
 * @brief   The whole point-guided segmentation in one filter (Jiao, Zhang, Wu 2015).
 *
 * Runs, on a surface mesh: two-ring curvatures (vtkMeshSegCurvatures),
 * average geodesic distance and feature points (vtkMeshSegFeaturePoints),
 * seed selection (vtkMeshSegSeedSelection) and the seed-guided segmentation
 * (vtkMeshSegSegmentation). Every parameter of the steps is a property here,
 * with the same name, range and default as in the step's filter; the
 * defaults are the best setting measured on the Princeton benchmark.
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
 * `StageSeconds` (one tuple per stage, named by `StageNames`: curvature,
 * feature points, seeds, segmentation, total).
 * Output port 1: the seeds as vertices (`SeedId`, `SeedRole`), for glyphs.
 *
 * @sa vtkMeshSegCurvatures vtkMeshSegFeaturePoints vtkMeshSegSeedSelection
 * vtkMeshSegSegmentation
 */
#ifndef vtkMeshSegPointGuidedSegmentation_h
#define vtkMeshSegPointGuidedSegmentation_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkMeshSegMeshAlgorithm.h"

#include <vector> // for std::vector

class MESHSEGFILTERS_EXPORT vtkMeshSegPointGuidedSegmentation : public vtkMeshSegMeshAlgorithm
{
public:
  static vtkMeshSegPointGuidedSegmentation* New();
  vtkTypeMacro(vtkMeshSegPointGuidedSegmentation, vtkMeshSegMeshAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Curvature step (see vtkMeshSegCurvatures). */
  vtkSetClampMacro(NumberOfRings, int, 1, 8);
  vtkGetMacro(NumberOfRings, int);
  vtkSetMacro(FitLinearTerms, bool);
  vtkGetMacro(FitLinearTerms, bool);
  ///@}

  ///@{
  /** Feature-point step (see vtkMeshSegFeaturePoints): mode 0 all, 1 sampled. */
  vtkSetClampMacro(FeaturePointMode, int, 0, 1);
  vtkGetMacro(FeaturePointMode, int);
  vtkSetClampMacro(NumberOfSamples, int, 1, 100000);
  vtkGetMacro(NumberOfSamples, int);
  /** Threads of the geodesic solver, 0 (automatic) to 64; no effect on the result. */
  vtkSetClampMacro(NumberOfThreads, int, 0, 64);
  vtkGetMacro(NumberOfThreads, int);
  vtkSetClampMacro(GeodesicMethod, int, 0, 2);
  vtkGetMacro(GeodesicMethod, int);
  ///@}

  ///@{
  /** Seed step (see vtkMeshSegSeedSelection). */
  vtkSetClampMacro(MaximumNumberOfSeeds, int, 1, 1000);
  vtkGetMacro(MaximumNumberOfSeeds, int);
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  vtkSetClampMacro(RadiusFactor, double, 0.0, 1.0);
  vtkGetMacro(RadiusFactor, double);
  vtkSetMacro(CentreRule, bool);
  vtkGetMacro(CentreRule, bool);
  void AddSeedId(vtkIdType id);
  void RemoveAllSeedIds();
  ///@}

  ///@{
  /** Segmentation step (see vtkMeshSegSegmentation). */
  vtkSetClampMacro(PathMode, int, 0, 1);
  vtkGetMacro(PathMode, int);
  vtkSetClampMacro(LengthTerm, int, 0, 1);
  vtkGetMacro(LengthTerm, int);
  vtkSetClampMacro(ConvexityTest, int, 0, 2);
  vtkGetMacro(ConvexityTest, int);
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

  /** Sets the segmentation step to the paper's literal reading. */
  void SetToPaperLiteral();

  /** Optional second input: points whose nearest vertices become the seeds. */
  void SetSeedPointsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  /// The seeds as vertices (output port 1).
  vtkPolyData* GetSeedsOutput();

protected:
  vtkMeshSegPointGuidedSegmentation();
  ~vtkMeshSegPointGuidedSegmentation() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int ExecuteMesh(vtkPolyData* mesh, vtkDataSet* points, vtkPolyData* output,
    vtkPolyData* secondOutput) override;
  const char* GetActionDescription() const override;

  int NumberOfRings;
  bool FitLinearTerms;
  int FeaturePointMode;
  int NumberOfSamples;
  int NumberOfThreads;
  int GeodesicMethod;
  int MaximumNumberOfSeeds;
  double Radius;
  double RadiusFactor;
  bool CentreRule;
  std::vector<vtkIdType> SeedIds;
  int PathMode;
  int LengthTerm;
  int ConvexityTest;
  double ConvexLengthWeight;
  double ConvexAngleWeight;
  double ConcaveLengthWeight;
  double ConcaveAngleWeight;
  double CurvatureWeight;
  double MinimumSegmentAreaFraction;
  double ConcaveCreaseFactor;
  double MergeConcavityThreshold;
  double MergeNeckRatio;

private:
  vtkMeshSegPointGuidedSegmentation(const vtkMeshSegPointGuidedSegmentation&) = delete;
  void operator=(const vtkMeshSegPointGuidedSegmentation&) = delete;
};

#endif
