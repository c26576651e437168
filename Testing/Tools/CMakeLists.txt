# SPDX-License-Identifier: BSD-3-Clause
# Tests of the meshseg command-line tool, driven by a Python script (standard
# library only) that runs the built binary.
add_test(NAME MeshSegTool-cli
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py"
          "$<TARGET_FILE:meshseg>" "${CMAKE_CURRENT_SOURCE_DIR}/../../Data"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/cli")
set_tests_properties(MeshSegTool-cli PROPERTIES LABELS "tool"
  ENVIRONMENT "MESHSEG_SHARED_DIR=${MESHSEG_SHARED_DIR};${MESHSEG_RENDER_ENV}")

# meshseg benchmark on a benchmark folder of three synthetic meshes made by the
# test (renders the charts and the contact sheet: runs under Xvfb).
add_test(NAME MeshSegTool-benchmark
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_benchmark.py"
          "$<TARGET_FILE:meshseg>" "${CMAKE_BINARY_DIR}/Testing/Temporary/benchmark")
set_tests_properties(MeshSegTool-benchmark PROPERTIES LABELS "tool")
if (MESHSEG_RENDER_ENV)
  set_property(TEST MeshSegTool-benchmark APPEND PROPERTY ENVIRONMENT "${MESHSEG_RENDER_ENV}")
endif ()

# meshseg batch: jobs, resumption, a bad mesh, --split.
add_test(NAME MeshSegTool-batch
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_batch.py"
          "$<TARGET_FILE:meshseg>" "${CMAKE_CURRENT_SOURCE_DIR}/../../Data"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/batch")
set_tests_properties(MeshSegTool-batch PROPERTIES LABELS "tool" PROCESSORS 2)

# meshseg batch killed mid-run with its workers, then started again.
add_test(NAME MeshSegTool-batch-resume
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_batch_resume.py"
          "$<TARGET_FILE:meshseg>" "${CMAKE_CURRENT_SOURCE_DIR}/../../Data"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/batch-resume")
set_tests_properties(MeshSegTool-batch-resume PROPERTIES LABELS "tool" TIMEOUT 300)

# Seeded byte mutants of valid PLY files through `meshseg info`: status 0 or
# 1, never a signal or a hang (mutants.py makes them).
add_test(NAME MeshSegTool-mutants
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_mutants.py"
          "$<TARGET_FILE:meshseg>" "${CMAKE_CURRENT_SOURCE_DIR}/../../Data"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/mutants")
set_tests_properties(MeshSegTool-mutants PROPERTIES LABELS "tool;robustness" TIMEOUT 120)
