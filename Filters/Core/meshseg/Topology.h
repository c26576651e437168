// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Topology.h
 * @brief Connectivity and basic per-element geometry of a triangle mesh.
 *
 * meshseg::TriMeshTopology is built once from (V, F) and then answers
 * adjacency queries in O(1) through flat CSR arrays:
 *  - vertex one-ring (neighbours sorted by vertex id) and, on demand, two-ring;
 *  - vertex -> incident faces;
 *  - unique undirected edges (a < b) with their incident faces, per-face edge
 *    ids, boundary (1 face) and non-manifold (> 2 faces) edges;
 *  - connected components (vertices and faces);
 *  - a consistently oriented copy of the faces (outward on closed components)
 *    with face normals, area-weighted vertex normals, face and vertex areas and
 *    the mean incident edge length per vertex.
 *
 * Everything is computed eagerly in the constructor, except the two-ring.
 * Complexity: O(F log F) time (one sort of the 3F half-edges), O(V + F) memory.
 */
#ifndef meshseg_Topology_h
#define meshseg_Topology_h

#include "meshseg/Types.h"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

namespace meshseg
{

/// A read-only contiguous range of indices (a view into a CSR array).
struct IndexRange
{
  const Index* First = nullptr;
  const Index* Last = nullptr;
  const Index* begin() const { return First; }
  const Index* end() const { return Last; }
  Index size() const { return static_cast<Index>(Last - First); }
  bool empty() const { return First == Last; }
  Index operator[](Index i) const { return First[i]; }
};

/**
 * Connectivity of a triangle mesh plus consistently oriented normals/areas.
 *
 * Input validation (throws meshseg::Error with a message naming the culprit):
 * vertex indices out of [0, #V), non-finite coordinates, and faces that use the
 * same vertex twice. Geometrically degenerate faces (zero area but three
 * distinct vertices) are accepted; their normal is zero.
 *
 * Vertices that belong to no face ("isolated") are valid: they have an empty
 * one-ring, zero area, zero normal and form a component of their own.
 *
 * Orientation: within each component, faces are made consistent by a
 * breadth-first traversal across manifold edges (exactly two incident faces),
 * starting from the face of smallest id; a face whose shared edge runs in the
 * same direction as in its already-visited neighbour is flipped (its vertices
 * 1 and 2 swapped). Non-manifold edges do not propagate orientation, so a
 * component may consist of several independently oriented "patches". A patch
 * without boundary or non-manifold edges is closed; it is then flipped as a
 * whole if its signed volume is negative, so that normals point outward. An
 * open patch keeps the orientation of its first face, unless it is a closed
 * surface with holes (a scan): the total length of its boundary edges is
 * below the square root of its area (a flat disc's is 3.5 times that, a
 * hemisphere's 2.5). Such a patch is flipped as a whole if the signed
 * volume of the cones from its centroid (the mean of its faces' corners) to
 * its faces is negative, so that it faces outward whatever the file's
 * orientation. On a
 * non-orientable patch (e.g. a Moebius strip) the traversal keeps the first
 * orientation it assigns; IsOrientable() reports the conflict.
 */
class TriMeshTopology
{
public:
  /**
   * Builds the topology.
   * @param[in] V         #V by 3 vertex positions (finite).
   * @param[in] F         #F by 3 vertex indices in [0, #V), three distinct
   *                      per face.
   * @param[in] progress  optional; called between the construction's passes
   *                      and within the longer ones; returning false throws
   *                      meshseg::Aborted.
   * @param[in] threads   threads of the passes that are shared out
   *                      (ResolveThreadCount: 0 automatic, 1 none); the
   *                      topology does not depend on it.
   * @throws meshseg::Error on invalid input.
   */
  TriMeshTopology(const Points& V, const Triangles& F, const ProgressCallback& progress = {}, int threads = 0);

  Index NumVertices() const { return NumV; }
  Index NumFaces() const { return NumF; }
  Index NumEdges() const { return static_cast<Index>(EdgeVerts.size()); }

  /// @name Vertex adjacency
  /// @{
  /// Vertices sharing an edge with v, sorted by increasing id.
  IndexRange OneRing(Index v) const { return Range(RingOffsets, RingVerts, v); }
  /// Edge ids parallel to OneRing(v): OneRingEdges(v)[i] joins v and OneRing(v)[i].
  IndexRange OneRingEdges(Index v) const { return Range(RingOffsets, RingEdges, v); }
  /// CSR offsets (#V + 1) of the one-ring arrays.
  const std::vector<Index>& OneRingOffsets() const { return RingOffsets; }
  /// CSR concatenation of all one-rings.
  const std::vector<Index>& OneRingVertices() const { return RingVerts; }
  /// CSR concatenation of the one-rings' edge ids, parallel to
  /// OneRingVertices() (entry k is the edge to OneRingVertices()[k]).
  const std::vector<Index>& OneRingEdgeIds() const { return RingEdges; }
  /**
   * Vertices at edge distance 1 or 2 from v (v excluded), sorted by id.
   * @param[in]  v   vertex id.
   * @param[out] out the two-ring (cleared first).
   */
  void TwoRing(Index v, std::vector<Index>& out) const;
  /// Faces incident to v, sorted by increasing face id.
  IndexRange VertexFaces(Index v) const { return Range(VFOffsets, VFFaces, v); }
  /// True when v belongs to no face.
  bool IsIsolated(Index v) const { return VFOffsets[v] == VFOffsets[v + 1]; }
  /// @}

  /// @name Edges
  /// Edges are numbered in lexicographic order of (a, b) with a < b.
  /// @{
  /// The two endpoints {a, b} of edge e, a < b.
  const std::array<Index, 2>& EdgeVertices(Index e) const { return EdgeVerts[e]; }
  /// Faces incident to edge e, sorted by face id (1 = boundary, 2 = manifold).
  IndexRange EdgeFaces(Index e) const { return Range(EFOffsets, EFFaces, e); }
  /// Edge id of side k of face f: the side joining F(f,k) and F(f,(k+1)%3),
  /// with k referring to the *input* face order.
  Index FaceEdge(Index f, int k) const { return FaceEdges[3 * static_cast<size_t>(f) + k]; }
  bool IsBoundaryEdge(Index e) const { return EdgeFaces(e).size() == 1; }
  bool IsNonManifoldEdge(Index e) const { return EdgeFaces(e).size() > 2; }
  Index NumBoundaryEdges() const { return NumBoundary; }
  Index NumNonManifoldEdges() const { return NumNonManifold; }
  /// Length of edge e.
  double EdgeLength(Index e) const { return EdgeLengths[e]; }
  /// Edge id joining a and b, or -1 (O(log degree)).
  Index FindEdge(Index a, Index b) const;
  /// @}

  /// @name Components
  /// @{
  /// Number of connected components (isolated vertices count as components).
  Index NumComponents() const { return NumComp; }
  /// #V component labels in [0, NumComponents()), numbered in the order of
  /// each component's smallest vertex id.
  const std::vector<Index>& VertexComponents() const { return VertexComp; }
  /// #F component labels (the label of the face's vertices).
  const std::vector<Index>& FaceComponents() const { return FaceComp; }
  /// True when component c has faces and none of its edges is boundary or
  /// non-manifold.
  bool IsComponentClosed(Index c) const { return CompClosed[c] != 0; }
  /// True when some face of component c had to be flipped by the orientation.
  bool ComponentOrientationChanged(Index c) const { return CompFlipped[c] != 0; }
  /// True when any face had to be flipped.
  bool OrientationChanged() const { return AnyFlipped; }
  /// False when an orientation conflict was met (non-orientable patch).
  bool IsOrientable() const { return Orientable; }
  /// @}

  /// @name Orientation and geometry
  /// @{
  /// #F by 3 faces, consistently oriented (outward on closed patches). Use
  /// this for anything orientation-dependent (curvature, cotangent Laplacian).
  const Triangles& OrientedFaces() const { return OFaces; }
  /// True when face f is reversed in OrientedFaces() relative to the input.
  bool IsFaceFlipped(Index f) const { return FaceFlipped[f] != 0; }
  /// #F by 3 unit normals of OrientedFaces() (zero for zero-area faces).
  const Points& FaceNormals() const { return FNormals; }
  /// #F face areas.
  const Eigen::VectorXd& FaceAreas() const { return FAreas; }
  /// #V by 3 unit area-weighted vertex normals (sum of area * face normal over
  /// incident oriented faces, normalised; zero for isolated vertices or when
  /// the sum vanishes).
  const Points& VertexNormals() const { return VNormals; }
  /// #V barycentric vertex areas: one third of the areas of the incident faces
  /// (so they sum to the total area; zero for isolated vertices).
  const Eigen::VectorXd& VertexAreas() const { return VAreas; }
  /// #V mean length of the edges incident to each vertex (zero if isolated).
  const Eigen::VectorXd& MeanEdgeLengths() const { return VMeanEdge; }
  /// Total surface area.
  double TotalArea() const { return FAreas.sum(); }
  /// @}

private:
  static IndexRange Range(const std::vector<Index>& off, const std::vector<Index>& data, Index i)
  {
    const Index* base = data.data();
    return IndexRange{ base + off[i], base + off[i + 1] };
  }
  void Validate(const Points& V, const Triangles& F) const;
  void BuildEdges(const Points& V, const Triangles& F, int threads, const ProgressCallback& progress);
  void BuildComponents(const Triangles& F);
  void Orient(const Points& V, const Triangles& F, const ProgressCallback& progress);
  void BuildGeometry(const Points& V, int threads, const ProgressCallback& progress);

  Index NumV = 0;
  Index NumF = 0;
  std::vector<Index> RingOffsets, RingVerts, RingEdges;
  std::vector<Index> VFOffsets, VFFaces;
  std::vector<std::array<Index, 2>> EdgeVerts;
  std::vector<Index> EFOffsets, EFFaces;
  std::vector<Index> FaceEdges;
  std::vector<double> EdgeLengths;
  Index NumBoundary = 0;
  Index NumNonManifold = 0;
  Index NumComp = 0;
  std::vector<Index> VertexComp, FaceComp;
  std::vector<char> CompClosed, CompFlipped, FaceFlipped;
  bool AnyFlipped = false;
  bool Orientable = true;
  Triangles OFaces;
  Points FNormals, VNormals;
  Eigen::VectorXd FAreas, VAreas, VMeanEdge;
};

/// The area of each connected component (the sum of its faces' areas, in
/// face order); 0 for a component of one isolated vertex.
std::vector<double> ComponentAreas(const TriMeshTopology& topo);

} // namespace meshseg

#endif
