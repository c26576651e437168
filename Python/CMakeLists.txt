# SPDX-License-Identifier: BSD-3-Clause
# meshseg_core: the numpy-only Python module over the VTK-free core
# (pybind11, Debian's pybind11-dev). It links the static core and nothing of
# VTK, so it loads beside any VTK (pyvista's, Open3D's) or none.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
if (NOT pybind11_FOUND)
  message(WARNING "MeshSeg: pybind11 not found (Debian: apt-get install pybind11-dev): "
    "the Python module meshseg_core is not built")
  return ()
endif ()

# Where the build puts the package (the tests import it from there), and
# where the install puts it (beside `meshseg`, Debian's layout).
set(MESHSEG_CORE_PYTHONPATH "${CMAKE_BINARY_DIR}/lib/python3/core-packages" CACHE INTERNAL "")
set(_meshseg_core_package_dir "${MESHSEG_CORE_PYTHONPATH}/meshseg_core")
set(MESHSEG_CORE_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "Where `cmake --install` puts the meshseg_core package")

pybind11_add_module(meshseg_core_python MODULE
  src/Module.cxx
  src/MeshInput.cxx
  src/Options.cxx
  src/Progress.cxx
  src/Segment.cxx
  src/Geometry.cxx)
target_link_libraries(meshseg_core_python PRIVATE MeshSegCore)
set_target_properties(meshseg_core_python PROPERTIES
  OUTPUT_NAME "_core"
  LIBRARY_OUTPUT_DIRECTORY "${_meshseg_core_package_dir}")
target_compile_definitions(meshseg_core_python PRIVATE "MESHSEG_VERSION=\"${MeshSeg_VERSION}\"")

# The pure-Python part of the package and its type stubs, next to _core.
set(_meshseg_core_python_files __init__.py _core.pyi py.typed)
foreach (_f IN LISTS _meshseg_core_python_files)
  configure_file("meshseg_core/${_f}" "${_meshseg_core_package_dir}/${_f}" COPYONLY)
  list(APPEND _meshseg_core_installed "${_meshseg_core_package_dir}/${_f}")
endforeach ()
install(TARGETS meshseg_core_python
  LIBRARY DESTINATION "${MESHSEG_CORE_PYTHON_INSTALL_DIR}/meshseg_core" COMPONENT core)
install(FILES ${_meshseg_core_installed}
  DESTINATION "${MESHSEG_CORE_PYTHON_INSTALL_DIR}/meshseg_core" COMPONENT core)
