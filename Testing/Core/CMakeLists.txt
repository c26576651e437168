# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of the VTK-free core (GoogleTest), one executable per header.
find_package(GTest REQUIRED)
include(GoogleTest)
set(meshseg_core_tests
  TestBoundaryRefinement
  TestClean
  TestCoarseProxy
  TestCurvature
  TestFeaturePoints
  TestGeodesic
  TestHeatGeodesic
  TestKnownParts
  TestParallel
  TestPipeline
  TestResolution
  TestSampleSeeds
  TestSeeds
  TestSegmenter
  TestSegmentation
  TestSegmentHierarchy
  TestSegmentationMetrics
  TestShortestPaths
  TestSmoothing
  TestBenchmarkLibrary
  TestTopology
  TestTriangulationInvariance
  TestMergeOrder)
foreach (_t IN LISTS meshseg_core_tests)
  add_executable(MeshSegCore${_t} ${_t}.cxx)
  target_link_libraries(MeshSegCore${_t} PRIVATE MeshSegCore MeshSegTestSupport
    GTest::gtest GTest::gtest_main)
  # One CTest test per GoogleTest case, so that a case that skips itself
  # (GTEST_SKIP, e.g. benchmark data absent) is reported as skipped alone.
  gtest_discover_tests(MeshSegCore${_t}
    TEST_PREFIX "MeshSegCore."
    DISCOVERY_MODE PRE_TEST
    PROPERTIES
      ENVIRONMENT "MESHSEG_SHARED_DIR=${MESHSEG_SHARED_DIR}"
      SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
      LABELS "core")
endforeach ()
