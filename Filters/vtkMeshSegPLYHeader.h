// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegPLYHeader.h
 * @brief Private to vtkMeshSegPLYReader (not wrapped, VTK-free): the header
 * of a PLY file, its value types, and the smallest number of bytes a record
 * of each element can take, from which element counts are checked against
 * the size of the file before anything is allocated.
 */
#ifndef vtkMeshSegPLYHeader_h
#define vtkMeshSegPLYHeader_h

#include <cstddef>
#include <string>
#include <vector>

namespace vtkMeshSegPLY
{
/// The value types of PLY (both spellings: char or int8, ..., double or float64).
enum class ValueType : unsigned char
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

/// Bytes of one binary value of `type`.
std::size_t SizeOf(ValueType type);

/// True for the integer types.
bool IsInteger(ValueType type);

/// One property of an element: a scalar, or a list of values after their count.
struct Property
{
  std::string Name;
  ValueType Type = ValueType::Float32;
  bool IsList = false;
  ValueType CountType = ValueType::UInt8; ///< the type of a list's count
};

/// One element of the header (`element NAME COUNT` and its properties).
struct Element
{
  std::string Name;
  long long Count = 0;
  std::vector<Property> Properties;

  /// The index of the property named `name` in Properties, or -1.
  int Find(const std::string& name) const;
};

enum class Format : unsigned char
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

/// What the header of a PLY file says.
struct Header
{
  Format DataFormat = Format::Ascii;
  std::vector<Element> Elements;
  std::size_t DataOffset = 0; ///< bytes from the start of the file to the data

  /// The element named `name`, or nullptr.
  const Element* Find(const std::string& name) const;
  /// "vertex (35947), tristrips (1)": the elements and their counts.
  std::string Describe() const;
};

/**
 * Parses the header at the start of `data` (`size` bytes). Returns false and
 * sets `error` (naming the header line) when it is not a well-formed PLY
 * header: no `ply` magic line, no or an unknown format, an element count that
 * is not a non-negative integer, an unknown type, a property outside an
 * element, an element named twice, an unknown keyword, no `end_header`.
 */
bool ParseHeader(const char* data, std::size_t size, Header& header, std::string& error);

/**
 * The fewest bytes one record of `element` can take: in binary the sum of
 * its scalar sizes and list count sizes (every list empty); in ascii two
 * bytes per scalar and per list count (a digit and a separator).
 */
std::size_t MinimumRecordBytes(const Element& element, Format format);

/**
 * Checks every element's count against the `available` bytes after the
 * header: the records, each of at least MinimumRecordBytes, must fit. False
 * and `error` naming the element otherwise (a header count larger than the
 * file could hold, as a damaged or cut file has).
 */
bool CheckCountsFit(const Header& header, std::size_t available, std::string& error);
}

#endif
