# SPDX-License-Identifier: BSD-3-Clause
# Added by vtk_module_build() for module MeshSeg::Filters (its test folder).
add_subdirectory(Cxx)
if (MESHSEG_STANDALONE)
  if (MESHSEG_WRAP_PYTHON)
    add_subdirectory(Python)
  endif ()
  add_subdirectory(Core)
  add_subdirectory(Tools)
  if (MESHSEG_HAVE_PARAVIEW)
    add_subdirectory(ParaView)
  endif ()
endif ()

# The install: into a temporary prefix, then used from there (Install/).
# Not in the sanitizer build: an outside program would need the ASan runtime.
if (MESHSEG_STANDALONE AND MESHSEG_WRAP_PYTHON AND MESHSEG_HAVE_PARAVIEW AND NOT MESHSEG_ENABLE_SANITIZERS)
  find_program(MESHSEG_INSTALL_TEST_PVBATCH NAMES pvbatch)
  add_test(NAME MeshSegInstall
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Install/test_install.py"
      "${CMAKE_COMMAND}" "${CMAKE_BINARY_DIR}" "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/Testing/Temporary/install"
      "${Python3_EXECUTABLE}" "${MESHSEG_INSTALL_TEST_PVBATCH}")
  set_tests_properties(MeshSegInstall PROPERTIES LABELS "install" TIMEOUT 600 PROCESSORS 2)
endif ()

# The layers: nothing includes from Testing/ or Benchmarks/ outside them, the
# product nothing of Support/, the core nothing of VTK (Layers/).
add_test(NAME MeshSegLayers
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Layers/check_layers.py" "${CMAKE_SOURCE_DIR}")
add_test(NAME MeshSegLayers-Check
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Layers/test_check_layers.py")
set_tests_properties(MeshSegLayers MeshSegLayers-Check PROPERTIES LABELS "layers")
