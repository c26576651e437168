// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegInternal.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVersion.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace
{
/// False (with a message) when a cell of `cells` refers to a point id
/// outside [0, np): such ids would make the triangulation and the core read
/// outside the points.
bool CheckPointIds(
  vtkCellArray* cells, vtkIdType np, vtkIdType firstCell, const char* kind, std::string& error)
{
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType c = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (ids[k] < 0 || ids[k] >= np)
      {
        std::ostringstream os;
        os << kind << " " << c << " (cell " << firstCell + c << ") refers to point " << ids[k]
           << ", out of range [0, " << np << ")";
        error = os.str();
        return false;
      }
    }
  }
  return true;
}
} // namespace

namespace vtkMeshSegInternal
{
bool ToCoreMesh(vtkPolyData* input, meshseg::Points& V, meshseg::Triangles& F, std::string& error,
  std::vector<vtkIdType>* faceCells)
{
  const vtkIdType np = input->GetNumberOfPoints();
  if (np > std::numeric_limits<meshseg::Index>::max())
  {
    error = "the mesh has too many points for MeshSeg (limit 2^31 - 1)";
    return false;
  }
  if (input->GetNumberOfStrips() > 0)
  {
    std::ostringstream os;
    os << "the input has " << input->GetNumberOfStrips()
       << " triangle strips; MeshSeg needs triangles: apply vtkTriangleFilter (ParaView: "
          "Filters > Triangulate) first";
    error = os.str();
    return false;
  }
  vtkCellArray* polys = input->GetPolys();
  vtkIdType nonTriangles = 0;
  vtkIdType firstBad = -1;
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    if (polys->GetCellSize(c) != 3)
    {
      if (firstBad < 0)
      {
        firstBad = c;
      }
      ++nonTriangles;
    }
  }
  if (nonTriangles > 0)
  {
    std::ostringstream os;
    os << "the input has " << nonTriangles << " polygons that are not triangles (the first is polygon "
       << firstBad << ", with " << polys->GetCellSize(firstBad)
       << " vertices); MeshSeg needs triangles: apply vtkTriangleFilter (ParaView: Filters > "
          "Triangulate) first";
    error = os.str();
    return false;
  }
  if (polys->GetNumberOfCells() == 0)
  {
    error = "the input has no triangles";
    return false;
  }
  if (polys->GetNumberOfCells() > std::numeric_limits<meshseg::Index>::max())
  {
    error = "the mesh has too many triangles for MeshSeg (limit 2^31 - 1)";
    return false;
  }
  if (!CheckPointIds(polys, np, input->GetNumberOfVerts() + input->GetNumberOfLines(), "triangle",
        error))
  {
    return false;
  }

  V.resize(np, 3);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    input->GetPoints()->GetPoint(i, p);
    V(i, 0) = p[0];
    V(i, 1) = p[1];
    V(i, 2) = p[2];
  }
  F.resize(polys->GetNumberOfCells(), 3);
  const vtkIdType firstPolyCell = input->GetNumberOfVerts() + input->GetNumberOfLines();
  if (faceCells)
  {
    faceCells->resize(static_cast<std::size_t>(polys->GetNumberOfCells()));
  }
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType f = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++f)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    it->GetCurrentCell(n, ids);
    for (int k = 0; k < 3; ++k)
    {
      F(f, k) = static_cast<meshseg::Index>(ids[k]);
    }
    if (faceCells)
    {
      (*faceCells)[static_cast<std::size_t>(f)] = firstPolyCell + f;
    }
  }
  return true;
}

bool IsTriangleMesh(vtkPolyData* input)
{
  if (input->GetNumberOfStrips() > 0)
  {
    return false;
  }
  vtkCellArray* polys = input->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    if (polys->GetCellSize(c) != 3)
    {
      return false;
    }
  }
  return true;
}

bool ToCoreMeshTriangulating(vtkPolyData* input, meshseg::Points& V, meshseg::Triangles& F,
  std::vector<vtkIdType>& triangleCell, std::string& error)
{
  if (IsTriangleMesh(input))
  {
    return ToCoreMesh(input, V, F, error, &triangleCell);
  }
  // vtkTriangleFilter reads the points of every cell without a check.
  const vtkIdType np = input->GetNumberOfPoints();
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  if (!CheckPointIds(input->GetPolys(), np, firstPoly, "polygon", error) ||
    !CheckPointIds(
      input->GetStrips(), np, firstPoly + input->GetNumberOfPolys(), "triangle strip", error))
  {
    return false;
  }
  // Triangulate a copy holding only the surface cells, tagged with their
  // input cell ids (polys come after verts and lines, strips last).
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(input->GetPoints());
  surface->SetPolys(input->GetPolys());
  surface->SetStrips(input->GetStrips());
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("vtkMeshSegCellId");
  const vtkIdType count = input->GetNumberOfPolys() + input->GetNumberOfStrips();
  ids->SetNumberOfTuples(count);
  for (vtkIdType c = 0; c < count; ++c)
  {
    ids->SetValue(c, firstPoly + c);
  }
  surface->GetCellData()->AddArray(ids);
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surface);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  triangulate->Update();
  vtkPolyData* tri = triangulate->GetOutput();
  auto* map = vtkIdTypeArray::SafeDownCast(tri->GetCellData()->GetArray("vtkMeshSegCellId"));
  if (!map || map->GetNumberOfTuples() != tri->GetNumberOfCells())
  {
    error = "triangulating the input failed";
    return false;
  }
  // vtkTriangleFilter drops the polygons its ear cutting fails on (some
  // warped or self-overlapping quads, polygons with repeated points): they
  // would lose their faces and get no label. Add them as triangle fans.
  std::vector<char> covered(static_cast<std::size_t>(input->GetNumberOfCells()), 0);
  for (vtkIdType t = 0; t < map->GetNumberOfTuples(); ++t)
  {
    covered[static_cast<std::size_t>(map->GetValue(t))] = 1;
  }
  auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  vtkIdType c = firstPoly;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* cell = nullptr;
    it->GetCurrentCell(n, cell);
    if (covered[static_cast<std::size_t>(c)])
    {
      continue;
    }
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      const vtkIdType fan[3] = { cell[0], cell[k], cell[k + 1] };
      tri->GetPolys()->InsertNextCell(3, fan);
      map->InsertNextValue(c);
    }
  }
  if (!ToCoreMesh(tri, V, F, error))
  {
    return false;
  }
  triangleCell.assign(map->GetPointer(0), map->GetPointer(0) + map->GetNumberOfTuples());
  return true;
}

void CellLabels(vtkPolyData* input, const meshseg::Points& V, const meshseg::Triangles& F,
  const std::vector<vtkIdType>& triangleCell, const std::vector<meshseg::Index>& faceLabels,
  std::vector<int>& cellLabels)
{
  cellLabels.assign(static_cast<std::size_t>(input->GetNumberOfCells()), -1);
  // Most cells are single triangles: take their label directly; for cells
  // made of several triangles, sum the areas per label.
  std::vector<std::vector<std::pair<int, double>>> votes;
  std::vector<int> count(cellLabels.size(), 0);
  for (std::size_t t = 0; t < triangleCell.size(); ++t)
  {
    ++count[static_cast<std::size_t>(triangleCell[t])];
  }
  for (std::size_t t = 0; t < triangleCell.size(); ++t)
  {
    const auto c = static_cast<std::size_t>(triangleCell[t]);
    const int label = static_cast<int>(faceLabels[t]);
    if (count[c] == 1)
    {
      cellLabels[c] = label;
      continue;
    }
    const Eigen::RowVector3d a = V.row(F(t, 0)), b = V.row(F(t, 1)), d = V.row(F(t, 2));
    const double area = 0.5 * (b - a).cross(d - a).norm();
    if (cellLabels[c] == -1)
    {
      cellLabels[c] = -2 - static_cast<int>(votes.size()); // index into votes
      votes.emplace_back();
    }
    auto& v = votes[static_cast<std::size_t>(-2 - cellLabels[c])];
    auto it = std::find_if(v.begin(), v.end(), [label](const std::pair<int, double>& p) { return p.first == label; });
    if (it == v.end())
    {
      v.emplace_back(label, area);
    }
    else
    {
      it->second += area;
    }
  }
  for (int& label : cellLabels)
  {
    if (label <= -2)
    {
      const auto& v = votes[static_cast<std::size_t>(-2 - label)];
      std::pair<int, double> best = v.front();
      for (const auto& p : v)
      {
        if (p.second > best.second || (p.second == best.second && p.first < best.first))
        {
          best = p;
        }
      }
      label = best.first;
    }
  }
}

void AddSegmentArrays(vtkPolyData* output, const meshseg::Points& V, const meshseg::Triangles& F,
  const std::vector<vtkIdType>& triangleCell, const std::vector<meshseg::Index>& vertexLabels,
  const std::vector<meshseg::Index>& faceLabels, meshseg::Index numberOfSegments,
  const std::vector<double>* cost)
{
  vtkNew<vtkIntArray> pointLabels;
  pointLabels->SetName("SegmentId");
  pointLabels->SetNumberOfTuples(output->GetNumberOfPoints());
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    pointLabels->SetValue(i, static_cast<int>(vertexLabels[static_cast<std::size_t>(i)]));
  }
  output->GetPointData()->AddArray(pointLabels);
  if (cost)
  {
    vtkNew<vtkDoubleArray> c;
    c->SetName("SegmentCost");
    c->SetNumberOfTuples(output->GetNumberOfPoints());
    for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
    {
      const double v = (*cost)[static_cast<std::size_t>(i)];
      c->SetValue(i, std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN());
    }
    output->GetPointData()->AddArray(c);
  }
  std::vector<int> cells;
  CellLabels(output, V, F, triangleCell, faceLabels, cells);
  vtkNew<vtkIntArray> cellLabels;
  cellLabels->SetName("SegmentId");
  cellLabels->SetNumberOfTuples(static_cast<vtkIdType>(cells.size()));
  std::copy(cells.begin(), cells.end(), cellLabels->GetPointer(0));
  output->GetCellData()->AddArray(cellLabels);
  output->GetCellData()->SetActiveScalars("SegmentId");
  output->GetPointData()->SetActiveScalars(nullptr); // colour by the cell labels
  vtkNew<vtkIntArray> count;
  count->SetName("NumberOfSegments");
  count->InsertNextValue(static_cast<int>(numberOfSegments));
  output->GetFieldData()->AddArray(count);
}

int FillMeshAndPointsPorts(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

meshseg::ProgressCallback MakeProgress(vtkAlgorithm* algorithm, double begin, double end)
{
  return [algorithm, begin, end](double fraction) {
    algorithm->UpdateProgress(begin + (end - begin) * std::min(1.0, std::max(0.0, fraction)));
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
    return !algorithm->CheckAbort();
#else
    return !algorithm->GetAbortExecute();
#endif
  };
}

meshseg::GeodesicMethod ToCoreMethod(int method)
{
  return method == 1 ? meshseg::GeodesicMethod::Heat
                     : (method == 2 ? meshseg::GeodesicMethod::Dijkstra : meshseg::GeodesicMethod::Exact);
}

int ToVTKMethod(meshseg::GeodesicMethod method)
{
  return method == meshseg::GeodesicMethod::Heat ? 1 : (method == meshseg::GeodesicMethod::Dijkstra ? 2 : 0);
}

void NearestVertices(vtkPolyData* mesh, vtkDataSet* points, std::vector<meshseg::Index>& ids)
{
  ids.clear();
  if (!points || points->GetNumberOfPoints() == 0 || mesh->GetNumberOfPoints() == 0)
  {
    return;
  }
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(mesh);
  locator->BuildLocator();
  std::unordered_set<meshseg::Index> seen;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    const auto id = static_cast<meshseg::Index>(locator->FindClosestPoint(p));
    if (id >= 0 && seen.insert(id).second)
    {
      ids.push_back(id);
    }
  }
}
}

//------------------------------------------------------------------------------
// Distributed (MPI) execution.
namespace
{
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
}

namespace vtkMeshSegInternal
{
vtkSmartPointer<vtkPolyData> MergePieces(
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

  // Points: one per global id (then in id order) or per exact position.
  std::vector<std::pair<std::size_t, vtkIdType>> pointSource; // (piece, point) per merged point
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

  // Cells: owned cells once (per global id when there are ids), ordered by
  // kind (verts, lines, polys, strips), then by id or by appearance.
  struct Kept
  {
    std::size_t Piece;
    vtkIdType Cell; // in its piece
    int Kind;
    vtkIdType Key; // global id, or order of appearance
  };
  std::vector<Kept> kept;
  std::unordered_map<vtkIdType, vtkIdType> keptById; // global cell id -> index in kept
  std::vector<std::pair<std::size_t, vtkIdType>> ghosts; // (piece, cell) left out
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
          ghosts.emplace_back(r, cell);
          continue;
        }
        const vtkIdType key = ids ? static_cast<vtkIdType>(ids->GetTuple1(cell))
                                  : static_cast<vtkIdType>(kept.size());
        if (ids && !keptById.emplace(key, static_cast<vtkIdType>(kept.size())).second)
        {
          ghosts.emplace_back(r, cell); // the same cell is kept from an earlier piece
          continue;
        }
        kept.push_back({ r, cell, kind, key });
      }
    }
  }
  std::vector<vtkIdType> order(kept.size());
  std::iota(order.begin(), order.end(), vtkIdType(0));
  std::stable_sort(order.begin(), order.end(), [&kept](vtkIdType a, vtkIdType b) {
    const Kept& ka = kept[static_cast<std::size_t>(a)];
    const Kept& kb = kept[static_cast<std::size_t>(b)];
    return ka.Kind != kb.Kind ? ka.Kind < kb.Kind : ka.Key < kb.Key;
  });

  std::array<vtkNew<vtkCellArray>, 4> cells;
  std::vector<vtkIdType> ptIds;
  std::map<std::pair<int, std::vector<vtkIdType>>, vtkIdType> byPoints; // for ghosts without ids
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    const Kept& c = kept[static_cast<std::size_t>(order[k])];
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
    if (!cellIds && !ghosts.empty())
    {
      std::sort(ptIds.begin(), ptIds.end());
      byPoints.emplace(std::make_pair(c.Kind, ptIds), static_cast<vtkIdType>(k));
    }
  }
  // Left-out cells map to the cell kept for them (same id, or same points).
  for (const auto& g : ghosts)
  {
    vtkPolyData* piece = pieces[g.first];
    vtkIdType& target = maps[g.first].Cells[static_cast<std::size_t>(g.second)];
    if (cellIds)
    {
      const auto gid = static_cast<vtkIdType>(
        GlobalIds(piece->GetCellData(), "GlobalCellIds")->GetTuple1(g.second));
      const auto it = keptById.find(gid);
      if (it != keptById.end())
      {
        const Kept& c = kept[static_cast<std::size_t>(it->second)];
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

  // The merged mesh: points, cells and the point arrays every piece has.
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
  return merged;
}

//------------------------------------------------------------------------------
void PieceArrays(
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

//------------------------------------------------------------------------------
void AddPieceArrays(vtkPolyData* carrier, vtkPolyData* piece, vtkPolyData* output)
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
bool RunOnGatheredMesh(vtkAlgorithm* self, vtkInformation* request,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, int& status)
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
    return false;
  }
  const int rank = controller->GetLocalProcessId();
  const int size = controller->GetNumberOfProcesses();

  // Port 0: what the merge needs of the piece (points, cells, point data,
  // cell ids and ghost flags). Port 1 (optional points): the points.
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkNew<vtkPolyData> slim;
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
  const std::vector<std::string> pieces = GatherBytes(controller, ToBytes(slim));
  const bool withPoints =
    self->GetNumberOfInputPorts() > 1 && inputVector[1]->GetNumberOfInformationObjects() > 0;
  std::vector<std::string> pointPieces;
  if (withPoints)
  {
    pointPieces =
      GatherBytes(controller, ToBytes(PointsOnly(vtkDataSet::GetData(inputVector[1]))));
  }

  std::vector<PieceMap> maps;
  vtkSmartPointer<vtkPolyData> merged;
  vtkNew<vtkInformationVector> outputs;
  vtkNew<vtkPolyData> carrier;
  // 0: failed, 1: done, 2: empty result (aborted).
  int code = 0;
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
        data = gathered;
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
    if (self->ProcessRequest(request, raw.data(), outputs))
    {
      vtkPolyData* result = vtkPolyData::GetData(outputs, 0);
      code = result && result->GetNumberOfPoints() == merged->GetNumberOfPoints() &&
          result->GetNumberOfCells() == merged->GetNumberOfCells()
        ? 1
        : 2;
      if (code == 2 && result && result->GetNumberOfPoints() > 0)
      {
        vtkErrorWithObjectMacro(self, "The result on the gathered mesh does not match it.");
        code = 0;
      }
    }
  }
  controller->Broadcast(&code, 1, 0);

  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  for (int port = 1; port < self->GetNumberOfOutputPorts(); ++port)
  {
    vtkDataObject* local =
      outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT());
    local->Initialize();
    if (rank == 0 && code == 1)
    {
      local->ShallowCopy(outputs->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()));
    }
  }
  status = code == 0 ? 0 : 1;
  if (code != 1)
  {
    output->Initialize();
    if (code == 0 && rank != 0)
    {
      vtkErrorWithObjectMacro(self, "Failed on the mesh gathered to rank 0 (see its messages).");
    }
    return true;
  }
  vtkNew<vtkPolyData> empty;
  vtkPolyData* piece = input ? input : empty.GetPointer();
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
}
