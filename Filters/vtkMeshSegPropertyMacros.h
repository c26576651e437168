// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegPropertyMacros.h
 * @brief The properties of the MeshSeg filters, each declared once: a macro
 * per property that expands to its VTK Set/Get methods (with the clamp of
 * its range, and the SetXToY shortcuts of an enumeration), and a macro per
 * group that the one-shot filter uses to have the step filter's properties
 * under the same names.
 *
 * A step filter (vtkMeshSegCurvatures, vtkMeshSegFeaturePoints,
 * vtkMeshSegSeedSelection, vtkMeshSegSegmentation) documents each property
 * (meaning, range, default) where it invokes the property's macro;
 * vtkMeshSegPointGuidedSegmentation invokes the groups. The members the
 * methods set are declared by the group's Members macro, their defaults
 * set by the constructors from the core's option structs, and their
 * PrintSelf lines written by the Print functions of
 * vtkMeshSegFilterSupport.h. VTK's wrappers expand these macros as the
 * compiler does, so Python and ParaView see ordinary VTK methods.
 */
#ifndef vtkMeshSegPropertyMacros_h
#define vtkMeshSegPropertyMacros_h

#include "vtkSetGet.h"

/// @name Curvature (vtkMeshSegCurvatures, meshseg::CurvatureOptions)
///@{
#define vtkMeshSegNumberOfRingsProperty()                                                         \
  vtkSetClampMacro(NumberOfRings, int, 1, 8);                                                      \
  vtkGetMacro(NumberOfRings, int)
#define vtkMeshSegFitLinearTermsProperty()                                                        \
  vtkSetMacro(FitLinearTerms, bool);                                                               \
  vtkGetMacro(FitLinearTerms, bool);                                                               \
  vtkBooleanMacro(FitLinearTerms, bool)
#define vtkMeshSegCurvatureProperties()                                                           \
  vtkMeshSegNumberOfRingsProperty();                                                               \
  vtkMeshSegFitLinearTermsProperty()
#define vtkMeshSegCurvatureMembers()                                                              \
  int NumberOfRings = 0;                                                                           \
  bool FitLinearTerms = false
///@}

/// @name Feature points (vtkMeshSegFeaturePoints, meshseg::FeaturePointOptions)
/// The mode is `Mode` in vtkMeshSegFeaturePoints and `FeaturePointMode` in
/// the filters that compute feature points on the way to seeds.
///@{
#define vtkMeshSegFeaturePointModeProperty(name)                                                  \
  vtkSetClampMacro(name, int, ALL, SAMPLED);                                                       \
  vtkGetMacro(name, int);                                                                          \
  void Set##name##ToAll() { this->Set##name(ALL); }                                                \
  void Set##name##ToSampled() { this->Set##name(SAMPLED); }
#define vtkMeshSegNumberOfSamplesProperty()                                                       \
  vtkSetClampMacro(NumberOfSamples, int, 1, 100000);                                               \
  vtkGetMacro(NumberOfSamples, int)
#define vtkMeshSegGeodesicMethodProperty()                                                        \
  vtkSetClampMacro(GeodesicMethod, int, EXACT, DIJKSTRA);                                          \
  vtkGetMacro(GeodesicMethod, int);                                                                \
  void SetGeodesicMethodToExact() { this->SetGeodesicMethod(EXACT); }                              \
  void SetGeodesicMethodToHeat() { this->SetGeodesicMethod(HEAT); }                                \
  void SetGeodesicMethodToDijkstra() { this->SetGeodesicMethod(DIJKSTRA); }
#define vtkMeshSegNumberOfThreadsProperty()                                                       \
  vtkSetClampMacro(NumberOfThreads, int, 0, 64);                                                   \
  vtkGetMacro(NumberOfThreads, int)
#define vtkMeshSegProxyFacesProperty()                                                            \
  vtkSetClampMacro(ProxyFaces, int, 0, VTK_INT_MAX);                                               \
  vtkGetMacro(ProxyFaces, int)
/// What a filter that finds feature points on the way to seeds has of them.
#define vtkMeshSegFeaturePointProperties()                                                        \
  vtkMeshSegFeaturePointModeProperty(FeaturePointMode);                                            \
  vtkMeshSegNumberOfSamplesProperty();                                                             \
  vtkMeshSegGeodesicMethodProperty();                                                              \
  vtkMeshSegProxyFacesProperty()
#define vtkMeshSegFeaturePointMembers()                                                           \
  int FeaturePointMode = 0;                                                                        \
  int NumberOfSamples = 0;                                                                         \
  int GeodesicMethod = 0;                                                                          \
  int ProxyFaces = 0
///@}

/// @name Seeds (vtkMeshSegSeedSelection, meshseg::SeedOptions)
///@{
#define vtkMeshSegMaximumNumberOfSeedsProperty()                                                  \
  vtkSetClampMacro(MaximumNumberOfSeeds, int, 1, 1000);                                            \
  vtkGetMacro(MaximumNumberOfSeeds, int)
#define vtkMeshSegRadiusProperty()                                                                \
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);                                           \
  vtkGetMacro(Radius, double)
#define vtkMeshSegRadiusFactorProperty()                                                          \
  vtkSetClampMacro(RadiusFactor, double, 0.0, 1.0);                                                \
  vtkGetMacro(RadiusFactor, double)
/// CenterRule, as VTK spells it; CentreRule, the name it had first, stays.
#define vtkMeshSegCenterRuleProperty()                                                            \
  vtkSetMacro(CenterRule, bool);                                                                   \
  vtkGetMacro(CenterRule, bool);                                                                   \
  vtkBooleanMacro(CenterRule, bool);                                                               \
  void SetCentreRule(bool rule) { this->SetCenterRule(rule); }                                     \
  bool GetCentreRule() { return this->GetCenterRule(); }                                           \
  void CentreRuleOn() { this->SetCenterRule(true); }                                               \
  void CentreRuleOff() { this->SetCenterRule(false); }
#define vtkMeshSegNumberOfSampleSeedsProperty()                                                   \
  vtkSetClampMacro(NumberOfSampleSeeds, int, 0, 1000);                                             \
  vtkGetMacro(NumberOfSampleSeeds, int)
#define vtkMeshSegSmallComponentAreaFractionProperty()                                            \
  vtkSetClampMacro(SmallComponentAreaFraction, double, 0.0, 0.99);                                 \
  vtkGetMacro(SmallComponentAreaFraction, double)
#define vtkMeshSegSeedProperties()                                                                \
  vtkMeshSegMaximumNumberOfSeedsProperty();                                                        \
  vtkMeshSegRadiusProperty();                                                                      \
  vtkMeshSegRadiusFactorProperty();                                                                \
  vtkMeshSegCenterRuleProperty();                                                                  \
  vtkMeshSegNumberOfSampleSeedsProperty();                                                         \
  vtkMeshSegSmallComponentAreaFractionProperty()
#define vtkMeshSegSeedMembers()                                                                   \
  int MaximumNumberOfSeeds = 0;                                                                    \
  double Radius = 0.0;                                                                             \
  double RadiusFactor = 0.0;                                                                       \
  bool CenterRule = false;                                                                         \
  int NumberOfSampleSeeds = 0;                                                                     \
  double SmallComponentAreaFraction = 0.0
///@}

/// @name Segmentation (vtkMeshSegSegmentation, meshseg::SegmentationOptions)
/// NumberOfSegments is not among them: each filter declares its own (the
/// one-shot filter re-cuts its kept stages when only the count changes).
///@{
#define vtkMeshSegPathModeProperty()                                                              \
  vtkSetClampMacro(PathMode, int, SHORTEST_PATH_THEN_COST, COST_AS_EDGE_WEIGHT);                   \
  vtkGetMacro(PathMode, int);                                                                      \
  void SetPathModeToShortestPathThenCost() { this->SetPathMode(SHORTEST_PATH_THEN_COST); }         \
  void SetPathModeToCostAsEdgeWeight() { this->SetPathMode(COST_AS_EDGE_WEIGHT); }
#define vtkMeshSegLengthTermProperty()                                                            \
  vtkSetClampMacro(LengthTerm, int, PRINTED, SCALED_EDGE_LENGTH);                                  \
  vtkGetMacro(LengthTerm, int);                                                                    \
  void SetLengthTermToPrinted() { this->SetLengthTerm(PRINTED); }                                  \
  void SetLengthTermToScaledEdgeLength() { this->SetLengthTerm(SCALED_EDGE_LENGTH); }
#define vtkMeshSegConvexityTestProperty()                                                         \
  vtkSetClampMacro(ConvexityTest, int, MEAN_CURVATURE, DIHEDRAL_ANGLE);                            \
  vtkGetMacro(ConvexityTest, int);                                                                 \
  void SetConvexityTestToMeanCurvature() { this->SetConvexityTest(MEAN_CURVATURE); }               \
  void SetConvexityTestToShapeIndex() { this->SetConvexityTest(SHAPE_INDEX); }                     \
  void SetConvexityTestToDihedralAngle() { this->SetConvexityTest(DIHEDRAL_ANGLE); }
/// A weight of eq. 10 (0 to 100).
#define vtkMeshSegWeightProperty(name)                                                            \
  vtkSetClampMacro(name, double, 0.0, 100.0);                                                      \
  vtkGetMacro(name, double)
#define vtkMeshSegMinimumSegmentAreaFractionProperty()                                            \
  vtkSetClampMacro(MinimumSegmentAreaFraction, double, 0.0, 0.5);                                  \
  vtkGetMacro(MinimumSegmentAreaFraction, double)
#define vtkMeshSegConcaveCreaseFactorProperty()                                                   \
  vtkSetClampMacro(ConcaveCreaseFactor, double, 0.0, 1000.0);                                      \
  vtkGetMacro(ConcaveCreaseFactor, double)
#define vtkMeshSegMergeConcavityThresholdProperty()                                               \
  vtkSetClampMacro(MergeConcavityThreshold, double, 0.0, 3.2);                                     \
  vtkGetMacro(MergeConcavityThreshold, double)
#define vtkMeshSegMergeNeckRatioProperty()                                                        \
  vtkSetClampMacro(MergeNeckRatio, double, 0.0, 1000.0);                                           \
  vtkGetMacro(MergeNeckRatio, double)
#define vtkMeshSegMergeBendRadiusProperty()                                                       \
  vtkSetClampMacro(MergeBendRadius, double, 0.0, 0.5);                                             \
  vtkGetMacro(MergeBendRadius, double)
#define vtkMeshSegMergeConvexWeightProperty()                                                     \
  vtkSetClampMacro(MergeConvexWeight, double, 0.0, 1.0);                                           \
  vtkGetMacro(MergeConvexWeight, double)
#define vtkMeshSegMergeHollowConvexityProperty()                                                  \
  vtkSetClampMacro(MergeHollowConvexity, double, 0.0, 100.0);                                      \
  vtkGetMacro(MergeHollowConvexity, double)
#define vtkMeshSegBoundaryRefinementRingsProperty()                                               \
  vtkSetClampMacro(BoundaryRefinementRings, int, 0, 100);                                          \
  vtkGetMacro(BoundaryRefinementRings, int)
#define vtkMeshSegSegmentationProperties()                                                        \
  vtkMeshSegPathModeProperty();                                                                    \
  vtkMeshSegLengthTermProperty();                                                                  \
  vtkMeshSegConvexityTestProperty();                                                               \
  vtkMeshSegWeightProperty(ConvexLengthWeight);                                                    \
  vtkMeshSegWeightProperty(ConvexAngleWeight);                                                     \
  vtkMeshSegWeightProperty(ConcaveLengthWeight);                                                   \
  vtkMeshSegWeightProperty(ConcaveAngleWeight);                                                    \
  vtkMeshSegWeightProperty(CurvatureWeight);                                                       \
  vtkMeshSegMinimumSegmentAreaFractionProperty();                                                  \
  vtkMeshSegConcaveCreaseFactorProperty();                                                         \
  vtkMeshSegMergeConcavityThresholdProperty();                                                     \
  vtkMeshSegMergeNeckRatioProperty();                                                              \
  vtkMeshSegMergeBendRadiusProperty();                                                             \
  vtkMeshSegMergeConvexWeightProperty();                                                           \
  vtkMeshSegMergeHollowConvexityProperty();                                                        \
  vtkMeshSegBoundaryRefinementRingsProperty()
#define vtkMeshSegSegmentationMembers()                                                           \
  int PathMode = 0;                                                                                \
  int LengthTerm = 0;                                                                              \
  int ConvexityTest = 0;                                                                           \
  double ConvexLengthWeight = 0.0;                                                                 \
  double ConvexAngleWeight = 0.0;                                                                  \
  double ConcaveLengthWeight = 0.0;                                                                \
  double ConcaveAngleWeight = 0.0;                                                                 \
  double CurvatureWeight = 0.0;                                                                    \
  double MinimumSegmentAreaFraction = 0.0;                                                         \
  double ConcaveCreaseFactor = 0.0;                                                                \
  double MergeConcavityThreshold = 0.0;                                                            \
  double MergeNeckRatio = 0.0;                                                                     \
  double MergeBendRadius = 0.0;                                                                    \
  double MergeConvexWeight = 0.0;                                                                  \
  double MergeHollowConvexity = 0.0;                                                               \
  int BoundaryRefinementRings = 0
///@}

#endif
