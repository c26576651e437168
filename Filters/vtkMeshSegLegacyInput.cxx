// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegLegacyInput.h"

#include "vtkMeshSegLegacyMetadata.h"
#include "vtkMeshSegLegacyTypes.h"
#include "vtkMeshSegWordScanner.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <limits>

namespace
{
using Count = std::uint64_t;
constexpr Count Most = std::numeric_limits<Count>::max();

Count Multiply(Count a, Count b)
{
  return b != 0 && a > Most / b ? Most : a * b;
}

using vtkMeshSegLegacyTypes::Lower;

/// Reads `count` ascii values as `>> T` does; how many read.
template <class T>
Count ReadValues(std::istream& in, Count count)
{
  T value;
  Count read = 0;
  while (read < count && in >> value)
  {
    ++read;
  }
  return read;
}

Count ReadAsciiValues(std::istream& in, Count count, vtkMeshSegLegacyTypes::Ascii type)
{
  using Ascii = vtkMeshSegLegacyTypes::Ascii;
  switch (type)
  {
    case Ascii::Short:
      return ReadValues<short>(in, count);
    case Ascii::UnsignedShort:
      return ReadValues<unsigned short>(in, count);
    case Ascii::UnsignedInt:
      return ReadValues<unsigned int>(in, count);
    case Ascii::Long:
      return ReadValues<long>(in, count);
    case Ascii::UnsignedLong:
      return ReadValues<unsigned long>(in, count);
    case Ascii::LongLong:
      return ReadValues<long long>(in, count);
    case Ascii::UnsignedLongLong:
      return ReadValues<unsigned long long>(in, count);
    case Ascii::Float:
      return ReadValues<float>(in, count);
    case Ascii::Double:
      return ReadValues<double>(in, count);
    default:
      return ReadValues<int>(in, count);
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkMeshSegLegacyInput::vtkMeshSegLegacyInput(std::istream& in, bool binary, std::uint64_t fileSize)
  : In(in)
  , Binary(binary)
  , FileSize(fileSize)
{
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::IsKnownType(const std::string& type)
{
  return vtkMeshSegLegacyTypes::Of(Lower(type)).Kind != vtkMeshSegLegacyTypes::Storage::Unknown;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::CheckNumeric(const std::string& what, const std::string& type)
{
  using Storage = vtkMeshSegLegacyTypes::Storage;
  const Storage kind = vtkMeshSegLegacyTypes::Of(Lower(type)).Kind;
  if (kind == Storage::Strings || kind == Storage::Variants)
  {
    return this->Refuse(
      what + " is of type " + type + ", which VTK 9.2 reads, cannot use as numbers, and leaks");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::Word(std::string& word)
{
  return static_cast<bool>(this->In >> std::setw(255) >> word);
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::LowerWord(std::string& word)
{
  const bool read = this->Word(word);
  word = Lower(word);
  return read;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::Line(std::string& line)
{
  if (!std::getline(this->In, line))
  {
    return false;
  }
  line.resize(std::min<std::size_t>(line.size(), 255));
  if (!line.empty() && line.back() == '\r')
  {
    line.pop_back();
  }
  return true;
}

//------------------------------------------------------------------------------
std::uint64_t vtkMeshSegLegacyInput::Left()
{
  const std::streamoff at = this->In.tellg();
  return at >= 0 && static_cast<std::uint64_t>(at) < this->FileSize
    ? this->FileSize - static_cast<std::uint64_t>(at)
    : 0;
}

//------------------------------------------------------------------------------
std::uint64_t vtkMeshSegLegacyInput::MostWords()
{
  // Words are one character or more, with a blank between two.
  return this->Left() / 2 + this->Left() % 2;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::Refuse(const std::string& problem)
{
  this->Problem = problem;
  return false;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::CheckCount(const std::string& what, long long count, const char* things)
{
  if (count > 0 && static_cast<std::uint64_t>(count) > this->Left())
  {
    return this->Refuse(what + " announces " + std::to_string(count) + " " + things +
      ", more than the " + std::to_string(this->Left()) + " bytes left in the file");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipArray(const std::string& what, long long tuples,
  long long components, const std::string& type, bool metadata)
{
  if (tuples < 0 || components < 0)
  {
    return this->Refuse(what + " announces a negative size");
  }
  if (!this->CheckCount(what, components, "components"))
  {
    return false;
  }
  const Count values = Multiply(static_cast<Count>(tuples), static_cast<Count>(components));
  using Storage = vtkMeshSegLegacyTypes::Storage;
  const vtkMeshSegLegacyTypes::Type kind = vtkMeshSegLegacyTypes::Of(Lower(type));
  bool passed = true;
  std::string rest;
  switch (kind.Kind)
  {
    case Storage::Unknown:
      return false;
    case Storage::Strings:
      passed = this->SkipStrings(values, what);
      break;
    case Storage::Variants:
      passed = this->SkipVariants(values, what);
      break;
    case Storage::Bits:
    case Storage::Fixed:
      if (values > 0 && this->Binary)
      {
        std::getline(this->In, rest);
        passed = this->SkipBytes(kind.Kind == Storage::Bits ? values / 8 + (values % 8 != 0)
                                                            : Multiply(values, kind.Bytes),
          what + " (" + std::to_string(values) + " values of " + type + ")");
      }
      else if (values > 0)
      {
        passed = this->ReadAscii(values, kind.Read, what);
      }
      break;
  }
  return passed && (!metadata || vtkMeshSegLegacyMetadata::Skip(*this, what, components));
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipLegacyCells(const std::string& what, long long size)
{
  if (size < 0)
  {
    return this->Refuse(what + " announces a negative size");
  }
  // Before it reads them, VTK allocates the values; after, it trusts each
  // cell's point count to find the next cell.
  const Count values = static_cast<Count>(size);
  std::string rest;
  if (this->Binary)
  {
    std::getline(this->In, rest);
    if (Multiply(values, 4) > this->Left())
    {
      return this->SkipBytes(Multiply(values, 4), what + " (" + std::to_string(size) + " ints)");
    }
  }
  else if (!this->CheckWords(values, what))
  {
    return false;
  }
  auto badCell = [&](Count index, long long points) {
    return this->Refuse(what + ": the cell at value " + std::to_string(index) + " announces " +
      std::to_string(points) + " points, but " + std::to_string(values - index - 1) +
      " values follow it");
  };
  Count cellAt = 0;
  if (this->Binary)
  {
    unsigned char block[1 << 16];
    for (Count index = 0; index < values;)
    {
      const Count n = std::min<Count>((values - index) * 4, sizeof(block));
      if (!this->In.read(reinterpret_cast<char*>(block), static_cast<std::streamsize>(n)))
      {
        return this->Refuse(
          what + " needs " + std::to_string(size) + " ints, but the file ends before");
      }
      for (Count b = 0; b < n; b += 4, ++index)
      {
        if (index == cellAt)
        {
          const std::int32_t points =
            static_cast<std::int32_t>((static_cast<std::uint32_t>(block[b]) << 24) |
              (static_cast<std::uint32_t>(block[b + 1]) << 16) |
              (static_cast<std::uint32_t>(block[b + 2]) << 8) | block[b + 3]);
          if (points < 0 || static_cast<Count>(points) >= values - index)
          {
            return badCell(index, points);
          }
          cellAt = index + 1 + static_cast<Count>(points);
        }
      }
    }
    return true;
  }
  vtkMeshSegWordScanner scanner(this->In);
  Count index = 0;
  long long value = 0;
  for (; index < values; ++index)
  {
    // An int that fails to read makes VTK fail by itself.
    if (!scanner.Int(value))
    {
      scanner.Finish();
      if (this->In.peek() == EOF)
      {
        this->Refuse(what + " needs " + std::to_string(size) + " values, but the file ends after " +
          std::to_string(index));
      }
      return false;
    }
    if (index == cellAt)
    {
      if (value < 0 || static_cast<Count>(value) >= values - index)
      {
        scanner.Finish();
        return badCell(index, value);
      }
      cellAt = index + 1 + static_cast<Count>(value);
    }
  }
  scanner.Finish();
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipLookupTable(const std::string& what, long long entries)
{
  if (entries < 0)
  {
    return this->Refuse(what + " announces a negative size");
  }
  const Count values = Multiply(static_cast<Count>(entries), 4);
  std::string rest;
  if (this->Binary)
  {
    std::getline(this->In, rest);
    return this->SkipBytes(values, what + " (" + std::to_string(entries) + " entries of 4 bytes)");
  }
  if (!this->CheckWords(values, what))
  {
    return false;
  }
  // VTK leaks the table when a value fails to read: read them as it does.
  float value = 0;
  for (Count v = 0; v < values; ++v)
  {
    if (!(this->In >> value))
    {
      return this->Refuse(what + " needs " + std::to_string(values) + " numbers, but value " +
        std::to_string(v) + (this->In.eof() ? " is past the end of the file" : " is not a number"));
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipBytes(std::uint64_t count, const std::string& what)
{
  const Count left = this->Left();
  if (count > left)
  {
    return this->Refuse(what + " needs " + std::to_string(count) + " bytes, but the file has " +
      std::to_string(left) + " left");
  }
  this->In.seekg(static_cast<std::streamoff>(count), std::ios::cur);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::CheckWords(std::uint64_t count, const std::string& what)
{
  if (count > this->MostWords())
  {
    return this->Refuse(what + " needs " + std::to_string(count) + " values, but the " +
      std::to_string(this->Left()) + " bytes left in the file hold at most " +
      std::to_string(this->MostWords()));
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::ReadAscii(
  std::uint64_t count, vtkMeshSegLegacyTypes::Ascii type, const std::string& what)
{
  // Read as VTK reads them. One it fails to read is refused: there VTK stops
  // the array, its other values left as allocated, and reads on from that
  // value as keywords.
  if (!this->CheckWords(count, what))
  {
    return false;
  }
  const Count read = ReadAsciiValues(this->In, count, type);
  if (read < count)
  {
    const bool end = this->In.eof();
    this->In.clear();
    return this->Refuse(what + " needs " + std::to_string(count) + " values, but " +
      (end ? "the file ends after " + std::to_string(read)
           : "value " + std::to_string(read) + " is not a number"));
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipVariants(std::uint64_t count, const std::string& what)
{
  // A type and a word each, read without a check: VTK stores a value for each
  // whether it reads or not.
  if (!this->CheckWords(Multiply(count, 2), what))
  {
    return false;
  }
  int type = 0;
  std::string word;
  for (Count v = 0; v < count; ++v)
  {
    if (!(this->In >> type >> word))
    {
      const bool end = this->In.eof();
      this->In.clear();
      return this->Refuse(what + " needs " + std::to_string(count) + " variants, but " +
        (end ? "the file ends after " + std::to_string(v)
             : "variant " + std::to_string(v) + " does not read"));
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipStrings(std::uint64_t count, const std::string& what)
{
  std::string line;
  std::getline(this->In, line);
  if (count > this->Left())
  {
    return this->Refuse(what + " needs " + std::to_string(count) + " strings, more than the " +
      std::to_string(this->Left()) + " bytes left in the file");
  }
  for (Count s = 0; s < count; ++s)
  {
    if (!this->Binary)
    {
      if (!std::getline(this->In, line))
      {
        return this->Refuse(what + " needs " + std::to_string(count) +
          " strings, but the file ends after " + std::to_string(s));
      }
      continue;
    }
    // A binary string's length: its first byte's top two bits say how many
    // big-endian bytes hold it (3: one, 2: two, 1: four, 0: eight), those
    // bits masked off except for eight.
    const int first = this->In.peek();
    const int header = first == EOF ? 1 : 1 << (3 - (first >> 6));
    unsigned char bytes[8] = { 0 };
    if (first == EOF || !this->In.read(reinterpret_cast<char*>(bytes), header))
    {
      return this->Refuse(what + " needs " + std::to_string(count) +
        " strings, but the file ends after " + std::to_string(s));
    }
    Count length = header == 8 ? bytes[0] : bytes[0] & 0x3f;
    for (int b = 1; b < header; ++b)
    {
      length = (length << 8) | bytes[b];
    }
    if (!this->SkipBytes(length, what + " string " + std::to_string(s)))
    {
      return false;
    }
  }
  return true;
}
