// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the bytes are a PLY file, read from memory by
// vtkMeshSegPLYReader (ReadFromInputString). A read either fails with an
// error, an error code and an empty output, or gives a mesh whose point
// count is the one the header announces (found here, independently of the
// reader), whose cells are polygons with ids in range, whose coordinates are
// finite and whose arrays have a tuple per point or per cell.
#include "FuzzReaderChecks.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkErrorCode.h"
#include "vtkMeshSegPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
/// The count of "element vertex N" in the header, or -1.
long long AnnouncedVertices(const std::string& bytes)
{
  const std::string tag = "\nelement vertex ";
  const auto end = bytes.find("\nend_header");
  const auto at = bytes.find(tag);
  if (at == std::string::npos || end == std::string::npos || at > end)
  {
    return -1;
  }
  return std::strtoll(bytes.c_str() + at + tag.size(), nullptr, 10);
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = MeshSegFuzz::SilenceVTK();
  (void)quiet;
  const std::string bytes(reinterpret_cast<const char*>(data), size);

  vtkNew<vtkMeshSegPLYReader> reader;
  if (!MeshSegFuzz::ReadChecked(reader.GetPointer(), bytes))
  {
    return 0;
  }
  vtkPolyData* mesh = reader->GetOutput();
  const vtkIdType np = mesh->GetNumberOfPoints();
  MESHSEG_FUZZ_CHECK(np == AnnouncedVertices(bytes), "the point count is not the announced one");
  MESHSEG_FUZZ_CHECK(mesh->GetNumberOfCells() == mesh->GetNumberOfPolys(), "a cell is not a polygon");
  MeshSegFuzz::CheckFinitePolygons(mesh);
  MeshSegFuzz::CheckArrayLengths(mesh);
  return 0;
}
