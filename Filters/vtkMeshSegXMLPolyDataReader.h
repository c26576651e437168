// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegXMLPolyDataReader
 * @brief   Private to vtkMeshSegMeshReader (not wrapped): the .vtp reader of
 *          the read path, a vtkXMLPolyDataReader that refuses, as it reads the
 *          file's description, what VTK 9.2 would mishandle.
 *
 * Refused, each with one error:
 * - a Points array of other than 3 components, which VTK 9.2 reads, cannot
 *   make the points, and leaks with its iterator;
 * - an array of more components than the file has bytes (VTK allocates a
 *   tuple of doubles when it creates an array), or whose data cannot hold what
 *   the file announces for it
 *   (vtkMeshSegXMLArrayData): the points (NumberOfPoints), the point and cell
 *   data, the field data (NumberOfTuples), the offsets of the vertices,
 *   lines, strips and polygons (their counts), and their connectivity (the
 *   last offset; and its NumberOfTuples, when given). VTK 9.2 allocates each
 *   of these for the announced size before it reads a value;
 * - offsets that are negative or decrease, or binary data whose header is cut
 *   or impossible.
 * The offsets, one a cell, are read here to find the connectivity's size.
 */
#ifndef vtkMeshSegXMLPolyDataReader_h
#define vtkMeshSegXMLPolyDataReader_h

#include "vtkMeshSegXMLArrayData.h" // for FileLayout
#include "vtkXMLPolyDataReader.h"

#include <string> // for CheckArray

class vtkMeshSegXMLPolyDataReader : public vtkXMLPolyDataReader
{
public:
  static vtkMeshSegXMLPolyDataReader* New();
  vtkTypeMacro(vtkMeshSegXMLPolyDataReader, vtkXMLPolyDataReader);

protected:
  vtkMeshSegXMLPolyDataReader() = default;
  ~vtkMeshSegXMLPolyDataReader() override = default;

  int ReadPrimaryElement(vtkXMLDataElement* ePrimary) override;
  int ReadPiece(vtkXMLDataElement* ePiece) override;

private:
  vtkMeshSegXMLPolyDataReader(const vtkMeshSegXMLPolyDataReader&) = delete;
  void operator=(const vtkMeshSegXMLPolyDataReader&) = delete;

  /// The layout of the file being parsed (its stream is open while the
  /// file's description is read).
  vtkMeshSegXMLArrayData::FileLayout FindLayout();

  /// False, after an error naming `what`, when `array` has more components
  /// than the file has bytes.
  bool CheckComponents(vtkXMLDataElement* array, const std::string& what);

  /// False, after an error naming `what`, when `array` fails CheckComponents
  /// or its data cannot hold `tuples` tuples.
  bool CheckArray(vtkXMLDataElement* array, vtkIdType tuples, const std::string& what);

  /// False, after an error, when the `count` cells of element `cells` (kind
  /// `kind`: Verts, Lines, Strips, Polys) have offsets or a connectivity
  /// array that the data does not hold, or offsets that decrease.
  bool CheckCells(vtkXMLDataElement* cells, vtkIdType count, const char* kind);

  vtkMeshSegXMLArrayData::FileLayout Layout;
};

#endif
