// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the whole read path by extension (vtkMeshSegMeshReader, the
// tool's and meshseg.read_mesh's). The first byte chooses the extension, its
// value modulo 6 indexing off ply obj stl vtp vtk; the other bytes are the
// file, written to a temporary file of that extension and read. A read
// either fails with an error, an error code and an empty output, or gives a
// mesh that is sound by checks made here (finite points; vertex cells of 1
// id or more, lines of 2, polygons and strips of 3, every id in range; a
// tuple per point or cell in every array). For .off and .ply the outcome
// must also be that of the format's reader on the same bytes in memory: the
// same points and cells, or an error from both (a PLY file with points but
// no faces is refused by the read path only).
#include "FuzzReaderChecks.h"

#include "vtkErrorCode.h"
#include "vtkMeshSegMeshReader.h"
#include "vtkMeshSegOFFReader.h"
#include "vtkMeshSegPLYReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace
{
const char* const Extensions[] = { "off", "ply", "obj", "stl", "vtp", "vtk" };

/// Writes `bytes` to a file of this process with extension `ext`; its path.
std::string WriteTemporary(const std::string& bytes, const char* ext)
{
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
    ("meshseg-fuzz-mesh-reader-" + std::to_string(::getpid()) + "." + ext);
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

/// Reads `bytes` from memory with the format's own reader; whether it read.
template <typename Reader>
bool ReadFromMemory(const std::string& bytes, vtkIdType& points, vtkIdType& polys)
{
  vtkNew<Reader> reader;
  if (!MeshSegFuzz::ReadChecked(reader.GetPointer(), bytes))
  {
    return false;
  }
  points = reader->GetOutput()->GetNumberOfPoints();
  polys = reader->GetOutput()->GetNumberOfPolys();
  return true;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = MeshSegFuzz::SilenceVTK();
  (void)quiet;
  if (size == 0)
  {
    return 0;
  }
  const std::string ext = Extensions[data[0] % 6];
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string path = WriteTemporary(bytes, ext.c_str());

  vtkNew<vtkMeshSegMeshReader> reader;
  reader->SetFileName(path.c_str());
  int errors = 0;
  {
    MeshSegFuzz::ErrorWatcher watcher(reader);
    reader->Update();
    errors = watcher.Errors;
  }
  std::remove(path.c_str());
  vtkPolyData* mesh = reader->GetOutput();
  const bool read = errors == 0;
  if (read)
  {
    MESHSEG_FUZZ_CHECK(reader->GetErrorCode() == vtkErrorCode::NoError, "an error code without an error event");
    const vtkIdType np = mesh->GetNumberOfPoints();
    MeshSegFuzz::CheckFinitePolygons(mesh);
    MeshSegFuzz::CheckCellIds(mesh->GetVerts(), 1, np);
    MeshSegFuzz::CheckCellIds(mesh->GetLines(), 2, np);
    MeshSegFuzz::CheckCellIds(mesh->GetStrips(), 3, np);
    MeshSegFuzz::CheckArrayLengths(mesh);
  }
  else
  {
    MESHSEG_FUZZ_CHECK(reader->GetErrorCode() != vtkErrorCode::NoError, "an error was reported without an error code");
    MESHSEG_FUZZ_CHECK(mesh->GetNumberOfPoints() == 0 && mesh->GetNumberOfCells() == 0,
      "an error was reported but the output is not empty");
  }

  if (ext == "off" || ext == "ply")
  {
    vtkIdType points = 0, polys = 0;
    bool direct = ext == "off" ? ReadFromMemory<vtkMeshSegOFFReader>(bytes, points, polys)
                               : ReadFromMemory<vtkMeshSegPLYReader>(bytes, points, polys);
    if (direct && ext == "ply" && polys == 0 && points > 0)
    {
      MESHSEG_FUZZ_CHECK(!read, "a PLY file with points but no faces was read");
      return 0;
    }
    MESHSEG_FUZZ_CHECK(read == direct, "the read path and the format's reader disagree on reading");
    MESHSEG_FUZZ_CHECK(!read || (mesh->GetNumberOfPoints() == points && mesh->GetNumberOfPolys() == polys),
      "the read path and the format's reader give other counts");
  }
  return 0;
}
