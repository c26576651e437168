// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/RegionGraph.h"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <utility>

namespace meshseg
{

RegionGraph::RegionGraph(Index n)
  : Links(static_cast<size_t>(n))
  , Root(static_cast<size_t>(n))
{
  std::iota(this->Root.begin(), this->Root.end(), 0);
}

void RegionGraph::Build(std::vector<RegionBoundary>& boundaries)
{
  for (RegionBoundary& b : boundaries)
  {
    if (b.A > b.B)
    {
      std::swap(b.A, b.B);
    }
  }
  const auto pairOrder = [](const RegionBoundary& x, const RegionBoundary& y) {
    return x.A < y.A || (x.A == y.A && x.B < y.B);
  };
  std::sort(boundaries.begin(), boundaries.end(), pairOrder);
  for (size_t i = 0; i < boundaries.size();)
  {
    size_t j = i;
    double length = 0.0, concavity = 0.0, bend = 0.0, localConcavity = 0.0, localBend = 0.0;
    while (j < boundaries.size() && boundaries[j].A == boundaries[i].A &&
      boundaries[j].B == boundaries[i].B)
    {
      length += boundaries[j].Length;
      concavity += boundaries[j].Concavity;
      bend += boundaries[j].Bend;
      localConcavity += boundaries[j].LocalConcavity;
      localBend += boundaries[j].LocalBend;
      ++j;
    }
    const Index a = boundaries[i].A, b = boundaries[i].B;
    this->Links[a].push_back({ b, length, concavity, bend, localConcavity, localBend });
    this->Links[b].push_back({ a, length, concavity, bend, localConcavity, localBend });
    i = j;
  }
}

Index RegionGraph::Find(Index x)
{
  while (this->Root[x] != x)
  {
    this->Root[x] = this->Root[this->Root[x]];
    x = this->Root[x];
  }
  return x;
}

Index RegionGraph::LongestBoundaryNeighbour(Index root) const
{
  Index best = -1;
  double bestLength = -1.0;
  for (const Link& l : this->Links[root])
  {
    if (l.Length > bestLength || (l.Length == bestLength && l.To < best))
    {
      best = l.To;
      bestLength = l.Length;
    }
  }
  return best;
}

Index SmallestRegionBelow(RegionGraph& graph, const std::vector<double>& area,
  const std::vector<double>& threshold)
{
  Index smallest = -1;
  for (Index p = 0; p < static_cast<Index>(area.size()); ++p)
  {
    if (graph.Find(p) != p || graph.Neighbours(p).empty())
    {
      continue;
    }
    if (area[p] < threshold[p] && (smallest < 0 || area[p] < area[smallest]))
    {
      smallest = p;
    }
  }
  return smallest;
}

void RegionGraph::Merge(Index from, Index into)
{
  this->Root[from] = into;
  std::vector<Link> fromLinks;
  fromLinks.swap(this->Links[from]);
  std::vector<Link>& intoLinks = this->Links[into];
  // Remove the link between the two.
  intoLinks.erase(std::remove_if(intoLinks.begin(), intoLinks.end(),
                    [from](const Link& l) { return l.To == from; }),
    intoLinks.end());
  for (const Link& l : fromLinks)
  {
    if (l.To == into)
    {
      continue;
    }
    // Redirect the neighbour's link from `from` to `into`.
    std::vector<Link>& nl = this->Links[l.To];
    Link* toInto = nullptr;
    size_t fromPos = nl.size();
    for (size_t i = 0; i < nl.size(); ++i)
    {
      if (nl[i].To == into)
      {
        toInto = &nl[i];
      }
      else if (nl[i].To == from)
      {
        fromPos = i;
      }
    }
    if (toInto)
    {
      toInto->Length += l.Length;
      toInto->Concavity += l.Concavity;
      toInto->Bend += l.Bend;
      toInto->LocalConcavity += l.LocalConcavity;
      toInto->LocalBend += l.LocalBend;
      nl.erase(nl.begin() + static_cast<std::ptrdiff_t>(fromPos));
    }
    else
    {
      nl[fromPos].To = into;
    }
    bool found = false;
    for (Link& il : intoLinks)
    {
      if (il.To == l.To)
      {
        il.Length += l.Length;
        il.Concavity += l.Concavity;
        il.Bend += l.Bend;
        il.LocalConcavity += l.LocalConcavity;
        il.LocalBend += l.LocalBend;
        found = true;
        break;
      }
    }
    if (!found)
    {
      intoLinks.push_back(l);
    }
  }
}

void AbsorbIslands(RegionGraph& graph, const std::vector<double>& area,
  const std::vector<char>& isMain)
{
  const Index n = static_cast<Index>(area.size());
  std::vector<Index> order;
  for (Index p = 0; p < n; ++p)
  {
    if (!isMain[p])
    {
      order.push_back(p);
    }
  }
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return area[a] < area[b]; });
  for (Index p : order)
  {
    const Index r = graph.Find(p);
    if (isMain[r])
    {
      continue;
    }
    const Index target = graph.LongestBoundaryNeighbour(r);
    if (target >= 0)
    {
      graph.Merge(r, target);
    }
  }
}

} // namespace meshseg
