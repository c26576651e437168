// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Clean.h
 * @brief Input cleaning: merging duplicated points and removing degenerate
 * faces, with the maps back to the input's points and faces.
 *
 * Real meshes are dirty: STL-like triangle soups repeat every vertex once
 * per face, marching-cubes and decimation leave faces of zero area or faces
 * that use a vertex twice, and merged files repeat faces. The methods need a
 * mesh whose faces are real triangles and whose neighbouring faces share
 * vertices, so the filters clean their input first (on by default) and give
 * their results back in the input's own points and faces through the maps
 * made here.
 *
 * Cleaning never moves a point and never changes the order of what it
 * keeps: clean vertex i is the i-th input point that is not a duplicate of
 * an earlier one, and clean face j is the j-th input face that is kept. So a
 * mesh that needs no cleaning comes out unchanged, with identity maps
 * (CleanMeshResult::Changed() is false).
 */
#ifndef meshseg_Clean_h
#define meshseg_Clean_h

#include "meshseg/Types.h"

#include <string>
#include <vector>

namespace meshseg
{

/// What CleanMesh does. Defaults are those of the MeshSeg filters.
struct CleanOptions
{
  /**
   * Merge points with exactly the same coordinates (+0 and -0 are the same)
   * into the one of smallest id. Default true. Exact, not within a
   * tolerance: points a tolerance apart are distinct vertices of a valid
   * mesh, and no tolerance suits every scale.
   */
  bool MergeDuplicatePoints = true;
  /**
   * Remove degenerate faces (default true): faces that use a vertex twice
   * (after merging), faces of zero area (DegenerateAreaTolerance) and faces
   * that repeat the vertices of an earlier face (in any order). When false,
   * a face that uses a vertex twice is an error (no triangle can be made of
   * it); zero-area and repeated faces are kept.
   */
  bool RemoveDegenerateFaces = true;
  /**
   * A face is of zero area when |(b - a) x (c - a)| <= tolerance * l^2, l
   * being its longest edge, i.e. when its smallest angle is below about
   * `tolerance` radians (also when all three points coincide). Default
   * 1e-12: a triangle flatter than that has cotangents beyond 1e12 and no
   * usable normal. Needle triangles with a small angle of 1e-6 are kept.
   */
  double DegenerateAreaTolerance = 1e-12;
};

/// Why an input face is not in the clean mesh.
enum class FaceFate : unsigned char
{
  Kept = 0,
  RepeatedVertex, ///< uses a vertex twice (after merging)
  ZeroArea,       ///< three distinct vertices on a line (or nearly)
  Duplicate       ///< same vertices as an earlier kept face
};

/// The clean mesh and the maps between it and the input.
struct CleanMeshResult
{
  Points V;    ///< clean vertices (a subset of the input's, in input order)
  Triangles F; ///< clean faces (input faces kept, in input order, renumbered)
  /// #input points: the clean vertex each input point became.
  std::vector<Index> PointToClean;
  /// #clean vertices: the input point each clean vertex is (smallest id).
  std::vector<Index> CleanToPoint;
  /// #input faces: the clean face of each kept input face; for a removed
  /// face, a clean face to take its results from (the kept face it repeats,
  /// else the first clean face at one of its vertices, else the first face
  /// at the clean vertex nearest to its first point). -1 only when no face
  /// is left at all.
  std::vector<Index> FaceToClean;
  /// #clean faces: the input face each clean face is.
  std::vector<Index> CleanToFace;
  /// #input faces: what happened to each face.
  std::vector<FaceFate> Fates;

  Index MergedPoints = 0;        ///< input points merged into an earlier one
  Index RepeatedVertexFaces = 0; ///< faces removed for using a vertex twice
  Index ZeroAreaFaces = 0;       ///< faces removed for zero area
  Index DuplicateFaces = 0;      ///< faces removed as repeats

  /// Faces removed, for any reason.
  Index RemovedFaces() const { return RepeatedVertexFaces + ZeroAreaFaces + DuplicateFaces; }
  /// False when the clean mesh is the input itself (identity maps).
  bool Changed() const { return MergedPoints > 0 || RemovedFaces() > 0; }
  /// One line for the user, e.g. "merged 12 duplicated points, removed 3
  /// degenerate faces (2 using a vertex twice, 1 of zero area)"; empty when
  /// nothing changed.
  std::string Summary() const;
};

/**
 * Cleans (V, F). `progress`, optional, is called between the passes;
 * returning false throws meshseg::Aborted.
 * @throws meshseg::Error when a point has a NaN or infinite coordinate, a
 * face uses a vertex index outside [0, #V), or (RemoveDegenerateFaces off) a
 * face uses a vertex twice; the message names the first such point or face.
 * Complexity: O(#V + #F) expected (hashing).
 */
CleanMeshResult CleanMesh(const Points& V, const Triangles& F, const CleanOptions& options = {},
  const ProgressCallback& progress = {});

} // namespace meshseg

#endif
