// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegLegacyInput.h"

#include "vtkInformationDoubleKey.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationIdTypeKey.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationIntegerVectorKey.h"
#include "vtkInformationKeyLookup.h"
#include "vtkInformationStringKey.h"
#include "vtkInformationStringVectorKey.h"
#include "vtkInformationUnsignedLongKey.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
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

std::string Lower(std::string text)
{
  std::transform(
    text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// The white space of `istream >>` in the C locale.
bool IsBlank(char c)
{
  return c == ' ' || (c >= '\t' && c <= '\r');
}

bool StartsWith(const std::string& text, const char* prefix)
{
  return text.compare(0, std::char_traits<char>::length(prefix), prefix) == 0;
}

/// How ReadArray stores a value of a legacy type, in the order it matches
/// the type's name.
enum class Storage
{
  Bits,
  Fixed,
  Strings,
  Variants,
  Unknown
};

Storage StorageOf(const std::string& type, Count& bytes)
{
  struct Fixed
  {
    const char* Prefix;
    bool Exact;
    Count Bytes;
  };
  // vtkidtype is written as int; long is the platform's.
  static const Fixed fixed[] = { { "char", true, 1 }, { "signed_char", true, 1 }, { "unsigned_char", false, 1 },
    { "short", false, 2 }, { "unsigned_short", false, 2 }, { "vtkidtype", false, 4 }, { "int", false, 4 },
    { "unsigned_int", false, 4 }, { "long", false, sizeof(long) }, { "unsigned_long", false, sizeof(long) },
    { "vtktypeint64", false, 8 }, { "vtktypeuint64", false, 8 }, { "float", false, 4 }, { "double", false, 8 } };
  if (StartsWith(type, "bit"))
  {
    return Storage::Bits;
  }
  for (const Fixed& f : fixed)
  {
    if (f.Exact ? type == f.Prefix : StartsWith(type, f.Prefix))
    {
      bytes = f.Bytes;
      return Storage::Fixed;
    }
  }
  if (StartsWith(type, "string") || StartsWith(type, "utf8_string"))
  {
    return Storage::Strings;
  }
  return StartsWith(type, "variant") ? Storage::Variants : Storage::Unknown;
}

/// How ReadInformation reads the data of a key.
enum class KeyData
{
  None,    ///< a key it cannot read: no data
  Line,    ///< a scalar or a string: one DATA line
  Numbers, ///< a double or integer vector: DATA, a length, the values
  Lines    ///< a string vector: DATA and a length, then a line a string
};

KeyData KeyDataOf(vtkInformationKey* key)
{
  if (vtkInformationDoubleVectorKey::SafeDownCast(key) || vtkInformationIntegerVectorKey::SafeDownCast(key))
  {
    return KeyData::Numbers;
  }
  if (vtkInformationStringVectorKey::SafeDownCast(key))
  {
    return KeyData::Lines;
  }
  const bool line = vtkInformationDoubleKey::SafeDownCast(key) || vtkInformationIdTypeKey::SafeDownCast(key) ||
    vtkInformationIntegerKey::SafeDownCast(key) || vtkInformationUnsignedLongKey::SafeDownCast(key) ||
    vtkInformationStringKey::SafeDownCast(key);
  return line ? KeyData::Line : KeyData::None;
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
    return this->Refuse(what + " announces " + std::to_string(count) + " " + things + ", more than the " +
      std::to_string(this->Left()) + " bytes left in the file");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipArray(
  const std::string& what, long long tuples, long long components, const std::string& type, bool metadata)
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
  Count bytes = 0;
  const Storage storage = StorageOf(Lower(type), bytes);
  bool passed = true;
  std::string rest;
  switch (storage)
  {
    case Storage::Unknown:
      return false;
    case Storage::Strings:
      passed = this->SkipStrings(values, what);
      break;
    case Storage::Variants:
      passed = this->SkipWords(Multiply(values, 2), what);
      break;
    case Storage::Bits:
    case Storage::Fixed:
      if (values > 0 && this->Binary)
      {
        std::getline(this->In, rest);
        passed = this->SkipBytes(storage == Storage::Bits ? values / 8 + (values % 8 != 0) : Multiply(values, bytes),
          what + " (" + std::to_string(values) + " values of " + type + ")");
      }
      else if (values > 0)
      {
        passed = this->SkipWords(values, what);
      }
      break;
  }
  return passed && (!metadata || this->SkipMetadata(what, components));
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipBytes(std::uint64_t count, const std::string& what)
{
  const Count left = this->Left();
  if (count > left)
  {
    return this->Refuse(
      what + " needs " + std::to_string(count) + " bytes, but the file has " + std::to_string(left) + " left");
  }
  this->In.seekg(static_cast<std::streamoff>(count), std::ios::cur);
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipWords(std::uint64_t count, const std::string& what)
{
  if (count > this->MostWords())
  {
    return this->Refuse(what + " needs " + std::to_string(count) + " values, but the " +
      std::to_string(this->Left()) + " bytes left in the file hold at most " + std::to_string(this->MostWords()));
  }
  // Read in blocks, then back to just after the count-th word.
  std::streamoff position = this->In.tellg();
  char block[1 << 16];
  Count words = 0;
  bool inWord = false;
  bool done = count == 0;
  while (!done && this->In.read(block, sizeof(block)).gcount() > 0)
  {
    const std::streamsize n = this->In.gcount();
    std::streamsize i = 0;
    for (; i < n && !done; ++i)
    {
      const bool blank = IsBlank(block[i]);
      done = inWord && blank && words == count;
      words += !inWord && !blank;
      inWord = !blank;
    }
    position += done ? i - 1 : n;
  }
  this->In.clear();
  this->In.seekg(position);
  if (words < count)
  {
    return this->Refuse(
      what + " needs " + std::to_string(count) + " values, but the file ends after " + std::to_string(words));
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
        return this->Refuse(
          what + " needs " + std::to_string(count) + " strings, but the file ends after " + std::to_string(s));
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
      return this->Refuse(
        what + " needs " + std::to_string(count) + " strings, but the file ends after " + std::to_string(s));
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

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipMetadata(const std::string& what, long long components)
{
  // ReadArray first passes over blanks, a window of 256 bytes at a time, and
  // re-reads the same window forever when it holds nothing but ' ' and '\r'.
  std::streambuf* buffer = this->In.rdbuf();
  int blanks = 0;
  for (int c = buffer->sgetc(); c == ' ' || c == '\r' || c == '\n'; c = buffer->snextc())
  {
    blanks = c == '\n' ? 0 : blanks + 1;
    if (blanks == 256)
    {
      return this->Refuse(
        "a run of 256 blanks follows the data of " + what + ", on which VTK 9.2's legacy reader loops forever");
    }
  }
  this->In.clear();
  char peek[8];
  const std::streamoff at = this->In.tellg();
  const bool metadata = this->In.read(peek, 8) && Lower(std::string(peek, 8)) == "metadata";
  this->In.clear();
  this->In.seekg(at);
  std::string line;
  if (!metadata || !this->Line(line))
  {
    return true;
  }
  while (this->Line(line))
  {
    line = Lower(line);
    if (line.empty())
    {
      break;
    }
    if (StartsWith(line, "component_names"))
    {
      for (long long i = 0; i < components; ++i)
      {
        if (!this->Line(line))
        {
          return this->Refuse("the METADATA of " + what + " ends before its " + std::to_string(components) +
            " component names");
        }
      }
    }
    int keys = 0;
    if (StartsWith(line, "information") && std::sscanf(line.c_str(), "information %d", &keys) == 1 &&
      !this->SkipInformation(keys))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegLegacyInput::SkipInformation(int keys)
{
  std::string line;
  for (int k = 0; k < keys; ++k)
  {
    do
    {
      if (!this->Line(line))
      {
        return false;
      }
    } while (line.empty());
    char name[256];
    char location[256];
    if (!StartsWith(line, "NAME ") || std::sscanf(line.c_str(), "NAME %255s LOCATION %255s", name, location) != 2)
    {
      continue;
    }
    const KeyData kind = KeyDataOf(vtkInformationKeyLookup::Find(name, location));
    if (kind == KeyData::None)
    {
      continue;
    }
    if (kind == KeyData::Line)
    {
      if (!this->Line(line))
      {
        return false;
      }
      continue;
    }
    std::string data;
    int length = 0;
    if (!this->Word(data) || !StartsWith(data, "DATA") || !this->Number(length))
    {
      return false;
    }
    if (kind == KeyData::Lines)
    {
      this->Line(line);
      for (int l = 0; l < length; ++l)
      {
        if (!this->Line(line))
        {
          return false;
        }
      }
      continue;
    }
    // VTK reserves the values before it reads them (a negative length throws).
    if (length < 0)
    {
      return this->Refuse("the information key " + std::string(name) + " announces a negative length");
    }
    if (static_cast<Count>(length) > this->MostWords())
    {
      return this->Refuse("the information key " + std::string(name) + " announces " + std::to_string(length) +
        " values, but the " + std::to_string(this->Left()) + " bytes left in the file hold at most " +
        std::to_string(this->MostWords()));
    }
    if (length > 0)
    {
      if (!this->SkipWords(static_cast<Count>(length), "the information key " + std::string(name)))
      {
        return false;
      }
      this->Line(line);
    }
  }
  return true;
}
