# SPDX-License-Identifier: BSD-3-Clause
# Declares module MeshSeg::Filters. Included from Filters/CMakeLists.txt
# (standalone build) or from the root CMakeLists.txt (Remote-module build
# inside a VTK source tree). MESHSEG_MODULE_SOURCE_DIR is this folder.

# The VTK-free core (Eigen only), linked privately into the module.
add_subdirectory("${MESHSEG_MODULE_SOURCE_DIR}/Core" "${CMAKE_CURRENT_BINARY_DIR}/MeshSegCore")

set(classes
  vtkMeshSegCurvatures
  vtkMeshSegFeaturePoints
  vtkMeshSegGeodesicDistance
  vtkMeshSegMeshAlgorithm
  vtkMeshSegOFFReader
  vtkMeshSegPointGuidedSegmentation
  vtkMeshSegSeedSelection
  vtkMeshSegSegmentation
  vtkMeshSegSegmentationMetrics
  )
list(TRANSFORM classes PREPEND "${MESHSEG_MODULE_SOURCE_DIR}/")

# Private helpers, not wrapped.
set(private_sources "${MESHSEG_MODULE_SOURCE_DIR}/vtkMeshSegInternal.cxx")
set(private_headers "${MESHSEG_MODULE_SOURCE_DIR}/vtkMeshSegInternal.h")

vtk_module_add_module(MeshSeg::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(MeshSeg::Filters
  PUBLIC "$<BUILD_INTERFACE:${MESHSEG_MODULE_SOURCE_DIR}>")
vtk_module_link(MeshSeg::Filters
  PRIVATE MeshSegCore)
vtk_module_definitions(MeshSeg::Filters
  PRIVATE "MESHSEG_VERSION=\"${MeshSeg_VERSION}\"")
