# SPDX-License-Identifier: BSD-3-Clause
# MeshSegTestSupport: what the tests and the benchmarks share and the product
# does not (synthetic meshes, shapes with known parts, the data folders).
# Header-only, over the VTK-free core; `meshseg/testing/TestSupport.h`
# includes all of it.
add_library(MeshSegTestSupport INTERFACE)
target_include_directories(MeshSegTestSupport INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(MeshSegTestSupport INTERFACE MeshSegCore)
# Where the repository's Data/ folder and, beside the repository, ../shared are.
target_compile_definitions(MeshSegTestSupport INTERFACE "MESHSEG_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
