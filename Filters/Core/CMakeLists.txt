# SPDX-License-Identifier: BSD-3-Clause
# MeshSegCore: the mathematics of MeshSeg, free of VTK types (Eigen 3 and the
# standard library only). Static and position independent, linked privately
# into the VTK module and into the Python extension meshseg_core (Python/),
# and used directly by the core unit tests. Static on purpose: each of its
# users is then a single self-contained file, found without a search path
# (the pip-installed extension above all), and the installed package has no
# shared library whose ABI would have to be kept.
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
  Parallel.cxx
  Pipeline.cxx
  ProxyFeaturePoints.cxx
  RegionGraph.cxx
  SampleSeeds.cxx
  SegmentHierarchy.cxx
  BoundaryWidening.cxx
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
add_library(MeshSeg::Core ALIAS MeshSegCore)
target_include_directories(MeshSegCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:include/MeshSeg>")
target_link_libraries(MeshSegCore PUBLIC Eigen3::Eigen)
target_compile_features(MeshSegCore PUBLIC cxx_std_17)
set_target_properties(MeshSegCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
if (DEFINED MeshSeg_VERSION)
  target_compile_definitions(MeshSegCore PRIVATE "MESHSEG_CORE_VERSION=\"${MeshSeg_VERSION}\"")
endif ()

# The CMake package MeshSegCore (find_package(MeshSegCore) gives
# MeshSeg::Core), installed by both builds as the install component `core`
# (the Debian package meshseg-core, CMake/MeshSegPackaging.cmake), with the
# licence in share/doc/meshseg-core (each Debian package has its own).
if (MESHSEG_INSTALL_CORE)
  include(CMakePackageConfigHelpers)
  set_target_properties(MeshSegCore PROPERTIES EXPORT_NAME Core)
  install(TARGETS MeshSegCore EXPORT MeshSegCoreTargets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT core)
  install(DIRECTORY meshseg/ DESTINATION "include/MeshSeg/meshseg" COMPONENT core
    FILES_MATCHING PATTERN "*.h")
  set(_meshseg_core_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/MeshSegCore")
  install(EXPORT MeshSegCoreTargets NAMESPACE MeshSeg:: DESTINATION "${_meshseg_core_cmake_dir}"
    COMPONENT core)
  configure_package_config_file("${PROJECT_SOURCE_DIR}/CMake/MeshSegCoreConfig.cmake.in"
    "${CMAKE_CURRENT_BINARY_DIR}/MeshSegCoreConfig.cmake" INSTALL_DESTINATION "${_meshseg_core_cmake_dir}")
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/MeshSegCoreConfigVersion.cmake"
    VERSION "${MeshSeg_VERSION}" COMPATIBILITY SameMinorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/MeshSegCoreConfig.cmake"
    "${CMAKE_CURRENT_BINARY_DIR}/MeshSegCoreConfigVersion.cmake" DESTINATION "${_meshseg_core_cmake_dir}"
    COMPONENT core)
  install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "share/doc/meshseg-core" COMPONENT core)
endif ()
