// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BoundaryWidening.h
 * @brief How much the surface widens away from the boundary between two
 *        regions of a labelled mesh. A side's widening is the area of the
 *        faces reached from the boundary without crossing into the other
 *        region, within a reach of the boundary, against the boundary's
 *        length times that reach; the reach is the boundary's length over
 *        pi, the diameter of a circle that long. A cut across a tube reads
 *        about 1 on either side (a strip as long as the cut), and less
 *        where the tube ends within the reach; where a limb meets a body,
 *        the body's side reads about 2 (an annulus around the limb). The
 *        merge hierarchy (SegmentHierarchy.h) uses it to tell a cut across
 *        a thin part from a narrow junction.
 */
#ifndef meshseg_BoundaryWidening_h
#define meshseg_BoundaryWidening_h

#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace meshseg
{

class BoundaryWidening
{
public:
  /// The representative region of a fine label (the merge's union-find).
  using RegionOf = std::function<Index(Index)>;

  /**
   * @param topo        the mesh topology.
   * @param V           the vertex positions.
   * @param faceLabels  the fine label of each face, in 0..labels - 1.
   * @param labels      the number of fine labels.
   * @param widening    the widening a side must reach for the boundary
   *                    not to be thin.
   * topo, V and faceLabels are referenced, not copied, and must outlive
   * this object.
   */
  BoundaryWidening(const TriMeshTopology& topo, const Points& V, const std::vector<Index>& faceLabels, Index labels,
    double widening);

  /**
   * Whether the boundary between regions `p` and `q` (unions of fine
   * labels, by `region`), `length` long, crosses a thin part: neither side
   * widens by the constructor's `widening` or more. Measured once per pair
   * until Forget is called for either region.
   */
  bool Thin(Index p, Index q, double length, const RegionOf& region);

  /// Drops what was measured for pairs with `region`, which has changed.
  void Forget(Index region);

private:
  /// The area of a side's faces within `reach`, or at least `limit`.
  double SideArea(const std::vector<Index>& edges, Index side, Index other, double reach, double limit);

  const TriMeshTopology& Topo;
  const Points& V;
  const std::vector<Index>& FaceLabels;
  double Widening;
  /// The mesh edges between faces of two fine labels, by the pair.
  std::map<std::pair<Index, Index>, std::vector<Index>> FinePairEdges;
  std::vector<Index> Stamp;         ///< per face: the walk that took it
  std::vector<Index> Regions;       ///< per fine label: its region, for the walks
  Index Walk = 0;
  std::map<std::pair<Index, Index>, bool> Measured;
};

} // namespace meshseg

#endif
