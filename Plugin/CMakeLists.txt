# SPDX-License-Identifier: BSD-3-Clause
# The MeshSeg ParaView plugin wraps module MeshSeg::Filters, which is built
# once by the top-level vtk_module_build (no second compile): the plugin adds
# its client-server wrapping and the server-manager XML. On load, the
# initializer sets display defaults the XML cannot express (categorical colour
# maps for SegmentId / SeedRole, seeds as large points; vtkMeshSegPluginBehavior.h).
paraview_add_plugin(MeshSeg
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${MeshSeg_VERSION}"
  MODULES MeshSeg::Filters
  SERVER_MANAGER_XML MeshSeg.xml
  SOURCES vtkMeshSegPluginBehavior.cxx vtkMeshSegPluginBehavior.h
  INITIALIZERS vtkMeshSegPluginInitialize
  EXTRA_INCLUDES vtkMeshSegPluginBehavior.h
  XML_DOCUMENTATION OFF)
target_link_libraries(MeshSeg PRIVATE ParaView::RemotingServerManager)
