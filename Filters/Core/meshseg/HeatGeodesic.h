// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HeatGeodesic.h
 * @brief Geodesic distance on a triangle mesh by the heat method, computed on
 *        the intrinsic Delaunay triangulation.
 *
 * The heat method (K. Crane, C. Weischedel, M. Wardetzky, "Geodesics in
 * Heat: A New Approach to Computing Distance Based on Heat Flow", ACM Trans.
 * Graph. 32(5), 2013; and "The heat method for distance computation",
 * Commun. ACM 60(11), 2017):
 *   1. integrate the heat flow for a short time t:  (M + t L) u = delta,
 *   2. normalise its gradient per face:             X = -grad u / |grad u|,
 *   3. solve the Poisson equation:                  L phi = -div X,
 * then shift phi so that the sources are at distance 0. Here L is the
 * (positive semi-definite) cotangent Laplacian, L_ij = -(cot a_ij + cot b_ij)/2,
 * and M the lumped (barycentric, one third of the incident triangle areas)
 * mass matrix; delta is 1 at the sources and 0 elsewhere. Both systems are
 * factorised once (sparse Cholesky, Eigen::SimplicialLDLT) in the constructor
 * and reused by every Compute call.
 *
 * Intrinsic Delaunay triangulation. By default L, M, the gradient and the
 * divergence are computed on the intrinsic Delaunay triangulation of the
 * input (meshseg::IntrinsicTriangulation; Bobenko & Springborn 2007, Fisher
 * et al. 2007, Sharp, Soliman & Crane 2019), which has the same vertices and
 * the same surface but no edge with negative cotangent weight: the result no
 * longer depends on poor (obtuse, sliver) input triangles, as recommended in
 * section 3.3 of the CACM paper. Boundary edges are never flipped, non-manifold
 * edges are kept fixed (see IntrinsicDelaunay.h). Options::IntrinsicDelaunay =
 * false uses the input triangles directly (for comparison).
 *
 * Long edges. Flips keep the vertex set. Where the input has very large
 * triangles among small ones, the vertex set itself is too sparse; edges
 * longer than Options::RefineLongEdges times the median edge length are
 * therefore split at their midpoints beforehand (extrinsically, on the
 * surface; see HeatGeodesicOptions::RefineLongEdges). On the 38 PSB meshes
 * this brings the three worst meshes from 3.5-3.9% mean relative error to
 * about 1% (against exact polyhedral geodesics).
 *
 * Choices (documented next to the code as well):
 *  - t = m h^2 with h the mean edge length of the triangulation the operators
 *    are built on (after refinement and flips), m = Options::TimeStep (1 by
 *    default, the paper's recommendation). Sliver input has long edges that
 *    overstate the resolution; the iDT's edges measure it.
 *  - The Poisson matrix L is singular (constants per connected component). It
 *    is made definite by pinning one vertex per component (its row and column
 *    replaced by those of the identity, right-hand side 0). The discrete
 *    divergence sums to zero over each component exactly (it is minus the
 *    transpose of the gradient applied to X), so the pinned equation holds
 *    automatically and the solution is exact up to the additive constant,
 *    which is removed by the final shift.
 *  - Boundary conditions for the heat step: Neumann (natural for the cotangent
 *    Laplacian) by default; BoundaryCondition::Average uses the mean of the
 *    Neumann solution and the Dirichlet (u = 0 on boundary vertices) solution,
 *    as recommended in section 3.2.2 of the TOG paper. It costs one more
 *    factorisation and one more solve per Compute. The Poisson step always
 *    uses Neumann conditions.
 *  - Multiple sources: delta = 1 at every source; the result approximates the
 *    distance to the nearest source (a smoothed minimum near the equidistant
 *    set). In each connected component with sources, phi is shifted by the
 *    mean of phi over the sources of that component, values below 0 are
 *    clamped to 0 and the sources are set to exactly 0. Vertices of a
 *    component without a source get +infinity.
 *  - Connected components are those of the (intrinsic) triangles of non-zero
 *    area; a vertex used by no such triangle is its own component (distance 0
 *    if it is a source, +infinity otherwise). Triangles with zero area
 *    (A <= 1e-12 * longest edge^2, after the flips) contribute nothing; with
 *    the iDT they are normally flipped away.
 *  - Far from the sources the heat u decays exponentially (about e^{-d/sqrt(t)});
 *    with the default t it stays far above the double-precision underflow
 *    limit for geodesic distances of up to several hundred mean edge lengths.
 */
#ifndef meshseg_HeatGeodesic_h
#define meshseg_HeatGeodesic_h

#include "meshseg/IntrinsicDelaunay.h"
#include "meshseg/Types.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <chrono>
#include <memory>
#include <vector>

namespace meshseg
{

/// Boundary conditions of the heat step (see HeatGeodesic.h).
enum class HeatBoundaryCondition
{
  Neumann, ///< zero normal derivative (natural boundary condition), default
  Average  ///< mean of the Neumann and Dirichlet (u = 0) solutions
};

/// Options of HeatGeodesicSolver (defaults documented per field).
struct HeatGeodesicOptions
{
  /// Factor m of the time step t = m h^2, h = mean edge length of the input.
  /// Must be finite and > 0. Default 1 (Crane et al.). Larger values give
  /// smoother, less accurate distances.
  double TimeStep = 1.0;

  /// Compute on the intrinsic Delaunay triangulation (default true). false:
  /// use the input triangles as they are, without refinement (for comparison).
  bool IntrinsicDelaunay = true;

  /// Extrinsic refinement of long edges before the iDT, as a multiple of the
  /// median edge length (0 disables it). Flips cannot create vertices, so a
  /// region tiled by a few huge triangles (the flat bottom of a cup, the base
  /// of a bust) stays under-resolved and the heat method errs there by 20-40%.
  /// Edges longer than RefineLongEdges * median are split at their midpoints
  /// (which lie on the surface, so the surface is unchanged) until none is
  /// left or the number of added vertices would exceed the number of input
  /// vertices. The added vertices are internal: distances are returned for the
  /// input vertices only. Ignored when IntrinsicDelaunay is false (the split
  /// triangles can be poor; only the flips repair them). Default 4.
  double RefineLongEdges = 4.0;

  /// Boundary conditions of the heat step. Default Neumann.
  HeatBoundaryCondition Boundary = HeatBoundaryCondition::Neumann;

  /// Tolerances of the intrinsic Delaunay flips.
  IntrinsicDelaunayOptions Delaunay;

  /// Threads for the factorisations: the heat and Poisson systems (and the
  /// Dirichlet one) are independent and are factorised concurrently when
  /// threads != 1. 0 (default) = automatic: two when the machine has two
  /// cores or more. The result does not depend on it (each factorisation is
  /// computed by one thread in a fixed order).
  int NumberOfThreads = 0;
};

/**
 * Heat method geodesic distance solver (Crane, Weischedel & Wardetzky 2013).
 * The constructor builds the intrinsic Delaunay triangulation and factorises
 * the heat and Poisson systems; Compute is then cheap (two sparse triangular
 * solve pairs plus linear work) and may be called for any number of source
 * sets. Compute is const and keeps no state between calls (results do not
 * depend on earlier calls).
 */
class HeatGeodesicSolver
{
public:
  using Options = HeatGeodesicOptions;
  using BoundaryCondition = HeatBoundaryCondition;

  /**
   * Precomputation.
   * @param[in] V         #V by 3 vertex positions (finite).
   * @param[in] F         #F by 3 triangles, indices in [0, #V), three distinct
   *                      vertices per face. Need not be manifold or oriented.
   * @param[in] opts      options (see HeatGeodesicOptions).
   * @param[in] progress  optional progress callback (flips, assembly,
   *                      factorisations); returning false throws Aborted.
   * @throws meshseg::Error on invalid input or a failed factorisation.
   */
  HeatGeodesicSolver(const Points& V, const Triangles& F, const Options& opts = {},
    ProgressCallback progress = {});
  ~HeatGeodesicSolver();

  HeatGeodesicSolver(const HeatGeodesicSolver&) = delete;
  HeatGeodesicSolver& operator=(const HeatGeodesicSolver&) = delete;

  /**
   * Geodesic distance to the nearest source.
   * @param[in]  sources   vertex ids in [0, #V), at least one (duplicates are
   *                       ignored).
   * @param[out] distance  #V distances; 0 at the sources, +infinity in
   *                       connected components without a source.
   * @throws meshseg::Error when sources is empty or holds an invalid id.
   */
  void Compute(const std::vector<Index>& sources, std::vector<double>& distance) const;

  /**
   * Several Compute calls at once: distances[j] is, bit for bit, what
   * Compute(sourceSets[j], ...) gives (Compute is this with one set). The
   * sets share every pass over the Cholesky factors (the triangular solves
   * take all right-hand sides together), which makes a set several times
   * cheaper than a separate call on large meshes, where the solves are
   * bound by reading the factors from memory. Const and thread-safe: calls
   * on one solver may run concurrently.
   * @throws meshseg::Error when a set is empty or holds an invalid id.
   */
  void ComputeMany(const std::vector<std::vector<Index>>& sourceSets,
    std::vector<std::vector<double>>& distances) const;

  /// Number of (input) vertices.
  Index NumberOfVertices() const { return this->NV; }
  /// Number of vertices added by Options::RefineLongEdges.
  Index NumberOfAddedVertices() const { return this->NVI - this->NV; }
  /// Number of edge flips of the intrinsic Delaunay triangulation (0 when
  /// Options::IntrinsicDelaunay is false).
  Index NumberOfFlips() const { return this->NFlips; }
  /// Number of edges of the (refined) mesh, unchanged by flips.
  Index NumberOfEdges() const { return this->NEdges; }
  /// Number of boundary edges (of the refined mesh).
  Index NumberOfBoundaryEdges() const { return this->NBoundaryEdges; }
  /// Number of edges kept fixed (non-manifold or non-orientable).
  Index NumberOfFixedEdges() const { return this->NFixedEdges; }
  /// Number of triangles with zero area ignored by the operators.
  Index NumberOfDegenerateFaces() const { return this->NDegenerate; }
  /// Number of connected components (see HeatGeodesic.h).
  Index NumberOfComponents() const { return this->NComponents; }
  /// True if the flip algorithm stopped at its safety limit.
  bool HitFlipLimit() const { return this->FlipLimit; }
  /// Mean edge length h of the input mesh.
  double MeanEdgeLength() const { return this->H; }
  /// Time step t = m h^2 actually used.
  double TimeStep() const { return this->T; }
  /// Seconds spent refining long edges, building the intrinsic
  /// triangulation and flipping.
  double DelaunaySeconds() const { return this->SecondsDelaunay; }
  /// Seconds spent assembling L and M.
  double AssemblySeconds() const { return this->SecondsAssembly; }
  /// Seconds spent in the sparse Cholesky factorisations.
  double FactorizationSeconds() const { return this->SecondsFactor; }

private:
  using SpMat = Eigen::SparseMatrix<double>;
  using Cholesky = Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>>;

  // distance = phi (stride apart in memory) shifted to 0 at the sources.
  void ShiftToDistance(const std::vector<Index>& sources, const double* phi, Index stride,
    std::vector<double>& distance) const;

  /// Construction, step 2: the per-face data (FaceV, FaceCot, FaceInv2A)
  /// of the non-degenerate triangles of `tri`, the components with their
  /// pinned vertices, the boundary vertices (Average); returns the lumped
  /// mass per vertex.
  std::vector<double> BuildFaceData(const IntrinsicTriangulation& tri);
  /// Construction, step 3: assembles and factorises the heat and Poisson
  /// systems (concurrently when threads allow); `start` times the assembly.
  void Factorize(const std::vector<double>& mass, std::chrono::steady_clock::time_point start,
    const ProgressCallback& progress);

  Index NV = 0;  // input vertices (the first NV internal vertices)
  Index NVI = 0; // internal vertices (input + refinement)
  Options Opts;
  // Per non-degenerate intrinsic face: vertices, cotangents of the corner
  // angles and 1 / (2 area), flat arrays of 3, 3 and 1 entries per face.
  std::vector<Index> FaceV;
  std::vector<double> FaceCot;
  std::vector<double> FaceInv2A;
  std::vector<Index> Component;  // per vertex
  std::vector<Index> Pinned;     // pinned vertex per component
  std::vector<unsigned char> OnBoundary; // per vertex (Average only)
  std::unique_ptr<Cholesky> HeatNeumann;
  std::unique_ptr<Cholesky> HeatDirichlet;
  std::unique_ptr<Cholesky> Poisson;

  Index NFlips = 0;
  Index NEdges = 0;
  Index NBoundaryEdges = 0;
  Index NFixedEdges = 0;
  Index NDegenerate = 0;
  Index NComponents = 0;
  bool FlipLimit = false;
  double H = 0.0;
  double T = 0.0;
  double SecondsDelaunay = 0.0;
  double SecondsAssembly = 0.0;
  double SecondsFactor = 0.0;
};

} // namespace meshseg

#endif
