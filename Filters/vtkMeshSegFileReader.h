// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegFileReader
 * @brief   Superclass of the MeshSeg mesh readers: the file or the bytes in
 *          memory they read, and the piece that reads them.
 *
 * A reader reads FileName, or, with ReadFromInputString on, the bytes held
 * in InputString (FileName is then not used; messages name the source
 * "input string"). Under ParaView with several ranks the file is read once,
 * by piece 0; the other pieces are empty.
 *
 * @sa vtkMeshSegOFFReader vtkMeshSegPLYReader
 */
#ifndef vtkMeshSegFileReader_h
#define vtkMeshSegFileReader_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <fstream> // for std::ifstream
#include <memory>  // for std::unique_ptr
#include <string>  // for std::string

class MESHSEGFILTERS_EXPORT vtkMeshSegFileReader : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkMeshSegFileReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Name of the file to read. Default: empty.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Read the file's contents held in InputString instead of the file
   * FileName. Default: off. The same parsing rules and errors apply.
   */
  vtkSetMacro(ReadFromInputString, bool);
  vtkGetMacro(ReadFromInputString, bool);
  vtkBooleanMacro(ReadFromInputString, bool);
  ///@}

  ///@{
  /**
   * The file's contents, read when ReadFromInputString is on (any bytes,
   * NUL included). Default: empty.
   */
  void SetInputString(const std::string& bytes);
  const std::string& GetInputString() const { return this->InputString; }
  ///@}

  /**
   * Whether the piece `outInfo` asks for is the one that reads the file
   * (piece 0, or no piece asked for). vtkMeshSegMeshReader uses it too.
   */
  static bool IsReadingPiece(vtkInformation* outInfo);

protected:
  vtkMeshSegFileReader();
  ~vtkMeshSegFileReader() override;

  /// Declares that any piece can be asked for (piece 0 reads the file).
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Opens FileName (binary mode), or reports why it cannot (error codes
   * NoFileNameError, CannotOpenFileError; `format` names the format in the
   * message) and returns nullptr.
   */
  std::unique_ptr<std::ifstream> OpenFile(const char* format);

  /// "input string" or "file 'NAME'", for messages.
  std::string SourceName() const;

  char* FileName = nullptr;
  bool ReadFromInputString = false;
  std::string InputString;

private:
  vtkMeshSegFileReader(const vtkMeshSegFileReader&) = delete;
  void operator=(const vtkMeshSegFileReader&) = delete;
};

#endif
