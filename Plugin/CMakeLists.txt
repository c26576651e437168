# SPDX-License-Identifier: BSD-3-Clause
# The MeshSeg ParaView plugin wraps module MeshSeg::Filters, which is built
# once by the top-level vtk_module_build (no second compile): the plugin adds
# its client-server wrapping and the server-manager XML.
paraview_add_plugin(MeshSeg
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${MeshSeg_VERSION}"
  MODULES MeshSeg::Filters
  SERVER_MANAGER_XML MeshSeg.xml
  XML_DOCUMENTATION OFF)
