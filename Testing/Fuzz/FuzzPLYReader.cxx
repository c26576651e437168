// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the bytes are a PLY file, read from memory by
// vtkMeshSegPLYReader (ReadFromInputString). A read either fails with an
// error, an error code and an empty output, or gives a mesh whose point
// count is the one the header announces (found here, independently of the
// reader), whose cells are polygons with ids in range, whose coordinates are
// finite and whose arrays have a tuple per point or per cell.
#include "FuzzSupport.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkErrorCode.h"
#include "vtkMeshSegPLYReader.h"
#include "vtkPointData.h"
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
  reader->ReadFromInputStringOn();
  reader->SetInputString(bytes);
  int errors = 0;
  {
    MeshSegFuzz::ErrorWatcher watcher(reader);
    reader->Update();
    errors = watcher.Errors;
  }
  vtkPolyData* mesh = reader->GetOutput();
  if (errors > 0)
  {
    MESHSEG_FUZZ_CHECK(reader->GetErrorCode() != vtkErrorCode::NoError,
      "an error was reported without an error code");
    MESHSEG_FUZZ_CHECK(mesh->GetNumberOfPoints() == 0 && mesh->GetNumberOfCells() == 0,
      "an error was reported but the output is not empty");
    return 0;
  }
  MESHSEG_FUZZ_CHECK(reader->GetErrorCode() == vtkErrorCode::NoError, "an error code without an error event");
  const vtkIdType np = mesh->GetNumberOfPoints();
  MESHSEG_FUZZ_CHECK(np == AnnouncedVertices(bytes), "the point count is not the announced one");
  MESHSEG_FUZZ_CHECK(mesh->GetNumberOfCells() == mesh->GetNumberOfPolys(), "a cell is not a polygon");
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    MESHSEG_FUZZ_CHECK(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]),
      "a coordinate is not finite");
  }
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(n, ids);
    MESHSEG_FUZZ_CHECK(n >= 3, "a polygon with fewer than 3 vertices");
    for (vtkIdType k = 0; k < n; ++k)
    {
      MESHSEG_FUZZ_CHECK(ids[k] >= 0 && ids[k] < np, "a vertex id out of range");
    }
  }
  for (int a = 0; a < mesh->GetPointData()->GetNumberOfArrays(); ++a)
  {
    MESHSEG_FUZZ_CHECK(mesh->GetPointData()->GetAbstractArray(a)->GetNumberOfTuples() == np,
      "a point array without a tuple per point");
  }
  for (int a = 0; a < mesh->GetCellData()->GetNumberOfArrays(); ++a)
  {
    MESHSEG_FUZZ_CHECK(mesh->GetCellData()->GetAbstractArray(a)->GetNumberOfTuples() == mesh->GetNumberOfCells(),
      "a cell array without a tuple per cell");
  }
  return 0;
}
