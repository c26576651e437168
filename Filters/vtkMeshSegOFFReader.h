// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegOFFReader
 * @brief   Read an Object File Format (OFF) mesh into vtkPolyData.
 *
 * vtkMeshSegOFFReader reads the ASCII OFF format used by the Princeton
 * Segmentation Benchmark (Chen, Golovinskiy, Funkhouser 2009) and by
 * Geomview. Face i of the file becomes cell i of the output, so that
 * per-face label files (`.seg`, one label per line in file order) line up
 * with the output's cell data. Polygons with more than three vertices are kept
 * as polygons (run vtkTriangleFilter, or let the MeshSeg filters triangulate,
 * where triangles are needed). Points are stored in double precision.
 *
 * Accepted:
 * - the header keywords `OFF`, `COFF`, `NOFF`, `CNOFF`, `STOFF` and the other
 *   combinations of the ST/C/N prefixes (extra vertex values such as colours,
 *   normals or texture coordinates are ignored), a missing header (the first
 *   line holding the counts), and counts on the header line (`OFF 8 6 12`);
 * - `#` comments anywhere (to the end of the line) and blank lines;
 * - per-face colours after the vertex indices (ignored).
 *
 * The reader is line based: each vertex and each face is on its own line,
 * as every OFF writer we know of produces.
 *
 * Rejected with an error (vtkErrorMacro, error code FileFormatError) and an
 * empty output: a missing or unreadable file, `OFF BINARY`, 4OFF / nOFF with a
 * dimension other than 3, missing or negative counts, non-numeric values,
 * fewer vertex or face lines than announced (a truncated file), vertex
 * coordinates that are NaN or infinite, faces with fewer than 3 vertices and
 * vertex indices out of range. Data after the last announced face is
 * ignored with a warning.
 *
 * The mesh can also be read from memory: set ReadFromInputString on and put
 * the file's text in InputString (FileName is then not used).
 *
 * Under ParaView with several ranks the file is read once, by piece 0; the
 * other pieces are empty.
 *
 * @sa vtkPLYReader vtkOBJReader vtkSTLReader
 */
#ifndef vtkMeshSegOFFReader_h
#define vtkMeshSegOFFReader_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkMeshSegFileReader.h"

class MESHSEGFILTERS_EXPORT vtkMeshSegOFFReader : public vtkMeshSegFileReader
{
public:
  static vtkMeshSegOFFReader* New();
  vtkTypeMacro(vtkMeshSegOFFReader, vtkMeshSegFileReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Return 1 if the file looks like an OFF file (its first keyword ends in
   * "OFF"), 0 otherwise. Used by ParaView's reader factory.
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkMeshSegOFFReader() = default;
  ~vtkMeshSegOFFReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMeshSegOFFReader(const vtkMeshSegOFFReader&) = delete;
  void operator=(const vtkMeshSegOFFReader&) = delete;
};

#endif
