// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Curvature.h
 * @brief Per-vertex principal curvatures from a local quadric fit over the
 *        k-ring neighbourhood (default: two rings).
 *
 * Used by the segmentation of Jiao, Zhang, Wu 2015 ("Mesh segmentation guided
 * by points", section 5), which estimates curvature by fitting a quadric to
 * the two-ring neighbourhood of each vertex. The fit itself follows the usual
 * local height-function approach (e.g. Goldfeather & Interrante 2004;
 * Cazals & Pouget 2005 for the jet-fitting view):
 *
 *  1. Local frame (t1, t2, n) at vertex p: n = the area-weighted vertex normal
 *     of meshseg::TriMeshTopology (faces consistently oriented, outward on
 *     closed patches); t1, t2 = a deterministic orthonormal basis of the
 *     plane orthogonal to n.
 *  2. Least squares fit of the height function over the k-ring vertices q
 *     (local coordinates x = (q-p).t1, y = (q-p).t2, z = (q-p).n):
 *        z = a x^2 + b x y + c y^2 + d x + e y
 *     The surface is forced through p (no constant term). The linear terms
 *     d, e are included by default (CurvatureOptions::FitLinearTerms): they
 *     absorb the error of the vertex normal, i.e. the normal is implicitly
 *     re-estimated as the normal of the fitted surface at p, (-d, -e, 1)
 *     normalised.
 *  3. Shape operator of the fitted surface at p, with the first fundamental
 *     form correction: I = [[1+d^2, de], [de, 1+e^2]],
 *     II = [[2a, b], [b, 2c]] / sqrt(1 + d^2 + e^2), S = I^-1 II. Its
 *     eigenvalues are the principal curvatures and its eigenvectors, mapped
 *     to 3D as u (t1 + d n) + v (t2 + e n), the principal directions (unit,
 *     mutually orthogonal, tangent to the fitted surface).
 *
 * Sign convention: curvatures are positive where the surface bends away from
 * the outward normal, i.e. a convex bump has positive mean curvature and a
 * sphere of radius r has kmin = kmax = +1/r (with outward normals).
 *
 * Derived quantities: Mean = (kmin + kmax) / 2, Gauss = kmin kmax,
 * Absolute = |kmin| + |kmax|, ShapeIndex = (2/pi) atan((kmax+kmin)/(kmax-kmin))
 * in [-1, 1]: +1 convex cap, +0.5 convex cylinder ridge, 0 symmetric saddle,
 * -0.5 concave cylinder (valley), -1 concave cup. It is evaluated as
 * (2/pi) atan2(kmax + kmin, kmax - kmin), so umbilic points (kmin = kmax != 0)
 * get exactly +1 or -1 (the limit of the formula). Planar points, where both
 * |kmin| and |kmax| times the local neighbourhood size are below 1e-9, get
 * ShapeIndex 0 (the formula is undefined there).
 *
 * Special cases (never NaN or infinity in the output):
 *  - a vertex whose neighbourhood gives fewer than 5 usable points (or a
 *    rank-deficient 5-term fit: the normal equations' smallest pivot of a
 *    pivoted LDL^T under 1e-9 of the largest) is retried with one more ring (up to
 *    NumberOfRings + 1, e.g. three rings by default); if that still fails, a 3-term
 *    fit z = a x^2 + b x y + c y^2 (no linear terms) is tried (needs rank 3);
 *    if that fails too, or the vertex has no usable normal (isolated vertex,
 *    normals cancelling on a non-manifold fan), its curvatures are 0, its
 *    shape index 0 and its directions an arbitrary orthonormal tangent pair;
 *  - boundary vertices use their (one-sided) neighbourhood as is; the linear
 *    terms let the fitted tangent plane tilt, which matters most there since
 *    the area-weighted normal of a boundary vertex is one-sided too;
 *  - the fit is unweighted; its discretisation error is O(h^2) (h = edge
 *    length / radius of curvature): e.g. 0.6% on a 5120-face icosphere, 0.15%
 *    on a 20480-face one;
 *  - non-manifold neighbourhoods: the rings follow mesh edges whatever the
 *    number of faces per edge; points far "behind" the tangent plane are not
 *    rejected (the least squares fit averages them).
 */
#ifndef meshseg_Curvature_h
#define meshseg_Curvature_h

#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Options of ComputeCurvatures.
struct CurvatureOptions
{
  /// Neighbourhood size in edge rings (>= 1, <= 8). Default 2, as in Jiao et
  /// al. 2015. Vertices with too few neighbours are retried with NumberOfRings + 1.
  int NumberOfRings = 2;
  /// Include the linear terms d x + e y in the quadric (recommended; see the
  /// file documentation). When false, the vertex normal is taken as exact and
  /// only z = a x^2 + b x y + c y^2 is fitted.
  bool FitLinearTerms = true;
  /// Threads of the fits (ResolveThreadCount: 0 automatic, 1 none). The
  /// result does not depend on it.
  int NumberOfThreads = 0;
  /// Whether CurvatureResult::MinDirection and MaxDirection are filled;
  /// when false they are left empty (no later stage of the method reads
  /// them, and at millions of vertices they are large). Default true.
  bool ComputeDirections = true;
};

/// Per-vertex curvature quantities (all arrays have #V entries / rows).
struct CurvatureResult
{
  std::vector<double> MinCurvature; ///< kmin (kmin <= kmax), 1/length
  std::vector<double> MaxCurvature; ///< kmax, 1/length
  std::vector<double> Mean;         ///< (kmin + kmax) / 2
  std::vector<double> Gauss;        ///< kmin * kmax
  std::vector<double> Absolute;     ///< |kmin| + |kmax|
  std::vector<double> ShapeIndex;   ///< in [-1, 1], see the file documentation
  /// #V by 3 unit principal direction of kmin (0 rows unless
  /// CurvatureOptions::ComputeDirections).
  Points MinDirection;
  Points MaxDirection; ///< the same for kmax
  /// Number of vertices that needed NumberOfRings + 1 rings.
  Index NumWidened = 0;
  /// Number of vertices fitted without linear terms as a fallback.
  Index NumReducedFit = 0;
  /// Number of vertices where no fit was possible (curvatures set to 0).
  Index NumFailed = 0;
};

/**
 * Computes principal curvatures and derived quantities at every vertex.
 *
 * @param[in] topo      topology of the mesh built from (V, F); provides the
 *                      rings and the outward area-weighted vertex normals.
 * @param[in] V         #V by 3 vertex positions (the same as used for topo).
 * @param[in] options   see CurvatureOptions.
 * @param[in] progress  optional progress callback (fraction of vertices).
 * @return per-vertex curvatures, see CurvatureResult.
 * @throws meshseg::Error if V does not match topo or options are invalid;
 *         meshseg::Aborted if the progress callback asks to stop.
 *
 * Complexity: O(V * m) where m is the neighbourhood size (~19 points for two
 * rings on a regular mesh), shared out among the threads; no allocation per
 * vertex.
 */
CurvatureResult ComputeCurvatures(const TriMeshTopology& topo, const Points& V,
  const CurvatureOptions& options = {}, const ProgressCallback& progress = {});

} // namespace meshseg

#endif
