// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/MaxFlow.h"

#include <algorithm>
#include <limits>
#include <queue>

namespace meshseg
{

namespace
{
// Residuals below this are spent: the capacities are lengths of mesh edges
// (scaled by up to 1), and a flow of 1e-300 would keep a level graph alive.
constexpr double Spent = 1e-12;
}

MaxFlowGraph::MaxFlowGraph(Index n)
  : Out(static_cast<size_t>(n))
{
}

void MaxFlowGraph::AddEdge(Index a, Index b, double capacity)
{
  this->Out[a].push_back(static_cast<Index>(this->Arcs.size()));
  this->Arcs.push_back({ b, capacity });
  this->Out[b].push_back(static_cast<Index>(this->Arcs.size()));
  this->Arcs.push_back({ a, capacity });
}

bool MaxFlowGraph::Levels(Index source, Index sink)
{
  std::fill(this->Level.begin(), this->Level.end(), -1);
  std::queue<Index> queue;
  this->Level[source] = 0;
  queue.push(source);
  while (!queue.empty())
  {
    const Index v = queue.front();
    queue.pop();
    for (Index a : this->Out[v])
    {
      const Arc& arc = this->Arcs[a];
      if (arc.Residual > Spent && this->Level[arc.To] < 0)
      {
        this->Level[arc.To] = this->Level[v] + 1;
        queue.push(arc.To);
      }
    }
  }
  return this->Level[sink] >= 0;
}

double MaxFlowGraph::Push(Index v, Index sink, double limit)
{
  if (v == sink)
  {
    return limit;
  }
  for (size_t& i = this->Next[v]; i < this->Out[v].size(); ++i)
  {
    const Index a = this->Out[v][i];
    Arc& arc = this->Arcs[a];
    if (arc.Residual > Spent && this->Level[arc.To] == this->Level[v] + 1)
    {
      const double pushed = this->Push(arc.To, sink, std::min(limit, arc.Residual));
      if (pushed > 0.0)
      {
        // Infinite capacities stay infinite (inf - x = inf).
        arc.Residual -= pushed;
        this->Arcs[a ^ 1].Residual += pushed;
        return pushed;
      }
    }
  }
  return 0.0;
}

std::vector<char> MaxFlowGraph::MinCut(Index source, Index sink)
{
  const size_t n = this->Out.size();
  this->Level.assign(n, -1);
  this->Flow = 0.0;
  const double unlimited = std::numeric_limits<double>::infinity();
  while (this->Levels(source, sink))
  {
    this->Next.assign(n, 0);
    for (double pushed; (pushed = this->Push(source, sink, unlimited)) > 0.0;)
    {
      this->Flow += pushed;
    }
  }
  std::vector<char> sourceSide(n, 0);
  for (size_t v = 0; v < n; ++v)
  {
    sourceSide[v] = this->Level[v] >= 0;
  }
  return sourceSide;
}

} // namespace meshseg
