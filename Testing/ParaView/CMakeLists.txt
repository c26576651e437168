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

# The ParaView GUI itself, under the X server of Scripts/test.sh (xvfb-run):
# pictures of its render view compared with Testing/Data/Baseline/TestGUI*.png
# (TestGUI.py).
find_program(MESHSEG_PARAVIEW paraview)
if (MESHSEG_PARAVIEW)
  # GUI: paraview.simple in the GUI; GUIApply: the clicks (Apply, Filters menu)
  # replayed by ParaView's test player. In the sanitizer build the GUI gets
  # the ASan runtime preloaded, as pvbatch does.
  foreach (_mode IN ITEMS script apply)
    if (_mode STREQUAL "script")
      set(_name MeshSegParaView-GUI)
      set(_baseline TestGUISegmentAnimal.png)
    else ()
      set(_name MeshSegParaView-GUIApply)
      set(_baseline TestGUIApplySegmentAnimal.png)
    endif ()
    add_test(NAME ${_name}
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestGUI.py" ${_mode}
        "${MESHSEG_PARAVIEW}" "${MESHSEG_PLUGIN_FILE}" "${CMAKE_CURRENT_SOURCE_DIR}/../../Data"
        "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/${_baseline}"
        "${CMAKE_BINARY_DIR}/Testing/Temporary/GUI")
    set_tests_properties(${_name} PROPERTIES
      LABELS "paraview;gui"
      ENVIRONMENT "${MESHSEG_PRELOAD_ENV}"
      TIMEOUT 300)
  endforeach ()
endif ()
