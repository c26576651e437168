// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkMeshSegPLYMesh.h
 * @brief Private to vtkMeshSegPLYReader (not wrapped): the data part of a PLY
 * file, whose header is parsed and whose counts fit the file, into a
 * vtkPolyData, checking every value as it is decoded.
 *
 * What becomes what:
 * - element `vertex`: x, y, z are the points (float when all three are
 *   float, else double), and must be finite; nx, ny, nz the point normals
 *   ("Normals", float); red, green, blue (and alpha) an unsigned char array
 *   "RGB" ("RGBA"), the active scalars (float colours are scaled from 0..1);
 *   u, v (or s, t, or texture_u, texture_v) "TCoords"; any other scalar an
 *   array of its own name and type;
 * - element `face`: the list vertex_indices (or vertex_index) gives polygons
 *   of at least 3 vertices, in file order; colours and other scalars become
 *   cell arrays as above;
 * - element `tristrips`: each list vertex_indices (or vertex_index) is one or
 *   more strips separated by -1; the strip (v0, v1, v2, v3, ...) becomes the
 *   triangles (v0, v1, v2), (v2, v1, v3), (v2, v3, v4), ... (every other one
 *   turned, so that all keep the strip's orientation), appended after the
 *   faces in the order of the strips; triangles that use a vertex twice (the
 *   joins between strips) are left out;
 * - other elements, and lists other than the indices, are read past.
 *
 * Every index must lie in 0..(vertex count - 1); a record that the data ends
 * in, a token that is not a number (ascii), or a list count that is not one
 * is an error naming the element and the record ("face 17: vertex index 40012
 * is outside 0..35946").
 */
#ifndef vtkMeshSegPLYMesh_h
#define vtkMeshSegPLYMesh_h

#include "vtkMeshSegPLYHeader.h"

#include <cstddef>
#include <functional>
#include <string>

class vtkPolyData;

namespace vtkMeshSegPLY
{
/**
 * Reads the data of `header` from `data` (`size` bytes) into `mesh`.
 * `progress` gets a fraction now and then and returns false to stop (then
 * `aborted` is true). Returns false and sets `error` on a bad record; a
 * remark for the user (data that was left out) goes to `warning`.
 */
bool ReadData(const char* data, std::size_t size, const Header& header, vtkPolyData* mesh,
  const std::function<bool(double)>& progress, bool& aborted, std::string& error,
  std::string& warning);
}

#endif
