# SPDX-License-Identifier: BSD-3-Clause
# MeshSegCore: the mathematics of MeshSeg, free of VTK types (Eigen 3 and the
# standard library only). Static and position independent, linked privately
# into the VTK module and used directly by the core unit tests.
if (NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif ()

set(meshseg_core_sources
  BenchmarkData.cxx
  BenchmarkScores.cxx
  BoundaryRefinement.cxx
  Clean.cxx
  CoarseProxy.cxx
  ConnectedSegments.cxx
  Curvature.cxx
  DijkstraGeodesic.cxx
  EdgeCost.cxx
  ExactGeodesic.cxx
  FaceLabels.cxx
  FeaturePoints.cxx
  Geodesic.cxx
  HeatGeodesic.cxx
  IntrinsicDelaunay.cxx
  LongEdgeRefinement.cxx
  MaxFlow.cxx
  OFFFile.cxx
  Pipeline.cxx
  ProxyFeaturePoints.cxx
  RegionGraph.cxx
  SampleSeeds.cxx
  SegmentHierarchy.cxx
  SegmentAssignment.cxx
  Seeds.cxx
  Segmenter.cxx
  Segmentation.cxx
  Smoothing.cxx
  SegmentationMetrics.cxx
  ShortestPaths.cxx
  Topology.cxx
  UnionFind.cxx
  Version.cxx)

add_library(MeshSegCore STATIC ${meshseg_core_sources})
target_include_directories(MeshSegCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(MeshSegCore PUBLIC Eigen3::Eigen)
target_compile_features(MeshSegCore PUBLIC cxx_std_17)
set_target_properties(MeshSegCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
if (DEFINED MeshSeg_VERSION)
  target_compile_definitions(MeshSegCore PRIVATE "MESHSEG_CORE_VERSION=\"${MeshSeg_VERSION}\"")
endif ()
