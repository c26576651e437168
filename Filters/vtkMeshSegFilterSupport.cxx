// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegFilterSupport.h"

#include "vtkAlgorithm.h"
#include "vtkInformation.h"

namespace vtkMeshSegInternal
{
int FillMeshAndPointsPorts(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

meshseg::GeodesicMethod ToCore(vtkMeshSegMeshAlgorithm::GeodesicMethods method)
{
  switch (method)
  {
    case vtkMeshSegMeshAlgorithm::HEAT:
      return meshseg::GeodesicMethod::Heat;
    case vtkMeshSegMeshAlgorithm::DIJKSTRA:
      return meshseg::GeodesicMethod::Dijkstra;
    case vtkMeshSegMeshAlgorithm::EXACT:
      break;
  }
  return meshseg::GeodesicMethod::Exact;
}

meshseg::AverageGeodesicMode ToCore(vtkMeshSegMeshAlgorithm::FeaturePointModes mode)
{
  return mode == vtkMeshSegMeshAlgorithm::ALL ? meshseg::AverageGeodesicMode::All
                                              : meshseg::AverageGeodesicMode::Sampled;
}

meshseg::PathMode ToCore(vtkMeshSegMeshAlgorithm::PathModes mode)
{
  return mode == vtkMeshSegMeshAlgorithm::SHORTEST_PATH_THEN_COST
    ? meshseg::PathMode::ShortestPathThenCost
    : meshseg::PathMode::CostAsEdgeWeight;
}

meshseg::LengthTerm ToCore(vtkMeshSegMeshAlgorithm::LengthTerms term)
{
  return term == vtkMeshSegMeshAlgorithm::PRINTED ? meshseg::LengthTerm::Printed
                                                  : meshseg::LengthTerm::ScaledEdgeLength;
}

meshseg::ConvexityTest ToCore(vtkMeshSegMeshAlgorithm::ConvexityTests test)
{
  switch (test)
  {
    case vtkMeshSegMeshAlgorithm::MEAN_CURVATURE:
      return meshseg::ConvexityTest::MeanCurvature;
    case vtkMeshSegMeshAlgorithm::SHAPE_INDEX:
      return meshseg::ConvexityTest::ShapeIndex;
    case vtkMeshSegMeshAlgorithm::DIHEDRAL_ANGLE:
      break;
  }
  return meshseg::ConvexityTest::DihedralAngle;
}

int FromCore(meshseg::GeodesicMethod method)
{
  switch (method)
  {
    case meshseg::GeodesicMethod::Heat:
      return vtkMeshSegMeshAlgorithm::HEAT;
    case meshseg::GeodesicMethod::Dijkstra:
      return vtkMeshSegMeshAlgorithm::DIJKSTRA;
    case meshseg::GeodesicMethod::Exact:
      break;
  }
  return vtkMeshSegMeshAlgorithm::EXACT;
}

int FromCore(meshseg::AverageGeodesicMode mode)
{
  return mode == meshseg::AverageGeodesicMode::All ? vtkMeshSegMeshAlgorithm::ALL
                                                   : vtkMeshSegMeshAlgorithm::SAMPLED;
}

int FromCore(meshseg::PathMode mode)
{
  return mode == meshseg::PathMode::ShortestPathThenCost
    ? vtkMeshSegMeshAlgorithm::SHORTEST_PATH_THEN_COST
    : vtkMeshSegMeshAlgorithm::COST_AS_EDGE_WEIGHT;
}

int FromCore(meshseg::LengthTerm term)
{
  return term == meshseg::LengthTerm::Printed ? vtkMeshSegMeshAlgorithm::PRINTED
                                              : vtkMeshSegMeshAlgorithm::SCALED_EDGE_LENGTH;
}

int FromCore(meshseg::ConvexityTest test)
{
  switch (test)
  {
    case meshseg::ConvexityTest::MeanCurvature:
      return vtkMeshSegMeshAlgorithm::MEAN_CURVATURE;
    case meshseg::ConvexityTest::ShapeIndex:
      return vtkMeshSegMeshAlgorithm::SHAPE_INDEX;
    case meshseg::ConvexityTest::DihedralAngle:
      break;
  }
  return vtkMeshSegMeshAlgorithm::DIHEDRAL_ANGLE;
}

meshseg::FeaturePointOptions FeaturePointOptionsOf(
  int mode, int numberOfSamples, int geodesicMethod, int numberOfThreads, int proxyFaces)
{
  meshseg::FeaturePointOptions o;
  o.Mode = ToCore(static_cast<vtkMeshSegMeshAlgorithm::FeaturePointModes>(mode));
  o.NumberOfSamples = numberOfSamples;
  o.Method = ToCore(static_cast<vtkMeshSegMeshAlgorithm::GeodesicMethods>(geodesicMethod));
  o.NumberOfThreads = numberOfThreads;
  o.ProxyFaces = proxyFaces;
  return o;
}
}
