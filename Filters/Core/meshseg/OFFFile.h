// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OFFFile.h
 * @brief The ASCII Object File Format (OFF) of the Princeton Segmentation
 *        Benchmark and Geomview, parsed strictly: the one OFF parser of
 *        MeshSeg, under vtkMeshSegOFFReader (whose class documentation lists
 *        what is accepted and what is refused) and the tests.
 *
 * Face i of the file is polygon i of the result, in the file's order, so
 * that per-face label files line up with it. Polygons are kept as they are
 * (no triangulation).
 */
#ifndef meshseg_OFFFile_h
#define meshseg_OFFFile_h

#include "meshseg/Types.h"

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace meshseg
{

/// What ParseOFF read, or why it could not.
struct OFFMesh
{
  /// x, y, z of each vertex in turn.
  std::vector<double> Points;
  /// Polygon i uses Connectivity[Offsets[i]] to Connectivity[Offsets[i + 1]].
  std::vector<std::int64_t> Offsets{ 0 };
  std::vector<std::int64_t> Connectivity;
  /// Empty on success; "aborted" when the progress callback stopped the
  /// parse; else the first problem, naming its line ("line 12: ...").
  std::string Error;
  /// Set when data follows the last announced face (it is ignored).
  std::string Warning;
};

/**
 * Parses a whole OFF stream into `mesh`. On failure mesh.Error is set and
 * the rest of `mesh` is undefined. `progress` (optional) is called now and
 * then with the fraction read; returning false stops the parse.
 */
void ParseOFF(std::istream& in, OFFMesh& mesh, const ProgressCallback& progress = {});

/// Whether the first non-comment line of `in` is an OFF header keyword
/// ([ST][C][N][4][n]OFF).
bool IsOFFHeader(std::istream& in);

} // namespace meshseg

#endif
