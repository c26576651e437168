# SPDX-License-Identifier: BSD-3-Clause
# The Debian package: `cpack -G DEB` in the build folder makes
# meshseg_<version>_<arch>.deb, installed under /usr (the tool in /usr/bin,
# the Python package where Debian's python3 and pvpython find it, the plugin
# with a profile script that names it to ParaView). Its dependencies are
# Debian 12 package names: those of the shared libraries it links (found by
# dpkg-shlibdeps, package dpkg-dev) and the ParaView it was built against.
set(CPACK_PACKAGE_NAME "meshseg")
set(CPACK_PACKAGE_VENDOR "MeshSeg developers")
set(CPACK_PACKAGE_VERSION "${MeshSeg_VERSION}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "point-guided mesh segmentation: a VTK module, a ParaView plugin, a Python package and a tool")
set(CPACK_PACKAGE_DESCRIPTION
  "MeshSeg cuts a triangle mesh into its meaningful parts, following Jiao, Zhang and Wu, Mesh segmentation guided by points (2015). It ships the VTK module MeshSeg::Filters (C++ headers and CMake package), the Python package meshseg, the ParaView plugin MeshSeg and the command-line tool meshseg.")
set(CPACK_RESOURCE_FILE_LICENSE "${CMAKE_CURRENT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_FILE_NAME "DEB-DEFAULT")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "MeshSeg developers <meshseg@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Installed with CMAKE_INSTALL_PREFIX /usr into a staging DESTDIR, so that the
# install rules can tell the package (the profile script, below).
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX "/usr")
# dpkg-shlibdeps pins paraview to the version built against (the module
# cannot load into another VTK); Python needs ParaView's vtkmodules.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-paraview, python3")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "xvfb")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${CMAKE_CURRENT_LIST_DIR}/prerm")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.invalid/meshseg")

# Under /usr (the package), ParaView is told where the plugin is by a login
# shell profile script; other prefixes document PV_PLUGIN_PATH instead.
set(MESHSEG_PLUGIN_CONFIG_INSTALLED "/usr/lib/paraview-plugins/MeshSeg.plugins.xml")
configure_file("${CMAKE_CURRENT_LIST_DIR}/meshseg-paraview.sh.in"
  "${CMAKE_BINARY_DIR}/CMakeFiles/meshseg-paraview.sh" @ONLY)
install(CODE "
  if (CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    file(INSTALL \"${CMAKE_BINARY_DIR}/CMakeFiles/meshseg-paraview.sh\"
      DESTINATION \"/etc/profile.d\")
  endif ()")
include(CPack)
