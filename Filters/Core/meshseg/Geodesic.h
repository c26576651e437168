// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Geodesic.h
 * @brief One interface to the geodesic distance methods of MeshSeg.
 *
 * meshseg::GeodesicSolver is built once from (V, F, method) and precomputes
 * what the method needs; Compute then answers any number of queries:
 *  - GeodesicMethod::Exact    exact polyhedral distance (ExactGeodesic.h,
 *                             improved Chen-Han of Xin & Wang 2009);
 *  - GeodesicMethod::Heat     heat method on the intrinsic Delaunay
 *                             triangulation (HeatGeodesic.h, Crane et al. 2013);
 *  - GeodesicMethod::Dijkstra shortest paths along edges (DijkstraGeodesic.h),
 *                             an upper bound of the exact distance.
 *
 * Heat specifics (the heat solver has no cut-off and no labels):
 *  - maxDistance is applied after the solve: values > maxDistance become
 *    +infinity;
 *  - the nearest source is derived from the distance field by a label
 *    propagation in increasing distance order: vertices are visited by
 *    increasing heat distance (ties by vertex id); a source takes its own
 *    label (first occurrence in the list), and every other vertex takes the
 *    label of its already visited one-ring neighbour u minimising
 *    d(u) + |uv| (ties by smaller u). So labels form connected regions grown
 *    from the sources along the distance field. Vertices with an infinite
 *    distance get -1.
 */
#ifndef meshseg_Geodesic_h
#define meshseg_Geodesic_h

#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace meshseg
{

/// Geodesic distance method.
enum class GeodesicMethod
{
  Exact,
  Heat,
  Dijkstra
};

class DijkstraGeodesicSolver;
class ExactGeodesicSolver;
class HeatGeodesicSolver;

/**
 * Geodesic distance solver with one interface for all methods. Not
 * thread-safe (the exact solver reuses buffers): use one per thread.
 */
class GeodesicSolver
{
public:
  /**
   * Precomputation (topology; plus the factorisations for Heat).
   * @param[in] V      #V by 3 vertex positions.
   * @param[in] F      #F by 3 triangles.
   * @param[in] method the method used by every Compute.
   * @param[in] threads threads for the precomputation and ComputeMany (Heat:
   *                   concurrent factorisations and blocks); 0 = automatic
   *                   (two on a machine with two cores or more), 1 = none.
   *                   Results do not depend on it.
   * @param[in] progress optional; reports the precomputation (Heat: the flips,
   *                   the assembly, the factorisations); returning false
   *                   throws meshseg::Aborted.
   * @throws meshseg::Error on invalid input (see TriMeshTopology).
   */
  GeodesicSolver(const Points& V, const Triangles& F, GeodesicMethod method = GeodesicMethod::Exact,
    int threads = 0, const ProgressCallback& progress = {});
  /**
   * The same on a topology built already from (V, F), which the solver
   * borrows: it must outlive the solver.
   * @throws meshseg::Error when V does not match the topology.
   */
  GeodesicSolver(const TriMeshTopology& topology, const Points& V, const Triangles& F,
    GeodesicMethod method = GeodesicMethod::Exact, int threads = 0,
    const ProgressCallback& progress = {});
  ~GeodesicSolver();
  GeodesicSolver(const GeodesicSolver&) = delete;
  GeodesicSolver& operator=(const GeodesicSolver&) = delete;

  /**
   * Distance to the nearest source.
   * @param[in]  sources        vertex ids in [0, #V), at least one.
   * @param[out] distance       #V distances; +infinity beyond maxDistance and
   *                            in components without a source.
   * @param[out] nearestSource  optional #V indices into `sources` (-1 where
   *                            the distance is infinite).
   * @param[in]  maxDistance    cut-off (>= 0), default +infinity.
   * @param[in]  progress       optional; returning false throws Aborted.
   * @throws meshseg::Error for invalid sources or maxDistance.
   */
  void Compute(const std::vector<Index>& sources, std::vector<double>& distance,
    std::vector<Index>* nearestSource = nullptr,
    double maxDistance = std::numeric_limits<double>::infinity(), ProgressCallback progress = {});

  /**
   * Distance fields of several source sets, each as Compute(set) gives it,
   * handed to consume(j, distance) in the order of the sets (the vector is
   * reused between calls). Heat solves blocks of sets together
   * (HeatGeodesicSolver::ComputeMany; several times cheaper per set on large
   * meshes), up to `threads` blocks at a time; the other methods solve one set
   * after the other. progress gets the fraction of sets done; returning
   * false throws Aborted.
   * @throws meshseg::Error for an empty or invalid set.
   */
  void ComputeMany(const std::vector<std::vector<Index>>& sourceSets,
    const std::function<void(std::size_t, const std::vector<double>&)>& consume,
    ProgressCallback progress = {});

  GeodesicMethod Method() const { return Kind; }
  const TriMeshTopology& Topology() const { return *Topo; }

private:
  void Build(const Triangles& F, int threads, const ProgressCallback& progress);

  GeodesicMethod Kind;
  int Threads = 1; // resolved thread count (>= 1)
  Points V;
  std::unique_ptr<TriMeshTopology> OwnedTopology; // null when borrowed
  const TriMeshTopology* Topo;
  std::unique_ptr<DijkstraGeodesicSolver> Dijkstra;
  std::unique_ptr<ExactGeodesicSolver> Exact;
  std::unique_ptr<HeatGeodesicSolver> Heat;
};

} // namespace meshseg

#endif
