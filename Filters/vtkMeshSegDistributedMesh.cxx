// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegDistributedMesh.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>

namespace
{
using PieceMap = vtkMeshSegDistributedMesh::PieceMap;
/// (piece, point) each merged point comes from.
using PointSources = std::vector<std::pair<std::size_t, vtkIdType>>;

/// Tag of the messages from rank 0 to the other ranks.
constexpr int PieceArraysTag = 870231;

/// The global ids of `data`: the GlobalIds attribute, else an array `name`.
vtkDataArray* GlobalIds(vtkDataSetAttributes* data, const char* name)
{
  vtkDataArray* ids = data->GetGlobalIds();
  if (!ids)
  {
    ids = data->GetArray(name);
  }
  return ids && ids->GetNumberOfComponents() == 1 ? ids : nullptr;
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

/// Sets every component of tuple `i` of `array` to "no value" (-1, NaN).
void SetMissing(vtkAbstractArray* array, vtkIdType i)
{
  vtkDataArray* data = vtkDataArray::SafeDownCast(array);
  if (!data)
  {
    return; // e.g. strings: left empty
  }
  const bool real = data->GetDataType() == VTK_FLOAT || data->GetDataType() == VTK_DOUBLE;
  for (int c = 0; c < data->GetNumberOfComponents(); ++c)
  {
    data->SetComponent(i, c, real ? std::numeric_limits<double>::quiet_NaN() : -1.0);
  }
}

/// `source` restricted to the tuples `ids` (-1: missing), named `name`.
vtkSmartPointer<vtkAbstractArray> Restrict(
  vtkAbstractArray* source, const std::vector<vtkIdType>& ids, const std::string& name)
{
  vtkSmartPointer<vtkAbstractArray> out = vtk::TakeSmartPointer(source->NewInstance());
  out->SetName(name.c_str());
  out->SetNumberOfComponents(source->GetNumberOfComponents());
  out->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    if (ids[i] >= 0)
    {
      out->SetTuple(static_cast<vtkIdType>(i), ids[i], source);
    }
    else
    {
      SetMissing(out, static_cast<vtkIdType>(i));
    }
  }
  return out;
}

/**
 * `data` as bytes: VTK XML, binary (base64) and uncompressed, so that every
 * value travels exactly. (vtkCommunicator's own Send of a data object uses
 * the legacy format in ASCII, which keeps 11 digits of a double.)
 */
std::string ToBytes(vtkPolyData* data)
{
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(data);
  if (!copy->GetPoints())
  {
    vtkNew<vtkPoints> none; // the reader wants a Points element
    copy->SetPoints(none);
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(copy);
  writer->WriteToOutputStringOn();
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToNone();
  writer->Write();
  return writer->GetOutputString();
}

vtkSmartPointer<vtkPolyData> FromBytes(const std::string& bytes)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(bytes);
  reader->Update();
  return reader->GetOutput();
}

/// Every rank's `bytes`, on rank 0 (empty elsewhere).
std::vector<std::string> GatherBytes(
  vtkMultiProcessController* controller, const std::string& bytes)
{
  const int size = controller->GetNumberOfProcesses();
  long long length = static_cast<long long>(bytes.size());
  std::vector<long long> lengths(static_cast<std::size_t>(size), 0);
  controller->Gather(&length, lengths.data(), 1, 0);
  std::vector<vtkIdType> counts(lengths.begin(), lengths.end());
  std::vector<vtkIdType> offsets(static_cast<std::size_t>(size), 0);
  for (int r = 1; r < size; ++r)
  {
    offsets[static_cast<std::size_t>(r)] =
      offsets[static_cast<std::size_t>(r - 1)] + counts[static_cast<std::size_t>(r - 1)];
  }
  const bool root = controller->GetLocalProcessId() == 0;
  std::vector<char> all(root ? static_cast<std::size_t>(offsets.back() + counts.back()) + 1 : 1);
  controller->GatherV(bytes.data(), all.data(), length, counts.data(), offsets.data(), 0);
  std::vector<std::string> out;
  for (int r = 0; root && r < size; ++r)
  {
    out.emplace_back(all.data() + offsets[static_cast<std::size_t>(r)],
      static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]));
  }
  return out;
}

void SendBytes(vtkMultiProcessController* controller, const std::string& bytes, int to)
{
  const long long length = static_cast<long long>(bytes.size());
  controller->Send(&length, 1, to, PieceArraysTag);
  controller->Send(bytes.data(), static_cast<vtkIdType>(length), to, PieceArraysTag);
}

std::string ReceiveBytes(vtkMultiProcessController* controller, int from)
{
  long long length = 0;
  controller->Receive(&length, 1, from, PieceArraysTag);
  std::string bytes(static_cast<std::size_t>(length), '\0');
  controller->Receive(&bytes[0], static_cast<vtkIdType>(length), from, PieceArraysTag);
  return bytes;
}

/// The points of `data` (any dataset) as a vtkPolyData without cells.
vtkSmartPointer<vtkPolyData> PointsOnly(vtkDataSet* data)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType n = data ? data->GetNumberOfPoints() : 0;
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, data->GetPoint(i));
  }
  out->SetPoints(points);
  return out;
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

/// The global controller when `outputVector` asks for this process' piece
/// of as many pieces as there are processes (more than one); else null.
vtkMultiProcessController* DistributedController(vtkInformationVector* outputVector)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!controller || controller->GetNumberOfProcesses() < 2 || !outInfo ||
    !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) ||
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) !=
      controller->GetNumberOfProcesses() ||
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) !=
      controller->GetLocalProcessId())
  {
    return nullptr;
  }
  return controller;
}

/// What the merge needs of an input piece: points, cells, point data, cell
/// ids and ghost flags.
vtkSmartPointer<vtkPolyData> SlimPiece(vtkPolyData* input)
{
  auto slim = vtkSmartPointer<vtkPolyData>::New();
  if (input)
  {
    slim->CopyStructure(input);
    slim->GetPointData()->PassData(input->GetPointData());
    if (vtkDataArray* ids = GlobalIds(input->GetCellData(), "GlobalCellIds"))
    {
      slim->GetCellData()->SetGlobalIds(ids);
    }
    if (vtkDataArray* ghost =
          input->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()))
    {
      slim->GetCellData()->AddArray(ghost);
    }
  }
  return slim;
}

/// The points of every rank's port-1 input, in rank order.
vtkSmartPointer<vtkPolyData> JoinPoints(const std::vector<std::string>& pointPieces)
{
  vtkNew<vtkPoints> all;
  all->SetDataTypeToDouble();
  for (const std::string& piece : pointPieces)
  {
    vtkSmartPointer<vtkPolyData> points = FromBytes(piece);
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      all->InsertNextPoint(points->GetPoint(i));
    }
  }
  auto gathered = vtkSmartPointer<vtkPolyData>::New();
  gathered->SetPoints(all);
  return gathered;
}

/// Outcome of the computation on rank 0.
enum class RootOutcome
{
  Failed = 0,
  Done = 1,
  Empty = 2 ///< aborted: an empty result
};

/**
 * Rank 0: runs `self` on the gathered mesh `merged` (and the gathered points
 * when `withPoints`) as one piece, into `outputs` (one information object
 * per output port, with new data objects of the local outputs' types).
 */
RootOutcome ComputeOnRoot(vtkAlgorithm* self, vtkInformation* request, vtkPolyData* merged,
  const std::vector<std::string>& pointPieces, bool withPoints,
  vtkInformationVector* outputVector, vtkInformationVector* outputs)
{
  std::vector<vtkSmartPointer<vtkInformationVector>> inputs;
  for (int port = 0; port < self->GetNumberOfInputPorts(); ++port)
  {
    inputs.push_back(vtkSmartPointer<vtkInformationVector>::New());
    vtkSmartPointer<vtkDataObject> data;
    if (port == 0)
    {
      data = merged;
    }
    else if (port == 1 && withPoints)
    {
      data = JoinPoints(pointPieces);
    }
    if (data)
    {
      vtkNew<vtkInformation> info;
      info->Set(vtkDataObject::DATA_OBJECT(), data);
      inputs.back()->Append(info);
    }
  }
  for (int port = 0; port < self->GetNumberOfOutputPorts(); ++port)
  {
    vtkDataObject* local =
      outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT());
    vtkSmartPointer<vtkDataObject> data = vtk::TakeSmartPointer(local->NewInstance());
    vtkNew<vtkInformation> info;
    info->Set(vtkDataObject::DATA_OBJECT(), data);
    outputs->Append(info);
  }
  std::vector<vtkInformationVector*> raw;
  for (const auto& v : inputs)
  {
    raw.push_back(v);
  }
  // The gathered mesh is one piece: this call computes (it does not gather).
  if (!self->ProcessRequest(request, raw.data(), outputs))
  {
    return RootOutcome::Failed;
  }
  vtkPolyData* result = vtkPolyData::GetData(outputs, 0);
  if (result && result->GetNumberOfPoints() == merged->GetNumberOfPoints() &&
    result->GetNumberOfCells() == merged->GetNumberOfCells())
  {
    return RootOutcome::Done;
  }
  if (result && result->GetNumberOfPoints() > 0)
  {
    vtkErrorWithObjectMacro(self, "The result on the gathered mesh does not match it.");
    return RootOutcome::Failed;
  }
  return RootOutcome::Empty;
}
} // namespace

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

void vtkMeshSegDistributedMesh::PieceArrays(
  vtkPolyData* merged, vtkPolyData* result, const PieceMap& map, vtkPolyData* carrier)
{
  carrier->Initialize();
  vtkFieldData* out = carrier->GetFieldData();
  const auto collect = [out](vtkFieldData* from, vtkFieldData* given,
                         const std::vector<vtkIdType>* ids, const char* prefix) {
    for (int a = 0; a < from->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = from->GetAbstractArray(a);
      const char* name = array ? array->GetName() : nullptr;
      if (!name || given->GetAbstractArray(name) == array)
      {
        continue; // unnamed, or passed through from the input
      }
      if (ids)
      {
        out->AddArray(Restrict(array, *ids, std::string(prefix) + name));
      }
      else
      {
        vtkSmartPointer<vtkAbstractArray> copy = vtk::TakeSmartPointer(array->NewInstance());
        copy->DeepCopy(array); // field data: small
        copy->SetName((std::string(prefix) + name).c_str());
        out->AddArray(copy);
      }
    }
  };
  collect(result->GetPointData(), merged->GetPointData(), &map.Points, "P");
  collect(result->GetCellData(), merged->GetCellData(), &map.Cells, "C");
  collect(result->GetFieldData(), merged->GetFieldData(), nullptr, "F");
  vtkNew<vtkStringArray> active;
  active->SetName("A");
  vtkDataArray* pointScalars = result->GetPointData()->GetScalars();
  vtkDataArray* cellScalars = result->GetCellData()->GetScalars();
  active->InsertNextValue(pointScalars && pointScalars->GetName() ? pointScalars->GetName() : "");
  active->InsertNextValue(cellScalars && cellScalars->GetName() ? cellScalars->GetName() : "");
  out->AddArray(active);
}

void vtkMeshSegDistributedMesh::AddPieceArrays(vtkPolyData* carrier, vtkPolyData* piece, vtkPolyData* output)
{
  output->ShallowCopy(piece);
  vtkFieldData* in = carrier->GetFieldData();
  vtkSmartPointer<vtkStringArray> active = vtkStringArray::SafeDownCast(in->GetAbstractArray("A"));
  // The carrier's arrays are renamed and handed over (no copy).
  std::vector<vtkSmartPointer<vtkAbstractArray>> arrays;
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    arrays.emplace_back(in->GetAbstractArray(a));
  }
  for (vtkAbstractArray* array : arrays)
  {
    const std::string name = array && array->GetName() ? array->GetName() : "";
    if (name.size() < 2 || array == active)
    {
      continue;
    }
    array->SetName(name.c_str() + 1);
    switch (name[0])
    {
      case 'P':
        output->GetPointData()->AddArray(array);
        break;
      case 'C':
        output->GetCellData()->AddArray(array);
        break;
      case 'F':
        output->GetFieldData()->AddArray(array);
        break;
      default:
        break;
    }
  }
  if (active && active->GetNumberOfValues() == 2)
  {
    if (!active->GetValue(0).empty())
    {
      output->GetPointData()->SetActiveScalars(active->GetValue(0).c_str());
    }
    if (!active->GetValue(1).empty())
    {
      output->GetCellData()->SetActiveScalars(active->GetValue(1).c_str());
    }
  }
}

//------------------------------------------------------------------------------
bool vtkMeshSegDistributedMesh::Execute(vtkAlgorithm* self, vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, int& status)
{
  vtkMultiProcessController* controller = DistributedController(outputVector);
  if (!controller)
  {
    return false;
  }
  const int rank = controller->GetLocalProcessId();
  const int size = controller->GetNumberOfProcesses();

  // Gather port 0's pieces and port 1's points (optional) to rank 0.
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  const std::vector<std::string> pieces = GatherBytes(controller, ToBytes(SlimPiece(input)));
  const bool withPoints =
    self->GetNumberOfInputPorts() > 1 && inputVector[1]->GetNumberOfInformationObjects() > 0;
  std::vector<std::string> pointPieces;
  if (withPoints)
  {
    pointPieces =
      GatherBytes(controller, ToBytes(PointsOnly(vtkDataSet::GetData(inputVector[1]))));
  }

  // Compute on rank 0.
  std::vector<PieceMap> maps;
  vtkSmartPointer<vtkPolyData> merged;
  vtkNew<vtkInformationVector> outputs;
  int code = static_cast<int>(RootOutcome::Failed);
  if (rank == 0)
  {
    std::vector<vtkSmartPointer<vtkPolyData>> owned;
    std::vector<vtkPolyData*> meshes;
    for (const std::string& piece : pieces)
    {
      owned.push_back(FromBytes(piece));
      meshes.push_back(owned.back());
    }
    merged = MergePieces(meshes, maps);
    maps.resize(static_cast<std::size_t>(size));
    code = static_cast<int>(
      ComputeOnRoot(self, request, merged, pointPieces, withPoints, outputVector, outputs));
  }
  controller->Broadcast(&code, 1, 0);
  const auto outcome = static_cast<RootOutcome>(code);

  // Further output ports: rank 0's results, empty elsewhere.
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  for (int port = 1; port < self->GetNumberOfOutputPorts(); ++port)
  {
    vtkDataObject* local =
      outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT());
    local->Initialize();
    if (rank == 0 && outcome == RootOutcome::Done)
    {
      local->ShallowCopy(outputs->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()));
    }
  }
  status = outcome == RootOutcome::Failed ? 0 : 1;
  if (outcome != RootOutcome::Done)
  {
    output->Initialize();
    if (outcome == RootOutcome::Failed && rank != 0)
    {
      vtkErrorWithObjectMacro(self, "Failed on the mesh gathered to rank 0 (see its messages).");
    }
    return true;
  }

  // Scatter: each rank's piece plus the arrays of its points and cells.
  vtkNew<vtkPolyData> empty;
  vtkPolyData* piece = input ? input : empty.GetPointer();
  vtkNew<vtkPolyData> carrier;
  if (rank == 0)
  {
    vtkPolyData* result = vtkPolyData::GetData(outputs, 0);
    for (int r = 1; r < size; ++r)
    {
      PieceArrays(merged, result, maps[static_cast<std::size_t>(r)], carrier);
      SendBytes(controller, ToBytes(carrier), r);
    }
    PieceArrays(merged, result, maps[0], carrier);
    AddPieceArrays(carrier, piece, output);
  }
  else
  {
    AddPieceArrays(FromBytes(ReceiveBytes(controller, 0)), piece, output);
  }
  return true;
}
