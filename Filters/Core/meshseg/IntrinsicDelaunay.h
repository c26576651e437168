// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IntrinsicDelaunay.h
 * @brief Intrinsic triangulation of a triangle mesh and its intrinsic
 *        Delaunay triangulation (iDT) by edge flips.
 *
 * An intrinsic triangulation keeps the vertices of the input mesh but may
 * connect them by edges that are geodesic segments on the surface rather than
 * straight segments in space. It is described by its connectivity and one
 * length per edge only. Flipping an edge of a pair of triangles lays the two
 * triangles out in the plane and replaces the edge by the other diagonal of
 * the quadrilateral; the surface (its metric) is unchanged, only the
 * triangulation of it changes. Flipping every non-Delaunay edge until none
 * is left yields the intrinsic Delaunay triangulation, on which the cotangent
 * Laplacian has non-negative edge weights (it is then an M-matrix) whatever
 * the quality of the input triangles.
 *
 * References:
 *  - A. I. Bobenko, B. A. Springborn, "A discrete Laplace-Beltrami operator
 *    for simplicial surfaces", Discrete Comput. Geom. 38 (2007).
 *  - M. Fisher, B. Springborn, P. Schroeder, A. I. Bobenko, "An algorithm for
 *    the construction of intrinsic Delaunay triangulations with applications
 *    to digital geometry processing", Computing 81 (2007).
 *  - N. Sharp, Y. Soliman, K. Crane, "Navigating intrinsic triangulations",
 *    ACM Trans. Graph. 38(4) (2019): edge-flip data structure on halfedges
 *    (the signposts used there for tracing are not needed here, because all
 *    quantities computed on the intrinsic mesh live on the vertices).
 *
 * Data structure. Face f owns the three halfedges 3f, 3f+1, 3f+2; halfedge
 * 3f+c starts at corner c of face f and ends at corner (c+1)%3. Each halfedge
 * stores its start vertex, the length of its edge, its twin (the halfedge of
 * the other face on the same edge, or -1) and the id of its edge. A flip
 * rewrites the two faces in place, so face and edge ids are stable and the
 * numbers of faces, edges and vertices never change.
 *
 * Which edges can flip:
 *  - boundary edges (one face) never flip;
 *  - non-manifold edges (three or more faces) are kept fixed: an intrinsic
 *    flip needs exactly two triangles to unfold;
 *  - faces are re-oriented consistently per connected component (breadth
 *    first over manifold edges, lowest face id first; the caller's face list
 *    is not modified, only this object's copy). An edge whose two faces
 *    cannot be oriented consistently (non-orientable surface, e.g. a Moebius
 *    strip) is kept fixed as well.
 * Fixed edges still carry their two or more faces; the cotangent formulas
 * are evaluated per face, so every quantity stays well defined.
 *
 * An intrinsic triangulation may contain self-edges (both ends at the same
 * vertex) and multiple edges between two vertices; everything here is
 * written per corner / per halfedge and never looks edges up by their pair of
 * vertices, so these cases are handled.
 */
#ifndef meshseg_IntrinsicDelaunay_h
#define meshseg_IntrinsicDelaunay_h

#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Options of IntrinsicTriangulation::FlipToDelaunay (defaults documented per field).
struct IntrinsicDelaunayOptions
{
  /// An edge is flipped when cot(alpha) + cot(beta) < -tolerance * scale,
  /// i.e. when the angles opposite to it sum to more than pi (up to a
  /// relative tolerance; see IsDelaunay). The tolerance avoids endless flips
  /// of (numerically) cocircular configurations. Default 1e-12.
  double DelaunayTolerance = 1e-12;

  /// Safety limit on the number of flips, as a multiple of the number of
  /// edges. The flip algorithm terminates in theory (Bobenko & Springborn
  /// 2007); this only guarantees termination against round-off. When the
  /// limit is hit, FlipToDelaunay stops and HitFlipLimit() returns true.
  /// Default 100.
  double MaximumFlipsPerEdge = 100.0;
};

/**
 * Intrinsic triangulation (connectivity + edge lengths) of a triangle mesh,
 * with edge flips and the flip algorithm to the intrinsic Delaunay
 * triangulation (Fisher et al. 2007; data structure after Sharp et al. 2019).
 */
class IntrinsicTriangulation
{
public:
  using Options = IntrinsicDelaunayOptions;

  /**
   * Builds the intrinsic triangulation equal to the input mesh (edge lengths
   * are the Euclidean lengths of the input edges).
   * @param[in] V  #V by 3 vertex positions (finite).
   * @param[in] F  #F by 3 vertex indices in [0, #V), three distinct per face.
   * @throws meshseg::Error on invalid input.
   */
  IntrinsicTriangulation(const Points& V, const Triangles& F);

  /// Checks the input as the constructor does (finite coordinates, indices
  /// in range, three distinct vertices per face).
  /// @throws meshseg::Error naming the first offending vertex or face.
  static void Validate(const Points& V, const Triangles& F);

  /**
   * Flips non-Delaunay edges until every flippable edge is Delaunay.
   * Starts with all edges in a queue (lowest edge id first) and re-queues
   * the four outer edges of every flipped quadrilateral.
   * @param[in] opts      tolerances (see Options).
   * @param[in] progress  optional progress callback (may throw Aborted).
   * @return the number of flips performed by this call.
   */
  Index FlipToDelaunay(const Options& opts = Options(), const ProgressCallback& progress = {});

  /// Flips edge e if it is flippable (interior, manifold, consistently
  /// oriented, non-degenerate quadrilateral). Returns false otherwise.
  /// The surface is unchanged; the new edge length is computed by laying
  /// the two triangles out in the plane.
  bool FlipEdge(Index e);

  /// True if edge e has two consistently oriented faces and may be flipped.
  bool IsFlippable(Index e) const;

  /// True if edge e is on the boundary (exactly one face).
  bool IsBoundaryEdge(Index e) const { return this->EdgeType[e] == Boundary; }

  /// True if edge e is a non-manifold edge (three or more faces) or one whose
  /// two faces cannot be oriented consistently; such edges are never flipped.
  bool IsFixedEdge(Index e) const { return this->EdgeType[e] == Fixed; }

  /// Sum of the two angles opposite to a flippable edge (radians);
  /// the edge is Delaunay iff this is <= pi. Returns NaN for other edges.
  double OppositeAngleSum(Index e) const;

  /// Delaunay test of a flippable edge with the relative tolerance of
  /// Options::DelaunayTolerance. Non-flippable edges count as Delaunay.
  bool IsDelaunay(Index e, double tolerance = 1e-12) const;

  Index NumberOfVertices() const { return this->NV; }
  Index NumberOfFaces() const { return static_cast<Index>(this->HeVertex.size() / 3); }
  Index NumberOfEdges() const { return static_cast<Index>(this->EdgeHe.size()); }
  Index NumberOfBoundaryEdges() const { return this->NBoundary; }
  Index NumberOfFixedEdges() const { return this->NFixed; }

  /// Total number of flips performed so far.
  Index NumberOfFlips() const { return this->NFlips; }
  /// True if the last FlipToDelaunay stopped at Options::MaximumFlipsPerEdge.
  bool HitFlipLimit() const { return this->FlipLimitHit; }

  /// Vertex at corner c (0..2) of face f. Faces may be re-oriented with
  /// respect to the input (see file comment), never otherwise permuted.
  Index FaceVertex(Index f, int c) const { return this->HeVertex[3 * f + c]; }
  /// Length of the edge of face f from corner c to corner (c+1)%3.
  double FaceEdgeLength(Index f, int c) const { return this->HeLength[3 * f + c]; }
  /// Edge id of the edge of face f from corner c to corner (c+1)%3.
  Index FaceEdge(Index f, int c) const { return this->HeEdge[3 * f + c]; }
  /// Interior angle of face f at corner c (radians).
  double CornerAngle(Index f, int c) const;
  /// Area of face f (Heron's formula in its numerically stable form).
  double FaceArea(Index f) const;
  /// Sum of the face areas.
  double TotalArea() const;

  /// The two end vertices of edge e.
  void EdgeVertices(Index e, Index& a, Index& b) const;
  /// Length of edge e.
  double EdgeLength(Index e) const { return this->HeLength[this->EdgeHe[e]]; }

  /// Area of a triangle with side lengths a, b, c (0 when the triangle
  /// inequality fails because of round-off). Stable form of Heron's formula
  /// (W. Kahan, "Miscalculating area and angles of a needle-like triangle").
  static double TriangleArea(double a, double b, double c);

private:
  enum Type : unsigned char
  {
    Interior = 0,
    Boundary = 1,
    Fixed = 2
  };

  Index NV = 0;
  std::vector<Index> HeVertex;  // start vertex per halfedge (3 per face)
  std::vector<double> HeLength; // edge length per halfedge
  std::vector<Index> HeTwin;    // twin halfedge or -1
  std::vector<Index> HeEdge;    // edge id per halfedge
  std::vector<Index> EdgeHe;    // one halfedge per edge
  std::vector<Type> EdgeType;
  Index NBoundary = 0;
  Index NFixed = 0;
  Index NFlips = 0;
  bool FlipLimitHit = false;

  // Signed Delaunay indicator of an interior edge: its sign is that of
  // cot(alpha) + cot(beta); also returns a scale for the relative tolerance.
  double DelaunayIndicator(Index h, double& scale) const;
};

} // namespace meshseg

#endif
