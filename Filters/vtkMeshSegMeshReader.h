// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegMeshReader
 * @brief   Read a mesh file of any format MeshSeg reads, the reader chosen by
 *          the file's extension, and check it before any filter sees it.
 *
 * The extension of FileName (any case) chooses the reader: `.off`
 * vtkMeshSegOFFReader, `.ply` vtkMeshSegPLYReader, `.obj` vtkOBJReader,
 * `.stl` vtkSTLReader, `.vtp` vtkXMLPolyDataReader, `.vtk`
 * vtkPolyDataReader (legacy files holding polydata only). What the
 * reader returns then goes through vtkMeshSegValidateMesh (finite points,
 * cells of the right sizes, point ids in range, a tuple per point or cell in
 * every array). This is the read path of the meshseg tool and of
 * meshseg.read_polydata / read_mesh.
 *
 * A file that cannot be read gives one error (vtkErrorMacro) and an empty
 * output, with an error code:
 * - UnrecognizedFileTypeError: "unknown mesh format '.EXT' of 'NAME' (known:
 *   .off .ply .obj .stl .vtp .vtk)", whether the file exists or not;
 * - CannotOpenFileError: "cannot open 'NAME'" (missing, unreadable, or a
 *   folder);
 * - FileFormatError: "cannot read 'NAME': " followed by the first error of
 *   the reader or of the validation ("Malformed PLY file 'NAME': face 17:
 *   vertex index 40012 is outside 0..35946"); "'NAME' is a legacy VTK file
 *   but not polydata; extract its surface first"; for a PLY file with
 *   points but neither a `face` nor a `tristrips` element, "'NAME' has no
 *   faces: its elements are ..."; for an STL file that vtkSTLReader would
 *   read as binary (vtksys does not call it text) but that is shorter than
 *   the 84 bytes of header and triangle count, "a binary STL file starts
 *   with an 80-byte header and a 4-byte triangle count, but the file has N
 *   bytes", or whose count is larger than the 50-byte triangles the file
 *   holds (VTK 9.2 would allocate for the count unchecked), "the binary STL
 *   header announces N triangles, but the file's S bytes hold M ..."; for an
 *   OBJ file whose faces give texture coordinate indices without any texture
 *   coordinates (on which VTK 9.2's vtkOBJReader crashes), "the face at line
 *   L gives texture coordinate indices, but the file has no texture
 *   coordinates (vt) ..."; for a .vtp file whose Points array has other
 *   than 3 components (which VTK 9.2 would read and leak), "piece P: the
 *   Points array has N components; points have 3"; for a .vtp file
 *   announcing more than an array's data holds (VTK 9.2 would allocate for
 *   the announced size), e.g. "piece P: the Points array must hold V values
 *   (T tuples of 3 components), but its data holds at most M", "piece P:
 *   the Polys offsets end at E, so the connectivity array must hold E
 *   values, but its data holds at most M" (see
 *   vtkMeshSegXMLPolyDataReader); for a legacy .vtk file a section
 *   announcing more than the rest of the file holds (VTK 9.2 would allocate
 *   for it), e.g. "POINTS N float needs V values, but the B bytes left in the
 *   file hold at most M", or a file on which VTK 9.2 loops forever or crashes
 *   (see vtkMeshSegLegacySizes).
 *
 * Under MPI the file is read once, by piece 0; the other pieces are empty.
 *
 * @sa vtkMeshSegOFFReader vtkMeshSegPLYReader vtkMeshSegValidateMesh
 */
#ifndef vtkMeshSegMeshReader_h
#define vtkMeshSegMeshReader_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for GetFileExtension

class MESHSEGFILTERS_EXPORT vtkMeshSegMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshSegMeshReader* New();
  vtkTypeMacro(vtkMeshSegMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Name of the file to read; its extension chooses the reader. Default:
   * empty.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * The name of the error code of the last read as vtkErrorCode spells it
   * ("NoError", "CannotOpenFileError", "UnrecognizedFileTypeError",
   * "FileFormatError", "NoFileNameError"): for Python, where vtkErrorCode is
   * not wrapped.
   */
  const char* GetErrorCodeName();

  /**
   * The extensions read, with their dots, in the order of the messages:
   * ".off .ply .obj .stl .vtp .vtk".
   */
  static const char* GetKnownExtensions();

  /**
   * The lower-case extension of `path` without its dot ("off", "vtp"), or
   * an empty string: what chooses the format here, and the tool's writer.
   */
  static std::string GetFileExtension(const std::string& path);

protected:
  vtkMeshSegMeshReader();
  ~vtkMeshSegMeshReader() override;

  /// Declares that any piece can be asked for (piece 0 reads the file).
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkMeshSegMeshReader(const vtkMeshSegMeshReader&) = delete;
  void operator=(const vtkMeshSegMeshReader&) = delete;
};

#endif
