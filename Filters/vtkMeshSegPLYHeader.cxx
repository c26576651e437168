// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegPLYHeader.h"

#include <charconv>
#include <sstream>
#include <utility>

namespace vtkMeshSegPLY
{
namespace
{
bool ParseType(const std::string& word, ValueType& type)
{
  static const std::pair<const char*, ValueType> names[] = { { "char", ValueType::Int8 },
    { "int8", ValueType::Int8 }, { "uchar", ValueType::UInt8 }, { "uint8", ValueType::UInt8 },
    { "short", ValueType::Int16 }, { "int16", ValueType::Int16 }, { "ushort", ValueType::UInt16 },
    { "uint16", ValueType::UInt16 }, { "int", ValueType::Int32 }, { "int32", ValueType::Int32 },
    { "uint", ValueType::UInt32 }, { "uint32", ValueType::UInt32 }, { "float", ValueType::Float32 },
    { "float32", ValueType::Float32 }, { "double", ValueType::Float64 },
    { "float64", ValueType::Float64 } };
  for (const auto& name : names)
  {
    if (word == name.first)
    {
      type = name.second;
      return true;
    }
  }
  return false;
}

bool ParseCount(const std::string& word, long long& count)
{
  const char* end = word.data() + word.size();
  const auto result = std::from_chars(word.data(), end, count);
  return result.ec == std::errc() && result.ptr == end && count >= 0;
}

std::vector<std::string> Words(const std::string& line)
{
  std::vector<std::string> words;
  std::istringstream in(line);
  std::string word;
  while (in >> word)
  {
    words.push_back(word);
  }
  return words;
}
}

std::size_t SizeOf(ValueType type)
{
  switch (type)
  {
    case ValueType::Int8:
    case ValueType::UInt8:
      return 1;
    case ValueType::Int16:
    case ValueType::UInt16:
      return 2;
    case ValueType::Int32:
    case ValueType::UInt32:
    case ValueType::Float32:
      return 4;
    case ValueType::Float64:
      return 8;
  }
  return 1;
}

bool IsInteger(ValueType type)
{
  return type != ValueType::Float32 && type != ValueType::Float64;
}

int Element::Find(const std::string& name) const
{
  for (std::size_t i = 0; i < this->Properties.size(); ++i)
  {
    if (this->Properties[i].Name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

const Element* Header::Find(const std::string& name) const
{
  for (const Element& element : this->Elements)
  {
    if (element.Name == name)
    {
      return &element;
    }
  }
  return nullptr;
}

std::string Header::Describe() const
{
  std::string text;
  for (const Element& element : this->Elements)
  {
    text += (text.empty() ? "" : ", ") + element.Name + " (" + std::to_string(element.Count) + ")";
  }
  return text.empty() ? "none" : text;
}

bool ParseHeader(const char* data, std::size_t size, Header& header, std::string& error)
{
  header = Header();
  std::size_t position = 0;
  int lineNumber = 0;
  bool haveFormat = false;
  // The header is text; lines end in "\n" or "\r\n". A NUL byte or the end
  // of the data before end_header means this is no PLY header.
  auto nextLine = [&](std::string& line) {
    const std::size_t start = position;
    while (position < size && data[position] != '\n')
    {
      if (data[position] == '\0')
      {
        return false;
      }
      ++position;
    }
    if (position == size)
    {
      return false;
    }
    line.assign(data + start, position - start);
    ++position;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    return true;
  };
  auto fail = [&](const std::string& what) {
    error = "header line " + std::to_string(lineNumber) + ": " + what;
    return false;
  };

  std::string line;
  if (!nextLine(line) || line != "ply")
  {
    error = "not a PLY file (the first line is not 'ply')";
    return false;
  }
  while (nextLine(line))
  {
    const std::vector<std::string> words = Words(line);
    if (words.empty())
    {
      continue;
    }
    const std::string& keyword = words[0];
    if (keyword == "end_header")
    {
      if (!haveFormat)
      {
        return fail("end_header before a format line");
      }
      header.DataOffset = position;
      return true;
    }
    if (keyword == "comment" || keyword == "obj_info")
    {
      continue;
    }
    if (keyword == "format")
    {
      if (haveFormat)
      {
        return fail("a second format line");
      }
      if (words.size() < 2 || words.size() > 3)
      {
        return fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      }
      if (words[1] == "ascii")
      {
        header.DataFormat = Format::Ascii;
      }
      else if (words[1] == "binary_little_endian")
      {
        header.DataFormat = Format::BinaryLittleEndian;
      }
      else if (words[1] == "binary_big_endian")
      {
        header.DataFormat = Format::BinaryBigEndian;
      }
      else
      {
        return fail("unknown format '" + words[1] + "'");
      }
      haveFormat = true;
    }
    else if (keyword == "element")
    {
      Element element;
      if (words.size() != 3 || !ParseCount(words[2], element.Count))
      {
        return fail("expected 'element NAME COUNT' with a count of 0 or more, found '" + line + "'");
      }
      element.Name = words[1];
      if (header.Find(element.Name))
      {
        return fail("element '" + element.Name + "' is declared twice");
      }
      header.Elements.push_back(element);
    }
    else if (keyword == "property")
    {
      Property property;
      bool typesKnown = false;
      if (words.size() == 3)
      {
        typesKnown = ParseType(words[1], property.Type);
        property.Name = words[2];
      }
      else if (words.size() == 5 && words[1] == "list")
      {
        property.IsList = true;
        typesKnown = ParseType(words[2], property.CountType) && ParseType(words[3], property.Type);
        property.Name = words[4];
        if (typesKnown && !IsInteger(property.CountType))
        {
          return fail("the count type of list '" + property.Name + "' is not an integer type");
        }
      }
      if (!typesKnown)
      {
        return fail("expected 'property TYPE NAME' or 'property list COUNTTYPE TYPE NAME' with "
                    "known types, found '" +
          line + "'");
      }
      if (header.Elements.empty())
      {
        return fail("property '" + property.Name + "' before any element");
      }
      if (header.Elements.back().Find(property.Name) >= 0)
      {
        return fail("property '" + property.Name + "' is declared twice");
      }
      header.Elements.back().Properties.push_back(property);
    }
    else
    {
      return fail("unknown keyword '" + keyword + "'");
    }
  }
  error = "the header has no end_header line";
  return false;
}

std::size_t MinimumRecordBytes(const Element& element, Format format)
{
  std::size_t bytes = 0;
  for (const Property& property : element.Properties)
  {
    if (format == Format::Ascii)
    {
      bytes += 2;
    }
    else
    {
      bytes += SizeOf(property.IsList ? property.CountType : property.Type);
    }
  }
  return bytes;
}

bool CheckCountsFit(const Header& header, std::size_t available, std::string& error)
{
  // In ascii the last value of the file needs no separator.
  std::size_t remaining = available + (header.DataFormat == Format::Ascii ? 1 : 0);
  for (const Element& element : header.Elements)
  {
    const std::size_t record = MinimumRecordBytes(element, header.DataFormat);
    if (record == 0)
    {
      continue; // nothing to read, whatever the count
    }
    const auto count = static_cast<unsigned long long>(element.Count);
    if (count > remaining / record)
    {
      std::ostringstream os;
      os << "element '" << element.Name << "' announces " << element.Count
         << " records, but the file has room for at most " << remaining / record << " (each takes at least "
         << record << " bytes, " << available << " bytes follow the header)";
      error = os.str();
      return false;
    }
    remaining -= static_cast<std::size_t>(count) * record;
  }
  return true;
}
}
