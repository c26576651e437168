# SPDX-License-Identifier: BSD-3-Clause
# Checks that the root vtk.module is a valid module the way a VTK source tree
# uses a Remote module: scan the root vtk.module, build it with
# vtk_module_build (which adds the repository root as the module folder).
# Run by hand (see Documentation/Development.md, "Build arrangement"):
#   cmake -S Testing/RemoteModule -B /tmp/meshseg-remote -G Ninja \
#     -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk && cmake --build /tmp/meshseg-remote
cmake_minimum_required(VERSION 3.16)
project(MeshSegRemoteModuleCheck LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel
  CommonMisc FiltersCore FiltersGeneral IOCore IOGeometry IOLegacy IOXML IOXMLParser ParallelCore vtksys)
get_filename_component(_meshseg_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
vtk_module_scan(
  MODULE_FILES      "${_meshseg_root}/vtk.module"
  REQUEST_MODULES   MeshSeg::Filters
  PROVIDES_MODULES  _modules
  ENABLE_TESTS      OFF)
vtk_module_build(MODULES ${_modules} INSTALL_HEADERS OFF)
