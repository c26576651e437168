# SPDX-License-Identifier: BSD-3-Clause
# The core-only build (cmake -DMESHSEG_CORE_ONLY=ON), included by the root
# CMakeLists.txt before it looks for ParaView or VTK, which this build never
# does: the VTK-free core (Filters/Core) with its headers and its CMake
# package MeshSegCore, the numpy-only Python module meshseg_core (Python/),
# the core's GoogleTest tests, meshseg_core's tests and the layering check.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(MESHSEG_INSTALL_CORE ON)
add_subdirectory(Filters/Core)
if (MESHSEG_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
if (BUILD_TESTING)
  add_subdirectory(Support)
  add_subdirectory(Testing/Core)
  if (TARGET meshseg_core_python)
    add_subdirectory(Testing/CorePython)
  endif ()
  add_test(NAME MeshSegLayers
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Testing/Layers/check_layers.py"
      "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(MeshSegLayers PROPERTIES LABELS "layers")
endif ()
message(STATUS "MeshSeg: core-only build (no VTK, no ParaView)")
