// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegXMLArrayData.h
 * @brief Private to vtkMeshSegXMLPolyDataReader (not wrapped): how many values
 * the data of one DataArray element of a VTK XML file can hold, found from the
 * bytes the file has for it and read the way VTK 9.2 reads them, without
 * allocating for any size the file announces.
 *
 * Inline ascii data (any format but "binary" and "appended") holds at most as
 * many values as it has words before the next '<'. Binary data, inline base64
 * or appended (raw or base64), starts with a header: the byte count of the
 * data, or, compressed, the block count, the block size, the size of a partial
 * last block and the compressed size of each block. It holds at most what the
 * header announces and at most what the file's bytes after the header hold;
 * compressed bytes, at most what they can expand to. A header that the file
 * cannot hold, blocks of no bytes (VTK divides by the block size), a partial
 * last block longer than the others (VTK then reads past its table of
 * blocks) or without blocks (VTK reads it), or blocks announcing more than
 * their compressed bytes can expand to (VTK allocates a block before it
 * decompresses it) are problems of their own.
 */
#ifndef vtkMeshSegXMLArrayData_h
#define vtkMeshSegXMLArrayData_h

#include <cstdint>
#include <iosfwd>
#include <string>

class vtkXMLDataElement;

namespace vtkMeshSegXMLArrayData
{
/// How a file stores its binary data: from its VTKFile element and parser.
struct FileLayout
{
  std::istream* Stream = nullptr;
  std::uint64_t FileSize = 0;
  unsigned HeaderWordSize = 4; ///< header_type UInt32 (4) or UInt64 (8)
  bool BigEndian = false;      ///< byte_order
  std::int64_t AppendedDataPosition = 0;
  bool AppendedBase64 = true; ///< false for AppendedData encoding="raw"
  /// Zero for uncompressed data, else the most bytes one compressed byte
  /// can expand to with the file's compressor.
  std::uint64_t MaxExpansion = 0;
};

/// The most values the data of an array holds, or why its data is broken.
struct Capacity
{
  std::uint64_t Values = 0;
  std::string Problem; ///< empty when the data's header is sound
};

/// The capacity of DataArray element `array` in values of `valueSize` bytes.
/// Reads the array's header and scans inline text; the stream's state and
/// position are left cleared and unspecified.
Capacity Of(vtkXMLDataElement* array, std::uint64_t valueSize, const FileLayout& file);

/// The most bytes one compressed byte expands to with the compressor of
/// VTK class `compressorClass` (the largest of them for one not known here).
std::uint64_t MaxExpansion(const std::string& compressorClass);
}

#endif
