# SPDX-License-Identifier: BSD-3-Clause
# Python tests: the `meshseg` package from Debian's /usr/bin/python3 (and from
# pvpython when ParaView is there), with PYTHONPATH set to the build's package
# folder as the README documents.
set(_meshseg_py_env
  "PYTHONPATH=${MESHSEG_PYTHONPATH}"
  "MESHSEG_DATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/../../Data"
  "MESHSEG_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary"
  ${MESHSEG_PRELOAD_ENV})
foreach (_t IN ITEMS TestPythonImport TestSegmentationMetrics TestDocumentedDefaults TestReadMesh)
  add_test(NAME MeshSegPython-${_t}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${_t}.py")
  set_tests_properties(MeshSegPython-${_t} PROPERTIES ENVIRONMENT "${_meshseg_py_env}" LABELS "python")
  if (MESHSEG_HAVE_PARAVIEW)
    find_program(MESHSEG_PVPYTHON pvpython)
    if (MESHSEG_PVPYTHON)
      add_test(NAME MeshSegPython-${_t}-pvpython
        COMMAND "${MESHSEG_PVPYTHON}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/${_t}.py")
      set_tests_properties(MeshSegPython-${_t}-pvpython PROPERTIES ENVIRONMENT "${_meshseg_py_env}" LABELS "python")
    endif ()
  endif ()
endforeach ()

# The abort test hook of vtkMeshSegProgress.h (set in the environment).
add_test(NAME MeshSegPython-TestAbortHook
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestAbortHook.py")
set_tests_properties(MeshSegPython-TestAbortHook PROPERTIES LABELS "python" ENVIRONMENT
  "${_meshseg_py_env};MESHSEG_TEST_ABORT_AT=0.3;MESHSEG_TEST_ABORT_CLASS=vtkMeshSegPointGuidedSegmentation")

# meshseg.segment (numpy) against the tool, from both interpreters.
add_test(NAME MeshSegPython-TestNumpySegment
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestNumpySegment.py" "$<TARGET_FILE:meshseg>")
set_tests_properties(MeshSegPython-TestNumpySegment PROPERTIES ENVIRONMENT "${_meshseg_py_env}" LABELS "python")
if (MESHSEG_PVPYTHON)
  add_test(NAME MeshSegPython-TestNumpySegment-pvpython
    COMMAND "${MESHSEG_PVPYTHON}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestNumpySegment.py"
      "$<TARGET_FILE:meshseg>")
  set_tests_properties(MeshSegPython-TestNumpySegment-pvpython PROPERTIES ENVIRONMENT "${_meshseg_py_env}" LABELS "python")
endif ()

# The scripts of Examples/Python, each run as the README says (PYTHONPATH set
# to the build's package folder), writing into the build tree.
set(_meshseg_examples_dir "${CMAKE_CURRENT_SOURCE_DIR}/../../Examples/Python")
foreach (_e IN ITEMS segment_animal picked_seeds evaluate_against_truth)
  add_test(NAME MeshSegExample-${_e}
    COMMAND "${Python3_EXECUTABLE}" "${_meshseg_examples_dir}/${_e}.py"
      "${CMAKE_BINARY_DIR}/Testing/Temporary/Examples/python3")
  set_tests_properties(MeshSegExample-${_e} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${MESHSEG_PYTHONPATH};${MESHSEG_PRELOAD_ENV}" LABELS "python;example")
  if (MESHSEG_PVPYTHON)
    add_test(NAME MeshSegExample-${_e}-pvpython
      COMMAND "${MESHSEG_PVPYTHON}" --force-offscreen-rendering "${_meshseg_examples_dir}/${_e}.py"
        "${CMAKE_BINARY_DIR}/Testing/Temporary/Examples/pvpython")
    set_tests_properties(MeshSegExample-${_e}-pvpython PROPERTIES
      ENVIRONMENT "PYTHONPATH=${MESHSEG_PYTHONPATH};${MESHSEG_PRELOAD_ENV}" LABELS "python;example")
  endif ()
endforeach ()

# The bad-input corpus (Testing/Data/BadInput, made by its make_corpus.py):
# one test per case, through the reader, every filter and `meshseg segment`.
set(_meshseg_bad_dir "${CMAKE_CURRENT_SOURCE_DIR}/../Data/BadInput")
file(READ "${_meshseg_bad_dir}/cases.json" _meshseg_bad_json)
string(JSON _meshseg_bad_count LENGTH "${_meshseg_bad_json}")
math(EXPR _meshseg_bad_last "${_meshseg_bad_count} - 1")
foreach (_i RANGE ${_meshseg_bad_last})
  string(JSON _case MEMBER "${_meshseg_bad_json}" ${_i})
  add_test(NAME MeshSegBadInput-${_case}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBadInput.py" "${_case}"
      "$<TARGET_FILE:meshseg>" "${_meshseg_bad_dir}" "${CMAKE_BINARY_DIR}/Testing/Temporary/BadInput")
  set_tests_properties(MeshSegBadInput-${_case} PROPERTIES
    ENVIRONMENT "${_meshseg_py_env}" LABELS "python;robustness" TIMEOUT 120)
endforeach ()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_meshseg_bad_dir}/cases.json")

# Absurd parameters, through every filter and the tool.
add_test(NAME MeshSegBadParameters
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestBadParameters.py"
    "$<TARGET_FILE:meshseg>" "${CMAKE_CURRENT_SOURCE_DIR}/../../Data"
    "${CMAKE_BINARY_DIR}/Testing/Temporary/BadParameters")
set_tests_properties(MeshSegBadParameters PROPERTIES
  ENVIRONMENT "${_meshseg_py_env}" LABELS "python;robustness" TIMEOUT 300)

# A million faces with a single seed.
add_test(NAME MeshSegLargeSingleSeed
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestLargeSingleSeed.py")
set_tests_properties(MeshSegLargeSingleSeed PROPERTIES
  ENVIRONMENT "${_meshseg_py_env}" LABELS "python;robustness" TIMEOUT 600)
