// SPDX-License-Identifier: BSD-3-Clause
// PLY files whose faces are triangle strips (a `tristrips` element, as in
// many scanned data sets), which VTK's PLY reader does not read, and the
// header check that tells what a PLY file without faces holds instead.
#ifndef meshseg_apps_PLYStrips_h
#define meshseg_apps_PLYStrips_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace meshsegapp
{
/// The value types of PLY (both spellings: char or int8, ..., double or float64).
enum class PLYType : unsigned char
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

/// One property of a PLY element: a scalar, or a list of values preceded by
/// their count.
struct PLYProperty
{
  std::string Name;
  PLYType Type = PLYType::Float32; ///< the value type
  bool List = false;
  PLYType CountType = PLYType::UInt8; ///< a list's count type
};

/// One element of a PLY header (`element NAME COUNT` and its properties).
struct PLYElement
{
  std::string Name;
  long long Count = 0;
  std::vector<PLYProperty> Properties;
};

/// What the header of a PLY file says.
struct PLYHeader
{
  std::string Format; ///< ascii, binary_little_endian or binary_big_endian
  std::vector<PLYElement> Elements;
  std::size_t DataOffset = 0; ///< bytes from the start of the file to the data

  /// The element named `name`, or nullptr.
  const PLYElement* Find(const std::string& name) const;
  /// "vertex (35947), tristrips (1)": the elements and their counts.
  std::string Describe() const;
};

/// Reads the header of the PLY file `path`. False and `error` when it is not one.
bool ReadPLYHeader(const std::string& path, PLYHeader& header, std::string& error);

/**
 * Reads the vertices (x, y, z of element `vertex`) and the triangle strips
 * (list `vertex_indices` of element `tristrips`, -1 ending a strip) of a PLY
 * file, ascii or binary. Each strip (v0, v1, v2, v3, ...) becomes the
 * triangles (v0, v1, v2), (v2, v1, v3), (v2, v3, v4), ... (every other one
 * turned, so that all keep the strip's orientation), in the order of the
 * strips; triangles that use a vertex twice (the joins between strips) are
 * left out. Face i of the result, and of the labels written for it, is the
 * i-th triangle so made. Returns nullptr and sets `error` on a malformed
 * file.
 */
vtkSmartPointer<vtkPolyData> ReadPLYTriangleStrips(const std::string& path, const PLYHeader& header, std::string& error);
}

#endif
