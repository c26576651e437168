// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegPLYReader
 * @brief   Read a PLY mesh into vtkPolyData, checking the whole file first.
 *
 * vtkMeshSegPLYReader reads the PLY format (Turk, Stanford 1994) as scanners
 * and photogrammetry programs write it: ascii, binary_little_endian and
 * binary_big_endian; every value type in both spellings (char/int8, uchar/
 * uint8, short/int16, ushort/uint16, int/int32, uint/uint32, float/float32,
 * double/float64), lists with any integer count type; faces in an element
 * `face` (polygons, file order) and triangle strips in an element
 * `tristrips` (decomposed into triangles after the faces, in strip order).
 * Face i of the file is cell i of the output, so that per-face label files
 * line up with the output's cell data.
 *
 * Vertex and face properties are kept as point and cell arrays: x, y, z the
 * points; red, green, blue (alpha) an unsigned char array "RGB" ("RGBA"),
 * the active scalars; nx, ny, nz the normals ("Normals"); u, v (s, t) the
 * texture coordinates ("TCoords"); any other scalar property (quality,
 * label, intensity ...) an array of its own name and type. Other elements
 * (edges, materials) are read past.
 *
 * A damaged file cannot crash it: the header is parsed first, every element
 * count is checked against the size of the file (each record takes at least
 * a known number of bytes), so nothing is allocated for a count the file
 * cannot hold; every vertex index is checked against the vertex count and
 * every coordinate for being finite. A bad file gives one error
 * (vtkErrorMacro, error code FileFormatError) naming the element and the
 * record, for instance "face 17: vertex index 40012 is outside 0..35946",
 * and an empty output.
 *
 * The mesh can also be read from memory: set ReadFromInputString on and put
 * the file's bytes in InputString (FileName is then not used).
 *
 * Under ParaView with several ranks the file is read once, by piece 0; the
 * other pieces are empty.
 *
 * @sa vtkMeshSegOFFReader vtkMeshSegValidateMesh vtkPLYReader
 */
#ifndef vtkMeshSegPLYReader_h
#define vtkMeshSegPLYReader_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkMeshSegFileReader.h"

#include <string> // for std::string

class MESHSEGFILTERS_EXPORT vtkMeshSegPLYReader : public vtkMeshSegFileReader
{
public:
  static vtkMeshSegPLYReader* New();
  vtkTypeMacro(vtkMeshSegPLYReader, vtkMeshSegFileReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The elements of the last file read and their counts, as its header
   * declares them ("vertex (8), face (12)"); empty before a read or when the
   * header could not be parsed.
   */
  const std::string& GetElementSummary() const { return this->ElementSummary; }

  /**
   * Return 1 if the file starts with a PLY header line ("ply"), 0 otherwise.
   * Used by ParaView's reader factory.
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkMeshSegPLYReader();
  ~vtkMeshSegPLYReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ElementSummary;

private:
  vtkMeshSegPLYReader(const vtkMeshSegPLYReader&) = delete;
  void operator=(const vtkMeshSegPLYReader&) = delete;
};

#endif
