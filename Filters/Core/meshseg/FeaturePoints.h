// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeaturePoints.h
 * @brief Average geodesic distance and candidate feature points (Jiao, Zhang,
 *        Wu 2015, "Mesh segmentation guided by points", section 3.1).
 *
 * The paper defines, for a vertex p of the surface M,
 *     A(p) = integral over q in M of geod(p, q) dq                 (eq. 1)
 * and calls v a feature point when A(v) > A(v_i) for every one-ring
 * neighbour v_i (eq. 2). The candidate set T is the set of feature points; the
 * vertex of minimum A is the centre of the model (eq. 3, see Seeds.h).
 *
 * Discretisation (choices left open by the paper, made explicit here):
 *  - The integral is an area-weighted sum over vertices, with the barycentric
 *    vertex areas a_q of meshseg::TriMeshTopology (one third of the incident
 *    face areas), divided by the area of the connected component of p:
 *        A(p) = sum_q a_q geod(p, q) / sum_q a_q      (q in the component).
 *    A is therefore the *average* geodesic distance (a length), not the raw
 *    integral: the division does not change the local maxima or the minimum
 *    within a component, but makes A comparable between components and
 *    independent of the mesh area (A scales linearly with the mesh).
 *  - Each connected component is handled on its own (geodesic distances are
 *    infinite between components). An isolated vertex (in no face) gets
 *    A = 0 and is never a candidate. A component whose vertex areas are all
 *    zero (only degenerate faces) uses uniform weights instead.
 *  - Candidates use the strict inequality of eq. (2): a vertex is a candidate
 *    when its A is larger than the A of every one-ring neighbour. Exact ties
 *    are handled by plateaus: an edge-connected set of vertices with exactly
 *    equal A, all of whose other neighbours have a smaller A, is one maximum
 *    and yields one candidate, its smallest vertex id. Such ties are not only
 *    symmetric configurations: meshers (marching cubes on a grid point that
 *    lies on the surface) leave vertices 1e-9 apart, whose A is then equal to
 *    the last bit; read strictly, the tips of a dumbbell built that way had
 *    no candidate at all. Which vertex of a plateau is taken depends on the
 *    numbering, but the plateau's vertices coincide in practice.
 *
 * Modes (AverageGeodesicMode):
 *  - All: every vertex p is a source; A(p) is the area-weighted mean of the
 *    distance field of p, exactly as in eq. (1). #V solves: O(#V^2) or worse,
 *    meant for small meshes and for measuring the Sampled mode.
 *  - Sampled (default): k = NumberOfSamples sources per component chosen by
 *    farthest-point sampling; each sample s is weighted by the area w_s of
 *    its geodesic Voronoi cell (the sum of the areas of the vertices whose
 *    nearest sample it is, by the solver's distances; ties go to the earlier
 *    sample), and by symmetry of the geodesic distance, geod(p, s) = geod(s, p),
 *        A(p) ~= sum_s w_s geod(s, p) / sum_s w_s.
 *    This is a quadrature of eq. (1) with the samples as nodes: k solves.
 *    The sampling itself uses edge-graph (Dijkstra) distances, updated
 *    incrementally (about #V log k relaxations for all k samples): the
 *    samples are only quadrature nodes, so their exact positions matter
 *    little, and knowing them all in advance lets the solver compute the k
 *    fields together (Heat: in blocks sharing each pass over the Cholesky
 *    factors, ~4x cheaper per field at 200k faces than one at a time; the
 *    sampling with the solver's own distances needed one solve per sample,
 *    in sequence); the segmentation measured alike either way
 *    (Documentation/PaperMapping.md).
 *    Start of the sampling (numbering independent): the vertex nearest (in
 *    Euclidean distance, ties by id) to the area-weighted centroid of the
 *    component; the first sample is the vertex farthest from it (ties by
 *    id), so the sampling starts at an extremity. Each further sample is the
 *    vertex farthest from all samples so far (ties by smallest id); sampling
 *    of a component stops early when every vertex is at distance 0 of a
 *    sample.
 *    The k distance fields are kept (as float, 4 k #V bytes) to apply the
 *    final Voronoi weights; above 256 MiB they are recomputed instead
 *    (2k solves).
 *  - Several components are processed in lock step: one solver call has one
 *    source in each component that still needs one (distances do not cross
 *    components), so the number of solver calls does not grow with the number
 *    of components.
 *
 * Defaults (measured on the 38 PSB meshes, see Benchmarks/MeasureSeeds.cxx):
 * NumberOfSamples and Method below; the measurements are summarised at the
 * fields.
 */
#ifndef meshseg_FeaturePoints_h
#define meshseg_FeaturePoints_h

#include "meshseg/Geodesic.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// How A(p) of eq. (1) is evaluated (see FeaturePoints.h).
enum class AverageGeodesicMode
{
  All,    ///< every vertex is a source (faithful, #V solves)
  Sampled ///< farthest-point samples with Voronoi-area weights (k solves)
};

/// Options of ComputeFeaturePoints (defaults documented per field).
struct FeaturePointOptions
{
  /// Evaluation of A. Default Sampled.
  AverageGeodesicMode Mode = AverageGeodesicMode::Sampled;
  /// Number of farthest-point samples per component in Sampled mode, >= 1
  /// (clamped to the number of vertices of the component). Default 64, where
  /// the correlation of A with Mode All saturates (the measurements are in
  /// Documentation/PaperMapping.md).
  int NumberOfSamples = 64;
  /// Geodesic method for the distance fields. Default Heat: after one
  /// factorisation a heat solve is far cheaper than an exact one, and A
  /// from either correlates closely (Documentation/PaperMapping.md).
  /// Ignored by the overload that takes a prebuilt GeodesicSolver (the
  /// solver's method is used).
  GeodesicMethod Method = GeodesicMethod::Heat;
  /// Threads of the geodesic solver built by ComputeFeaturePoints(V, F, ...)
  /// (see GeodesicSolver): 0 = automatic, 1 = none. The result does not
  /// depend on it. Ignored by the overload with a prebuilt solver.
  int NumberOfThreads = 0;
  /// Beyond the paper, for large meshes (CoarseProxy.h): a mesh of more than
  /// twice ProxyFaces faces has A computed on a coarse proxy of about
  /// ProxyFaces faces, each of its vertices standing for a mesh vertex, then
  /// carried back to every vertex; the candidates are the proxy's local
  /// maxima (eq. 2 on the proxy), at the mesh vertices they stand for. (Below
  /// twice, a proxy would save little: the benchmark's meshes, at most 56k
  /// faces, are always computed at full resolution.) 0: always at full
  /// resolution. Default 50000 (measured on finer copies of the benchmark
  /// models: Documentation/Filters.md, "Large meshes"). Ignored by the
  /// overload with a prebuilt solver.
  Index ProxyFaces = 50000;
};

/// Output of ComputeFeaturePoints (all per-vertex arrays have #V entries).
struct FeaturePointResult
{
  /// A(p) of eq. (1): area-weighted average geodesic distance from p to its
  /// component (a length; 0 for isolated vertices).
  std::vector<double> AverageGeodesicDistance;
  /// (A - min) / (max - min) per component, in [0, 1] (0 where max == min and
  /// for isolated vertices).
  std::vector<double> NormalizedAverageGeodesicDistance;
  /// 1 for the candidates T (strict local maxima of A, eq. 2), else 0.
  std::vector<unsigned char> FeaturePoint;
  /// The source vertices used: the farthest-point samples in sampling order
  /// (components interleaved in lock step) in Sampled mode; every vertex that
  /// belongs to a face in All mode.
  std::vector<Index> SampleVertices;
  /// The number of faces of the proxy A was computed on (0: at full
  /// resolution).
  Index ProxyFaces = 0;
};

/**
 * Computes A (eq. 1) and the candidate feature points (eq. 2).
 * @param[in] V        #V by 3 vertex positions (finite).
 * @param[in] F        #F by 3 triangles (indices in [0, #V), distinct).
 * @param[in] options  see FeaturePointOptions.
 * @param[in] progress optional; called with the fraction of solves done;
 *                     returning false throws meshseg::Aborted.
 * @return A, normalised A, candidates and the sources used.
 * @throws meshseg::Error on invalid mesh or options (NumberOfSamples < 1,
 *         unknown mode or method).
 *
 * Complexity: Sampled: one solver setup plus k + 1 solves plus O(k #V);
 * All: #V solves plus O(#V^2).
 */
FeaturePointResult ComputeFeaturePoints(const Points& V, const Triangles& F,
  const FeaturePointOptions& options = {}, const ProgressCallback& progress = {});

/**
 * Same as above with a prebuilt solver (its topology and method are used;
 * options.Method is ignored).
 * @param[in,out] solver  solver built from (V, F); Compute is called on it.
 * @param[in]     V       #V by 3 vertex positions the solver was built from
 *                        (used for the centroids that start the sampling).
 * @throws meshseg::Error if V.rows() differs from the solver's #V, or on
 *         invalid options.
 */
FeaturePointResult ComputeFeaturePoints(GeodesicSolver& solver, const Points& V,
  const FeaturePointOptions& options = {}, const ProgressCallback& progress = {});

/// Whether ComputeFeaturePoints(V, F, options) computes A on a coarse proxy
/// for a mesh of `numFaces` faces: more than twice ProxyFaces (> 0).
bool UsesCoarseProxy(Index numFaces, const FeaturePointOptions& options);

/**
 * A and the candidates of a large mesh from a coarse proxy of about
 * options.ProxyFaces faces (CoarseProxy.h): ComputeFeaturePoints on the
 * proxy, A carried to every vertex by TransferToMesh, normalised per
 * component of the mesh; FeaturePoint marks the mesh vertices of the proxy's
 * candidates, SampleVertices are the mesh vertices of the proxy's samples.
 * The candidates are therefore local maxima at the proxy's scale, not
 * necessarily strict maxima of the transferred A among mesh neighbours.
 * @param[in] topo      topology of the mesh.
 * @param[in] V         #V by 3 vertex positions (finite).
 * @param[in] options   see FeaturePointOptions (ProxyFaces >= 8).
 * @param[in] progress  optional; returning false throws meshseg::Aborted.
 * @throws meshseg::Error on invalid options.
 */
FeaturePointResult ComputeFeaturePointsOnProxy(const TriMeshTopology& topo, const Points& V,
  const FeaturePointOptions& options, const ProgressCallback& progress = {});

/// 1 for the strict local maxima of A among one-ring neighbours (eq. 2),
/// exact ties as plateaus (see FeaturePoints.h), else 0; 0 for isolated
/// vertices.
std::vector<unsigned char> StrictLocalMaxima(const TriMeshTopology& topo, const std::vector<double>& A);

/// (A - min) / (max - min) over the vertices with faces of each component of
/// `topo` (0 where max == min and for isolated vertices).
std::vector<double> NormalizedPerComponent(const TriMeshTopology& topo, const std::vector<double>& A);

} // namespace meshseg

#endif
