// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegSplitSegments
 * @brief   Each segment of a labelled surface as a mesh of its own.
 *
 * Input: any vtkPolyData with a cell array of segment labels (by default
 * `SegmentId`, as vtkMeshSegPointGuidedSegmentation and
 * vtkMeshSegSegmentation make; another one through
 * SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS,
 * name)). Output: a vtkPartitionedDataSetCollection with one block per label,
 * in increasing label order, named `Segment 0`, `Segment 1`, ... after the
 * label; cells whose label is negative (in no segment) go to a last block
 * named `No segment`, when there are any. Each block is one vtkPolyData
 * holding the cells of that label (vertices, lines, polygons and strips, in
 * the input's cell order), only the points they use, every point and cell
 * array of the input and, when PassOriginalIds is on (the default), the ids
 * of its cells and points in the input (`vtkOriginalCellIds`,
 * `vtkOriginalPointIds`, the names VTK's extraction filters use). Every input
 * cell is in exactly one block. A block's field data holds its label
 * (`SegmentId`, one value); the collection's field data is the input's.
 *
 * Errors (no label array, labels that are not one finite integer per cell)
 * are reported through VTK's error mechanism and leave the output empty.
 *
 * Usage:
 * @code
 * vtkNew<vtkMeshSegSplitSegments> split;
 * split->SetInputConnection(segmentation->GetOutputPort());
 * split->Update();
 * vtkPartitionedDataSetCollection* parts = split->GetOutput();
 * vtkPolyData* first = vtkPolyData::SafeDownCast(parts->GetPartition(0, 0));
 * @endcode
 */
#ifndef vtkMeshSegSplitSegments_h
#define vtkMeshSegSplitSegments_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkPartitionedDataSetCollectionAlgorithm.h"

#include <string> // for BlockName

class MESHSEGFILTERS_EXPORT vtkMeshSegSplitSegments : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkMeshSegSplitSegments* New();
  vtkTypeMacro(vtkMeshSegSplitSegments, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Add `vtkOriginalCellIds` and `vtkOriginalPointIds` (vtkIdTypeArray) to
   * each block: the ids in the input of its cells and points. Default on.
   */
  vtkSetMacro(PassOriginalIds, bool);
  vtkGetMacro(PassOriginalIds, bool);
  vtkBooleanMacro(PassOriginalIds, bool);
  ///@}

  /// The input (a vtkPolyData), for pipelines without a producer.
  void SetInputData(vtkDataObject* input) { this->SetInputDataObject(0, input); }

  /// The name of the block of label `label` ("Segment 3"; "No segment" for
  /// a negative label).
  static std::string BlockName(long long label);

protected:
  vtkMeshSegSplitSegments();
  ~vtkMeshSegSplitSegments() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMeshSegSplitSegments(const vtkMeshSegSplitSegments&) = delete;
  void operator=(const vtkMeshSegSplitSegments&) = delete;

  bool PassOriginalIds = true;
};

#endif
