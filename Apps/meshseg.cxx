// SPDX-License-Identifier: BSD-3-Clause
// meshseg: command-line front end of MeshSeg.
//
//   meshseg --help | --version
//   meshseg info INPUT [--json]
//   meshseg convert INPUT -o OUTPUT
//   meshseg render INPUT -o OUT.png [--array NAME] [--categorical] [--size WxH] [--edges]
//   meshseg geodesic INPUT --source ID[,ID...] [--method exact|heat|dijkstra] -o OUT.vtp
//   meshseg curvature INPUT [--rings N] [--directions] -o OUT.vtp
//   meshseg evaluate MESH PRED.seg TRUTH.seg [TRUTH.seg ...] [--json] [--match-segeval]
//   meshseg seeds | segment | split | batch | evaluate | benchmark ...
//   meshseg COMMAND --help   (the command's options, from the table its parser uses)
//
// Errors go to standard error with a non-zero exit status.
#include "CommandLine.h"
#include "Commands.h"
#include "MeshIO.h"
#include "Render.h"

#include "vtkMeshSegCurvatures.h"
#include "vtkMeshSegGeodesicDistance.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkVersion.h"

#include <climits>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#ifndef MESHSEG_VERSION
#define MESHSEG_VERSION "unknown"
#endif

namespace
{
using meshsegapp::Args;
using meshsegapp::CommandSpec;
using meshsegapp::Flag;
using meshsegapp::Integer;
using meshsegapp::Number;
using meshsegapp::OutputOption;
using meshsegapp::Valued;
using meshsegapp::Fail;
using meshsegapp::JsonEscape;
using meshsegapp::IntegerOption;
using meshsegapp::Options;
using meshsegapp::ParseCommand;
using meshsegapp::ParseIdList;

CommandSpec InfoCommand()
{
  return { "info", "INPUT [--json]", "print counts, bounds and arrays of a mesh (--json for JSON)", "",
    { Flag("--json", "print one JSON object") } };
}

int CmdInfo(const Args& args)
{
  const CommandSpec command = InfoCommand();
  const Options opt = ParseCommand(args, command);
  std::string error;
  auto mesh = meshsegapp::ReadMesh(opt.Positional[0], error);
  if (!mesh)
  {
    return Fail(error);
  }
  vtkIdType triangles = 0, polygons = 0;
  {
    vtkCellArray* polys = mesh->GetPolys();
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      (polys->GetCellSize(c) == 3 ? triangles : polygons)++;
    }
  }
  double bounds[6];
  mesh->GetBounds(bounds);
  if (opt.Has("--json"))
  {
    std::cout << "{\"file\": \"" << JsonEscape(opt.Positional[0]) << "\", \"points\": " << mesh->GetNumberOfPoints()
              << ", \"cells\": " << mesh->GetNumberOfCells() << ", \"triangles\": " << triangles
              << ", \"other_polygons\": " << polygons << ", \"lines\": " << mesh->GetNumberOfLines()
              << ", \"verts\": " << mesh->GetNumberOfVerts() << ", \"strips\": " << mesh->GetNumberOfStrips()
              << ", \"bounds\": [" << bounds[0] << ", " << bounds[1] << ", " << bounds[2] << ", " << bounds[3]
              << ", " << bounds[4] << ", " << bounds[5] << "]}\n";
  }
  else
  {
    std::cout << opt.Positional[0] << ": " << mesh->GetNumberOfPoints() << " points, "
              << mesh->GetNumberOfCells() << " cells (" << triangles << " triangles, " << polygons
              << " other polygons, " << mesh->GetNumberOfLines() << " lines, "
              << mesh->GetNumberOfVerts() << " verts, " << mesh->GetNumberOfStrips() << " strips)\n"
              << "bounds: [" << bounds[0] << ", " << bounds[1] << "] x [" << bounds[2] << ", "
              << bounds[3] << "] x [" << bounds[4] << ", " << bounds[5] << "]\n";
    for (int a = 0; a < mesh->GetPointData()->GetNumberOfArrays(); ++a)
    {
      std::cout << "point array: " << mesh->GetPointData()->GetArrayName(a) << "\n";
    }
    for (int a = 0; a < mesh->GetCellData()->GetNumberOfArrays(); ++a)
    {
      std::cout << "cell array: " << mesh->GetCellData()->GetArrayName(a) << "\n";
    }
  }
  return 0;
}

CommandSpec ConvertCommand()
{
  return { "convert", "INPUT -o OUTPUT", "convert a mesh to .vtp, .vtk, .ply, .stl, .obj or .off (-o OUTPUT)",
    "The output format is chosen by the extension of OUTPUT; arrays are kept where it holds them.",
    { OutputOption("OUTPUT", "the converted mesh") } };
}

int CmdConvert(const Args& args)
{
  const CommandSpec command = ConvertCommand();
  const Options opt = ParseCommand(args, command, { 1, 1, { "--output" } });
  const std::string out = opt.Get("--output");
  std::string error;
  auto mesh = meshsegapp::ReadMesh(opt.Positional[0], error);
  if (!mesh || !meshsegapp::WriteMesh(mesh, out, error))
  {
    return Fail(error);
  }
  return 0;
}

CommandSpec RenderCommand()
{
  return { "render", "INPUT -o OUT.png [--array NAME] [--categorical] [--size WxH] [--edges]",
    "render a mesh to a PNG (-o OUT.png, --array NAME, --categorical)",
    "Renders off screen. Without an X display it starts a virtual one (Xvfb) when installed,\n"
    "and fails with a message otherwise.",
    {
      OutputOption("OUT.png", "the image"),
      Valued("--array", "NAME", "colour by this cell or point array (cells first)"),
      Flag("--categorical", "colour integer labels with distinct colours, neighbours never alike"),
      Valued("--size", "WxH", "image size, each from 16 to 8192",
        std::to_string(meshsegapp::RenderOptions().Width) + "x" + std::to_string(meshsegapp::RenderOptions().Height)),
      Flag("--edges", "draw the mesh edges"),
    } };
}

int CmdRender(const Args& args)
{
  const CommandSpec command = RenderCommand();
  const Options opt = ParseCommand(args, command, { 1, 1, { "--output" } });
  const std::string out = opt.Get("--output");
  meshsegapp::RenderOptions ro;
  ro.ArrayName = opt.Get("--array");
  ro.Categorical = opt.Has("--categorical");
  ro.Edges = opt.Has("--edges");
  if (opt.Has("--size"))
  {
    const std::string s = opt.Get("--size");
    int w = 0, h = 0;
    if (std::sscanf(s.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192)
    {
      return Fail("--size must be WxH with 16 <= W, H <= 8192, got '" + s + "'");
    }
    ro.Width = w;
    ro.Height = h;
  }
  std::string error;
  auto mesh = meshsegapp::ReadMesh(opt.Positional[0], error);
  if (!mesh || !meshsegapp::RenderToPNG(mesh, out, ro, error))
  {
    return Fail(error);
  }
  return 0;
}

CommandSpec GeodesicCommand()
{
  return { "geodesic",
    "INPUT --source ID[,ID...] [--method exact|heat|dijkstra] [--max-distance D] [--nearest-source] -o OUT.vtp",
    "geodesic distance from source vertices (--source IDS, --method exact|heat|dijkstra)",
    "Adds the point array GeodesicDistance (and NearestSource with --nearest-source).",
    {
      OutputOption("OUT.vtp", "the mesh with the distances"),
      Valued("--source", "ID[,ID...]", "the source vertices"),
      Valued("--method", "exact|heat|dijkstra", "geodesic distance method", "exact"),
      Number("--max-distance", "D", "stop at this distance", 0.0, HUGE_VAL, true, "a positive number"),
      Flag("--nearest-source", "also record the nearest source of each vertex"),
    } };
}

int CmdGeodesic(const Args& args)
{
  const CommandSpec command = GeodesicCommand();
  const Options opt = ParseCommand(args, command, { 1, 1, { "--output", "--source" } });
  const std::string out = opt.Get("--output");
  std::vector<long long> ids;
  if (!ParseIdList(opt.Get("--source"), ids))
  {
    return Fail("--source must be a comma-separated list of point ids, got '" + opt.Get("--source") + "'");
  }
  vtkNew<vtkMeshSegGeodesicDistance> filter;
  int method = 0;
  std::string error;
  if (!meshsegapp::ParseGeodesicMethod("--method", opt.Get("--method", "exact"), method, error))
  {
    return Fail(error);
  }
  filter->SetMethod(method);
  if (std::optional<double> d; !meshsegapp::NumberOption(opt, "--max-distance", d, error))
  {
    return Fail(error);
  }
  else if (d)
  {
    filter->SetMaximumDistance(*d);
  }
  filter->SetComputeNearestSource(opt.Has("--nearest-source"));
  auto mesh = meshsegapp::ReadMesh(opt.Positional[0], error);
  if (!mesh)
  {
    return Fail(error);
  }
  for (long long id : ids)
  {
    if (id < 0 || id >= mesh->GetNumberOfPoints())
    {
      return Fail("source id " + std::to_string(id) + " is out of range [0, " +
        std::to_string(mesh->GetNumberOfPoints()) + ")");
    }
    filter->AddSourceId(static_cast<vtkIdType>(id));
  }
  auto result = meshsegapp::RunPointFilter(filter, mesh, error);
  if (!result || !meshsegapp::WriteMesh(result, out, error))
  {
    return Fail(error);
  }
  return 0;
}

CommandSpec CurvatureCommand()
{
  return { "curvature", "INPUT [--rings N] [--directions] -o OUT.vtp",
    "principal curvatures from a two-ring quadric fit (-o OUT.vtp)", "",
    {
      OutputOption("OUT.vtp", "the mesh with the curvature arrays"),
      Integer("--rings", "N", "rings of neighbours in the fit", 1, 8, "an integer from 1 to 8",
        std::to_string(vtkNew<vtkMeshSegCurvatures>()->GetNumberOfRings())),
      Flag("--directions", "also the principal directions"),
    } };
}

int CmdCurvature(const Args& args)
{
  const CommandSpec command = CurvatureCommand();
  const Options opt = ParseCommand(args, command, { 1, 1, { "--output" } });
  const std::string out = opt.Get("--output");
  vtkNew<vtkMeshSegCurvatures> filter;
  std::string error;
  if (std::optional<int> rings; !IntegerOption(opt, "--rings", rings, error))
  {
    return Fail(error);
  }
  else if (rings)
  {
    filter->SetNumberOfRings(*rings);
  }
  filter->SetComputePrincipalDirections(opt.Has("--directions"));
  auto mesh = meshsegapp::ReadMesh(opt.Positional[0], error);
  if (!mesh)
  {
    return Fail(error);
  }
  auto result = meshsegapp::RunPointFilter(filter, mesh, error);
  if (!result || !meshsegapp::WriteMesh(result, out, error))
  {
    return Fail(error);
  }
  return 0;
}

struct Command
{
  std::function<meshsegapp::CommandSpec()> Spec;
  std::function<int(const Args&)> Run;
};

const std::vector<Command>& Commands()
{
  static const std::vector<Command> commands = {
    { InfoCommand, CmdInfo },
    { ConvertCommand, CmdConvert },
    { RenderCommand, CmdRender },
    { GeodesicCommand, CmdGeodesic },
    { CurvatureCommand, CmdCurvature },
    { meshsegapp::SeedsCommand, meshsegapp::CmdSeeds },
    { meshsegapp::SegmentCommand, meshsegapp::CmdSegment },
    { meshsegapp::SplitCommand, meshsegapp::CmdSplit },
    { meshsegapp::BatchCommand, meshsegapp::CmdBatch },
    { meshsegapp::EvaluateCommand, meshsegapp::CmdEvaluate },
    { meshsegapp::BenchmarkCommand, meshsegapp::CmdBenchmark },
  };
  return commands;
}

void PrintHelp(std::ostream& os)
{
  os << "meshseg " << MESHSEG_VERSION << ": point-guided mesh segmentation (Jiao, Zhang, Wu 2015)\n\n"
     << "usage: meshseg COMMAND [ARGS...]\n"
     << "       meshseg COMMAND --help\n"
     << "       meshseg --help | --version\n\n"
     << "commands:\n";
  for (const auto& c : Commands())
  {
    const meshsegapp::CommandSpec spec = c.Spec();
    os << "  " << spec.Name << std::string(11 - spec.Name.size(), ' ') << spec.Summary << "\n";
  }
  os << "\nInput meshes: .off .ply .obj .stl .vtp .vtk (chosen by extension).\n";
}
/**
 * Keeps the memory the stages free for the next ones. By default glibc maps
 * each large array (a mesh's per-edge or per-face array) on its own and
 * unmaps it when freed, so the next stage's arrays fault every page in
 * again; on a virtual machine that was a sixth of the time at 8M faces.
 * Served from the heap and never trimmed, freed arrays are reused; the
 * peak is the same, and the process ends when the command does.
 */
void KeepFreedMemory()
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
#endif
}
} // namespace

int main(int argc, char* argv[])
{
  KeepFreedMemory();
  if (argc < 2)
  {
    PrintHelp(std::cerr);
    return 2;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help")
  {
    PrintHelp(std::cout);
    return 0;
  }
  if (first == "--version")
  {
    std::cout << "meshseg " << MESHSEG_VERSION << " (VTK " << vtkVersion::GetVTKVersion() << ")\n";
    return 0;
  }
  Args rest(argv + 2, argv + argc);
  for (const auto& c : Commands())
  {
    const meshsegapp::CommandSpec spec = c.Spec();
    if (first == spec.Name)
    {
      if (std::find(rest.begin(), rest.end(), "--help") != rest.end() ||
        std::find(rest.begin(), rest.end(), "-h") != rest.end())
      {
        meshsegapp::PrintCommandHelp(spec, std::cout);
        return 0;
      }
      try
      {
        return c.Run(rest);
      }
      catch (const meshsegapp::CommandRefused& refused)
      {
        return refused.Status;
      }
    }
  }
  std::cerr << "meshseg: error: unknown command '" << first << "'\n\n";
  PrintHelp(std::cerr);
  return 2;
}
