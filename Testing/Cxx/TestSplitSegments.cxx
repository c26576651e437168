// SPDX-License-Identifier: BSD-3-Clause
// vtkMeshSegSplitSegments: every input cell in exactly one block, the block
// of its label; the blocks' original ids map back to the input's cells and
// points (same corners, same coordinates, same arrays); cells of other kinds
// and negative labels; bad input gives an error and an empty output.
#include "MeshSegTestCheck.h"
#include "MeshSegTestRender.h"

#include "vtkMeshSegPointGuidedSegmentation.h"
#include "vtkMeshSegSplitSegments.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <set>
#include <string>
#include <vector>

namespace
{
/// Checks the split of `input` (its labels in the cell array `labelName`).
void CheckSplit(vtkPolyData* input, vtkPartitionedDataSetCollection* parts, const char* labelName,
  const std::string& what)
{
  vtkDataArray* labels = input->GetCellData()->GetArray(labelName);
  std::set<long long> distinct;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const double v = labels->GetTuple1(c);
    distinct.insert(v < 0 ? -1 : static_cast<long long>(v));
  }
  CHECK(parts->GetNumberOfPartitionedDataSets() == distinct.size(), what << ": one block per label");
  std::vector<int> seen(static_cast<std::size_t>(input->GetNumberOfCells()), 0);
  long long previous = -2;
  vtkNew<vtkIdList> inIds, outIds;
  for (unsigned int b = 0; b < parts->GetNumberOfPartitionedDataSets(); ++b)
  {
    auto* piece = vtkPolyData::SafeDownCast(parts->GetPartition(b, 0));
    CHECK(piece != nullptr, what << ": block " << b << " is a polydata");
    if (!piece)
    {
      continue;
    }
    vtkDataArray* blockLabel = piece->GetFieldData()->GetArray("SegmentId");
    const long long label = blockLabel ? static_cast<long long>(blockLabel->GetTuple1(0)) : -3;
    const char* name = parts->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    CHECK(name && std::string(name) == vtkMeshSegSplitSegments::BlockName(label),
      what << ": block " << b << " named after its label " << label);
    CHECK(label >= 0 ? label > previous : b + 1 == parts->GetNumberOfPartitionedDataSets(),
      what << ": labels increase, no segment last");
    previous = label;
    auto* cellIds = vtkIdTypeArray::SafeDownCast(piece->GetCellData()->GetArray("vtkOriginalCellIds"));
    auto* pointIds = vtkIdTypeArray::SafeDownCast(piece->GetPointData()->GetArray("vtkOriginalPointIds"));
    CHECK(cellIds && pointIds, what << ": original ids in block " << b);
    if (!cellIds || !pointIds)
    {
      continue;
    }
    CHECK(piece->GetNumberOfCells() > 0, what << ": block " << b << " has cells");
    std::vector<int> pointUsed(static_cast<std::size_t>(piece->GetNumberOfPoints()), 0);
    vtkIdType previousCell = -1;
    for (vtkIdType c = 0; c < piece->GetNumberOfCells(); ++c)
    {
      const vtkIdType original = cellIds->GetValue(c);
      CHECK(original > previousCell && original < input->GetNumberOfCells(),
        what << ": cells in input order");
      previousCell = original;
      ++seen[static_cast<std::size_t>(original)];
      const double l = labels->GetTuple1(original);
      CHECK((l < 0 ? -1 : static_cast<long long>(l)) == label, what << ": cell " << original << " in its label's block");
      CHECK(piece->GetCellType(c) == input->GetCellType(original), what << ": same cell type");
      CHECK(piece->GetCellData()->GetArray(labelName)->GetTuple1(c) == l, what << ": the cell's arrays follow it");
      input->GetCellPoints(original, inIds);
      piece->GetCellPoints(c, outIds);
      bool same = inIds->GetNumberOfIds() == outIds->GetNumberOfIds();
      for (vtkIdType j = 0; same && j < inIds->GetNumberOfIds(); ++j)
      {
        same = pointIds->GetValue(outIds->GetId(j)) == inIds->GetId(j);
        pointUsed[static_cast<std::size_t>(outIds->GetId(j))] = 1;
      }
      CHECK(same, what << ": the corners of cell " << original << " map back");
    }
    for (vtkIdType p = 0; p < piece->GetNumberOfPoints(); ++p)
    {
      const vtkIdType original = pointIds->GetValue(p);
      double a[3], bb[3];
      piece->GetPoint(p, a);
      input->GetPoint(original, bb);
      CHECK(a[0] == bb[0] && a[1] == bb[1] && a[2] == bb[2], what << ": point coordinates map back");
      CHECK(pointUsed[static_cast<std::size_t>(p)] == 1, what << ": only used points");
      for (int k = 0; k < input->GetPointData()->GetNumberOfArrays(); ++k)
      {
        vtkDataArray* in = input->GetPointData()->GetArray(k);
        vtkDataArray* out = in && in->GetName() ? piece->GetPointData()->GetArray(in->GetName()) : nullptr;
        CHECK(!in || !in->GetName() || (out && out->GetComponent(p, 0) == in->GetComponent(original, 0)),
          what << ": point array " << (in && in->GetName() ? in->GetName() : "?") << " follows the point");
      }
    }
  }
  int once = 0;
  for (int s : seen)
  {
    once += s == 1 ? 1 : 0;
  }
  CHECK(once == input->GetNumberOfCells(), what << ": every input cell in exactly one block (" << once << " of "
                                                << input->GetNumberOfCells() << ")");
}
}

int TestSplitSegments(int, char*[])
{
  // The toy animal, segmented.
  vtkNew<vtkMeshSegPointGuidedSegmentation> segmentation;
  segmentation->SetInputData(MeshSegTestRender::ReadDataMesh("animal.off"));
  vtkNew<vtkMeshSegSplitSegments> split;
  split->SetInputConnection(segmentation->GetOutputPort());
  split->Update();
  vtkPolyData* animal = segmentation->GetOutput();
  CheckSplit(animal, split->GetOutput(), "SegmentId", "animal");
  CHECK(split->GetOutput()->GetNumberOfPartitionedDataSets() ==
      static_cast<unsigned int>(animal->GetFieldData()->GetArray("NumberOfSegments")->GetTuple1(0)),
    "the animal: as many blocks as segments");
  CHECK(split->GetOutput()->GetFieldData()->GetArray("NumberOfSegments") != nullptr,
    "the input's field data is the collection's");

  // The one-shot filter's third output: empty by default; with
  // GenerateSegmentBlocks the blocks of the split filter, without the
  // stages being computed again.
  CHECK(segmentation->GetSegmentBlocksOutput()->GetNumberOfPartitionedDataSets() == 0,
    "GenerateSegmentBlocks off: output 2 is empty");
  segmentation->GenerateSegmentBlocksOn();
  segmentation->Update();
  vtkPartitionedDataSetCollection* blocks = segmentation->GetSegmentBlocksOutput();
  CheckSplit(segmentation->GetOutput(), blocks, "SegmentId", "output 2");
  CHECK(blocks->GetNumberOfPartitionedDataSets() == split->GetOutput()->GetNumberOfPartitionedDataSets(),
    "output 2 has the split filter's blocks");
  auto* names = vtkStringArray::SafeDownCast(
    segmentation->GetOutput()->GetFieldData()->GetAbstractArray("StageNames"));
  vtkDataArray* reused = segmentation->GetOutput()->GetFieldData()->GetArray("StageReused");
  bool curvatureReused = false;
  for (vtkIdType i = 0; names && reused && i < names->GetNumberOfValues() && i < reused->GetNumberOfTuples(); ++i)
  {
    curvatureReused = curvatureReused || (names->GetValue(i) == "curvature" && reused->GetTuple1(i) == 1.0);
  }
  CHECK(curvatureReused, "turning GenerateSegmentBlocks on reuses the cached stages");
  segmentation->GenerateSegmentBlocksOff();
  segmentation->Update();
  CHECK(segmentation->GetSegmentBlocksOutput()->GetNumberOfPartitionedDataSets() == 0,
    "GenerateSegmentBlocks off again: output 2 is empty");

  // Vertices, lines, a quad and a strip; labels with gaps and a negative one;
  // another label array chosen by name; original ids off.
  vtkNew<vtkPolyData> mixed;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 12; ++i)
  {
    points->InsertNextPoint(i, i % 3, i % 2);
  }
  mixed->SetPoints(points);
  vtkNew<vtkCellArray> verts, lines, polys, strips;
  const vtkIdType v0[] = { 11 }, l0[] = { 0, 1, 2 }, p0[] = { 0, 1, 2 }, p1[] = { 3, 4, 5, 6 },
                  p2[] = { 2, 3, 7 }, s0[] = { 7, 8, 9, 10 };
  verts->InsertNextCell(1, v0);
  lines->InsertNextCell(3, l0);
  polys->InsertNextCell(3, p0);
  polys->InsertNextCell(4, p1);
  polys->InsertNextCell(3, p2);
  strips->InsertNextCell(4, s0);
  mixed->SetVerts(verts);
  mixed->SetLines(lines);
  mixed->SetPolys(polys);
  mixed->SetStrips(strips);
  vtkNew<vtkIntArray> part;
  part->SetName("Part");
  for (int v : { 7, -1, 7, 30, -4, 30 })
  {
    part->InsertNextValue(v);
  }
  mixed->GetCellData()->AddArray(part);
  vtkNew<vtkDoubleArray> height;
  height->SetName("Height");
  for (vtkIdType p = 0; p < 12; ++p)
  {
    height->InsertNextValue(0.5 * p);
  }
  mixed->GetPointData()->AddArray(height);
  vtkNew<vtkMeshSegSplitSegments> byPart;
  byPart->SetInputData(mixed);
  byPart->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Part");
  byPart->Update();
  CheckSplit(mixed, byPart->GetOutput(), "Part", "mixed cells");
  CHECK(byPart->GetOutput()->GetNumberOfPartitionedDataSets() == 3, "mixed cells: labels 7, 30 and no segment");
  byPart->PassOriginalIdsOff();
  byPart->Update();
  auto* first = vtkPolyData::SafeDownCast(byPart->GetOutput()->GetPartition(0, 0));
  CHECK(first && !first->GetCellData()->GetArray("vtkOriginalCellIds") && first->GetNumberOfCells() == 2,
    "PassOriginalIds off: no id arrays");

  // Bad input: no label array; labels that are not integers.
  vtkNew<vtkMeshSegSplitSegments> bad;
  bad->SetInputData(mixed);
  CHECK(MeshSegTestCheck::RunExpectingError(bad), "no SegmentId: an error");
  CHECK(bad->GetOutput()->GetNumberOfPartitionedDataSets() == 0, "no SegmentId: empty output");
  vtkNew<vtkDoubleArray> fractional;
  fractional->SetName("SegmentId");
  for (int c = 0; c < 6; ++c)
  {
    fractional->InsertNextValue(c == 3 ? 0.5 : 1.0);
  }
  mixed->GetCellData()->AddArray(fractional);
  bad->Modified();
  CHECK(MeshSegTestCheck::RunExpectingError(bad), "a label 0.5: an error");
  CHECK(bad->GetOutput()->GetNumberOfPartitionedDataSets() == 0, "a label 0.5: empty output");

  return MeshSegTestCheck::Failures() == 0 ? 0 : 1;
}
