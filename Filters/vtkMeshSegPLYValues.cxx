// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegPLYValues.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace vtkMeshSegPLY
{
namespace
{
bool IsLittleEndianMachine()
{
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

template <typename T>
double Load(const char* bytes, bool swap)
{
  unsigned char copy[sizeof(T)];
  std::memcpy(copy, bytes, sizeof(T));
  if (swap)
  {
    std::reverse(copy, copy + sizeof(T));
  }
  T value;
  std::memcpy(&value, copy, sizeof(T));
  return static_cast<double>(value);
}
}

ValueReader::ValueReader(const char* data, std::size_t size, std::size_t offset, Format format)
  : Data(data)
  , Size(size)
  , Position(std::min(offset, size))
  , DataFormat(format)
  , Swap(format != Format::Ascii &&
      (format == Format::BinaryLittleEndian) != IsLittleEndianMachine())
{
}

ValueReader::Status ValueReader::NextToken(double& value)
{
  while (this->Position < this->Size && IsSpace(this->Data[this->Position]))
  {
    ++this->Position;
  }
  if (this->Position == this->Size)
  {
    return Status::End;
  }
  const char* begin = this->Data + this->Position;
  const char* end = begin;
  const char* last = this->Data + this->Size;
  while (end < last && !IsSpace(*end))
  {
    ++end;
  }
  this->Position = static_cast<std::size_t>(end - this->Data);
  // from_chars takes no leading '+', which some writers put before numbers.
  const char* number = (*begin == '+' && end - begin > 1) ? begin + 1 : begin;
  const auto result = std::from_chars(number, end, value);
  if (result.ec == std::errc::result_out_of_range && result.ptr == end)
  {
    // Too large or too small for a double: infinite (which the reader
    // rejects where it matters) or zero, as strtod would give.
    const char* exponent = std::find_if(number, end, [](char c) { return c == 'e' || c == 'E'; });
    const bool tiny = exponent + 1 < end && exponent[1] == '-';
    value = tiny ? 0.0 : (*number == '-' ? -HUGE_VAL : HUGE_VAL);
    return Status::Ok;
  }
  if (result.ec != std::errc() || result.ptr != end)
  {
    this->BadToken.assign(begin, std::min<std::size_t>(end - begin, 40));
    return Status::NotNumber;
  }
  return Status::Ok;
}

double ValueReader::Decode(ValueType type, const char* bytes) const
{
  switch (type)
  {
    case ValueType::Int8:
      return Load<std::int8_t>(bytes, this->Swap);
    case ValueType::UInt8:
      return Load<std::uint8_t>(bytes, this->Swap);
    case ValueType::Int16:
      return Load<std::int16_t>(bytes, this->Swap);
    case ValueType::UInt16:
      return Load<std::uint16_t>(bytes, this->Swap);
    case ValueType::Int32:
      return Load<std::int32_t>(bytes, this->Swap);
    case ValueType::UInt32:
      return Load<std::uint32_t>(bytes, this->Swap);
    case ValueType::Float32:
      return Load<float>(bytes, this->Swap);
    case ValueType::Float64:
      return Load<double>(bytes, this->Swap);
  }
  return 0.0;
}
}
