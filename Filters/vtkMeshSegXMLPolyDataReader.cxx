// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegXMLPolyDataReader.h"

#include "vtkObjectFactory.h"
#include "vtkXMLDataElement.h"

vtkStandardNewMacro(vtkMeshSegXMLPolyDataReader);

//------------------------------------------------------------------------------
int vtkMeshSegXMLPolyDataReader::ReadPiece(vtkXMLDataElement* ePiece)
{
  if (!this->Superclass::ReadPiece(ePiece))
  {
    return 0;
  }
  vtkXMLDataElement* points = this->PointElements ? this->PointElements[this->Piece] : nullptr;
  for (int i = 0; points && i < points->GetNumberOfNestedElements(); ++i)
  {
    int components = 1;
    points->GetNestedElement(i)->GetScalarAttribute("NumberOfComponents", components);
    if (components != 3)
    {
      vtkErrorMacro("piece " << this->Piece << ": the Points array has " << components
                             << " components; points have 3");
      return 0;
    }
  }
  return 1;
}
