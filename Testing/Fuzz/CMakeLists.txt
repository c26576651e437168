# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets (MESHSEG_ENABLE_FUZZING=ON, clang) or, in the other
# builds, the same fuzz functions linked with a small replay main, run by CTest
# on the committed corpus and regression inputs. See README.md here.
set(meshseg_fuzz_targets FuzzOFFReader FuzzPLYReader FuzzMeshReader FuzzSegmentation)
set(_meshseg_fuzz_names_FuzzOFFReader OFFReader)
set(_meshseg_fuzz_names_FuzzPLYReader PLYReader)
set(_meshseg_fuzz_names_FuzzMeshReader MeshReader)
set(_meshseg_fuzz_names_FuzzSegmentation Segmentation)

foreach (_t IN LISTS meshseg_fuzz_targets)
  # Inputs replayed by the tests: the seed corpus and the inputs of fixed
  # findings (a missing folder fails the test).
  set(_inputs
    "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_t}"
    "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${_t}")
  if (MESHSEG_ENABLE_FUZZING)
    set(_target ${_t})
    add_executable(${_target} ${_t}.cxx FuzzSupport.h FuzzReaderChecks.h)
    target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
    # libFuzzer's -runs=0 runs the given inputs once and stops.
    set(_command ${_target} -runs=0 ${_inputs})
  else ()
    set(_target ${_t}Replay)
    add_executable(${_target} ${_t}.cxx FuzzSupport.h FuzzReaderChecks.h FuzzReplayMain.cxx)
    set(_command ${_target} ${_inputs})
  endif ()
  target_link_libraries(${_target} PRIVATE
    MeshSeg::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
  if (BUILD_TESTING)
    add_test(NAME MeshSegFuzzReplay-${_meshseg_fuzz_names_${_t}} COMMAND ${_command})
    set_tests_properties(MeshSegFuzzReplay-${_meshseg_fuzz_names_${_t}} PROPERTIES
      LABELS "fuzz" TIMEOUT 120)
  endif ()
endforeach ()
