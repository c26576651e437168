# SPDX-License-Identifier: BSD-3-Clause
# Tests of meshseg_core (Python/), from Debian's /usr/bin/python3 with
# PYTHONPATH set to the module's own build folder (and, for the comparison
# with the VTK path, the `meshseg` package's).
set(_meshseg_core_env "PYTHONPATH=${MESHSEG_CORE_PYTHONPATH}" ${MESHSEG_PRELOAD_ENV})
add_test(NAME MeshSegCorePython-TestCoreModule
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestCoreModule.py"
    "${PROJECT_SOURCE_DIR}/Data")
add_test(NAME MeshSegCorePython-TestCoreIsolation
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestCoreIsolation.py" "${MESHSEG_CORE_PYTHONPATH}")
set_tests_properties(MeshSegCorePython-TestCoreModule MeshSegCorePython-TestCoreIsolation PROPERTIES
  ENVIRONMENT "${_meshseg_core_env}" LABELS "core-python" TIMEOUT 300)

if (NOT MESHSEG_CORE_ONLY)
  # Both paths: the VTK package and this module.
  add_test(NAME MeshSegCorePython-TestSameLabels
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestSameLabels.py" "${MESHSEG_SHARED_DIR}")
  set_tests_properties(MeshSegCorePython-TestSameLabels PROPERTIES
    ENVIRONMENT "PYTHONPATH=${MESHSEG_CORE_PYTHONPATH}:${MESHSEG_PYTHONPATH};${MESHSEG_PRELOAD_ENV}"
    LABELS "core-python;benchmark-data" SKIP_RETURN_CODE 77 TIMEOUT 600)
endif ()
