# SPDX-License-Identifier: BSD-3-Clause
# A project outside MeshSeg that uses the installed core's CMake package, as
# a user's would: find_package(MeshSegCore) and link MeshSeg::Core (no VTK).
cmake_minimum_required(VERSION 3.16)
project(MeshSegCoreConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(MeshSegCore 0.1 REQUIRED)
add_executable(segment_mesh_core segment_mesh_core.cxx)
target_link_libraries(segment_mesh_core PRIVATE MeshSeg::Core)
