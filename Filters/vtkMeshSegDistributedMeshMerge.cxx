// SPDX-License-Identifier: BSD-3-Clause
// vtkMeshSegDistributedMesh::MergePieces: the pieces of a distributed mesh
// merged into one mesh (points by global id or position, cells once, ghost
// copies mapped to their owners, the common point arrays).
#include "vtkMeshSegDistributedMesh.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>
#include <map>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace
{
using PieceMap = vtkMeshSegDistributedMesh::PieceMap;
/// (piece, point) each merged point comes from.
using PointSources = std::vector<std::pair<std::size_t, vtkIdType>>;

vtkDataArray* GlobalIds(vtkDataSetAttributes* data, const char* name)
{
  return vtkMeshSegDistributedMesh::GlobalIds(data, name);
}

struct Coordinates
{
  double X[3];
  bool operator==(const Coordinates& o) const
  {
    return this->X[0] == o.X[0] && this->X[1] == o.X[1] && this->X[2] == o.X[2];
  }
};

struct CoordinatesHash
{
  std::size_t operator()(const Coordinates& c) const
  {
    const std::hash<double> h;
    std::size_t seed = h(c.X[0]);
    seed ^= h(c.X[1]) + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2);
    seed ^= h(c.X[2]) + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2);
    return seed;
  }
};

/// The cell arrays of `mesh` in cell-id order: verts, lines, polys, strips.
std::array<vtkCellArray*, 4> CellArrays(vtkPolyData* mesh)
{
  return { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips() };
}

/// Renumbers the items 0..n-1 by ascending `keys` (stable): returns new[old].
std::vector<vtkIdType> OrderByKey(const std::vector<vtkIdType>& keys)
{
  std::vector<vtkIdType> order(keys.size());
  std::iota(order.begin(), order.end(), vtkIdType(0));
  std::stable_sort(order.begin(), order.end(),
    [&keys](vtkIdType a, vtkIdType b) { return keys[a] < keys[b]; });
  std::vector<vtkIdType> renumber(keys.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    renumber[static_cast<std::size_t>(order[k])] = static_cast<vtkIdType>(k);
  }
  return renumber;
}

/// Points: one per global id (then in id order) or per exact position. Fills
/// maps[r].Points; returns the (piece, point) each merged point comes from.
PointSources MergePoints(const std::vector<vtkPolyData*>& pieces,
  const std::vector<std::size_t>& used, bool pointIds, std::vector<PieceMap>& maps)
{
  PointSources pointSource;
  if (pointIds)
  {
    std::unordered_map<vtkIdType, vtkIdType> index;
    std::vector<vtkIdType> keys;
    for (std::size_t r : used)
    {
      vtkDataArray* ids = GlobalIds(pieces[r]->GetPointData(), "GlobalPointIds");
      for (vtkIdType i = 0; i < pieces[r]->GetNumberOfPoints(); ++i)
      {
        const auto gid = static_cast<vtkIdType>(ids->GetTuple1(i));
        const auto it = index.emplace(gid, static_cast<vtkIdType>(keys.size()));
        if (it.second)
        {
          keys.push_back(gid);
          pointSource.emplace_back(r, i);
        }
        maps[r].Points[static_cast<std::size_t>(i)] = it.first->second;
      }
    }
    const std::vector<vtkIdType> renumber = OrderByKey(keys);
    std::vector<std::pair<std::size_t, vtkIdType>> sorted(pointSource.size());
    for (std::size_t k = 0; k < pointSource.size(); ++k)
    {
      sorted[static_cast<std::size_t>(renumber[k])] = pointSource[k];
    }
    pointSource.swap(sorted);
    for (std::size_t r : used)
    {
      for (vtkIdType& id : maps[r].Points)
      {
        id = renumber[static_cast<std::size_t>(id)];
      }
    }
  }
  else
  {
    std::unordered_map<Coordinates, vtkIdType, CoordinatesHash> index;
    for (std::size_t r : used)
    {
      for (vtkIdType i = 0; i < pieces[r]->GetNumberOfPoints(); ++i)
      {
        Coordinates c;
        pieces[r]->GetPoint(i, c.X);
        const auto it = index.emplace(c, static_cast<vtkIdType>(pointSource.size()));
        if (it.second)
        {
          pointSource.emplace_back(r, i);
        }
        maps[r].Points[static_cast<std::size_t>(i)] = it.first->second;
      }
    }
  }
  return pointSource;
}

/// A cell of a piece that the merged mesh keeps.
struct KeptCell
{
  std::size_t Piece;
  vtkIdType Cell; // in its piece
  int Kind;       // 0 verts, 1 lines, 2 polys, 3 strips
  vtkIdType Key;  // global id, or order of appearance
};

/// Which cells the merged mesh keeps, in their merged order, and which are
/// left out (ghost copies, or cells kept from an earlier piece).
struct CellSelection
{
  std::vector<KeptCell> Kept;
  std::unordered_map<vtkIdType, vtkIdType> KeptById; // global cell id -> index in Kept
  std::vector<std::pair<std::size_t, vtkIdType>> LeftOut; // (piece, cell)
  std::vector<vtkIdType> Order; // indices into Kept, in merged order
};

/// Cells: owned cells once (per global id when there are ids), ordered by
/// kind (verts, lines, polys, strips), then by id or by appearance.
CellSelection SelectCells(
  const std::vector<vtkPolyData*>& pieces, const std::vector<std::size_t>& used, bool cellIds)
{
  CellSelection s;
  std::vector<KeptCell>& kept = s.Kept;
  for (std::size_t r : used)
  {
    vtkPolyData* piece = pieces[r];
    vtkDataArray* ids = cellIds ? GlobalIds(piece->GetCellData(), "GlobalCellIds") : nullptr;
    vtkDataArray* ghost = piece->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
    vtkIdType cell = 0;
    const std::array<vtkCellArray*, 4> arrays = CellArrays(piece);
    for (int kind = 0; kind < 4; ++kind)
    {
      for (vtkIdType j = 0; j < arrays[kind]->GetNumberOfCells(); ++j, ++cell)
      {
        if (ghost &&
          (static_cast<int>(ghost->GetTuple1(cell)) & vtkDataSetAttributes::DUPLICATECELL))
        {
          s.LeftOut.emplace_back(r, cell);
          continue;
        }
        const vtkIdType key = ids ? static_cast<vtkIdType>(ids->GetTuple1(cell))
                                  : static_cast<vtkIdType>(kept.size());
        if (ids && !s.KeptById.emplace(key, static_cast<vtkIdType>(kept.size())).second)
        {
          s.LeftOut.emplace_back(r, cell); // the same cell is kept from an earlier piece
          continue;
        }
        kept.push_back({ r, cell, kind, key });
      }
    }
  }
  s.Order.resize(kept.size());
  std::iota(s.Order.begin(), s.Order.end(), vtkIdType(0));
  std::stable_sort(s.Order.begin(), s.Order.end(), [&kept](vtkIdType a, vtkIdType b) {
    const KeptCell& ka = kept[static_cast<std::size_t>(a)];
    const KeptCell& kb = kept[static_cast<std::size_t>(b)];
    return ka.Kind != kb.Kind ? ka.Kind < kb.Kind : ka.Key < kb.Key;
  });
  return s;
}

/// The merged cells of each kind, with maps[r].Cells filled (left-out cells
/// map to the cell kept for them: same id, or same points).
std::array<vtkSmartPointer<vtkCellArray>, 4> MergeCells(const std::vector<vtkPolyData*>& pieces,
  const CellSelection& s, bool cellIds, std::vector<PieceMap>& maps)
{
  std::array<vtkSmartPointer<vtkCellArray>, 4> cells;
  for (auto& c : cells)
  {
    c = vtkSmartPointer<vtkCellArray>::New();
  }
  std::vector<vtkIdType> ptIds;
  std::map<std::pair<int, std::vector<vtkIdType>>, vtkIdType> byPoints; // for ghosts without ids
  for (std::size_t k = 0; k < s.Order.size(); ++k)
  {
    const KeptCell& c = s.Kept[static_cast<std::size_t>(s.Order[k])];
    vtkIdType npts;
    const vtkIdType* pts;
    pieces[c.Piece]->GetCellPoints(c.Cell, npts, pts);
    ptIds.resize(static_cast<std::size_t>(npts));
    for (vtkIdType p = 0; p < npts; ++p)
    {
      ptIds[static_cast<std::size_t>(p)] = maps[c.Piece].Points[static_cast<std::size_t>(pts[p])];
    }
    cells[c.Kind]->InsertNextCell(npts, ptIds.data());
    maps[c.Piece].Cells[static_cast<std::size_t>(c.Cell)] = static_cast<vtkIdType>(k);
    if (!cellIds && !s.LeftOut.empty())
    {
      std::sort(ptIds.begin(), ptIds.end());
      byPoints.emplace(std::make_pair(c.Kind, ptIds), static_cast<vtkIdType>(k));
    }
  }
  // Left-out cells map to the cell kept for them (same id, or same points).
  for (const auto& g : s.LeftOut)
  {
    vtkPolyData* piece = pieces[g.first];
    vtkIdType& target = maps[g.first].Cells[static_cast<std::size_t>(g.second)];
    if (cellIds)
    {
      const auto gid = static_cast<vtkIdType>(
        GlobalIds(piece->GetCellData(), "GlobalCellIds")->GetTuple1(g.second));
      const auto it = s.KeptById.find(gid);
      if (it != s.KeptById.end())
      {
        const KeptCell& c = s.Kept[static_cast<std::size_t>(it->second)];
        target = maps[c.Piece].Cells[static_cast<std::size_t>(c.Cell)];
      }
      continue;
    }
    vtkIdType npts;
    const vtkIdType* pts;
    piece->GetCellPoints(g.second, npts, pts);
    ptIds.resize(static_cast<std::size_t>(npts));
    for (vtkIdType p = 0; p < npts; ++p)
    {
      ptIds[static_cast<std::size_t>(p)] = maps[g.first].Points[static_cast<std::size_t>(pts[p])];
    }
    std::sort(ptIds.begin(), ptIds.end());
    const vtkIdType nv = piece->GetNumberOfVerts();
    const vtkIdType nl = piece->GetNumberOfLines();
    const vtkIdType np = piece->GetNumberOfPolys();
    const int kind =
      g.second < nv ? 0 : (g.second < nv + nl ? 1 : (g.second < nv + nl + np ? 2 : 3));
    const auto it = byPoints.find(std::make_pair(kind, ptIds));
    if (it != byPoints.end())
    {
      target = it->second;
    }
  }
  return cells;
}

/// The point arrays every used piece has (same type and components), for
/// the merged points; attributes stay attributes (ghost flags are dropped).
void CopyCommonPointArrays(const std::vector<vtkPolyData*>& pieces,
  const std::vector<std::size_t>& used, const PointSources& pointSource, vtkPolyData* merged)
{
  vtkPointData* first = pieces[used.front()]->GetPointData();
  for (int a = 0; a < first->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = first->GetAbstractArray(a);
    const char* name = array->GetName();
    if (!name || !strcmp(name, vtkDataSetAttributes::GhostArrayName()))
    {
      continue;
    }
    bool everywhere = true;
    for (std::size_t r : used)
    {
      vtkAbstractArray* other = pieces[r]->GetPointData()->GetAbstractArray(name);
      everywhere = everywhere && other && other->GetDataType() == array->GetDataType() &&
        other->GetNumberOfComponents() == array->GetNumberOfComponents();
    }
    if (!everywhere)
    {
      continue;
    }
    vtkSmartPointer<vtkAbstractArray> out = vtk::TakeSmartPointer(array->NewInstance());
    out->SetName(name);
    out->SetNumberOfComponents(array->GetNumberOfComponents());
    out->SetNumberOfTuples(static_cast<vtkIdType>(pointSource.size()));
    for (std::size_t k = 0; k < pointSource.size(); ++k)
    {
      out->SetTuple(static_cast<vtkIdType>(k), pointSource[k].second,
        pieces[pointSource[k].first]->GetPointData()->GetAbstractArray(name));
    }
    const int attribute = first->IsArrayAnAttribute(a);
    if (attribute >= 0)
    {
      merged->GetPointData()->SetAttribute(out, attribute);
    }
    else
    {
      merged->GetPointData()->AddArray(out);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkDataArray* vtkMeshSegDistributedMesh::GlobalIds(vtkDataSetAttributes* data, const char* name)
{
  vtkDataArray* ids = data->GetGlobalIds();
  if (!ids)
  {
    ids = data->GetArray(name);
  }
  return ids && ids->GetNumberOfComponents() == 1 ? ids : nullptr;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkMeshSegDistributedMesh::MergePieces(
  const std::vector<vtkPolyData*>& pieces, std::vector<PieceMap>& maps)
{
  auto merged = vtkSmartPointer<vtkPolyData>::New();
  maps.assign(pieces.size(), PieceMap());
  std::vector<std::size_t> used; // the non-empty pieces
  bool pointIds = true;
  bool cellIds = true;
  for (std::size_t r = 0; r < pieces.size(); ++r)
  {
    vtkPolyData* piece = pieces[r];
    if (!piece)
    {
      continue;
    }
    maps[r].Points.assign(static_cast<std::size_t>(piece->GetNumberOfPoints()), -1);
    maps[r].Cells.assign(static_cast<std::size_t>(piece->GetNumberOfCells()), -1);
    if (piece->GetNumberOfPoints() > 0)
    {
      used.push_back(r);
      pointIds = pointIds && GlobalIds(piece->GetPointData(), "GlobalPointIds");
      cellIds = cellIds &&
        (piece->GetNumberOfCells() == 0 || GlobalIds(piece->GetCellData(), "GlobalCellIds"));
    }
  }
  if (used.empty())
  {
    return merged;
  }
  const PointSources pointSource = MergePoints(pieces, used, pointIds, maps);
  const std::array<vtkSmartPointer<vtkCellArray>, 4> cells =
    MergeCells(pieces, SelectCells(pieces, used, cellIds), cellIds, maps);

  vtkNew<vtkPoints> points;
  points->SetDataType(pieces[used.front()]->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(pointSource.size()));
  for (std::size_t k = 0; k < pointSource.size(); ++k)
  {
    points->SetPoint(static_cast<vtkIdType>(k),
      pieces[pointSource[k].first]->GetPoint(pointSource[k].second));
  }
  merged->SetPoints(points);
  merged->SetVerts(cells[0]);
  merged->SetLines(cells[1]);
  merged->SetPolys(cells[2]);
  merged->SetStrips(cells[3]);
  CopyCommonPointArrays(pieces, used, pointSource, merged);
  return merged;
}
