// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/ShortestPaths.h"

#include "meshseg/Topology.h"

namespace meshseg
{

ArcGraph ArcGraph::OneRings(const TriMeshTopology& topology)
{
  return FromArrays(topology.OneRingOffsets(), topology.OneRingVertices());
}

ArcGraph ArcGraph::FromArrays(const std::vector<Index>& offsets, const std::vector<Index>& heads)
{
  ArcGraph g;
  g.Offsets = offsets.data();
  g.Heads = heads.data();
  g.NumVertices = offsets.empty() ? 0 : static_cast<Index>(offsets.size()) - 1;
  return g;
}

ShortestPathSearch::ShortestPathSearch(Index numVertices, unsigned fields)
{
  if (numVertices < 0)
  {
    throw Error("ShortestPathSearch: negative vertex count");
  }
  const auto n = static_cast<std::size_t>(numVertices);
  this->Cost.assign(n, std::numeric_limits<double>::infinity());
  if (fields & Secondary)
  {
    this->Second.assign(n, std::numeric_limits<double>::infinity());
  }
  if (fields & Labels)
  {
    this->Label.assign(n, -1);
  }
  if (fields & Parents)
  {
    this->Parent.assign(n, -1);
    this->ParentArc.assign(n, -1);
  }
  this->Settled.assign(n, 0);
  this->Touched.assign(n, 0);
}

void ShortestPathSearch::AddSource(Index v, Index label, PathCost cost)
{
  if (v < 0 || v >= static_cast<Index>(this->Cost.size()))
  {
    throw Error("ShortestPathSearch: source " + std::to_string(v) + " is out of range [0, " +
      std::to_string(this->Cost.size()) + ")");
  }
  if (!(cost < this->CostOf(v)))
  {
    return; // as good a path is known (a repeated source keeps its first label)
  }
  this->Touch(v);
  this->Cost[v] = cost.Primary;
  if (!this->Second.empty())
  {
    this->Second[v] = cost.Secondary;
  }
  if (!this->Label.empty())
  {
    this->Label[v] = label;
  }
  if (!this->Parent.empty())
  {
    this->Parent[v] = -1;
    this->ParentArc[v] = -1;
  }
  this->Push(cost, v);
}

void ShortestPathSearch::Reset()
{
  const double inf = std::numeric_limits<double>::infinity();
  for (Index v : this->TouchedList)
  {
    this->Cost[v] = inf;
    if (!this->Second.empty())
    {
      this->Second[v] = inf;
    }
    if (!this->Label.empty())
    {
      this->Label[v] = -1;
    }
    if (!this->Parent.empty())
    {
      this->Parent[v] = -1;
      this->ParentArc[v] = -1;
    }
    this->Touched[v] = 0;
  }
  this->TouchedList.clear();
  for (Index v : this->SettledList)
  {
    this->Settled[v] = 0; // left set by a search that threw
  }
  this->SettledList.clear();
  this->Heap.clear();
}

} // namespace meshseg
