# SPDX-License-Identifier: BSD-3-Clause
# Declares module MeshSeg::Filters. Included from Filters/CMakeLists.txt
# (standalone build) or from the root CMakeLists.txt (Remote-module build
# inside a VTK source tree). MESHSEG_MODULE_SOURCE_DIR is this folder.

# The VTK-free core (Eigen only), linked privately into the module.
add_subdirectory("${MESHSEG_MODULE_SOURCE_DIR}/Core" "${CMAKE_CURRENT_BINARY_DIR}/MeshSegCore")

set(classes
  vtkMeshSegCurvatures
  vtkMeshSegFeaturePoints
  vtkMeshSegFileReader
  vtkMeshSegGeodesicDistance
  vtkMeshSegMeshAlgorithm
  vtkMeshSegMeshReader
  vtkMeshSegOFFReader
  vtkMeshSegPLYReader
  vtkMeshSegPointGuidedSegmentation
  vtkMeshSegSeedSelection
  vtkMeshSegSegmentColors
  vtkMeshSegSegmentation
  vtkMeshSegSegmentationMetrics
  vtkMeshSegSplitSegments
  vtkMeshSegValidateMesh
  )
list(TRANSFORM classes PREPEND "${MESHSEG_MODULE_SOURCE_DIR}/")

# Private helpers, not wrapped, one concern each: conversion to the core's
# mesh, the mesh-to-input mapping of results, the output arrays, the shared
# filter glue (ports, options), progress and abort, the distributed (MPI)
# execution; the PLY reader's header (VTK-free), value decoding (VTK-free)
# and data; the read path's .vtp reader and its bound on what an XML data
# array holds; the read path's check of a legacy file's sizes, its reading
# of the file and of an array's metadata as vtkDataReader does.
set(private_names
  vtkMeshSegCoreMesh
  vtkMeshSegDistributedMesh
  vtkMeshSegFilterSupport
  vtkMeshSegInputMapping
  vtkMeshSegLegacyInput
  vtkMeshSegLegacyMetadata
  vtkMeshSegLegacySizes
  vtkMeshSegOutputArrays
  vtkMeshSegPLYHeader
  vtkMeshSegPLYMesh
  vtkMeshSegPLYValues
  vtkMeshSegProgress
  vtkMeshSegXMLArrayData
  vtkMeshSegXMLPolyDataReader
  )
set(private_sources ${private_names} vtkMeshSegDistributedMeshMerge)
list(TRANSFORM private_sources PREPEND "${MESHSEG_MODULE_SOURCE_DIR}/")
list(TRANSFORM private_sources APPEND ".cxx")
set(private_headers ${private_names})
list(TRANSFORM private_headers PREPEND "${MESHSEG_MODULE_SOURCE_DIR}/")
list(TRANSFORM private_headers APPEND ".h")
list(APPEND private_headers # header only
  "${MESHSEG_MODULE_SOURCE_DIR}/vtkMeshSegLegacyTypes.h"
  "${MESHSEG_MODULE_SOURCE_DIR}/vtkMeshSegPolygonCells.h"
  "${MESHSEG_MODULE_SOURCE_DIR}/vtkMeshSegWordScanner.h")

vtk_module_add_module(MeshSeg::Filters
  CLASSES ${classes}
  HEADERS "${MESHSEG_MODULE_SOURCE_DIR}/vtkMeshSegPropertyMacros.h"
  # Header only, for the module and the meshseg tool: the first error of a VTK object.
  NOWRAP_HEADERS "${MESHSEG_MODULE_SOURCE_DIR}/vtkMeshSegErrorObserver.h"
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(MeshSeg::Filters
  PUBLIC "$<BUILD_INTERFACE:${MESHSEG_MODULE_SOURCE_DIR}>")
vtk_module_link(MeshSeg::Filters
  PRIVATE MeshSegCore)
vtk_module_definitions(MeshSeg::Filters
  PRIVATE "MESHSEG_VERSION=\"${MeshSeg_VERSION}\"")
