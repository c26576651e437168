// SPDX-License-Identifier: BSD-3-Clause
// Shared by the reader fuzz targets: read the bytes from memory and check
// the outcome every MeshSeg reader promises (an error comes with an error
// code and an empty output; a read gives finite points, cells of enough ids
// in range, and arrays of a tuple per point or cell).
#ifndef MeshSegFuzzReaderChecks_h
#define MeshSegFuzzReaderChecks_h

#include "FuzzSupport.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkErrorCode.h"
#include "vtkPointData.h"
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

/// Checks that every cell of `cells` has `minimum` or more point ids, each
/// in [0, points).
inline void CheckCellIds(vtkCellArray* cells, vtkIdType minimum, vtkIdType points)
{
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(n, ids);
    MESHSEG_FUZZ_CHECK(n >= minimum, "a cell with too few points for its kind");
    for (vtkIdType k = 0; k < n; ++k)
    {
      MESHSEG_FUZZ_CHECK(ids[k] >= 0 && ids[k] < points, "a vertex id out of range");
    }
  }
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
  CheckCellIds(mesh->GetPolys(), 3, np);
}

/// Checks that every point (cell) array of `mesh` has a tuple per point
/// (cell).
inline void CheckArrayLengths(vtkPolyData* mesh)
{
  for (int a = 0; a < mesh->GetPointData()->GetNumberOfArrays(); ++a)
  {
    MESHSEG_FUZZ_CHECK(mesh->GetPointData()->GetAbstractArray(a)->GetNumberOfTuples() ==
        mesh->GetNumberOfPoints(),
      "a point array without a tuple per point");
  }
  for (int a = 0; a < mesh->GetCellData()->GetNumberOfArrays(); ++a)
  {
    MESHSEG_FUZZ_CHECK(mesh->GetCellData()->GetAbstractArray(a)->GetNumberOfTuples() ==
        mesh->GetNumberOfCells(),
      "a cell array without a tuple per cell");
  }
}
} // namespace MeshSegFuzz

#endif
