# SPDX-License-Identifier: BSD-3-Clause
# The MeshSeg ParaView plugin wraps module MeshSeg::Filters, which is built
# once by the top-level vtk_module_build (no second compile): the plugin adds
# its client-server wrapping and the server-manager XML. On load, the
# initializer sets display defaults the XML cannot express (categorical colour
# maps for SegmentId / SeedRole, seeds as large points; vtkMeshSegPluginBehavior.h).
# For the Qt client, an auto-start component makes the abort button of the
# status bar stop MeshSeg filters (pqMeshSegAbortBehavior.h). It needs Qt 5's
# development files and a few more (MESHSEG_PARAVIEW_GUI, set by the top-level
# CMakeLists.txt); without them the plugin is built without it.
set(_meshseg_ui_interfaces)
set(_meshseg_ui_sources)
if (MESHSEG_PARAVIEW_GUI)
  message(STATUS "MeshSeg: Qt ${Qt5_VERSION} found: the plugin's GUI part (abort button) is built")
  paraview_plugin_add_auto_start(
    CLASS_NAME pqMeshSegAbortBehavior
    INTERFACES _meshseg_ui_interfaces
    SOURCES _meshseg_ui_sources)
  list(APPEND _meshseg_ui_sources pqMeshSegAbortBehavior.cxx pqMeshSegAbortBehavior.h)
else ()
  message(STATUS "MeshSeg: no ParaView Qt development files (Debian: qtbase5-dev qttools5-dev "
    "libqt5opengl5-dev libxml2-dev libhdf5-dev libnetcdf-dev libboost-dev): "
    "the plugin's GUI part (abort button) is not built")
endif ()
paraview_add_plugin(MeshSeg
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${MeshSeg_VERSION}"
  MODULES MeshSeg::Filters
  SERVER_MANAGER_XML MeshSeg.xml
  SOURCES vtkMeshSegPluginBehavior.cxx vtkMeshSegPluginBehavior.h ${_meshseg_ui_sources}
  UI_INTERFACES ${_meshseg_ui_interfaces}
  INITIALIZERS vtkMeshSegPluginInitialize
  EXTRA_INCLUDES vtkMeshSegPluginBehavior.h
  XML_DOCUMENTATION OFF)
target_link_libraries(MeshSeg PRIVATE ParaView::RemotingServerManager)
