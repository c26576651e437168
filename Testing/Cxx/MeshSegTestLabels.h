// SPDX-License-Identifier: BSD-3-Clause
// CheckLabels: the invariants of a face segmentation of a VTK mesh, for the
// C++ tests of the VTK filters.
#ifndef MeshSegTestLabels_h
#define MeshSegTestLabels_h

#include "MeshSegTestCheck.h"

#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace MeshSegTestLabels
{
/// Labels 0..k-1 without gaps, every cell labelled, each segment connected
/// through shared edges. Returns k (0 on failure).
inline int CheckLabels(vtkPolyData* mesh, vtkDataArray* labels, const std::string& what)
{
  CHECK(labels && labels->GetNumberOfTuples() == mesh->GetNumberOfCells(), what << ": one label per cell");
  if (!labels || labels->GetNumberOfTuples() != mesh->GetNumberOfCells())
  {
    return 0;
  }
  std::set<int> values;
  for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
  {
    values.insert(static_cast<int>(labels->GetTuple1(c)));
  }
  const int k = static_cast<int>(values.size());
  CHECK(*values.begin() == 0 && *values.rbegin() == k - 1, what << ": labels 0..k-1 without gaps");
  // Connectivity of each segment through edges (union-find over cells).
  std::vector<vtkIdType> parent(static_cast<std::size_t>(mesh->GetNumberOfCells()));
  for (std::size_t i = 0; i < parent.size(); ++i)
  {
    parent[i] = static_cast<vtkIdType>(i);
  }
  auto find = [&](vtkIdType x) {
    while (parent[static_cast<std::size_t>(x)] != x)
    {
      x = parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    }
    return x;
  };
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> edgeCell;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    for (vtkIdType k2 = 0; k2 < ids->GetNumberOfIds(); ++k2)
    {
      vtkIdType a = ids->GetId(k2), b = ids->GetId((k2 + 1) % ids->GetNumberOfIds());
      if (a > b)
      {
        std::swap(a, b);
      }
      auto it = edgeCell.find({ a, b });
      if (it == edgeCell.end())
      {
        edgeCell[{ a, b }] = c;
      }
      else if (labels->GetTuple1(it->second) == labels->GetTuple1(c))
      {
        parent[static_cast<std::size_t>(find(c))] = find(it->second);
      }
    }
  }
  std::map<int, std::set<vtkIdType>> roots;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    roots[static_cast<int>(labels->GetTuple1(c))].insert(find(c));
  }
  for (const auto& r : roots)
  {
    CHECK(r.second.size() == 1, what << ": segment " << r.first << " is connected (" << r.second.size() << " pieces)");
  }
  return k;
}
}

#endif
