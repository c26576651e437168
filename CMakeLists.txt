# SPDX-License-Identifier: BSD-3-Clause
#
# MeshSeg: point-guided mesh segmentation as a VTK module, a Python package and
# a ParaView plugin.
#
# This file plays two roles:
#  1. Remote-module mode: when this tree sits in a VTK source tree (for
#     instance Remote/MeshSeg) VTK's module scan finds the root `vtk.module`
#     and adds this directory while building module MeshSeg::Filters. We then
#     only declare the module (sources live in Filters/).
#  2. Standalone mode (the usual one): a project that finds ParaView (or a
#     plain VTK >= 9.1), scans `Filters/meshseg.module` (same content as the
#     root `vtk.module`, checked below) and builds the module, its Python
#     package, the ParaView plugin, the command-line tool and the tests.
# A root `vtk.module` cannot be scanned by the standalone build itself:
# vtk_module_build would add_subdirectory() the source root into the binary
# root ("binary directory already used"); hence the second module file.
cmake_minimum_required(VERSION 3.16)

if (DEFINED _vtk_build_module AND NOT CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  # Remote-module mode.
  set(MESHSEG_MODULE_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Filters")
  include("${CMAKE_CURRENT_SOURCE_DIR}/Filters/MeshSegModule.cmake")
  return ()
endif ()

project(MeshSeg VERSION 0.1.0 LANGUAGES C CXX)
set(MESHSEG_STANDALONE ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(CTest)
include(GNUInstallDirs)

option(BUILD_SHARED_LIBS "Build shared libraries (needed for Python wrapping)" ON)
option(MESHSEG_WRAP_PYTHON "Build the Python packages: `meshseg` (VTK) and `meshseg_core` (numpy only; needs pybind11)" ON)
option(MESHSEG_BUILD_PARAVIEW_PLUGIN "Build the MeshSeg ParaView plugin when ParaView is found" ON)
option(MESHSEG_BUILD_BENCHMARKS "Build the Google Benchmark programs in Benchmarks/" ON)
option(MESHSEG_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MESHSEG_ENABLE_FUZZING "Build the libFuzzer targets in Testing/Fuzz (clang only)" OFF)
option(MESHSEG_CORE_ONLY "Build only the VTK-free core, its CMake package MeshSegCore and the numpy-only Python module (no VTK, no ParaView)" OFF)

if (MESHSEG_ENABLE_FUZZING)
  # libFuzzer targets (Testing/Fuzz): the project code is instrumented for
  # coverage, ASan and UBSan; the fuzzers link libFuzzer's main.
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang" OR NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MESHSEG_ENABLE_FUZZING needs clang (libFuzzer): configure a new build "
      "directory with CC=clang CXX=clang++ (found C: ${CMAKE_C_COMPILER_ID}, "
      "C++: ${CMAKE_CXX_COMPILER_ID}).")
  endif ()
  if (MESHSEG_ENABLE_SANITIZERS)
    message(FATAL_ERROR "MESHSEG_ENABLE_FUZZING already enables ASan and UBSan: "
      "turn MESHSEG_ENABLE_SANITIZERS off.")
  endif ()
  set(_meshseg_fuzz_flags -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined -g)
  add_compile_options(-fsanitize=fuzzer-no-link ${_meshseg_fuzz_flags})
  add_link_options(${_meshseg_fuzz_flags})
  # The fuzzing build holds the module and the fuzzers only: the Python
  # package, the plugin, the tool, the benchmarks and the other tests would
  # need the clang ASan runtime preloaded into programs that are not
  # instrumented. (ParaView is still looked for: it provides VTK.)
  set(MESHSEG_WRAP_PYTHON OFF)
  set(MESHSEG_BUILD_BENCHMARKS OFF)
  message(STATUS "MeshSeg: fuzzing build: only the module and Testing/Fuzz are built")
endif ()

if (MESHSEG_ENABLE_SANITIZERS)
  set(_meshseg_san_flags -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${_meshseg_san_flags})
  add_link_options(${_meshseg_san_flags})
  # Python and ParaView executables are not instrumented: tests that load the
  # instrumented module into them preload the ASan runtime. Leak checking is
  # off there (the interpreters keep their objects until exit).
  # libstdc++ is preloaded with it: loaded later (by the module), ASan's
  # interceptor of __cxa_throw finds no real function and aborts on the
  # first C++ exception ("CHECK failed: asan_interceptors.cpp").
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
    OUTPUT_VARIABLE _meshseg_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libstdc++.so
    OUTPUT_VARIABLE _meshseg_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(MESHSEG_PRELOAD_ENV "LD_PRELOAD=${_meshseg_libasan}:${_meshseg_libstdcxx}" "ASAN_OPTIONS=detect_leaks=0")
  # Mesa's llvmpipe driver (loaded and unloaded by the GL library) leaks
  # 112 bytes per context, from a module LeakSanitizer can no longer name, so
  # no suppression can match it: tests that render run without leak checks.
  set(MESHSEG_RENDER_ENV "ASAN_OPTIONS=detect_leaks=0")
else ()
  set(MESHSEG_PRELOAD_ENV "")
  set(MESHSEG_RENDER_ENV "")
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

set(MESHSEG_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
  "Folder holding data/psb (benchmark data used by some tests; optional)")

if (MESHSEG_CORE_ONLY)
  include(CMake/MeshSegCoreOnly.cmake)
  return ()
endif ()

# Keep the two module files identical (see the top of this file).
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/vtk.module" _meshseg_root_module)
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/Filters/meshseg.module" _meshseg_filters_module)
if (NOT _meshseg_root_module STREQUAL _meshseg_filters_module)
  message(FATAL_ERROR "vtk.module and Filters/meshseg.module differ: keep them identical.")
endif ()

# ParaView first: on Debian 12 its VTK (9.2) is the one Python and the plugin
# can load. Without ParaView, a plain VTK >= 9.1 builds the module alone.
set(_meshseg_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonSystem
  FiltersCore FiltersGeneral FiltersModeling FiltersSources FiltersExtraction
  IOCore IOGeometry IOLegacy IOPLY IOXML IOXMLParser IOImage ParallelCore vtksys
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
  ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2
  TestingCore TestingRendering)
set(MESHSEG_HAVE_PARAVIEW OFF)
if (MESHSEG_BUILD_PARAVIEW_PLUGIN)
  # pqComponents (optional): the plugin's GUI part, which needs Qt 5's
  # development files (Plugin/CMakeLists.txt).
  find_package(ParaView 5.11 QUIET COMPONENTS RemotingCore RemotingServerManager
    OPTIONAL_COMPONENTS pqComponents)
  if (ParaView_FOUND)
    set(MESHSEG_HAVE_PARAVIEW ON)
    message(STATUS "MeshSeg: ParaView ${ParaView_VERSION} found: building the plugin against its VTK")
  else ()
    message(STATUS "MeshSeg: ParaView not found: the plugin is not built")
  endif ()
endif ()
if (MESHSEG_WRAP_PYTHON)
  list(APPEND _meshseg_vtk_components Python WrappingPythonCore)
endif ()
# The plugin's GUI part links ParaView's pqComponents, whose VTK dependencies
# name packages that Debian's paraview-dev does not depend on (libxml2-dev,
# libhdf5-dev, libnetcdf-dev, libboost-dev, libqt5opengl5-dev): finding these
# VTK modules finds those packages, or tells that one is missing.
set(_meshseg_gui_vtk_components libxml2 hdf5 netcdf xdmf3 GUISupportQt)
set(_meshseg_vtk_optional)
if (MESHSEG_HAVE_PARAVIEW AND PARAVIEW_USE_QT AND ParaView_pqComponents_FOUND)
  set(_meshseg_vtk_optional ${_meshseg_gui_vtk_components})
endif ()
find_package(VTK 9.1 REQUIRED COMPONENTS ${_meshseg_vtk_components}
  OPTIONAL_COMPONENTS ${_meshseg_vtk_optional})
message(STATUS "MeshSeg: VTK ${VTK_VERSION} from ${VTK_DIR}")
# Whether the plugin gets its GUI part (Plugin/CMakeLists.txt): only when
# every target that ParaView::pqComponents links, directly or not, exists (a
# missing package leaves a name like hdf5::hdf5 undefined, and CMake would
# fail to generate).
function (meshseg_missing_link_targets target out)
  set(_todo "${target}")
  set(_seen)
  set(_missing)
  while (_todo)
    list(POP_FRONT _todo _t)
    if (_t IN_LIST _seen)
      continue ()
    endif ()
    list(APPEND _seen "${_t}")
    if (NOT TARGET "${_t}")
      list(APPEND _missing "${_t}")
      continue ()
    endif ()
    # What users link, and what the linker needs for a shared library's own
    # dependencies (Debian's packages are built in the Debug configuration).
    set(_links)
    foreach (_p IN ITEMS INTERFACE_LINK_LIBRARIES IMPORTED_LINK_DEPENDENT_LIBRARIES
        IMPORTED_LINK_DEPENDENT_LIBRARIES_DEBUG IMPORTED_LINK_DEPENDENT_LIBRARIES_RELEASE)
      get_target_property(_v "${_t}" "${_p}")
      if (_v)
        list(APPEND _links ${_v})
      endif ()
    endforeach ()
    foreach (_l IN LISTS _links)
      # Targets only (A::B, also as $<LINK_ONLY:A::B>; not library paths).
      if (_l MATCHES "^\\$<LINK_ONLY:(.*)>$")
        set(_l "${CMAKE_MATCH_1}")
      endif ()
      if (_l MATCHES "^[A-Za-z0-9_.+-]+::[A-Za-z0-9_.+-]+$")
        list(APPEND _todo "${_l}")
      endif ()
    endforeach ()
  endwhile ()
  set("${out}" "${_missing}" PARENT_SCOPE)
endfunction ()
set(MESHSEG_PARAVIEW_GUI OFF)
if (_meshseg_vtk_optional)
  meshseg_missing_link_targets(ParaView::pqComponents _meshseg_gui_missing)
  if (_meshseg_gui_missing)
    message(STATUS "MeshSeg: targets missing for the plugin's GUI part: ${_meshseg_gui_missing}")
  else ()
    set(MESHSEG_PARAVIEW_GUI ON)
  endif ()
endif ()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Where the build puts the Python package and the plugin (the tests, added by
# vtk_module_build below, need them).
set(MESHSEG_PYTHONPATH "${CMAKE_BINARY_DIR}/lib/python3/dist-packages")
set(MESHSEG_PLUGIN_FILE "${CMAKE_BINARY_DIR}/lib/paraview-plugins/MeshSeg/MeshSeg.so")

# Installed layout (cmake --install build --prefix P, and the Debian
# package): P/lib holds the library, P/lib/cmake/MeshSeg the CMake package,
# P/lib/python3/dist-packages/meshseg the Python package,
# P/lib/paraview-plugins the plugin, P/bin the tool. Each finds the library
# relative to itself.
set(MESHSEG_INCLUDE_INSTALL_DIR "include/MeshSeg")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
# Every install rule names one of two components, the two Debian packages
# (CMake/MeshSegPackaging.cmake): `core` (the VTK-free core, its headers and
# CMake package MeshSegCore, the Python module meshseg_core) and `meshseg`
# (everything of VTK and ParaView). The core is installed by this build too.
set(MESHSEG_INSTALL_CORE ON)

set(_meshseg_module_tests "${BUILD_TESTING}")
if (MESHSEG_ENABLE_FUZZING)
  set(_meshseg_module_tests OFF)
endif ()
vtk_module_scan(
  MODULE_FILES        "${CMAKE_CURRENT_SOURCE_DIR}/Filters/meshseg.module"
  REQUEST_MODULES     MeshSeg::Filters
  PROVIDES_MODULES    meshseg_modules
  ENABLE_TESTS        "${_meshseg_module_tests}")

vtk_module_build(
  MODULES                     ${meshseg_modules}
  INSTALL_EXPORT              MeshSeg
  ARCHIVE_DESTINATION         "lib"
  LIBRARY_DESTINATION         "lib"
  RUNTIME_DESTINATION         "bin"
  CMAKE_DESTINATION           "lib/cmake/MeshSeg"
  HEADERS_DESTINATION         "${MESHSEG_INCLUDE_INSTALL_DIR}"
  HIERARCHY_DESTINATION       "lib/vtk/hierarchy/MeshSeg"
  HEADERS_COMPONENT           meshseg
  TARGETS_COMPONENT           meshseg
  LICENSE_COMPONENT           meshseg
  TEST_DIRECTORY_NAME         "../Testing"
  TEST_INPUT_DATA_DIRECTORY   "${CMAKE_CURRENT_SOURCE_DIR}/Testing"
  TEST_OUTPUT_DATA_DIRECTORY  "${CMAKE_CURRENT_SOURCE_DIR}/Testing"
  TEST_OUTPUT_DIRECTORY       "${CMAKE_BINARY_DIR}/Testing/Temporary")

if (MESHSEG_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES               ${meshseg_modules}
    TARGET                MeshSeg::Python
    PYTHON_PACKAGE        "meshseg"
    MODULE_DESTINATION    "lib/python3/dist-packages"
    CMAKE_DESTINATION     "lib/cmake/MeshSeg"
    LIBRARY_DESTINATION   "lib"
    INSTALL_HEADERS       OFF
    BUILD_STATIC          OFF
    COMPONENT             meshseg)
  # The package's __init__.py imports the wrapped module's classes.
  configure_file(
    "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Python/__init__.py.in"
    "${MESHSEG_PYTHONPATH}/meshseg/__init__.py" @ONLY)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Filters/Python/arrays.py"
    "${MESHSEG_PYTHONPATH}/meshseg/arrays.py" COPYONLY)
  install(FILES "${MESHSEG_PYTHONPATH}/meshseg/__init__.py" "${MESHSEG_PYTHONPATH}/meshseg/arrays.py"
    DESTINATION "lib/python3/dist-packages/meshseg" COMPONENT meshseg)
endif ()

# The numpy-only module meshseg_core over the core (Python/), also built
# here so that its labels can be compared with those of `meshseg`.
if (MESHSEG_WRAP_PYTHON AND NOT MESHSEG_ENABLE_FUZZING)
  add_subdirectory(Python)
endif ()

if (MESHSEG_HAVE_PARAVIEW AND NOT MESHSEG_ENABLE_FUZZING)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  meshseg_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS               ${meshseg_plugins}
    RUNTIME_DESTINATION   "bin"
    LIBRARY_DESTINATION   "lib"
    LIBRARY_SUBDIRECTORY  "paraview-plugins"
    PLUGINS_FILE_NAME     "MeshSeg.plugins.xml"
    AUTOLOAD              MeshSeg
    ADD_INSTALL_RPATHS    ON
    INSTALL_HEADERS       OFF
    PLUGINS_COMPONENT     meshseg
    TARGET_COMPONENT      meshseg
    TARGET                MeshSeg::Plugins)
endif ()

# The CMake package: find_package(MeshSeg) gives MeshSeg::Filters.
include(CMakePackageConfigHelpers)
set(MESHSEG_CONFIG_VTK_COMPONENTS "CommonCore CommonDataModel CommonExecutionModel")
set(_meshseg_cmake_dir "${CMAKE_BINARY_DIR}/lib/cmake/MeshSeg")
configure_package_config_file("${CMAKE_CURRENT_SOURCE_DIR}/CMake/MeshSegConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/CMakeFiles/MeshSegConfig.cmake"
  INSTALL_DESTINATION "lib/cmake/MeshSeg")
write_basic_package_version_file("${CMAKE_BINARY_DIR}/CMakeFiles/MeshSegConfigVersion.cmake"
  VERSION "${MeshSeg_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/CMakeFiles/MeshSegConfig.cmake" "${CMAKE_BINARY_DIR}/CMakeFiles/MeshSegConfigVersion.cmake"
  DESTINATION "lib/cmake/MeshSeg" COMPONENT meshseg)
install(FILES LICENSE README.md DESTINATION "share/doc/meshseg" COMPONENT meshseg)
install(DIRECTORY Examples/Python/ DESTINATION "share/doc/meshseg/examples" COMPONENT meshseg
  FILES_MATCHING PATTERN "*.py")
if (MESHSEG_HAVE_PARAVIEW)
  include(CMake/MeshSegPackaging.cmake)
endif ()

if (NOT MESHSEG_ENABLE_FUZZING)
  add_subdirectory(Apps)
endif ()
if ((BUILD_TESTING OR MESHSEG_BUILD_BENCHMARKS) AND NOT MESHSEG_ENABLE_FUZZING)
  # What the tests and the benchmarks share (and the product does not).
  add_subdirectory(Support)
endif ()
if (MESHSEG_ENABLE_FUZZING OR BUILD_TESTING)
  # The fuzzers (fuzzing build) or their corpus replay tests (other builds).
  add_subdirectory(Testing/Fuzz)
endif ()
if (MESHSEG_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if (benchmark_FOUND)
    add_subdirectory(Benchmarks)
  else ()
    message(STATUS "MeshSeg: Google Benchmark not found: benchmarks are not built")
  endif ()
endif ()
if (BUILD_TESTING AND TARGET meshseg_core_python)
  add_subdirectory(Testing/CorePython)
endif ()
if (BUILD_TESTING AND NOT MESHSEG_ENABLE_FUZZING)
  # Testing/ itself is added by vtk_module_build (TEST_DIRECTORY_NAME); the
  # test data target must be declared once all tests are.
  include(ExternalData)
  set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects")
  ExternalData_Add_Target(MeshSeg-data)
endif ()
