# SPDX-License-Identifier: BSD-3-Clause
# A test helper plugin for the GUI (never installed): it presses the abort
# button of the status bar the way a mouse click does (pqMeshSegTestAbortClicker.h).
paraview_plugin_add_auto_start(
  CLASS_NAME pqMeshSegTestAbortClicker
  INTERFACES _clicker_interfaces
  SOURCES _clicker_sources)
paraview_add_plugin(MeshSegTestAbortClicker
  REQUIRED_ON_CLIENT
  VERSION "${MeshSeg_VERSION}"
  UI_INTERFACES ${_clicker_interfaces}
  SOURCES pqMeshSegTestAbortClicker.cxx pqMeshSegTestAbortClicker.h ${_clicker_sources}
  XML_DOCUMENTATION OFF)
