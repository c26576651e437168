// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegPolygonCells.h
 * @brief Private to the MeshSeg readers (not wrapped): a vtkCellArray of
 * polygons made from an offsets and a connectivity array, as the OFF and
 * PLY readers collect them.
 */
#ifndef vtkMeshSegPolygonCells_h
#define vtkMeshSegPolygonCells_h

#include "vtkCellArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <vector>

namespace vtkMeshSegInternal
{
/// Polygon i uses connectivity[offsets[i]] to connectivity[offsets[i + 1]]
/// (offsets starts with 0 and has one entry more than there are polygons).
template <typename Id>
vtkSmartPointer<vtkCellArray> PolygonCells(const std::vector<Id>& offsets, const std::vector<Id>& connectivity)
{
  vtkNew<vtkIdTypeArray> offsetArray;
  offsetArray->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
  std::copy(offsets.begin(), offsets.end(), offsetArray->GetPointer(0));
  vtkNew<vtkIdTypeArray> connectivityArray;
  connectivityArray->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
  std::copy(connectivity.begin(), connectivity.end(), connectivityArray->GetPointer(0));
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsetArray, connectivityArray);
  return cells;
}
}

#endif
