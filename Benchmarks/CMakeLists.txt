# SPDX-License-Identifier: BSD-3-Clause
# Google Benchmark programs (speed is measured here, never in unit tests).
# Run from the build folder, e.g. bin/MeshSegBenchGeodesic; benchmark meshes
# are read from MESHSEG_SHARED_DIR (default ../shared beside the repository).
foreach (_b IN ITEMS BenchGeodesic BenchHeatGeodesic BenchSeeds)
  add_executable(MeshSeg${_b} ${_b}.cxx)
  target_link_libraries(MeshSeg${_b} PRIVATE MeshSegCore MeshSegTestSupport benchmark::benchmark)
endforeach ()

# Geometry on Loop-subdivided benchmark meshes (needs VTK for the OFF reader
# and vtkLoopSubdivisionFilter).
add_executable(MeshSegBenchGeometry BenchGeometry.cxx)
target_link_libraries(MeshSegBenchGeometry PRIVATE
  MeshSeg::Filters MeshSegCore MeshSegTestSupport VTK::FiltersModeling VTK::CommonDataModel benchmark::benchmark)

# Reading a 2M-face binary PLY: vtkMeshSegPLYReader against vtkPLYReader.
add_executable(MeshSegBenchReadPLY BenchReadPLY.cxx)
target_link_libraries(MeshSegBenchReadPLY PRIVATE
  MeshSeg::Filters VTK::IOPLY VTK::FiltersSources VTK::CommonDataModel benchmark::benchmark)

# The one-shot filter re-executed for a new NumberOfSegments only (the
# ParaView slider): the cut of the cached hierarchy, against a full run.
add_executable(MeshSegBenchSegmentCount BenchSegmentCount.cxx)
target_link_libraries(MeshSegBenchSegmentCount PRIVATE
  MeshSeg::Filters MeshSegTestSupport VTK::FiltersModeling VTK::CommonDataModel benchmark::benchmark)

# Measurement programs (plain main): MeasureSeeds (seed counts, Sampled vs
# All, Heat vs Exact), EvaluatePSB (the core pipeline's 1 - Rand index on
# the benchmark subset, per category, several configurations) and
# MeasureHeatAccuracy (heat against exact geodesics on every model).
foreach (_m IN ITEMS MeasureSeeds EvaluatePSB MeasureHeatAccuracy)
  add_executable(MeshSeg${_m} ${_m}.cxx)
  target_link_libraries(MeshSeg${_m} PRIVATE MeshSegCore MeshSegTestSupport)
endforeach ()
