// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegLegacyMetadata.h"

#include "vtkMeshSegLegacyInput.h"
#include "vtkMeshSegLegacyTypes.h"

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
#include <istream>

namespace vtkMeshSegLegacyMetadata
{
namespace
{
using vtkMeshSegLegacyTypes::Lower;
using vtkMeshSegLegacyTypes::StartsWith;

/// How ReadInformation reads the data of a key.
enum class KeyData
{
  None,   ///< a key it cannot read: nothing
  String, ///< a line "DATA value"
  Double, ///< DATA and a number of the key's type, then the line's end
  IdType,
  Integer,
  UnsignedLong,
  DoubleVector, ///< DATA, a length, the numbers, then the line's end
  IntegerVector,
  StringVector ///< DATA and a length, the line's end, then a line a string
};

KeyData KeyDataOf(vtkInformationKey* key)
{
  if (vtkInformationDoubleVectorKey::SafeDownCast(key))
  {
    return KeyData::DoubleVector;
  }
  if (vtkInformationIntegerVectorKey::SafeDownCast(key))
  {
    return KeyData::IntegerVector;
  }
  if (vtkInformationStringVectorKey::SafeDownCast(key))
  {
    return KeyData::StringVector;
  }
  if (vtkInformationDoubleKey::SafeDownCast(key))
  {
    return KeyData::Double;
  }
  if (vtkInformationIdTypeKey::SafeDownCast(key))
  {
    return KeyData::IdType;
  }
  if (vtkInformationIntegerKey::SafeDownCast(key))
  {
    return KeyData::Integer;
  }
  if (vtkInformationUnsignedLongKey::SafeDownCast(key))
  {
    return KeyData::UnsignedLong;
  }
  return vtkInformationStringKey::SafeDownCast(key) ? KeyData::String : KeyData::None;
}

template <class T>
bool ReadNumber(vtkMeshSegLegacyInput& input)
{
  T value;
  return input.Number(value);
}

/// Whether the next number, of the type of `kind`, reads.
bool ReadNumberOf(vtkMeshSegLegacyInput& input, KeyData kind)
{
  switch (kind)
  {
    case KeyData::Double:
    case KeyData::DoubleVector:
      return ReadNumber<double>(input);
    case KeyData::IdType:
      return ReadNumber<long long>(input);
    case KeyData::UnsignedLong:
      return ReadNumber<unsigned long>(input);
    default:
      return ReadNumber<int>(input);
  }
}

/// The INFORMATION block of `keys` keys of `what`, as ReadInformation reads it.
bool SkipInformation(vtkMeshSegLegacyInput& input, const std::string& what, int keys)
{
  std::string line;
  for (int k = 0; k < keys; ++k)
  {
    // After a failed read, VTK's stream is failed but not at its end: its
    // ReadLine then gives empty lines, which the next key skips forever.
    auto failed = [&]() {
      if (k + 1 < keys && !input.Stream().eof())
      {
        input.Refuse("a value of the information keys of " + what +
          " fails to read, after which VTK 9.2's legacy reader loops forever");
      }
      return false;
    };
    do
    {
      if (!input.Line(line))
      {
        return false;
      }
    } while (line.empty());
    char name[256];
    char location[256];
    if (!StartsWith(line, "NAME ") ||
      std::sscanf(line.c_str(), "NAME %255s LOCATION %255s", name, location) != 2)
    {
      continue;
    }
    const KeyData kind = KeyDataOf(vtkInformationKeyLookup::Find(name, location));
    if (kind == KeyData::None)
    {
      continue;
    }
    if (kind == KeyData::String)
    {
      if (!input.Line(line))
      {
        return false;
      }
      continue;
    }
    std::string data;
    if (!input.Word(data))
    {
      return failed();
    }
    if (!StartsWith(data, "DATA"))
    {
      continue;
    }
    const bool vector = kind == KeyData::DoubleVector || kind == KeyData::IntegerVector ||
      kind == KeyData::StringVector;
    int length = 0;
    if (!vector)
    {
      if (!ReadNumberOf(input, kind))
      {
        return failed();
      }
      input.Line(line);
      continue;
    }
    if (!input.Number(length))
    {
      return failed();
    }
    if (kind == KeyData::StringVector)
    {
      input.Line(line);
      for (int l = 0; l < length; ++l)
      {
        if (!input.Line(line))
        {
          return false;
        }
      }
      continue;
    }
    if (length < 0)
    {
      return input.Refuse("the information key " + std::string(name) + " of " + what +
        " announces a negative length");
    }
    // VTK reserves the values before it reads them.
    if (static_cast<std::uint64_t>(length) > input.MostWords())
    {
      return input.Refuse("the information key " + std::string(name) + " of " + what +
        " announces " + std::to_string(length) + " values, but the " +
        std::to_string(input.Left()) + " bytes left in the file hold at most " +
        std::to_string(input.MostWords()));
    }
    if (length == 0)
    {
      continue;
    }
    for (int v = 0; v < length; ++v)
    {
      if (!ReadNumberOf(input, kind))
      {
        return failed();
      }
    }
    input.Line(line);
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool Skip(vtkMeshSegLegacyInput& input, const std::string& what, long long components)
{
  // ReadArray first passes over blanks, a window of 256 bytes at a time, and
  // re-reads the same window forever when it holds nothing but ' ' and '\r'.
  std::istream& in = input.Stream();
  std::streambuf* buffer = in.rdbuf();
  int blanks = 0;
  for (int c = buffer->sgetc(); c == ' ' || c == '\r' || c == '\n'; c = buffer->snextc())
  {
    blanks = c == '\n' ? 0 : blanks + 1;
    if (blanks == 256)
    {
      return input.Refuse("a run of 256 blanks follows the data of " + what +
        ", on which VTK 9.2's legacy reader loops forever");
    }
  }
  in.clear();
  char peek[8];
  const std::streamoff at = in.tellg();
  const bool metadata = in.read(peek, 8) && Lower(std::string(peek, 8)) == "metadata";
  in.clear();
  in.seekg(at);
  std::string line;
  if (!metadata || !input.Line(line))
  {
    return true;
  }
  while (input.Line(line))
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
        if (!input.Line(line))
        {
          return input.Refuse("the METADATA of " + what + " ends before its " +
            std::to_string(components) + " component names");
        }
      }
    }
    int keys = 0;
    if (StartsWith(line, "information") &&
      std::sscanf(line.c_str(), "information %d", &keys) == 1 &&
      !SkipInformation(input, what, keys))
    {
      return false;
    }
  }
  return true;
}
}
