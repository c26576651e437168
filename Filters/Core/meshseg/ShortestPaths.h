// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ShortestPaths.h
 * @brief The graph shortest-path search (Dijkstra) that every shortest-path
 *        computation of the core uses: several sources with labels, arc costs
 *        from a callback, two-part costs compared lexicographically, and an
 *        early stop.
 *
 * Users: edge-graph geodesics (DijkstraGeodesic.cxx), the farthest-point
 * sampling of the feature points (FeaturePoints.cxx), the centre rule of the
 * seeds (Seeds.cxx), the two readings of eq. 10 in the assignment
 * (SegmentAssignment.cxx) and the cut discrepancy (SegmentationMetrics.cxx).
 *
 * Determinism: vertices are settled in increasing order of (cost, secondary
 * cost, vertex id), a strict total order, so the result does not depend on
 * the heap's implementation. A vertex's label and parent arc change only on a
 * strictly better cost, or, with ShortestPathTies::SmallerLabel, on an equal
 * cost from a smaller label (before the vertex is settled).
 */
#ifndef meshseg_ShortestPaths_h
#define meshseg_ShortestPaths_h

#include "meshseg/Types.h"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace meshseg
{

class TriMeshTopology;

/**
 * A directed graph in compressed rows (a view, owning nothing): the arcs
 * leaving vertex v are k = Offsets[v] .. Offsets[v + 1] - 1, arc k leads to
 * Heads[k]. The one-rings of a TriMeshTopology are such a graph, arc k being
 * entry k of OneRingVertices() (so OneRingEdges gives the mesh edge of an arc).
 */
struct ArcGraph
{
  const Index* Offsets = nullptr; ///< #V + 1 entries
  const Index* Heads = nullptr;
  Index NumVertices = 0;

  /// The one-ring graph of `topology` (which must outlive the view).
  static ArcGraph OneRings(const TriMeshTopology& topology);
  /// A graph over the given arrays (which must outlive the view).
  static ArcGraph FromArrays(const std::vector<Index>& offsets, const std::vector<Index>& heads);
};

/// A path cost: compared lexicographically, Primary first. The secondary
/// part breaks ties of the primary one (for instance the path length on
/// plateaus of zero cost); searches that need none leave it 0.
struct PathCost
{
  double Primary = 0.0;
  double Secondary = 0.0;

  PathCost() = default;
  /// Implicit, so that a cost callback may return a plain double.
  PathCost(double primary, double secondary = 0.0)
    : Primary(primary)
    , Secondary(secondary)
  {
  }

  bool operator<(const PathCost& o) const
  {
    return this->Primary < o.Primary || (this->Primary == o.Primary && this->Secondary < o.Secondary);
  }
  bool operator==(const PathCost& o) const
  {
    return this->Primary == o.Primary && this->Secondary == o.Secondary;
  }
};

/// Which label a vertex keeps when two paths of equal cost reach it.
enum class ShortestPathTies
{
  FirstSettled, ///< the path through the neighbour settled first
  SmallerLabel  ///< the path from the source of smaller label
};

/**
 * The state of a search over a graph of NumVertices vertices: per vertex the
 * best cost found, and optionally (see the constructor) its secondary part,
 * the label of the source the path starts from and the arc it arrives by.
 * Reusable: Reset() restores the vertices a search touched (O(touched)), and
 * a search may also continue from the costs of an earlier one (sources added
 * later only improve them: incremental farthest-point sampling).
 */
class ShortestPathSearch
{
public:
  /// What the search keeps besides the primary cost.
  enum Fields : unsigned
  {
    CostOnly = 0,
    Secondary = 1,  ///< the secondary cost
    Labels = 2,     ///< the source label of each vertex
    Parents = 4     ///< the vertex and the arc each vertex was reached by
  };

  explicit ShortestPathSearch(Index numVertices, unsigned fields = CostOnly);

  /**
   * Makes `v` a source with `label` (>= 0) and `cost`, unless it already has
   * a cost at least as good (so the first of repeated sources keeps its label).
   */
  void AddSource(Index v, Index label = 0, PathCost cost = {});

  /**
   * Runs Dijkstra from the sources added since the last run (and from every
   * vertex whose cost an earlier run left, only as far as the new sources
   * improve them).
   * @param graph    the graph; its NumVertices must be the search's.
   * @param arcCost  PathCost(Index from, Index arc), >= 0 in both parts: the
   *                 cost of arc `arc` leaving `from`. A double converts to a
   *                 PathCost with secondary part 0.
   * @param settle   bool(Index v, const PathCost& cost): called once per
   *                 vertex when its cost is final, before its arcs are
   *                 relaxed; returning false ends the search there (the
   *                 vertices not settled keep tentative costs). It may throw
   *                 (for instance meshseg::Aborted); call Reset() before the
   *                 state is used again.
   * @param ties     see ShortestPathTies.
   */
  template <typename ArcCost, typename Settle>
  void Run(const ArcGraph& graph, ArcCost&& arcCost, Settle&& settle,
    ShortestPathTies ties = ShortestPathTies::FirstSettled);

  /// Restores every vertex touched since the last Reset to "unreached".
  void Reset();

  /// Primary cost of the best path found to each vertex; +infinity if none.
  const std::vector<double>& Costs() const { return this->Cost; }
  /// Secondary cost (empty unless Fields::Secondary).
  const std::vector<double>& SecondaryCosts() const { return this->Second; }
  /// Source label per vertex, -1 if unreached (empty unless Fields::Labels).
  const std::vector<Index>& SourceLabels() const { return this->Label; }
  /// The primary costs and the source labels moved out, for a search done
  /// with: it must not be used again.
  std::vector<double> ReleaseCosts() { return std::move(this->Cost); }
  std::vector<Index> ReleaseSourceLabels() { return std::move(this->Label); }
  /// The vertex and the arc each vertex was reached by, -1 for sources and
  /// unreached vertices (empty unless Fields::Parents).
  const std::vector<Index>& ParentVertices() const { return this->Parent; }
  const std::vector<Index>& ParentArcs() const { return this->ParentArc; }

private:
  struct Entry
  {
    PathCost Key;
    Index Vertex;
    /// Heap order: the entry that must come out first compares greater.
    bool operator<(const Entry& o) const
    {
      return o.Key < this->Key || (o.Key == this->Key && o.Vertex < this->Vertex);
    }
  };

  PathCost CostOf(Index v) const
  {
    return { this->Cost[v], this->Second.empty() ? 0.0 : this->Second[v] };
  }
  void Touch(Index v)
  {
    if (!this->Touched[v])
    {
      this->Touched[v] = 1;
      this->TouchedList.push_back(v);
    }
  }
  void Push(const PathCost& key, Index v)
  {
    this->Heap.push_back({ key, v });
    std::push_heap(this->Heap.begin(), this->Heap.end());
  }

  std::vector<double> Cost, Second;
  std::vector<Index> Label, Parent, ParentArc;
  std::vector<char> Settled, Touched;
  std::vector<Index> TouchedList, SettledList;
  std::vector<Entry> Heap;
};

//------------------------------------------------------------------------------
template <typename ArcCost, typename Settle>
void ShortestPathSearch::Run(
  const ArcGraph& graph, ArcCost&& arcCost, Settle&& settle, ShortestPathTies ties)
{
  if (graph.NumVertices != static_cast<Index>(this->Cost.size()))
  {
    throw Error("ShortestPathSearch: the graph has " + std::to_string(graph.NumVertices) +
      " vertices, the search " + std::to_string(this->Cost.size()));
  }
  const bool smallerLabel = ties == ShortestPathTies::SmallerLabel && !this->Label.empty();
  while (!this->Heap.empty())
  {
    std::pop_heap(this->Heap.begin(), this->Heap.end());
    const Entry top = this->Heap.back();
    this->Heap.pop_back();
    const Index v = top.Vertex;
    if (this->Settled[v] || this->CostOf(v) < top.Key)
    {
      continue; // settled already, or an entry superseded by a better cost
    }
    this->Settled[v] = 1;
    this->SettledList.push_back(v);
    if (!settle(v, top.Key))
    {
      this->Heap.clear();
      break;
    }
    for (Index k = graph.Offsets[v]; k < graph.Offsets[v + 1]; ++k)
    {
      const Index w = graph.Heads[k];
      if (this->Settled[w])
      {
        continue;
      }
      const PathCost step = arcCost(v, k);
      const PathCost reach{ top.Key.Primary + step.Primary, top.Key.Secondary + step.Secondary };
      const PathCost current = this->CostOf(w);
      const bool better = reach < current ||
        (smallerLabel && reach == current && this->Label[v] < this->Label[w]);
      if (!better)
      {
        continue;
      }
      this->Touch(w);
      this->Cost[w] = reach.Primary;
      if (!this->Second.empty())
      {
        this->Second[w] = reach.Secondary;
      }
      if (!this->Label.empty())
      {
        this->Label[w] = this->Label[v];
      }
      if (!this->Parent.empty())
      {
        this->Parent[w] = v;
        this->ParentArc[w] = k;
      }
      this->Push(reach, w);
    }
  }
  // Settled flags are per run: a later run may improve these vertices.
  for (Index v : this->SettledList)
  {
    this->Settled[v] = 0;
  }
  this->SettledList.clear();
}

} // namespace meshseg

#endif
