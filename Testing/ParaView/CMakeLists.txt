# SPDX-License-Identifier: BSD-3-Clause
# The MeshSeg plugin loaded in pvbatch (a filter/reader applied and checked).
find_program(MESHSEG_PVBATCH pvbatch)
if (MESHSEG_PVBATCH)
  add_test(NAME MeshSegParaView-LoadPlugin
    COMMAND "${MESHSEG_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestLoadPlugin.py")
  set_tests_properties(MeshSegParaView-LoadPlugin PROPERTIES
    LABELS "paraview"
    ENVIRONMENT "MESHSEG_PLUGIN=${MESHSEG_PLUGIN_FILE};MESHSEG_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../../Data;MESHSEG_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary;${MESHSEG_PRELOAD_ENV}")
  add_test(NAME MeshSegParaView-ProxyDefaults
    COMMAND "${MESHSEG_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestProxyDefaults.py")
  set_tests_properties(MeshSegParaView-ProxyDefaults PROPERTIES
    LABELS "paraview"
    ENVIRONMENT "MESHSEG_PLUGIN=${MESHSEG_PLUGIN_FILE};PYTHONPATH=${MESHSEG_PYTHONPATH};${MESHSEG_PRELOAD_ENV}")
  # Colouring and seed glyphs after Show, as the GUI's Apply makes them.
  add_test(NAME MeshSegParaView-DisplayDefaults
    COMMAND "${MESHSEG_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestDisplayDefaults.py")
  set_tests_properties(MeshSegParaView-DisplayDefaults PROPERTIES
    LABELS "paraview"
    ENVIRONMENT "MESHSEG_PLUGIN=${MESHSEG_PLUGIN_FILE};MESHSEG_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../../Data;${MESHSEG_PRELOAD_ENV}")
endif ()
