// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegXMLPolyDataReader
 * @brief   Private to vtkMeshSegMeshReader (not wrapped): the .vtp reader of
 *          the read path, a vtkXMLPolyDataReader that refuses, as it reads a
 *          piece's description, what VTK 9.2 would mishandle.
 *
 * Refused: a Points array of other than 3 components, which VTK 9.2 reads,
 * cannot make the points, and leaks with its iterator.
 */
#ifndef vtkMeshSegXMLPolyDataReader_h
#define vtkMeshSegXMLPolyDataReader_h

#include "vtkXMLPolyDataReader.h"

class vtkMeshSegXMLPolyDataReader : public vtkXMLPolyDataReader
{
public:
  static vtkMeshSegXMLPolyDataReader* New();
  vtkTypeMacro(vtkMeshSegXMLPolyDataReader, vtkXMLPolyDataReader);

protected:
  vtkMeshSegXMLPolyDataReader() = default;
  ~vtkMeshSegXMLPolyDataReader() override = default;

  int ReadPiece(vtkXMLDataElement* ePiece) override;

private:
  vtkMeshSegXMLPolyDataReader(const vtkMeshSegXMLPolyDataReader&) = delete;
  void operator=(const vtkMeshSegXMLPolyDataReader&) = delete;
};

#endif
