// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ExactGeodesic.h
 * @brief Exact polyhedral geodesic distance by window propagation (improved
 *        Chen-Han algorithm).
 *
 * Algorithm: S.-Q. Xin and G.-J. Wang, "Improving Chen and Han's algorithm
 * on the discrete geodesic problem", ACM Trans. Graph. 28(4), 2009 ("ICH"),
 * which builds on J. Chen and Y. Han, "Shortest paths on a polyhedron",
 * SoCG 1990. The unfolding/window geometry is the one of Surazhsky, Surazhsky,
 * Kirsanov, Gortler and Hoppe, "Fast exact and approximate geodesics on
 * meshes", SIGGRAPH 2005.
 *
 * Why ICH rather than MMP: windows are never intersected or trimmed against
 * the windows already stored on an edge (the delicate part of MMP); they are
 * propagated and then forgotten, so memory is bounded by the live queue, and
 * pruning is done by two filters that are cheap and provably safe:
 *
 *  1. "One angle, one split" (Chen & Han; Xin & Wang section 4): for every
 *     (edge, face) pair the best distance d* to the opposite vertex C reached
 *     through that edge, from the same side, and the point x* where that
 *     path crosses the edge, are recorded. A later window w that also sees C
 *     but reaches it with a longer distance keeps only the child on the side
 *     of C where its own crossing point x_w lies relative to x*: if
 *     x_w < x*, every path of w into the edge C->b crosses the recorded path,
 *     so a swap of the two paths at the crossing shows w is not shortest there
 *     (the other case is symmetric). The rule is applied only when the
 *     distance is longer by more than a relative epsilon.
 *  2. Vertex filter (in the spirit of Surazhsky et al. section 3.3): a window
 *     [b0, b1] on edge (A, B) with distance function d_w is dropped when
 *     D(B) + |B b0| < d_w(b0) or D(A) + |A b1| < d_w(b1), D = current vertex
 *     distances (upper bounds of the true distances). By the triangle
 *     inequality this means every point of the window is reached faster
 *     through A (or B), so no shortest path uses the window.
 *
 * Windows are processed in increasing order of their minimum distance (a
 * binary heap), the "Dijkstra-like" order of ICH, which also makes a
 * maximum-distance cut-off exact: propagation stops once the smallest key
 * exceeds maxDistance.
 *
 * Pseudo-sources: every vertex through which a geodesic may pass and then
 * leave in a new direction emits windows (on the edges opposite to it in all
 * its faces) once its distance is final: saddle vertices (total angle >=
 * 2 pi - Options::flatAngleTolerance, so flat vertices are included),
 * boundary vertices, vertices on non-manifold edges or with several face
 * fans, and vertices of degenerate faces. Convex interior vertices never do
 * (no shortest path passes through them).
 *
 * Non-manifold edges: a window on an edge propagates into every incident
 * face except the one it came from. Boundary edges stop windows.
 *
 * Robustness (all tolerances relative to the local edge length):
 *  - faces whose height over an edge is below Options::degenerateTolerance
 *    times the edge length are not entered by windows (their vertices are
 *    pseudo-sources instead, so distances still propagate through them,
 *    along edges); zero-length edges are skipped likewise;
 *  - windows narrower than Options::minWindowWidth times the edge length are
 *    dropped after updating the vertex they touch;
 *  - intersection parameters are clamped to the edges, source images are
 *    clamped to the correct side of each edge;
 *  - as a last resort, a query that creates more than
 *    Options::windowBudgetPerFace * #F + 10^5 windows stops with
 *    meshseg::Error rather than run away (never observed on valid meshes:
 *    on the 38 benchmark meshes, three sources each, a query creates at most
 *    90 windows per face, 110 times less than the default budget).
 *
 * Nearest source: every window carries the index of the source it comes from;
 * ties in vertex distance (exactly equal values) go to the smaller index.
 */
#ifndef meshseg_ExactGeodesic_h
#define meshseg_ExactGeodesic_h

#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace meshseg
{

/// Options of ExactGeodesicSolver (defaults documented per field).
struct ExactGeodesicOptions
{
  /// A vertex whose total angle is >= 2 pi - this value is treated as a
  /// saddle (pseudo-source). Default 1e-9 rad: flat vertices are included, so
  /// planar meshes are exact even with rounding in the angle sums.
  double flatAngleTolerance = 1e-9;
  /// Relative tolerance of the two filters (a window is dropped only when it
  /// is worse by more than this fraction of the distances involved). Default
  /// 1e-10. Smaller keeps fewer ties, larger keeps more windows.
  double filterTolerance = 1e-10;
  /// Faces with height < this * edge length are not crossed. Default 1e-12.
  double degenerateTolerance = 1e-12;
  /// Windows narrower than this * edge length are dropped. Default 1e-12.
  double minWindowWidth = 1e-12;
  /// Safety budget of windows per face and query (see file doc). Default
  /// 1e4. (It was 1e5: a fuzzed 12-vertex spike then kept the solver busy
  /// for 2 s before the error.)
  double windowBudgetPerFace = 1e4;
};

/**
 * Exact geodesic distance solver (improved Chen-Han, see file doc).
 *
 * Construction precomputes connectivity, edge lengths and pseudo-source flags
 * (O(F)). Compute reuses internal buffers between calls, so it is not const:
 * use one solver per thread.
 */
class ExactGeodesicSolver
{
public:
  using Options = ExactGeodesicOptions;

  /**
   * @param[in] topology mesh connectivity (not referenced after construction).
   * @param[in] V        #V by 3 vertex positions (the ones topology was built from).
   * @param[in] options  tolerances (see ExactGeodesicOptions).
   */
  ExactGeodesicSolver(const TriMeshTopology& topology, const Points& V, const Options& options = {});

  /**
   * Exact geodesic distance to the nearest source.
   * @param[in]  sources        vertex ids in [0, #V), at least one; duplicates
   *                            allowed (the first occurrence gives the label).
   * @param[in]  maxDistance    stop propagating beyond this distance (>= 0);
   *                            vertices farther away get +infinity.
   * @param[out] distance       #V distances (+infinity beyond maxDistance or
   *                            in components without a source).
   * @param[out] nearestSource  optional: #V indices into `sources`, -1 where
   *                            the distance is infinite.
   * @param[in]  progress       optional callback (fraction of the vertices
   *                            reached); returning false throws Aborted.
   * @throws meshseg::Error for invalid sources / maxDistance, or if the
   *         window budget is exceeded.
   */
  void Compute(const std::vector<Index>& sources, double maxDistance, std::vector<double>& distance,
    std::vector<Index>* nearestSource = nullptr, const ProgressCallback& progress = {});

  /// Number of windows created by the last Compute (for statistics).
  std::int64_t LastWindowCount() const { return WindowsCreated; }
  /// Largest number of windows alive at once in the last Compute.
  std::int64_t LastPeakWindows() const { return PeakWindows; }
  Index NumVertices() const { return NV; }

private:
  struct Window
  {
    double b0, b1;  // interval on the edge, measured from its first vertex
    double sx, sy;  // unfolded source image in the edge frame (sy <= 0)
    double sigma;   // distance at the (pseudo-)source
    Index edge;     // edge id
    Index fromFace; // face on the source side (sy < 0 side)
    Index label;    // index of the source in the query list
  };
  struct HeapItem
  {
    double key;
    std::uint32_t id;  // window id or vertex id
    std::uint32_t kind; // 0 = vertex event, 1 = window
  };
  struct SplitRecord
  {
    double d; // best distance to the opposite vertex through this side
    double x; // where that path crosses the edge (edge frame)
    Index fromFace;
  };

  void UpdateVertex(Index v, double d, Index label);
  void EmitFromVertex(Index v);
  void CreateWindow(Index edge, Index fromFace, double t0, double t1, double sx, double sy, double sigma,
    Index label);
  bool Trim(Window& w) const;
  void Propagate(const Window& w, Index face);
  void Push(double key, std::uint32_t id, std::uint32_t kind);

  Options Opts;
  Index NV = 0;
  Index NF = 0;
  Points P;                                  // positions
  std::vector<Index> FaceVerts;              // 3 per face
  std::vector<Index> FaceEdgeIds;            // 3 per face: side k joins corners k, k+1
  std::vector<std::array<Index, 2>> EdgeV;   // endpoints a < b
  std::vector<double> EdgeLen;
  std::vector<Index> EFOffsets, EFFaces;     // edge -> faces
  std::vector<Index> VFOffsets, VFFaces;     // vertex -> faces
  std::vector<char> Emitter;                 // pseudo-source flag per vertex
  std::vector<char> DegenerateFace;
  std::vector<Index> CanonicalFace;          // first face with the same corners

  // Per-query state (reused).
  double MaxDist = 0.0;
  double Tol = 1e-10;
  std::vector<double> D;
  std::vector<Index> Label;
  std::vector<double> Emitted; // distance at which a vertex last emitted
  std::vector<SplitRecord> Splits; // 3 per face
  std::vector<Window> Pool;
  std::vector<std::uint32_t> FreeList;
  std::vector<HeapItem> Heap;
  Index Reached = 0;
  std::int64_t WindowsCreated = 0;
  std::int64_t PeakWindows = 0;
  std::int64_t LiveWindows = 0;
  std::int64_t Budget = 0;
};

} // namespace meshseg

#endif
