# SPDX-License-Identifier: BSD-3-Clause
# The meshseg command-line tool, built to <build>/bin/meshseg.
add_executable(meshseg
  meshseg.cxx
  Benchmark.cxx
  BenchmarkReport.cxx
  Evaluate.cxx
  MeshIO.cxx
  Render.cxx
  Segment.cxx
  Split.cxx
  Batch.cxx
  StageMeter.cxx
  TerminalProgress.cxx
  Display.cxx)
find_package(X11 REQUIRED) # Display.cxx: is there a display to render with?
target_link_libraries(meshseg PRIVATE
  X11::X11
  MeshSeg::Filters
  MeshSegCore
  VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML
  VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingFreeType VTK::ChartsCore VTK::CommonColor VTK::ViewsContext2D VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2)
target_compile_definitions(meshseg PRIVATE "MESHSEG_VERSION=\"${MeshSeg_VERSION}\"")
vtk_module_autoinit(TARGETS meshseg MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingFreeType VTK::RenderingContextOpenGL2)
# Installed, it finds libMeshSegFilters in ../lib (and VTK where it was linked).
set_target_properties(meshseg PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS meshseg RUNTIME DESTINATION "bin" COMPONENT meshseg)
