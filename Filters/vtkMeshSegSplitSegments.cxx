// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegSplitSegments.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMeshSegSplitSegments);

namespace
{
/// The four cell arrays of a polydata in cell-id order: a cell id below
/// First[k + 1] and at least First[k] is cell (id - First[k]) of array k.
struct CellKinds
{
  std::array<vtkCellArray*, 4> Arrays;
  std::array<vtkIdType, 5> First;

  explicit CellKinds(vtkPolyData* mesh)
    : Arrays{ mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips() }
  {
    this->First[0] = 0;
    for (int k = 0; k < 4; ++k)
    {
      this->First[k + 1] = this->First[k] + (this->Arrays[k] ? this->Arrays[k]->GetNumberOfCells() : 0);
    }
  }

  int KindOf(vtkIdType cell) const
  {
    int k = 0;
    while (cell >= this->First[k + 1])
    {
      ++k;
    }
    return k;
  }
};
}

//------------------------------------------------------------------------------
vtkMeshSegSplitSegments::vtkMeshSegSplitSegments()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "SegmentId");
}

//------------------------------------------------------------------------------
std::string vtkMeshSegSplitSegments::BlockName(long long label)
{
  return label < 0 ? std::string("No segment") : "Segment " + std::to_string(label);
}

//------------------------------------------------------------------------------
int vtkMeshSegSplitSegments::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMeshSegSplitSegments::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPartitionedDataSetCollection* output = vtkPartitionedDataSetCollection::GetData(outputVector);
  output->Initialize(); // an error leaves the output empty
  if (!input || input->GetNumberOfCells() == 0)
  {
    return 1;
  }
  const vtkIdType numberOfCells = input->GetNumberOfCells();
  int association = -1;
  vtkDataArray* labels = this->GetInputArrayToProcess(0, input, association);
  vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
  const char* arrayName = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME())
    ? arrayInfo->Get(vtkDataObject::FIELD_NAME())
    : "SegmentId";
  if (!labels || association != vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    vtkErrorMacro("Cannot split: the input has no cell array '"
      << arrayName << "' of segment labels (segment it first, or choose the label array).");
    return 0;
  }
  if (labels->GetNumberOfComponents() != 1 || labels->GetNumberOfTuples() != numberOfCells)
  {
    vtkErrorMacro("Cannot split: '" << arrayName << "' must have one component and one value per cell ("
                                    << numberOfCells << "), it has " << labels->GetNumberOfTuples()
                                    << " tuples of " << labels->GetNumberOfComponents() << " components.");
    return 0;
  }

  // Each cell's label; the negative ones are all "in no segment" (-1).
  std::vector<long long> cellLabel(static_cast<std::size_t>(numberOfCells));
  for (vtkIdType c = 0; c < numberOfCells; ++c)
  {
    const double v = labels->GetComponent(c, 0);
    if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 9.0e15)
    {
      vtkErrorMacro("Cannot split: the label of cell " << c << " (" << v << ") is not an integer.");
      return 0;
    }
    cellLabel[static_cast<std::size_t>(c)] = v < 0.0 ? -1 : static_cast<long long>(v);
  }
  // The blocks: the labels in increasing order, -1 last.
  std::vector<long long> blockLabels(cellLabel);
  std::sort(blockLabels.begin(), blockLabels.end());
  blockLabels.erase(std::unique(blockLabels.begin(), blockLabels.end()), blockLabels.end());
  if (!blockLabels.empty() && blockLabels.front() < 0)
  {
    std::rotate(blockLabels.begin(), blockLabels.begin() + 1, blockLabels.end());
  }
  const std::size_t numberOfBlocks = blockLabels.size();
  // The cells of each block in increasing id (a counting sort by block).
  std::vector<vtkIdType> blockStart(numberOfBlocks + 1, 0);
  std::vector<std::size_t> cellBlock(cellLabel.size());
  for (std::size_t c = 0; c < cellLabel.size(); ++c)
  {
    const long long l = cellLabel[c];
    const auto it = l < 0 ? blockLabels.end() - 1 : std::lower_bound(blockLabels.begin(), blockLabels.end(), l);
    cellBlock[c] = static_cast<std::size_t>(it - blockLabels.begin());
    ++blockStart[cellBlock[c] + 1];
  }
  for (std::size_t b = 0; b < numberOfBlocks; ++b)
  {
    blockStart[b + 1] += blockStart[b];
  }
  std::vector<vtkIdType> blockCells(cellLabel.size());
  {
    std::vector<vtkIdType> next(blockStart.begin(), blockStart.end() - 1);
    for (std::size_t c = 0; c < cellLabel.size(); ++c)
    {
      blockCells[static_cast<std::size_t>(next[cellBlock[c]]++)] = static_cast<vtkIdType>(c);
    }
  }

  const CellKinds kinds(input);
  vtkCellData* inCD = input->GetCellData();
  vtkPointData* inPD = input->GetPointData();
  vtkPoints* inPoints = input->GetPoints();
  // Each input point's id in the block being built (-1: not in it).
  std::vector<vtkIdType> pointInBlock(static_cast<std::size_t>(input->GetNumberOfPoints()), -1);
  std::vector<vtkIdType> blockPoints;
  vtkNew<vtkIdList> scratch;
  output->SetNumberOfPartitionedDataSets(static_cast<unsigned int>(numberOfBlocks));
  for (std::size_t b = 0; b < numberOfBlocks; ++b)
  {
    this->UpdateProgress(static_cast<double>(b) / static_cast<double>(numberOfBlocks));
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
    const vtkIdType first = blockStart[b];
    const vtkIdType count = blockStart[b + 1] - first;
    // The block's points, in increasing input id.
    blockPoints.clear();
    for (vtkIdType i = first; i < first + count; ++i)
    {
      const vtkIdType cell = blockCells[static_cast<std::size_t>(i)];
      const int k = kinds.KindOf(cell);
      vtkIdType npts = 0;
      const vtkIdType* pts = nullptr;
      kinds.Arrays[k]->GetCellAtId(cell - kinds.First[k], npts, pts, scratch);
      for (vtkIdType j = 0; j < npts; ++j)
      {
        if (pointInBlock[static_cast<std::size_t>(pts[j])] < 0)
        {
          pointInBlock[static_cast<std::size_t>(pts[j])] = 0;
          blockPoints.push_back(pts[j]);
        }
      }
    }
    std::sort(blockPoints.begin(), blockPoints.end());
    const auto numberOfPoints = static_cast<vtkIdType>(blockPoints.size());

    vtkNew<vtkPolyData> piece;
    vtkNew<vtkPoints> points;
    points->SetDataType(inPoints->GetDataType());
    points->SetNumberOfPoints(numberOfPoints);
    vtkPointData* outPD = piece->GetPointData();
    outPD->CopyAllocate(inPD, numberOfPoints);
    vtkNew<vtkIdTypeArray> originalPoints;
    originalPoints->SetName("vtkOriginalPointIds");
    originalPoints->SetNumberOfValues(numberOfPoints);
    for (vtkIdType p = 0; p < numberOfPoints; ++p)
    {
      const vtkIdType original = blockPoints[static_cast<std::size_t>(p)];
      pointInBlock[static_cast<std::size_t>(original)] = p;
      points->SetPoint(p, inPoints->GetPoint(original));
      outPD->CopyData(inPD, original, p);
      originalPoints->SetValue(p, original);
    }
    piece->SetPoints(points);

    // The cells, in input order (vertices, lines, polygons, strips, as a
    // polydata numbers them), with their data.
    std::array<vtkNew<vtkCellArray>, 4> cells;
    vtkCellData* outCD = piece->GetCellData();
    outCD->CopyAllocate(inCD, count);
    vtkNew<vtkIdTypeArray> originalCells;
    originalCells->SetName("vtkOriginalCellIds");
    originalCells->SetNumberOfValues(count);
    std::vector<vtkIdType> mapped;
    for (vtkIdType i = 0; i < count; ++i)
    {
      const vtkIdType cell = blockCells[static_cast<std::size_t>(first + i)];
      const int k = kinds.KindOf(cell);
      vtkIdType npts = 0;
      const vtkIdType* pts = nullptr;
      kinds.Arrays[k]->GetCellAtId(cell - kinds.First[k], npts, pts, scratch);
      mapped.resize(static_cast<std::size_t>(npts));
      for (vtkIdType j = 0; j < npts; ++j)
      {
        mapped[static_cast<std::size_t>(j)] = pointInBlock[static_cast<std::size_t>(pts[j])];
      }
      cells[k]->InsertNextCell(npts, mapped.data());
      outCD->CopyData(inCD, cell, i);
      originalCells->SetValue(i, cell);
    }
    piece->SetVerts(cells[0]);
    piece->SetLines(cells[1]);
    piece->SetPolys(cells[2]);
    piece->SetStrips(cells[3]);
    if (this->PassOriginalIds)
    {
      outPD->AddArray(originalPoints);
      outCD->AddArray(originalCells);
    }
    for (const vtkIdType p : blockPoints)
    {
      pointInBlock[static_cast<std::size_t>(p)] = -1;
    }
    vtkNew<vtkIdTypeArray> label;
    label->SetName("SegmentId");
    label->InsertNextValue(static_cast<vtkIdType>(blockLabels[b]));
    piece->GetFieldData()->AddArray(label);

    const auto index = static_cast<unsigned int>(b);
    output->SetPartition(index, 0, piece);
    output->GetMetaData(index)->Set(vtkCompositeDataSet::NAME(), BlockName(blockLabels[b]).c_str());
  }
  output->GetFieldData()->PassData(input->GetFieldData());
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegSplitSegments::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PassOriginalIds: " << this->PassOriginalIds << "\n";
}
