# SPDX-License-Identifier: BSD-3-Clause
# C++ tests of the VTK filters. Image tests compare with plain PNG baselines in
# Testing/Data/Baseline/<Test>.png; NO_VALID marks tests without an image.
vtk_add_test_cxx(MeshSegFiltersCxxTests tests
  TestOFFReader.cxx,NO_VALID
  TestPLYReader.cxx,NO_VALID
  TestMeshReader.cxx,NO_VALID
  TestMeshReaderVTPSizes.cxx,NO_VALID
  TestMeshReaderLegacySizes.cxx,NO_VALID
  TestGeometryFilters.cxx,NO_VALID
  TestSegmentationFilters.cxx,NO_VALID
  TestDistributedMesh.cxx,NO_VALID
  TestConcurrentFilters.cxx,NO_VALID
  TestSegmentColors.cxx,NO_VALID
  TestRealLikeMeshes.cxx,NO_VALID
  TestSplitSegments.cxx,NO_VALID
  TestLargeMeshAbort.cxx,NO_VALID
  TestOFFReaderRender.cxx
  TestCurvaturesRender.cxx
  TestGeodesicDistanceRender.cxx
  TestPointGuidedSegmentationRender.cxx
  TestSeedSelectionRender.cxx
  )
vtk_test_cxx_executable(MeshSegFiltersCxxTests tests
  RENDERING_FACTORY)
# TestLargeMeshAbort reads the pipeline's stage table (meshseg/Pipeline.h, a
# header of the core; nothing of the core is linked for it).
target_link_libraries(MeshSegFiltersCxxTests PRIVATE Eigen3::Eigen)
target_include_directories(MeshSegFiltersCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
# TestDistributedMesh calls a private class of the module
# (vtkMeshSegDistributedMesh.h, found through the module's include path).
# The bundled meshes and scratch files are passed by path.
foreach (_t IN ITEMS TestOFFReader TestMeshReader TestMeshReaderVTPSizes TestMeshReaderLegacySizes TestSplitSegments TestGeometryFilters TestSegmentationFilters TestRealLikeMeshes TestConcurrentFilters TestOFFReaderRender TestCurvaturesRender TestGeodesicDistanceRender TestPointGuidedSegmentationRender TestSeedSelectionRender)
  set_property(TEST "MeshSeg::FiltersCxx-${_t}" APPEND PROPERTY
    ENVIRONMENT "MESHSEG_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../../Data;MESHSEG_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary")
  if (_t MATCHES "Render$" AND MESHSEG_RENDER_ENV)
    set_property(TEST "MeshSeg::FiltersCxx-${_t}" APPEND PROPERTY ENVIRONMENT "${MESHSEG_RENDER_ENV}")
  endif ()
endforeach ()
