// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegXMLArrayData.h"

#include "vtkType.h"
#include "vtkXMLDataElement.h"

#include <algorithm>
#include <cstring>
#include <istream>
#include <limits>

namespace vtkMeshSegXMLArrayData
{
namespace
{
using Bytes = std::uint64_t;
constexpr Bytes Most = std::numeric_limits<Bytes>::max();

Bytes Add(Bytes a, Bytes b)
{
  return a > Most - b ? Most : a + b;
}

Bytes Multiply(Bytes a, Bytes b)
{
  return b != 0 && a > Most / b ? Most : a * b;
}

/// The white space VTK skips before inline data.
bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

/// The white space that separates ascii numbers for `istream >>`.
bool SeparatesWords(char c)
{
  return IsSpace(c) || c == '\v' || c == '\f';
}

/// Where VTK starts reading an element's inline data: after the first '>'
/// from the element's start and the white space after it; -1 at the end.
std::int64_t InlineDataStart(std::istream& in, vtkXMLDataElement* array)
{
  in.clear();
  in.seekg(array->GetXMLByteIndex());
  char c = 0;
  while (in.get(c) && c != '>')
  {
  }
  while (in.get(c) && IsSpace(c))
  {
  }
  if (!in)
  {
    return -1;
  }
  return static_cast<std::int64_t>(in.tellg()) - 1;
}

struct Text
{
  Bytes Characters = 0;
  Bytes Words = 0;
};

/// The characters and words of inline data from `start` to the next '<'.
Text ScanText(std::istream& in, std::int64_t start)
{
  Text text;
  in.clear();
  in.seekg(start);
  char buffer[1 << 16];
  bool inWord = false;
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0)
  {
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i)
    {
      if (buffer[i] == '<')
      {
        return text;
      }
      ++text.Characters;
      const bool separator = SeparatesWords(buffer[i]);
      text.Words += !separator && !inWord;
      inWord = !separator;
    }
  }
  return text;
}

int Base64Digit(unsigned char c)
{
  if (c >= 'A' && c <= 'Z')
  {
    return c - 'A';
  }
  if (c >= 'a' && c <= 'z')
  {
    return c - 'a' + 26;
  }
  if (c >= '0' && c <= '9')
  {
    return c - '0' + 52;
  }
  if (c == '+' || c == '/')
  {
    return c == '+' ? 62 : 63;
  }
  return c == '=' ? 0 : -1;
}

/// The first `count` bytes of the base64 text at `start`, decoded as VTK's
/// base64 stream does: four characters a group, padding ('=') shortening a
/// group, the decoding stopping after a short group or at an invalid one.
std::string DecodeBase64(std::istream& in, std::int64_t start, Bytes count)
{
  std::string bytes;
  in.clear();
  in.seekg(start);
  unsigned char group[4];
  while (bytes.size() < count && in.read(reinterpret_cast<char*>(group), 4))
  {
    int d[4];
    for (int i = 0; i < 4; ++i)
    {
      d[i] = Base64Digit(group[i]);
    }
    if (d[0] < 0 || d[1] < 0 || d[2] < 0 || d[3] < 0)
    {
      break;
    }
    const char decoded[3] = { static_cast<char>((d[0] << 2) | (d[1] >> 4)),
      static_cast<char>(((d[1] & 0x0f) << 4) | (d[2] >> 2)),
      static_cast<char>(((d[2] & 0x03) << 6) | d[3]) };
    const int n = group[2] == '=' ? 1 : (group[3] == '=' ? 2 : 3);
    bytes.append(decoded, n);
    if (n < 3)
    {
      break;
    }
  }
  bytes.resize(std::min<Bytes>(bytes.size(), count));
  return bytes;
}

/// Up to `count` bytes at `start`.
std::string ReadRaw(std::istream& in, std::int64_t start, Bytes count)
{
  std::string bytes(static_cast<std::size_t>(count), '\0');
  in.clear();
  in.seekg(start);
  in.read(&bytes[0], static_cast<std::streamsize>(count));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return bytes;
}

/// Header word `index` of `size` bytes in `header`.
Bytes Word(const std::string& header, Bytes index, unsigned size, bool bigEndian)
{
  Bytes value = 0;
  for (unsigned b = 0; b < size; ++b)
  {
    const unsigned char byte = static_cast<unsigned char>(header[index * size + b]);
    value |= static_cast<Bytes>(byte) << (8 * (bigEndian ? size - 1 - b : b));
  }
  return value;
}

/// The binary data of an array: where it starts, how it is encoded, and how
/// many characters of the file it may take at most.
struct BinaryData
{
  std::istream* Stream;
  std::int64_t Start;
  bool Base64;
  Bytes Characters;

  /// The most bytes the characters from `offset` on decode to.
  Bytes BytesAfter(Bytes offset) const
  {
    const Bytes left = this->Characters > offset ? this->Characters - offset : 0;
    return this->Base64 ? left / 4 * 3 : left;
  }

  /// The first `count` bytes of the data (fewer at its end).
  std::string Read(Bytes count) const
  {
    return this->Base64 ? DecodeBase64(*this->Stream, this->Start, count)
                        : ReadRaw(*this->Stream, this->Start, count);
  }

  /// The characters the first `count` bytes take.
  Bytes CharactersOf(Bytes count) const { return this->Base64 ? Add(count, 2) / 3 * 4 : count; }
};

Capacity OfCompressed(const BinaryData& data, Bytes valueSize, const FileLayout& file)
{
  Capacity capacity;
  const unsigned word = file.HeaderWordSize;
  const std::string head = data.Read(3 * word);
  if (head.size() < 3 * word)
  {
    capacity.Problem = "its compression header is cut";
    return capacity;
  }
  const Bytes blocks = Word(head, 0, word, file.BigEndian);
  const Bytes blockSize = Word(head, 1, word, file.BigEndian);
  const Bytes lastBlockSize = Word(head, 2, word, file.BigEndian);
  const Bytes headerSize = Multiply(Add(blocks, 3), word);
  if (headerSize > data.BytesAfter(0))
  {
    const Bytes room = data.BytesAfter(0) / word;
    capacity.Problem = "its compression header announces " + std::to_string(blocks) +
      " blocks, but the file has room for the sizes of at most " +
      std::to_string(room > 3 ? room - 3 : 0);
    return capacity;
  }
  const std::string header = data.Read(headerSize);
  if (header.size() < headerSize)
  {
    capacity.Problem = "its compression header is cut";
    return capacity;
  }
  Bytes compressed = 0;
  for (Bytes b = 0; b < blocks; ++b)
  {
    compressed = Add(compressed, Word(header, 3 + b, word, file.BigEndian));
  }
  const Bytes stored = data.BytesAfter(data.CharactersOf(headerSize));
  if (compressed > stored)
  {
    capacity.Problem = "its compressed blocks announce " + std::to_string(compressed) +
      " bytes, but the file has at most " + std::to_string(stored) + " after its header";
    return capacity;
  }
  const Bytes total = blocks == 0
    ? 0
    : Add(Multiply(blocks - 1, blockSize), lastBlockSize ? lastBlockSize : blockSize);
  if (total > 0 && blockSize == 0)
  {
    capacity.Problem = "its compression header announces blocks of 0 bytes";
    return capacity;
  }
  // VTK finds a block by dividing by the block size: a longer last block
  // takes it past the table of blocks.
  if (lastBlockSize > blockSize && blocks > 0)
  {
    capacity.Problem = "its last block of " + std::to_string(lastBlockSize) +
      " bytes is longer than its blocks of " + std::to_string(blockSize);
    return capacity;
  }
  // VTK reads a last block of that size, which is not there.
  if (blocks == 0 && lastBlockSize > 0)
  {
    capacity.Problem = "its compression header announces no blocks, but a last block of " +
      std::to_string(lastBlockSize) + " bytes";
    return capacity;
  }
  if (total > Multiply(compressed, file.MaxExpansion))
  {
    capacity.Problem = "its blocks announce " + std::to_string(total) + " bytes, more than their " +
      std::to_string(compressed) + " compressed bytes can expand to";
    return capacity;
  }
  capacity.Values = total / valueSize;
  return capacity;
}
} // namespace

//------------------------------------------------------------------------------
Capacity Of(vtkXMLDataElement* array, std::uint64_t valueSize, const FileLayout& file)
{
  std::istream& in = *file.Stream;
  valueSize = std::max<Bytes>(valueSize, 1);
  const char* format = array->GetAttribute("format");
  const bool appended = format && std::strcmp(format, "appended") == 0;
  const bool binary = format && std::strcmp(format, "binary") == 0;
  Capacity capacity;
  if (!appended && !binary)
  {
    const std::int64_t start = InlineDataStart(in, array);
    capacity.Values = start < 0 ? 0 : ScanText(in, start).Words;
    return capacity;
  }

  BinaryData data{ &in, 0, true, 0 };
  if (appended)
  {
    vtkTypeInt64 offset = 0;
    if (!array->GetScalarAttribute("offset", offset))
    {
      capacity.Problem = "it has no offset into the appended data";
      return capacity;
    }
    data.Start = file.AppendedDataPosition + offset;
    data.Base64 = file.AppendedBase64;
    if (data.Start >= 0 && static_cast<Bytes>(data.Start) < file.FileSize)
    {
      data.Characters = file.FileSize - static_cast<Bytes>(data.Start);
    }
  }
  else
  {
    data.Start = InlineDataStart(in, array);
    data.Characters = data.Start < 0 ? 0 : ScanText(in, data.Start).Characters;
  }
  if (data.Characters == 0)
  {
    capacity.Problem = "it has no binary data";
    return capacity;
  }
  if (file.MaxExpansion > 0)
  {
    return OfCompressed(data, valueSize, file);
  }
  const unsigned word = file.HeaderWordSize;
  const std::string header = data.Read(word);
  if (header.size() < word)
  {
    capacity.Problem = "its binary data header is cut";
    return capacity;
  }
  const Bytes announced = Word(header, 0, word, file.BigEndian);
  const Bytes stored = data.BytesAfter(0) > word ? data.BytesAfter(0) - word : 0;
  capacity.Values = std::min(announced, stored) / valueSize;
  return capacity;
}

//------------------------------------------------------------------------------
std::uint64_t MaxExpansion(const std::string& compressorClass)
{
  // The limits of the formats: deflate's longest match of 258 bytes takes at
  // least 2 bits, LZ4's match length grows by 255 a byte; LZMA has no stated
  // limit, and its range coder spends about a quarter of a bit on its longest
  // match of 273 bytes, so its bound is twice that ratio.
  if (compressorClass == "vtkZLibDataCompressor")
  {
    return 1032;
  }
  if (compressorClass == "vtkLZ4DataCompressor")
  {
    return 256;
  }
  return 1 << 14;
}
}
