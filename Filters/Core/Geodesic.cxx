// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Geodesic.h"

#include "meshseg/DijkstraGeodesic.h"
#include "meshseg/ExactGeodesic.h"

#include "meshseg/HeatGeodesic.h"

#include <algorithm>
#include <exception>
#include <string>
#include <thread>
#include <numeric>

namespace meshseg
{

namespace
{

/// The one-ring neighbour u of v with usable(u) that minimises
/// d(u) + |uv| (ties: the smaller u), or -1 when there is none.
template <typename Usable>
Index BestNeighbour(
  const TriMeshTopology& topo, const std::vector<double>& distance, Index v, Usable&& usable)
{
  double best = std::numeric_limits<double>::infinity();
  Index bestU = -1;
  const IndexRange ring = topo.OneRing(v);
  const IndexRange edges = topo.OneRingEdges(v);
  for (Index i = 0; i < ring.size(); ++i)
  {
    const Index u = ring[i];
    if (!usable(u))
    {
      continue;
    }
    const double c = distance[u] + topo.EdgeLength(edges[i]);
    if (c < best)
    {
      best = c;
      bestU = u;
    }
  }
  return bestU;
}

/// The nearest source of each vertex from a heat distance field, by label
/// propagation in increasing distance order (see Geodesic.h); -1 where the
/// distance is infinite.
std::vector<Index> NearestSourceLabels(const TriMeshTopology& topo,
  const std::vector<Index>& sources, const std::vector<double>& distance)
{
  const Index nv = topo.NumVertices();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Index> label(nv, -1);
  for (size_t i = 0; i < sources.size(); ++i)
  {
    if (label[sources[i]] < 0)
    {
      label[sources[i]] = static_cast<Index>(i);
    }
  }
  std::vector<Index> order;
  order.reserve(nv);
  for (Index v = 0; v < nv; ++v)
  {
    if (distance[v] < inf)
    {
      order.push_back(v);
    }
  }
  std::sort(order.begin(), order.end(), [&distance](Index a, Index b) {
    return distance[a] < distance[b] || (distance[a] == distance[b] && a < b);
  });
  std::vector<char> visited(nv, 0);
  for (Index v : order)
  {
    visited[v] = 1;
    if (label[v] >= 0)
    {
      continue; // a source
    }
    const Index u =
      BestNeighbour(topo, distance, v, [&](Index w) { return visited[w] && label[w] >= 0; });
    label[v] = u >= 0 ? label[u] : -2; // -2: decided below
  }
  // Vertices with no visited labelled neighbour (the heat distance is not
  // exactly monotone along edges): grow labels into them from labelled
  // neighbours, one ring per pass (such vertices are rare and local).
  bool changed = true;
  while (changed)
  {
    changed = false;
    for (Index v : order)
    {
      if (label[v] != -2)
      {
        continue;
      }
      const Index u = BestNeighbour(topo, distance, v, [&](Index w) { return label[w] >= 0; });
      if (u >= 0)
      {
        label[v] = label[u];
        changed = true;
      }
    }
  }
  for (Index v = 0; v < nv; ++v)
  {
    if (!(distance[v] < inf))
    {
      label[v] = -1;
    }
  }
  return label;
}

} // namespace

GeodesicSolver::GeodesicSolver(const Points& points, const Triangles& F, GeodesicMethod method,
  int threads, const ProgressCallback& progress)
  : Kind(method)
  , V(points)
  , OwnedTopology(std::make_unique<TriMeshTopology>(points, F))
  , Topo(OwnedTopology.get())
{
  this->Build(F, threads, progress);
}

GeodesicSolver::GeodesicSolver(const TriMeshTopology& topology, const Points& points,
  const Triangles& F, GeodesicMethod method, int threads, const ProgressCallback& progress)
  : Kind(method)
  , V(points)
  , Topo(&topology)
{
  if (points.rows() != topology.NumVertices())
  {
    throw Error("GeodesicSolver: the points do not match the topology");
  }
  this->Build(F, threads, progress);
}

void GeodesicSolver::Build(const Triangles& F, int threads, const ProgressCallback& progress)
{
  if (threads < 0)
  {
    throw Error("GeodesicSolver: threads must be >= 0 (0 = automatic), got " +
      std::to_string(threads));
  }
  this->Threads = ResolveThreadCount(threads);
  switch (this->Kind)
  {
    case GeodesicMethod::Dijkstra:
      Dijkstra = std::make_unique<DijkstraGeodesicSolver>(*Topo, V);
      break;
    case GeodesicMethod::Exact:
      Exact = std::make_unique<ExactGeodesicSolver>(*Topo, V);
      break;
    case GeodesicMethod::Heat:
    {
      HeatGeodesicOptions options;
      options.NumberOfThreads = this->Threads;
      Heat = std::make_unique<HeatGeodesicSolver>(V, F, options, progress);
      break;
    }
    default:
      throw Error("unknown geodesic method");
  }
}

GeodesicSolver::~GeodesicSolver() = default;

void GeodesicSolver::Compute(const std::vector<Index>& sources, std::vector<double>& distance,
  std::vector<Index>* nearestSource, double maxDistance, ProgressCallback progress)
{
  const Index nv = Topo->NumVertices();
  ValidateGeodesicQuery(sources, nv, maxDistance);
  if (Dijkstra)
  {
    Dijkstra->Compute(sources, distance, nearestSource, maxDistance, progress);
    return;
  }
  if (Exact)
  {
    Exact->Compute(sources, maxDistance, distance, nearestSource, progress);
    return;
  }
  ReportProgress(progress, 0.0);
  Heat->Compute(sources, distance);
  ReportProgress(progress, 0.8);
  const double inf = std::numeric_limits<double>::infinity();
  for (double& d : distance)
  {
    if (!(d <= maxDistance))
    {
      d = inf;
    }
  }
  if (nearestSource)
  {
    *nearestSource = NearestSourceLabels(*Topo, sources, distance);
  }
  ReportProgress(progress, 1.0);
}

void GeodesicSolver::ComputeMany(const std::vector<std::vector<Index>>& sourceSets,
  const std::function<void(std::size_t, const std::vector<double>&)>& consume,
  ProgressCallback progress)
{
  const Index nv = Topo->NumVertices();
  const double inf = std::numeric_limits<double>::infinity();
  for (const std::vector<Index>& sources : sourceSets)
  {
    ValidateGeodesicQuery(sources, nv, inf);
  }
  const std::size_t n = sourceSets.size();
  ReportProgress(progress, 0.0);
  if (Heat)
  {
    // Groups of `Threads` blocks of kBlock sets; the blocks of a group are
    // solved concurrently, then handed out in order.
    constexpr std::size_t kBlock = 16;
    const std::size_t threads = static_cast<std::size_t>(this->Threads);
    std::vector<std::vector<std::vector<Index>>> blocks(threads);
    std::vector<std::vector<std::vector<double>>> results(threads);
    std::vector<std::exception_ptr> failed(threads);
    for (std::size_t first = 0; first < n; first += kBlock * threads)
    {
      std::size_t used = 0;
      for (std::size_t t = 0; t < threads; ++t)
      {
        const std::size_t lo = std::min(n, first + t * kBlock);
        const std::size_t hi = std::min(n, lo + kBlock);
        blocks[t].assign(sourceSets.begin() + static_cast<std::ptrdiff_t>(lo),
          sourceSets.begin() + static_cast<std::ptrdiff_t>(hi));
        used += hi > lo ? 1 : 0;
      }
      auto solve = [this, &blocks, &results, &failed](std::size_t t) {
        try
        {
          this->Heat->ComputeMany(blocks[t], results[t]);
        }
        catch (...)
        {
          failed[t] = std::current_exception();
        }
      };
      std::vector<std::thread> workers;
      for (std::size_t t = 1; t < used; ++t)
      {
        workers.emplace_back(solve, t);
      }
      solve(0);
      for (std::thread& w : workers)
      {
        w.join();
      }
      for (std::size_t t = 0; t < used; ++t)
      {
        if (failed[t])
        {
          std::rethrow_exception(failed[t]);
        }
        for (std::size_t k = 0; k < results[t].size(); ++k)
        {
          consume(first + t * kBlock + k, results[t][k]);
        }
      }
      ReportProgress(progress, static_cast<double>(std::min(n, first + kBlock * threads)) / n);
    }
    ReportProgress(progress, 1.0);
    return;
  }
  std::vector<double> distance;
  for (std::size_t j = 0; j < n; ++j)
  {
    this->Compute(sourceSets[j], distance);
    consume(j, distance);
    ReportProgress(progress, static_cast<double>(j + 1) / n);
  }
}

} // namespace meshseg
