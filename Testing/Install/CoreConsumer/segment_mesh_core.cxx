// SPDX-License-Identifier: BSD-3-Clause
// segment_mesh_core MESH.off: prints "faces F segments S" (the user's side of
// the installed core's checks), with the core alone: the OFF parser, the
// filters' default cleaning and the whole method.
#include "meshseg/Clean.h"
#include "meshseg/OFFFile.h"
#include "meshseg/Pipeline.h"

#include <cstddef>
#include <exception>
#include <fstream>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: segment_mesh_core MESH.off\n";
    return 2;
  }
  std::ifstream file(argv[1]);
  meshseg::OFFMesh off;
  meshseg::ParseOFF(file, off);
  if (!off.Error.empty())
  {
    std::cerr << argv[1] << ": " << off.Error << "\n";
    return 1;
  }
  const auto polygons = static_cast<meshseg::Index>(off.Offsets.size() - 1);
  meshseg::Points V(static_cast<meshseg::Index>(off.Points.size() / 3), 3);
  for (meshseg::Index i = 0; i < V.rows(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      V(i, c) = off.Points[static_cast<std::size_t>(3 * i + c)];
    }
  }
  meshseg::Triangles F(polygons, 3);
  for (meshseg::Index f = 0; f < polygons; ++f)
  {
    const auto begin = off.Offsets[static_cast<std::size_t>(f)];
    if (off.Offsets[static_cast<std::size_t>(f) + 1] - begin != 3)
    {
      std::cerr << argv[1] << ": face " << f << " is not a triangle\n";
      return 1;
    }
    for (int c = 0; c < 3; ++c)
    {
      F(f, c) = static_cast<meshseg::Index>(off.Connectivity[static_cast<std::size_t>(begin + c)]);
    }
  }
  try
  {
    const meshseg::CleanMeshResult clean = meshseg::CleanMesh(V, F);
    const meshseg::PipelineResult result = meshseg::RunPipeline(clean.V, clean.F);
    std::cout << "faces " << polygons << " segments " << result.Segmentation.NumberOfSegments << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
