// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CoarseProxy.h
 * @brief A coarse copy of a large mesh, each of its vertices standing for a
 *        vertex of the mesh, and the map between the two, for quantities
 *        smooth enough to be computed on the copy (the average geodesic
 *        distance of FeaturePoints.h).
 *
 * Beyond the paper, for meshes of millions of faces: the heat method's
 * factorisations grow as n^1.6-1.9 and dominate the run above a few hundred
 * thousand faces, while A(p) (eq. 1) is an integral of distances, as smooth
 * as the surface at the scale of its parts.
 *
 * Construction (vertex clustering, linear time):
 *  - A uniform grid of cubes of side h covers the mesh. A cluster is a set of
 *    vertices in one cube that are connected by mesh edges inside that cube,
 *    so the two sides of a thin plate or of a tube thinner than h stay apart
 *    as long as the cube does not hold the edge joining them; clusters never
 *    join separate components of the mesh.
 *  - h is chosen for about TargetFaces / 2 clusters (a closed surface has
 *    about twice as many faces as vertices): from the area, then corrected
 *    by at most a few counting passes.
 *  - The proxy vertex of a cluster lies at its members' area-weighted
 *    centroid and stands for the member nearest to it (ties by smaller id,
 *    MeshVertexOf), so a result found at a proxy vertex (a local maximum of
 *    A) is placed at a vertex of the mesh. Centroids rather than the members'
 *    own positions: the proxy's surface is smoother, and on the benchmark
 *    the heat method's A on it came closer to the full resolution (see
 *    FeaturePointOptions::ProxyFaces).
 *  - Proxy faces: the mesh's faces whose three corners are in three
 *    different clusters, each set of three clusters once (the first such
 *    face in face order and its orientation), without faces of zero area.
 *    The proxy need not be manifold (the heat method does not need it).
 *
 * Transfer of a proxy vertex field to the mesh (TransferToMesh): each mesh
 * vertex takes the barycentric interpolation of the field at its closest
 * point on the proxy faces around its cluster's proxy vertex (ties by face
 * order).
 * A mesh vertex whose cluster lost all its faces (a sliver or a tube thinner
 * than h collapsed) takes the value of the nearest vertex (in edges, ties by
 * smaller id) that has one; isolated vertices (in no face) get 0.
 */
#ifndef meshseg_CoarseProxy_h
#define meshseg_CoarseProxy_h

#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// A coarse copy of a mesh (see CoarseProxy.h).
struct CoarseProxy
{
  /// Proxy vertex positions (the clusters' centroids).
  Points V;
  /// Proxy faces (indices into V).
  Triangles F;
  /// For each mesh vertex, its cluster's proxy vertex (-1 for vertices in
  /// no face).
  std::vector<Index> ProxyVertexOf;
  /// For each proxy vertex, the mesh vertex it stands for (its cluster's
  /// member nearest to it).
  std::vector<Index> MeshVertexOf;
  /// The side of the grid's cubes.
  double CellSize = 0.0;
};

/**
 * Builds the proxy of the mesh of `topo` and `V` (see CoarseProxy.h).
 * @param[in] topo         topology of the mesh.
 * @param[in] V            #V by 3 vertex positions the topology was built on.
 * @param[in] targetFaces  the wanted number of proxy faces, >= 8.
 * @param[in] progress     optional; returning false throws meshseg::Aborted.
 * @throws meshseg::Error when targetFaces < 8 or V does not match.
 * Complexity: O(#V + #F) per counting pass (at most six), plus one sort of
 * the proxy faces.
 */
CoarseProxy BuildCoarseProxy(const TriMeshTopology& topo, const Points& V, Index targetFaces,
  const ProgressCallback& progress = {});

/**
 * Carries a field of the proxy's vertices to every mesh vertex (see
 * CoarseProxy.h).
 * @param[in] proxy   built by BuildCoarseProxy from (topo, V).
 * @param[in] topo    topology of the mesh.
 * @param[in] V       mesh vertex positions.
 * @param[in] values  one value per proxy vertex.
 * @param[in] threads threads of the closest-point search (ResolveThreadCount);
 *                    the result does not depend on it.
 * @return one value per mesh vertex.
 * @throws meshseg::Error when the sizes do not match.
 */
std::vector<double> TransferToMesh(const CoarseProxy& proxy, const TriMeshTopology& topo,
  const Points& V, const std::vector<double>& values, int threads = 0);

} // namespace meshseg

#endif
