// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegPLYValues.h
 * @brief Private to vtkMeshSegPLYReader (not wrapped, VTK-free): the values
 * of a PLY file's data part one at a time, ascii (whitespace-separated
 * numbers) or binary in either byte order, never reading past the data.
 */
#ifndef vtkMeshSegPLYValues_h
#define vtkMeshSegPLYValues_h

#include "vtkMeshSegPLYHeader.h"

#include <cstddef>
#include <string>

namespace vtkMeshSegPLY
{
class ValueReader
{
public:
  enum class Status : unsigned char
  {
    Ok,
    End,      ///< no value left
    NotNumber ///< ascii: a token that is not a number (see BadToken)
  };

  /// Reads `data` (`size` bytes, which must outlive the reader) from `offset`.
  ValueReader(const char* data, std::size_t size, std::size_t offset, Format format);

  /// The next value, of `type` in binary (ascii values carry no type).
  Status Next(ValueType type, double& value)
  {
    if (this->DataFormat == Format::Ascii)
    {
      return this->NextToken(value);
    }
    const std::size_t bytes = SizeOf(type);
    if (this->Size - this->Position < bytes)
    {
      return Status::End;
    }
    value = this->Decode(type, this->Data + this->Position);
    this->Position += bytes;
    return Status::Ok;
  }

  /// The bytes of data not read yet; every value takes at least one.
  std::size_t Remaining() const { return this->Size - this->Position; }

  /// The last token that was not a number (ascii).
  const std::string& GetBadToken() const { return this->BadToken; }

private:
  Status NextToken(double& value);
  double Decode(ValueType type, const char* bytes) const;

  const char* Data;
  std::size_t Size;
  std::size_t Position;
  Format DataFormat;
  bool Swap;
  std::string BadToken;
};
}

#endif
