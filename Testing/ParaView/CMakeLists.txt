# SPDX-License-Identifier: BSD-3-Clause
# The MeshSeg plugin loaded in pvbatch (a filter/reader applied and checked).
find_program(MESHSEG_PVBATCH pvbatch)
if (MESHSEG_PVBATCH)
  add_test(NAME MeshSegParaView-LoadPlugin
    COMMAND "${MESHSEG_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestLoadPlugin.py")
  set_tests_properties(MeshSegParaView-LoadPlugin PROPERTIES
    LABELS "paraview"
    ENVIRONMENT "MESHSEG_PLUGIN=${MESHSEG_PLUGIN_FILE};MESHSEG_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../../Data;MESHSEG_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary;${MESHSEG_PRELOAD_ENV}")
  add_test(NAME MeshSegParaView-PLYReader
    COMMAND "${MESHSEG_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestPLYReader.py")
  set_tests_properties(MeshSegParaView-PLYReader PROPERTIES
    LABELS "paraview;robustness"
    ENVIRONMENT "MESHSEG_PLUGIN=${MESHSEG_PLUGIN_FILE};MESHSEG_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary;${MESHSEG_PRELOAD_ENV}")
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
  # The Number Of Segments slider: only the cut of the hierarchy runs again.
  add_test(NAME MeshSegParaView-SegmentCountCache
    COMMAND "${MESHSEG_PVBATCH}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestSegmentCountCache.py")
  set_tests_properties(MeshSegParaView-SegmentCountCache PROPERTIES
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

# Client-server and MPI. The environment lets Open MPI run as root and with
# more ranks than cores (other MPIs ignore it).
find_program(MESHSEG_PVSERVER pvserver)
find_program(MESHSEG_PVPYTHON pvpython)
find_program(MESHSEG_MPIEXEC NAMES mpiexec mpirun)
set(_meshseg_pv_env
  "MESHSEG_PLUGIN=${MESHSEG_PLUGIN_FILE}"
  "MESHSEG_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../../Data"
  "PYTHONPATH=${MESHSEG_PYTHONPATH}"
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1"
  ${MESHSEG_PRELOAD_ENV})
# A test that only says why it cannot run (CTest shows it as skipped).
function (meshseg_skipped_test name reason)
  add_test(NAME "${name}" COMMAND "${CMAKE_COMMAND}" -E echo "SKIPPED: ${reason}")
  set_tests_properties("${name}" PROPERTIES LABELS "paraview" SKIP_REGULAR_EXPRESSION "SKIPPED:")
endfunction ()

# Abort from the GUI (TestGUIAbort.py says what is checked): GUIAbort and
# GUIAbortApply abort Point Guided Segmentation at a fixed progress through
# the test hook of Filters/vtkMeshSegProgress.h (deterministic); GUIAbortClick
# has a test plugin (AbortClicker/, never installed) click the status bar's
# abort button while it runs on a Loop-subdivided animal (96k faces). Needs
# the plugin's GUI part (Qt 5 development files, see Plugin/CMakeLists.txt).
if (MESHSEG_PARAVIEW AND MESHSEG_PARAVIEW_GUI)
  # Built by its own folder, excluded from `all` and so from the install
  # (cmake --install skips such folders); a target of `all` builds it.
  add_subdirectory(TestPlugins EXCLUDE_FROM_ALL)
  add_custom_target(MeshSegTestPlugins ALL)
  add_dependencies(MeshSegTestPlugins MeshSegTestAbortClicker)
  set(_meshseg_clicker
    "${CMAKE_BINARY_DIR}/lib/paraview-test-plugins/MeshSegTestAbortClicker/MeshSegTestAbortClicker.so")
  # GUIAbort: paraview.simple in the GUI; GUIAbortApply: the clicks replayed
  # by ParaView's test player, Apply again after the abort; GUIAbortClick:
  # paraview.simple, the abort button clicked.
  foreach (_mode IN ITEMS script apply click)
    if (_mode STREQUAL "script")
      set(_name MeshSegParaView-GUIAbort)
    elseif (_mode STREQUAL "apply")
      set(_name MeshSegParaView-GUIAbortApply)
    else ()
      set(_name MeshSegParaView-GUIAbortClick)
    endif ()
    add_test(NAME ${_name}
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestGUIAbort.py" ${_mode}
        "${MESHSEG_PARAVIEW}" "${MESHSEG_PLUGIN_FILE}" "${_meshseg_clicker}"
        "${CMAKE_CURRENT_SOURCE_DIR}/../../Data" "${CMAKE_BINARY_DIR}/Testing/Temporary/GUI")
    set_tests_properties(${_name} PROPERTIES
      LABELS "paraview;gui"
      ENVIRONMENT "${MESHSEG_PRELOAD_ENV}"
      TIMEOUT 300)
  endforeach ()
elseif (MESHSEG_PARAVIEW)
  foreach (_name IN ITEMS MeshSegParaView-GUIAbort MeshSegParaView-GUIAbortApply MeshSegParaView-GUIAbortClick)
    meshseg_skipped_test(${_name}
      "the plugin was built without its GUI part (see the CMake message MeshSeg: ... GUI part; Debian: bash Scripts/setup-debian.sh)")
  endforeach ()
endif ()

# pvserver on a free loopback port, pvpython client (RunWithServer.py starts
# the server, waits for it to listen, always stops it, and has time limits).
if (MESHSEG_PVSERVER AND MESHSEG_PVPYTHON)
  add_test(NAME MeshSegParaView-ClientServer
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunWithServer.py"
      --pvserver "${MESHSEG_PVSERVER}" --pvpython "${MESHSEG_PVPYTHON}" --timeout 150
      "${CMAKE_CURRENT_SOURCE_DIR}/TestClientServer.py")
  set_tests_properties(MeshSegParaView-ClientServer PROPERTIES
    LABELS "paraview" TIMEOUT 240 ENVIRONMENT "${_meshseg_pv_env}"
    FAIL_REGULAR_EXPRESSION "ERR\\|")
else ()
  meshseg_skipped_test(MeshSegParaView-ClientServer "pvserver or pvpython not found")
endif ()

# MPI: pvbatch on 2 ranks, and a pvserver on 2 ranks with a pvpython client.
if (MESHSEG_MPIEXEC AND MESHSEG_PVBATCH)
  add_test(NAME MeshSegParaView-MPISegmentation
    COMMAND "${MESHSEG_MPIEXEC}" -n 2 "${MESHSEG_PVBATCH}" --mpi --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestMPISegmentation.py")
  set_tests_properties(MeshSegParaView-MPISegmentation PROPERTIES
    LABELS "paraview;mpi" TIMEOUT 240 PROCESSORS 2 ENVIRONMENT "${_meshseg_pv_env}"
    FAIL_REGULAR_EXPRESSION "ERR\\|")
else ()
  meshseg_skipped_test(MeshSegParaView-MPISegmentation
    "mpiexec not found (Debian: apt-get install mpi-default-bin)")
endif ()
# The batch of Examples/Python/batch_segment.py on 2 ranks against meshseg batch.
if (MESHSEG_MPIEXEC AND MESHSEG_PVBATCH)
  add_test(NAME MeshSegParaView-MPIBatch
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestMPIBatch.py" "${MESHSEG_MPIEXEC}"
      "${MESHSEG_PVBATCH}" "$<TARGET_FILE:meshseg>" "${CMAKE_CURRENT_SOURCE_DIR}/../../Data"
      "${CMAKE_CURRENT_SOURCE_DIR}/../../Examples/Python" "${CMAKE_BINARY_DIR}/Testing/Temporary/mpi-batch")
  set_tests_properties(MeshSegParaView-MPIBatch PROPERTIES
    LABELS "paraview;mpi" TIMEOUT 300 PROCESSORS 2 ENVIRONMENT "${_meshseg_pv_env}")
else ()
  meshseg_skipped_test(MeshSegParaView-MPIBatch "mpiexec or pvbatch not found (Debian: apt-get install mpi-default-bin)")
endif ()
if (MESHSEG_MPIEXEC AND MESHSEG_PVSERVER AND MESHSEG_PVPYTHON)
  add_test(NAME MeshSegParaView-ClientServerMPI
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/RunWithServer.py"
      --pvserver "${MESHSEG_PVSERVER}" --pvpython "${MESHSEG_PVPYTHON}" --timeout 150
      --mpiexec "${MESHSEG_MPIEXEC}" --np 2
      "${CMAKE_CURRENT_SOURCE_DIR}/TestClientServer.py")
  set_tests_properties(MeshSegParaView-ClientServerMPI PROPERTIES
    LABELS "paraview;mpi" TIMEOUT 240 PROCESSORS 2 ENVIRONMENT "${_meshseg_pv_env}"
    FAIL_REGULAR_EXPRESSION "ERR\\|")
else ()
  meshseg_skipped_test(MeshSegParaView-ClientServerMPI
    "mpiexec, pvserver or pvpython not found (Debian: apt-get install mpi-default-bin)")
endif ()
