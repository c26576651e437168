// SPDX-License-Identifier: BSD-3-Clause
// vtkMeshSegDistributedMesh: the run on rank 0 of a mesh distributed over
// the processes (gather, compute, scatter) and the arrays of each piece.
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

/// Tag of the messages from rank 0 to the other ranks.
constexpr int PieceArraysTag = 870231;

vtkDataArray* GlobalIds(vtkDataSetAttributes* data, const char* name)
{
  return vtkMeshSegDistributedMesh::GlobalIds(data, name);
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

//------------------------------------------------------------------------------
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
