# SPDX-License-Identifier: BSD-3-Clause
# A project outside MeshSeg that uses its installed CMake package, as a user's
# would: find_package(MeshSeg) and link MeshSeg::Filters.
cmake_minimum_required(VERSION 3.16)
project(MeshSegConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(MeshSeg 0.1 REQUIRED)
add_executable(segment_mesh segment_mesh.cxx)
target_link_libraries(segment_mesh PRIVATE MeshSeg::Filters)
