// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegFilterSupport.h
 * @brief Private to the MeshSeg filters (not wrapped): what the filters share
 * besides their superclass: the port declaration of a mesh plus optional
 * points, and the conversion of the filters' properties to the core's
 * options (and, through vtkMeshSegProgress.h, the bridge from the core's
 * progress callback to UpdateProgress and abort).
 *
 * The core's option structs (meshseg::CurvatureOptions, FeaturePointOptions,
 * SeedOptions, SegmentationOptions) are the one statement of each
 * parameter's meaning and default; the filters take their defaults from
 * there through these functions, and the templates serve every filter that
 * has the property names they use (the step filter and the one-shot filter).
 */
#ifndef vtkMeshSegFilterSupport_h
#define vtkMeshSegFilterSupport_h

#include "vtkMeshSegMeshAlgorithm.h"
#include "vtkMeshSegProgress.h" // MakeProgress, for every filter

#include "meshseg/Curvature.h"
#include "meshseg/FeaturePoints.h"
#include "meshseg/Geodesic.h"
#include "meshseg/Seeds.h"
#include "meshseg/Segmentation.h"
#include "meshseg/Types.h"

#include "vtkIndent.h"

#include <ostream>

class vtkAlgorithm;
class vtkInformation;

namespace vtkMeshSegInternal
{
/**
 * FillInputPortInformation of the filters with a mesh on port 0 (vtkPolyData)
 * and optional points on port 1 (any vtkDataSet, e.g. picked points).
 */
int FillMeshAndPointsPorts(int port, vtkInformation* info);

/// @name The shared enumerations of vtkMeshSegMeshAlgorithm and the core's
///@{
meshseg::GeodesicMethod ToCore(vtkMeshSegMeshAlgorithm::GeodesicMethods method);
meshseg::AverageGeodesicMode ToCore(vtkMeshSegMeshAlgorithm::FeaturePointModes mode);
meshseg::PathMode ToCore(vtkMeshSegMeshAlgorithm::PathModes mode);
meshseg::LengthTerm ToCore(vtkMeshSegMeshAlgorithm::LengthTerms term);
meshseg::ConvexityTest ToCore(vtkMeshSegMeshAlgorithm::ConvexityTests test);
int FromCore(meshseg::GeodesicMethod method);
int FromCore(meshseg::AverageGeodesicMode mode);
int FromCore(meshseg::PathMode mode);
int FromCore(meshseg::LengthTerm term);
int FromCore(meshseg::ConvexityTest test);
///@}

/// The feature-point options from the filter properties of that name.
meshseg::FeaturePointOptions FeaturePointOptionsOf(
  int mode, int numberOfSamples, int geodesicMethod, int numberOfThreads, int proxyFaces);

/// Filters with NumberOfRings and FitLinearTerms.
template <class Filter>
meshseg::CurvatureOptions CurvatureOptionsOf(Filter* f)
{
  meshseg::CurvatureOptions o;
  o.NumberOfRings = f->GetNumberOfRings();
  o.FitLinearTerms = f->GetFitLinearTerms();
  return o;
}

template <class Filter>
void SetCurvatureOptions(Filter* f, const meshseg::CurvatureOptions& o)
{
  f->SetNumberOfRings(o.NumberOfRings);
  f->SetFitLinearTerms(o.FitLinearTerms);
}

/// Filters with MaximumNumberOfSeeds, Radius, RadiusFactor, CenterRule,
/// NumberOfSampleSeeds and SmallComponentAreaFraction.
template <class Filter>
meshseg::SeedOptions SeedOptionsOf(Filter* f)
{
  meshseg::SeedOptions o;
  o.MaximumNumberOfSeeds = f->GetMaximumNumberOfSeeds();
  o.Radius = f->GetRadius();
  o.RadiusFactor = f->GetRadiusFactor();
  o.CentreRule = f->GetCenterRule();
  o.NumberOfSampleSeeds = f->GetNumberOfSampleSeeds();
  o.SmallComponentAreaFraction = f->GetSmallComponentAreaFraction();
  return o;
}

template <class Filter>
void SetSeedOptions(Filter* f, const meshseg::SeedOptions& o)
{
  f->SetMaximumNumberOfSeeds(o.MaximumNumberOfSeeds);
  f->SetRadius(o.Radius);
  f->SetRadiusFactor(o.RadiusFactor);
  f->SetCenterRule(o.CentreRule);
  f->SetNumberOfSampleSeeds(o.NumberOfSampleSeeds);
  f->SetSmallComponentAreaFraction(o.SmallComponentAreaFraction);
}

/// Filters with the properties of vtkMeshSegSegmentation.
template <class Filter>
meshseg::SegmentationOptions SegmentationOptionsOf(Filter* f)
{
  meshseg::SegmentationOptions o;
  o.Path = ToCore(static_cast<vtkMeshSegMeshAlgorithm::PathModes>(f->GetPathMode()));
  o.Length = ToCore(static_cast<vtkMeshSegMeshAlgorithm::LengthTerms>(f->GetLengthTerm()));
  o.Convexity =
    ToCore(static_cast<vtkMeshSegMeshAlgorithm::ConvexityTests>(f->GetConvexityTest()));
  o.ConvexLengthWeight = f->GetConvexLengthWeight();
  o.ConvexAngleWeight = f->GetConvexAngleWeight();
  o.ConcaveLengthWeight = f->GetConcaveLengthWeight();
  o.ConcaveAngleWeight = f->GetConcaveAngleWeight();
  o.CurvatureWeight = f->GetCurvatureWeight();
  o.MinimumSegmentAreaFraction = f->GetMinimumSegmentAreaFraction();
  o.ConcaveCreaseFactor = f->GetConcaveCreaseFactor();
  o.MergeConcavityThreshold = f->GetMergeConcavityThreshold();
  o.MergeNeckRatio = f->GetMergeNeckRatio();
  o.MergeBendRadius = f->GetMergeBendRadius();
  o.MergeConvexWeight = f->GetMergeConvexWeight();
  o.MergeHollowConvexity = f->GetMergeHollowConvexity();
  o.BoundaryRefinementRings = f->GetBoundaryRefinementRings();
  o.NumberOfSegments = f->GetNumberOfSegments();
  return o;
}

template <class Filter>
void SetSegmentationOptions(Filter* f, const meshseg::SegmentationOptions& o)
{
  f->SetPathMode(FromCore(o.Path));
  f->SetLengthTerm(FromCore(o.Length));
  f->SetConvexityTest(FromCore(o.Convexity));
  f->SetConvexLengthWeight(o.ConvexLengthWeight);
  f->SetConvexAngleWeight(o.ConvexAngleWeight);
  f->SetConcaveLengthWeight(o.ConcaveLengthWeight);
  f->SetConcaveAngleWeight(o.ConcaveAngleWeight);
  f->SetCurvatureWeight(o.CurvatureWeight);
  f->SetMinimumSegmentAreaFraction(o.MinimumSegmentAreaFraction);
  f->SetConcaveCreaseFactor(o.ConcaveCreaseFactor);
  f->SetMergeConcavityThreshold(o.MergeConcavityThreshold);
  f->SetMergeNeckRatio(o.MergeNeckRatio);
  f->SetMergeBendRadius(o.MergeBendRadius);
  f->SetMergeConvexWeight(o.MergeConvexWeight);
  f->SetMergeHollowConvexity(o.MergeHollowConvexity);
  f->SetBoundaryRefinementRings(o.BoundaryRefinementRings);
  f->SetNumberOfSegments(o.NumberOfSegments);
}

template <class Filter>
void PrintSegmentationOptions(Filter* f, ostream& os, vtkIndent indent)
{
  os << indent << "PathMode: " << vtkMeshSegMeshAlgorithm::GetPathModeName(f->GetPathMode()) << "\n";
  os << indent << "LengthTerm: " << vtkMeshSegMeshAlgorithm::GetLengthTermName(f->GetLengthTerm())
     << "\n";
  os << indent << "ConvexityTest: "
     << vtkMeshSegMeshAlgorithm::GetConvexityTestName(f->GetConvexityTest()) << "\n";
  os << indent << "ConvexLengthWeight: " << f->GetConvexLengthWeight() << "\n";
  os << indent << "ConvexAngleWeight: " << f->GetConvexAngleWeight() << "\n";
  os << indent << "ConcaveLengthWeight: " << f->GetConcaveLengthWeight() << "\n";
  os << indent << "ConcaveAngleWeight: " << f->GetConcaveAngleWeight() << "\n";
  os << indent << "CurvatureWeight: " << f->GetCurvatureWeight() << "\n";
  os << indent << "MinimumSegmentAreaFraction: " << f->GetMinimumSegmentAreaFraction() << "\n";
  os << indent << "ConcaveCreaseFactor: " << f->GetConcaveCreaseFactor() << "\n";
  os << indent << "MergeConcavityThreshold: " << f->GetMergeConcavityThreshold() << "\n";
  os << indent << "MergeNeckRatio: " << f->GetMergeNeckRatio() << "\n";
  os << indent << "MergeBendRadius: " << f->GetMergeBendRadius() << "\n";
  os << indent << "MergeConvexWeight: " << f->GetMergeConvexWeight() << "\n";
  os << indent << "MergeHollowConvexity: " << f->GetMergeHollowConvexity() << "\n";
  os << indent << "BoundaryRefinementRings: " << f->GetBoundaryRefinementRings() << "\n";
  os << indent << "NumberOfSegments: " << f->GetNumberOfSegments() << "\n";
}

/// The PrintSelf lines of vtkMeshSegCurvatureProperties().
template <class Filter>
void PrintCurvatureOptions(Filter* f, ostream& os, vtkIndent indent)
{
  os << indent << "NumberOfRings: " << f->GetNumberOfRings() << "\n";
  os << indent << "FitLinearTerms: " << (f->GetFitLinearTerms() ? "On" : "Off") << "\n";
}

/// The PrintSelf lines of vtkMeshSegFeaturePointProperties(), the mode
/// printed under `modeName` with its value `mode`.
template <class Filter>
void PrintFeaturePointOptions(Filter* f, const char* modeName, int mode, ostream& os, vtkIndent indent)
{
  os << indent << modeName << ": " << vtkMeshSegMeshAlgorithm::GetFeaturePointModeName(mode) << "\n";
  os << indent << "NumberOfSamples: " << f->GetNumberOfSamples() << "\n";
  os << indent << "ProxyFaces: " << f->GetProxyFaces() << "\n";
  os << indent << "GeodesicMethod: " << vtkMeshSegMeshAlgorithm::GetGeodesicMethodName(f->GetGeodesicMethod())
     << "\n";
}

/// The PrintSelf lines of vtkMeshSegSeedProperties().
template <class Filter>
void PrintSeedOptions(Filter* f, ostream& os, vtkIndent indent)
{
  os << indent << "MaximumNumberOfSeeds: " << f->GetMaximumNumberOfSeeds() << "\n";
  os << indent << "Radius: " << f->GetRadius() << "\n";
  os << indent << "RadiusFactor: " << f->GetRadiusFactor() << "\n";
  os << indent << "CenterRule: " << (f->GetCenterRule() ? "On" : "Off") << "\n";
  os << indent << "NumberOfSampleSeeds: " << f->GetNumberOfSampleSeeds() << "\n";
  os << indent << "SmallComponentAreaFraction: " << f->GetSmallComponentAreaFraction() << "\n";
}
}

#endif
