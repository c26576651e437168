// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegValidateMesh
 * @brief   Pass a polydata through when its structure is sound, else refuse it.
 *
 * vtkMeshSegValidateMesh checks what a reader returned before any filter
 * reads it: every point coordinate is finite; each of the four cell arrays
 * (verts, lines, polys, strips) has offsets that start at 0, never decrease
 * and end at the connectivity's size; every cell has the size its kind needs
 * (a vertex 1 point or more, a line 2, a polygon or a strip 3); every point id
 * lies in 0..(points - 1); every point-data array has a tuple per point and
 * every cell-data array a tuple per cell. A sound input is passed through
 * (shallow copy); otherwise the filter reports one error (vtkErrorMacro)
 * naming the first problem and where it is ("polygon 17: point id 40012 is
 * outside 0..35946") and its output is empty.
 *
 * The meshseg tool and meshseg.read_polydata run it after every reader;
 * vtkMeshSegPLYReader and vtkMeshSegOFFReader check the same while reading.
 *
 * @sa vtkMeshSegPLYReader vtkMeshSegOFFReader
 */
#ifndef vtkMeshSegValidateMesh_h
#define vtkMeshSegValidateMesh_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class MESHSEGFILTERS_EXPORT vtkMeshSegValidateMesh : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshSegValidateMesh* New();
  vtkTypeMacro(vtkMeshSegValidateMesh, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkMeshSegValidateMesh() = default;
  ~vtkMeshSegValidateMesh() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMeshSegValidateMesh(const vtkMeshSegValidateMesh&) = delete;
  void operator=(const vtkMeshSegValidateMesh&) = delete;
};

#endif
