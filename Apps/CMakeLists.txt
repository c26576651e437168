# SPDX-License-Identifier: BSD-3-Clause
# The meshseg command-line tool, built to <build>/bin/meshseg.
add_executable(meshseg
  meshseg.cxx
  Benchmark.cxx
  BenchmarkReport.cxx
  Evaluate.cxx
  MeshIO.cxx
  PLYStrips.cxx
  Render.cxx
  Segment.cxx)
target_link_libraries(meshseg PRIVATE
  MeshSeg::Filters
  MeshSegCore
  MeshSegBenchmarkLibrary
  VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML
  VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingFreeType VTK::ChartsCore VTK::CommonColor VTK::ViewsContext2D VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2)
target_compile_definitions(meshseg PRIVATE "MESHSEG_VERSION=\"${MeshSeg_VERSION}\"")
vtk_module_autoinit(TARGETS meshseg MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingFreeType VTK::RenderingContextOpenGL2)
install(TARGETS meshseg RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
