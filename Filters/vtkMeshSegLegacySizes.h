// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegLegacySizes.h
 * @brief Private to vtkMeshSegMeshReader (not wrapped): whether a legacy VTK
 * polydata file holds what its sections announce, checked before VTK 9.2's
 * vtkPolyDataReader reads it.
 *
 * vtkPolyDataReader allocates for every size a section announces before it
 * reads the section: the points, the cells, each point and cell attribute
 * and field array (and a field's array count), a lookup table, an
 * information key's vector. It also loops forever on a run of blanks after
 * an array, deletes a dataset field it failed to read (SIGSEGV), leaks a
 * lookup table whose values fail to read, and, for cells in the layout of
 * file versions before 5, finds each cell by the point count of the one
 * before, reading past the values for a count too large.
 *
 * The file is walked as vtkPolyDataReader reads it (ascii or binary, cells
 * in the layout of the file's version), every section's data passed over by
 * vtkMeshSegLegacyInput, which refuses one the rest of the file cannot hold
 * and those other cases. Where the walk meets what vtkPolyDataReader would
 * not read either (an unknown keyword or type, a missing number), it stops,
 * and the reader reports the file itself.
 */
#ifndef vtkMeshSegLegacySizes_h
#define vtkMeshSegLegacySizes_h

#include <string>

namespace vtkMeshSegLegacySizes
{
struct Walk
{
  /// Why the file cannot be read safely (the section and its size), or empty.
  std::string Problem;
  /// Whether the walk reached the end of the file (it knew every section).
  bool Complete = false;
};

/// Walks the legacy polydata file `path`.
Walk Check(const std::string& path);

/// Check(path).Problem.
std::string Problem(const std::string& path);
}

#endif
