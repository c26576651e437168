// SPDX-License-Identifier: BSD-3-Clause
// segment_mesh MESH.off: prints "faces F segments S" (the user's side of the
// install test).
#include "vtkMeshSegOFFReader.h"
#include "vtkMeshSegPointGuidedSegmentation.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: segment_mesh MESH.off\n";
    return 2;
  }
  vtkNew<vtkMeshSegOFFReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkMeshSegPointGuidedSegmentation> segmentation;
  segmentation->SetInputConnection(reader->GetOutputPort());
  segmentation->Update();
  vtkDataArray* count = segmentation->GetOutput()->GetFieldData()->GetArray("NumberOfSegments");
  if (!count)
  {
    return 1;
  }
  std::cout << "faces " << segmentation->GetOutput()->GetNumberOfPolys() << " segments "
            << static_cast<int>(count->GetTuple1(0)) << "\n";
  return 0;
}
