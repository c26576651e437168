// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegLegacyTypes.h
 * @brief Private to vtkMeshSegLegacyInput (not wrapped, VTK-free): the value
 * types of legacy VTK files as VTK 9.2's vtkDataReader::ReadArray knows them:
 * how a value is stored in binary, and the C++ type an ascii value is read as
 * (`istream >>`).
 */
#ifndef vtkMeshSegLegacyTypes_h
#define vtkMeshSegLegacyTypes_h

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>

namespace vtkMeshSegLegacyTypes
{
/// Whether `text` begins with `prefix` (the legacy format's keywords are
/// matched by prefix, as vtkDataReader matches them).
inline bool StartsWith(const std::string& text, const char* prefix)
{
  return text.compare(0, std::char_traits<char>::length(prefix), prefix) == 0;
}

/// `text` in lower case (the keywords and type names are case-blind).
inline std::string Lower(std::string text)
{
  std::transform(
    text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

enum class Storage
{
  Bits,     ///< 8 values a byte
  Fixed,    ///< Bytes a value, big endian
  Strings,  ///< a length header, then the bytes (binary); a line (ascii)
  Variants, ///< a type and a word (ascii, also in binary files)
  Unknown   ///< ReadArray fails on it
};

/// The C++ type of an ascii value.
enum class Ascii
{
  Int,
  Short,
  UnsignedShort,
  UnsignedInt,
  Long,
  UnsignedLong,
  LongLong,
  UnsignedLongLong,
  Float,
  Double
};

struct Type
{
  Storage Kind = Storage::Unknown;
  std::uint64_t Bytes = 0;
  Ascii Read = Ascii::Int;
};

/// The type of lower-case name `name`, matched in ReadArray's order (most by
/// prefix).
inline Type Of(const std::string& name)
{
  struct Entry
  {
    const char* Name;
    bool Exact;
    Type Value;
  };
  // vtkidtype is written as int; char and unsigned char read as int.
  static const Entry entries[] = { { "bit", false, { Storage::Bits, 0, Ascii::LongLong } },
    { "char", true, { Storage::Fixed, 1, Ascii::Int } },
    { "signed_char", true, { Storage::Fixed, 1, Ascii::Int } },
    { "unsigned_char", false, { Storage::Fixed, 1, Ascii::Int } },
    { "short", false, { Storage::Fixed, 2, Ascii::Short } },
    { "unsigned_short", false, { Storage::Fixed, 2, Ascii::UnsignedShort } },
    { "vtkidtype", false, { Storage::Fixed, 4, Ascii::Int } },
    { "int", false, { Storage::Fixed, 4, Ascii::Int } },
    { "unsigned_int", false, { Storage::Fixed, 4, Ascii::UnsignedInt } },
    { "long", false, { Storage::Fixed, sizeof(long), Ascii::Long } },
    { "unsigned_long", false, { Storage::Fixed, sizeof(long), Ascii::UnsignedLong } },
    { "vtktypeint64", false, { Storage::Fixed, 8, Ascii::LongLong } },
    { "vtktypeuint64", false, { Storage::Fixed, 8, Ascii::UnsignedLongLong } },
    { "float", false, { Storage::Fixed, 4, Ascii::Float } },
    { "double", false, { Storage::Fixed, 8, Ascii::Double } },
    { "string", false, { Storage::Strings, 1, Ascii::Int } },
    { "utf8_string", false, { Storage::Strings, 1, Ascii::Int } },
    { "variant", false, { Storage::Variants, 1, Ascii::Int } } };
  for (const Entry& entry : entries)
  {
    if (entry.Exact ? name == entry.Name : StartsWith(name, entry.Name))
    {
      return entry.Value;
    }
  }
  return Type();
}
}

#endif
