# SPDX-License-Identifier: BSD-3-Clause
# MeshSegBenchmarkLibrary: the Princeton Segmentation Benchmark's data layout
# (manifest, .seg files) and its scoring (means over humans and models, the
# anchors, per-category groups), for `meshseg benchmark` and `evaluate`, the
# measurement programs of Benchmarks/ and the tests. VTK-free, static.
add_library(MeshSegBenchmarkLibrary STATIC
  meshsegbench/Data.cxx
  meshsegbench/Scores.cxx)
target_include_directories(MeshSegBenchmarkLibrary PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(MeshSegBenchmarkLibrary PUBLIC MeshSegCore)
set_target_properties(MeshSegBenchmarkLibrary PROPERTIES POSITION_INDEPENDENT_CODE ON)
