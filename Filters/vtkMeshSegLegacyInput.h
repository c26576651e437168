// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegLegacyInput
 * @brief   Private to vtkMeshSegLegacySizes (not wrapped): a legacy VTK file
 *          read as VTK 9.2's vtkDataReader reads it (words, numbers, lines),
 *          and its data sections passed over without storing them, each
 *          refused when it announces more than the rest of the file holds.
 *
 * Passing over data costs no memory: binary data is skipped by its exact
 * byte size (a string by its length header), ascii data read value by value
 * as VTK reads it (a string line by line), so a count is checked against what
 * is there, and a value VTK fails to read is refused. A
 * section's metadata is passed over by vtkMeshSegLegacyMetadata. A method returns
 * false when the file is refused (Problem) or when it stops making sense (an
 * empty Problem): VTK then stops reading or fails by itself.
 */
#ifndef vtkMeshSegLegacyInput_h
#define vtkMeshSegLegacyInput_h

#include "vtkMeshSegLegacyTypes.h" // for Ascii

#include <cstdint>
#include <istream>
#include <string>

class vtkMeshSegLegacyInput
{
public:
  vtkMeshSegLegacyInput(std::istream& in, bool binary, std::uint64_t fileSize);

  /// VTK's ReadString: the next word (at most 255 characters).
  bool Word(std::string& word);
  /// The next word in lower case.
  bool LowerWord(std::string& word);
  /// VTK's Read: the next number as `>>` parses it.
  template <class T>
  bool Number(T& value)
  {
    return static_cast<bool>(this->In >> value);
  }
  /// VTK's ReadLine: the rest of the line, without '\r'.
  bool Line(std::string& line);

  /// Whether ReadArray knows legacy type `type` (any case).
  static bool IsKnownType(const std::string& type);

  /// Refuses `what`, which VTK wants as numbers, of a string or variant
  /// type `type`: it reads such an array, cannot use it, and leaks it.
  bool CheckNumeric(const std::string& what, const std::string& type);

  /// Whether the file's data is binary.
  bool IsBinary() const { return this->Binary; }

  /// Passes over the data of `tuples` tuples of `components` values of legacy
  /// type `type` (as ReadArray reads them, with their metadata when
  /// `metadata`). `what` names the section in Problem.
  bool SkipArray(const std::string& what, long long tuples, long long components,
    const std::string& type, bool metadata = true);

  /// Passes over the `size` ints of cells in the layout of file versions
  /// before 5 (a point count, then the points, a cell), refusing a count
  /// that runs past the values or is negative.
  bool SkipLegacyCells(const std::string& what, long long size);

  /// Passes over a lookup table of `entries` entries of 4 values (bytes, or
  /// ascii numbers, each read as VTK reads it: it leaks the table when one
  /// fails).
  bool SkipLookupTable(const std::string& what, long long entries);

  /// Refuses `what` announcing `count` `things` (components, arrays) when
  /// they exceed the bytes left: VTK allocates for each before reading.
  bool CheckCount(const std::string& what, long long count, const char* things);

  /// Sets Problem; false.
  bool Refuse(const std::string& problem);

  /// Why the file is refused (empty if not).
  std::string Problem;

  /// The bytes from the stream's position to the end of the file.
  std::uint64_t Left();
  /// The most words the bytes left can hold.
  std::uint64_t MostWords();
  /// The stream itself.
  std::istream& Stream() { return this->In; }

private:
  bool CheckWords(std::uint64_t count, const std::string& what);
  bool ReadAscii(std::uint64_t count, vtkMeshSegLegacyTypes::Ascii type, const std::string& what);
  bool SkipVariants(std::uint64_t count, const std::string& what);
  bool SkipBytes(std::uint64_t count, const std::string& what);
  bool SkipStrings(std::uint64_t count, const std::string& what);

  std::istream& In;
  bool Binary;
  std::uint64_t FileSize;
};

#endif
