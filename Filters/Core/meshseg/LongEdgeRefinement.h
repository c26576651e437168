// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LongEdgeRefinement.h
 * @brief Extrinsic refinement of long edges before the heat method's
 *        intrinsic Delaunay triangulation (HeatGeodesicOptions::RefineLongEdges):
 *        flips keep the vertex set, so a region tiled by a few huge
 *        triangles gets vertices here.
 */
#ifndef meshseg_LongEdgeRefinement_h
#define meshseg_LongEdgeRefinement_h

#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/**
 * Splits the edges longer than `factor` times the median edge length of
 * (V, F) at their midpoints, in passes, until none is left or more than
 * `maxAdded` vertices would be added. In a pass every long edge gets one
 * midpoint (shared by all its faces, so the mesh stays conforming, also at
 * non-manifold edges); a face with k split edges becomes k + 1 triangles
 * (k = 2: the quadrilateral left over is cut along its shorter diagonal),
 * keeping the face's orientation. Input vertices keep their ids; the added
 * ones follow.
 * @param[out] P  the refined points, 3 per vertex (row-major).
 * @param[out] T  the refined triangles, 3 per face.
 * @return false (P, T untouched) when nothing was split.
 */
bool RefineLongEdges(const Points& V, const Triangles& F, double factor, Index maxAdded,
  std::vector<double>& P, std::vector<Index>& T);

} // namespace meshseg

#endif
