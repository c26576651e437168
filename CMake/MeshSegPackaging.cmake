# SPDX-License-Identifier: BSD-3-Clause
# The Debian packages: `cpack -G DEB` in the build folder makes two, one per
# component group (every install rule of the project names a component):
#  - meshseg-core_<version>_<arch>.deb (group `core`): the VTK-free core
#    (static library, headers, CMake package MeshSegCore) and the numpy-only
#    Python module meshseg_core; it needs the C++ runtime, python3 and
#    python3-numpy, nothing of VTK or ParaView;
#  - meshseg_<version>_<arch>.deb (group `meshseg`): the VTK module with
#    its headers and CMake package MeshSeg, the Python package meshseg, the
#    ParaView plugin (with a profile script that names it to ParaView) and the
#    tool; it depends on meshseg-core of the same version.
# Both install under /usr (the Python packages where Debian's python3 and
# pvpython find them). Their dependencies are Debian 12 package names: those
# of the shared libraries each links (found by dpkg-shlibdeps, package
# dpkg-dev) and the ones named below.
set(CPACK_PACKAGE_NAME "meshseg")
set(CPACK_PACKAGE_VENDOR "MeshSeg developers")
set(CPACK_PACKAGE_VERSION "${MeshSeg_VERSION}")
set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_CURRENT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "MeshSeg developers <meshseg@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.invalid/meshseg")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Installed with CMAKE_INSTALL_PREFIX /usr into a staging DESTDIR, so that the
# install rules can tell the package (the profile script, below).
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX "/usr")

# One package per component group: `core` holds component core; `meshseg`
# holds component meshseg and `development`, where ParaView's
# paraview_add_plugin installs the plugin's client-server wrapping
# (libMeshSegFiltersCS.a) with no way to name another. The components are
# listed: the test plugin's (`tests`, Testing/ParaView/TestPlugins) are never
# installed. MeshSegInstall (Testing/Install/test_install.py) checks that
# these three components hold every installed file.
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL core meshseg development)
set(CPACK_COMPONENTS_GROUPING ONE_PER_GROUP)
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")
# The summaries are per package (CPackDeb would prepend a global
# CPACK_PACKAGE_DESCRIPTION_SUMMARY to both descriptions).
unset(CPACK_PACKAGE_DESCRIPTION_SUMMARY)

# The package of group core, meshseg-core (CPACK_DEBIAN_<GROUP>_* below).
# The extension module is built for this Python (its file name says
# cpython-3XY); numpy is only used at run time (no numpy ABI).
set(_meshseg_python "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
math(EXPR _meshseg_python_next "${Python3_VERSION_MINOR} + 1")
set(CPACK_DEBIAN_CORE_PACKAGE_NAME "meshseg-core")
set(CPACK_DEBIAN_CORE_FILE_NAME "DEB-DEFAULT")
set(CPACK_DEBIAN_CORE_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_CORE_PACKAGE_DEPENDS
  "python3 (>= ${_meshseg_python}~), python3 (<< ${Python3_VERSION_MAJOR}.${_meshseg_python_next}), python3-numpy")
# find_package(MeshSegCore) finds Eigen 3 (headers only, for C++ users).
set(CPACK_DEBIAN_CORE_PACKAGE_RECOMMENDS "libeigen3-dev")
set(CPACK_DEBIAN_CORE_PACKAGE_SECTION "science")

# The package of group meshseg, meshseg. dpkg-shlibdeps pins paraview to
# the version built against (the module cannot load into another VTK);
# Python needs ParaView's vtkmodules.
set(CPACK_DEBIAN_MESHSEG_PACKAGE_NAME "meshseg")
set(CPACK_DEBIAN_MESHSEG_FILE_NAME "DEB-DEFAULT")
set(CPACK_DEBIAN_MESHSEG_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_MESHSEG_PACKAGE_DEPENDS
  "meshseg-core (= ${CPACK_PACKAGE_VERSION}), python3-paraview, python3")
set(CPACK_DEBIAN_MESHSEG_PACKAGE_RECOMMENDS "xvfb")
set(CPACK_DEBIAN_MESHSEG_PACKAGE_SECTION "science")

# Each package's prerm removes the byte code Python writes beside its modules.
foreach (_meshseg_deb IN ITEMS core:meshseg-core:meshseg_core meshseg:meshseg:meshseg)
  string(REPLACE ":" ";" _meshseg_deb "${_meshseg_deb}")
  list(GET _meshseg_deb 0 _meshseg_component)
  list(GET _meshseg_deb 1 MESHSEG_DEB_PACKAGE)
  list(GET _meshseg_deb 2 MESHSEG_DEB_PYTHON_PACKAGE)
  configure_file("${CMAKE_CURRENT_LIST_DIR}/prerm.in"
    "${CMAKE_BINARY_DIR}/CMakeFiles/deb/${MESHSEG_DEB_PACKAGE}/prerm" @ONLY)
  string(TOUPPER "${_meshseg_component}" _meshseg_component)
  set("CPACK_DEBIAN_${_meshseg_component}_PACKAGE_CONTROL_EXTRA"
    "${CMAKE_BINARY_DIR}/CMakeFiles/deb/${MESHSEG_DEB_PACKAGE}/prerm")
endforeach ()
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

# Under /usr (the package), ParaView is told where the plugin is by a login
# shell profile script; other prefixes document PV_PLUGIN_PATH instead.
set(MESHSEG_PLUGIN_CONFIG_INSTALLED "/usr/lib/paraview-plugins/MeshSeg.plugins.xml")
configure_file("${CMAKE_CURRENT_LIST_DIR}/meshseg-paraview.sh.in"
  "${CMAKE_BINARY_DIR}/CMakeFiles/meshseg-paraview.sh" @ONLY)
install(CODE "
  if (CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    file(INSTALL \"${CMAKE_BINARY_DIR}/CMakeFiles/meshseg-paraview.sh\"
      DESTINATION \"/etc/profile.d\")
  endif ()" COMPONENT meshseg)
# The descriptions: summary line, then the text (before include(CPack), which
# writes the variables out).
set(CPACK_DEBIAN_CORE_DESCRIPTION "point-guided mesh segmentation without VTK: a C++ library and a numpy-only Python module
MeshSeg cuts a triangle mesh into its meaningful parts, following Jiao, Zhang and Wu, Mesh segmentation guided by points (2015). This package holds its VTK-free core: the static C++ library with its headers and the CMake package MeshSegCore (target MeshSeg::Core; Eigen 3 is its only dependency), and the Python module meshseg_core, which segments meshes given as numpy arrays.")
set(CPACK_DEBIAN_MESHSEG_DESCRIPTION "point-guided mesh segmentation: a VTK module, a ParaView plugin, a Python package and a tool
MeshSeg cuts a triangle mesh into its meaningful parts, following Jiao, Zhang and Wu, Mesh segmentation guided by points (2015). It ships the VTK module MeshSeg::Filters (C++ headers and CMake package), the Python package meshseg, the ParaView plugin MeshSeg and the command-line tool meshseg. The VTK-free core and the numpy-only Python module meshseg_core are in meshseg-core.")
include(CPack)

cpack_add_component_group(core DISPLAY_NAME "MeshSeg core")
cpack_add_component_group(meshseg DISPLAY_NAME "MeshSeg")
cpack_add_component(core GROUP core)
cpack_add_component(meshseg GROUP meshseg DEPENDS core)
cpack_add_component(development GROUP meshseg)
