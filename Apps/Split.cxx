// SPDX-License-Identifier: BSD-3-Clause
// meshseg split IN.vtp -o DIR [--format off|ply|stl|obj|vtp|vtk] [--array NAME]
//
// Each segment of a labelled mesh as a file of its own (through
// vtkMeshSegSplitSegments); also used by meshseg segment --split.
#include "CommandLine.h"
#include "Commands.h"
#include "MeshIO.h"

#include "vtkMeshSegSplitSegments.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"

#include <filesystem>
#include <iostream>

namespace meshsegapp
{
OptionSpec PieceFormatOption(const std::string& help)
{
  return Valued("--format", "off|ply|stl|obj|vtp|vtk", help, "vtp");
}

bool PieceFormat(const Options& opt, std::string& format, std::string& error)
{
  format = opt.Get("--format", "vtp");
  if (!IsMeshFormat(format))
  {
    error = "--format must be off, ply, stl, obj, vtp or vtk, got '" + format + "'";
    return false;
  }
  return true;
}

std::string SegmentFileName(long long label, const std::string& format)
{
  return (label < 0 ? std::string("no-segment") : "segment-" + std::to_string(label)) + "." + format;
}

bool WriteSegmentFiles(vtkPolyData* labelled, const std::string& dir, const std::string& format,
  const std::string& arrayName, int& files, std::string& error)
{
  files = 0;
  vtkNew<vtkMeshSegSplitSegments> split;
  split->SetInputData(labelled);
  split->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, arrayName.c_str());
  if (!RunAlgorithm(split, error))
  {
    return false;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
  {
    error = "cannot create the folder '" + dir + "'";
    return false;
  }
  vtkPartitionedDataSetCollection* parts = split->GetOutput();
  for (unsigned int b = 0; b < parts->GetNumberOfPartitionedDataSets(); ++b)
  {
    auto* piece = vtkPolyData::SafeDownCast(parts->GetPartition(b, 0));
    vtkDataArray* label = piece ? piece->GetFieldData()->GetArray("SegmentId") : nullptr;
    if (!label)
    {
      error = "the split gave no mesh for block " + std::to_string(b);
      return false;
    }
    const std::string path =
      (std::filesystem::path(dir) / SegmentFileName(static_cast<long long>(label->GetTuple1(0)), format)).string();
    if (!WriteMesh(piece, path, error))
    {
      return false;
    }
    ++files;
  }
  return true;
}

CommandSpec SplitCommand()
{
  return { "split", "INPUT -o DIR [--format off|ply|stl|obj|vtp|vtk] [--array NAME]",
    "write each segment of a labelled mesh as a mesh of its own (-o DIR)",
    "INPUT is a mesh with a cell array of segment labels (the output of meshseg segment, for instance).\n"
    "DIR gets one file per label, segment-<label>.<format> (no-segment.<format> for negative labels),\n"
    "with the cells of that label, their arrays, and vtkOriginalCellIds / vtkOriginalPointIds (the ids\n"
    "in INPUT) where the format holds arrays (.vtp, .vtk).",
    {
      OutputOption("DIR", "the folder to write the pieces into (made when missing)"),
      PieceFormatOption("the pieces' file format"),
      Valued("--array", "NAME", "the cell array of segment labels", "SegmentId"),
    } };
}

int CmdSplit(const Args& args)
{
  const CommandSpec command = SplitCommand();
  const Options opt = ParseCommand(args, command, { 1, 1, { "--output" } });
  const std::string dir = opt.Get("--output");
  std::string format, error;
  if (!PieceFormat(opt, format, error))
  {
    return Fail(error);
  }
  auto mesh = ReadMesh(opt.Positional[0], error);
  if (!mesh)
  {
    return Fail(error);
  }
  int files = 0;
  if (!WriteSegmentFiles(mesh, dir, format, opt.Get("--array", "SegmentId"), files, error))
  {
    return Fail(error);
  }
  std::cout << "wrote " << files << " segment" << (files == 1 ? "" : "s") << " to " << dir << "\n";
  return 0;
}
}
