// SPDX-License-Identifier: BSD-3-Clause
// Shared by the reader fuzz targets: read the bytes from memory and check
// the outcome every MeshSeg reader promises (an error comes with an error
// code and an empty output; a read gives finite points and polygons of 3 or
// more ids in range).
#ifndef MeshSegFuzzReaderChecks_h
#define MeshSegFuzzReaderChecks_h

#include "FuzzSupport.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkErrorCode.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <string>

namespace MeshSegFuzz
{
/// Reads `bytes` with `reader` (ReadFromInputString); false when it reported
/// an error, after checking the error code and the empty output.
template <typename Reader>
bool ReadChecked(Reader* reader, const std::string& bytes)
{
  reader->ReadFromInputStringOn();
  reader->SetInputString(bytes);
  int errors = 0;
  {
    ErrorWatcher watcher(reader);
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
    return false;
  }
  MESHSEG_FUZZ_CHECK(reader->GetErrorCode() == vtkErrorCode::NoError, "an error code without an error event");
  return true;
}

/// Checks that every point of `mesh` is finite and every polygon has 3 or
/// more point ids, each in range.
inline void CheckFinitePolygons(vtkPolyData* mesh)
{
  const vtkIdType np = mesh->GetNumberOfPoints();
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
}
} // namespace MeshSegFuzz

#endif
