# SPDX-License-Identifier: BSD-3-Clause
# The test-only ParaView plugin (../AbortClicker), built into
# <build>/lib/paraview-test-plugins. This folder is added EXCLUDE_FROM_ALL, so
# that `cmake --install` and the Debian packages leave the plugin out; its
# install rules are named by a component of their own, `tests`, which no
# package holds (CMake/MeshSegPackaging.cmake).
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/../AbortClicker/paraview.plugin"
  PROVIDES_PLUGINS  _meshseg_test_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS               ${_meshseg_test_plugins}
  AUTOLOAD              ""
  LIBRARY_SUBDIRECTORY  "paraview-test-plugins"
  TARGET                MeshSeg::TestPlugins
  PLUGINS_COMPONENT     tests
  TARGET_COMPONENT      tests
  INSTALL_HEADERS       OFF)
