// SPDX-License-Identifier: BSD-3-Clause
// Average geodesic distance and feature points (Jiao, Zhang, Wu 2015, sec. 3.1).
// See meshseg/FeaturePoints.h for the definitions and the choices made.
#include "meshseg/FeaturePoints.h"

#include "meshseg/ShortestPaths.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <string>

namespace meshseg
{

namespace
{

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Fields kept in memory for the Voronoi weighting up to this many bytes;
/// beyond, they are recomputed (see FeaturePoints.h).
constexpr std::size_t kFieldBudgetBytes = std::size_t(256) << 20;

/// Share of the progress range of Sampled mode given to the sampling (the
/// rest goes to the distance fields).
constexpr double kSamplingShare = 0.2;

/// Vertices of the components that have faces, as CSR by component.
struct ComponentLists
{
  std::vector<Index> Offsets;  // NumComponents + 1
  std::vector<Index> Vertices; // sorted by id within each component
  std::vector<double> Area;    // sum of vertex areas (0 for isolated)
  std::vector<char> HasFaces;
  Index NumComponents = 0;
  Index Size(Index c) const { return Offsets[c + 1] - Offsets[c]; }
  const Index* Begin(Index c) const { return Vertices.data() + Offsets[c]; }
};

ComponentLists BuildComponentLists(const TriMeshTopology& topo)
{
  ComponentLists cl;
  const Index nv = topo.NumVertices();
  const Index nc = topo.NumComponents();
  const std::vector<Index>& comp = topo.VertexComponents();
  const Eigen::VectorXd& area = topo.VertexAreas();
  cl.NumComponents = nc;
  cl.Offsets.assign(static_cast<size_t>(nc) + 1, 0);
  cl.Area.assign(nc, 0.0);
  cl.HasFaces.assign(nc, 0);
  for (Index v = 0; v < nv; ++v)
  {
    ++cl.Offsets[comp[v] + 1];
    cl.Area[comp[v]] += area[v];
    if (!topo.IsIsolated(v))
    {
      cl.HasFaces[comp[v]] = 1;
    }
  }
  for (Index c = 0; c < nc; ++c)
  {
    cl.Offsets[c + 1] += cl.Offsets[c];
  }
  cl.Vertices.resize(nv);
  std::vector<Index> fill(cl.Offsets.begin(), cl.Offsets.end() - 1);
  for (Index v = 0; v < nv; ++v)
  {
    cl.Vertices[fill[comp[v]]++] = v; // increasing v: sorted within components
  }
  return cl;
}

/// Integration weight of vertex v: its area, or 1 in a component whose
/// vertex areas are all zero (degenerate faces only).
inline double Weight(const Eigen::VectorXd& area, const ComponentLists& cl, Index c, Index v)
{
  return cl.Area[c] > 0.0 ? area[v] : 1.0;
}

void ValidateOptions(const FeaturePointOptions& o)
{
  if (o.Mode != AverageGeodesicMode::All && o.Mode != AverageGeodesicMode::Sampled)
  {
    throw Error("ComputeFeaturePoints: unknown AverageGeodesicMode");
  }
  if (o.Mode == AverageGeodesicMode::Sampled && o.NumberOfSamples < 1)
  {
    throw Error("ComputeFeaturePoints: NumberOfSamples must be >= 1 (got " +
      std::to_string(o.NumberOfSamples) + ")");
  }
  if (o.ProxyFaces < 0 || (o.ProxyFaces > 0 && o.ProxyFaces < 8))
  {
    throw Error("ComputeFeaturePoints: ProxyFaces must be 0 (off) or >= 8 (got " +
      std::to_string(o.ProxyFaces) + ")");
  }
  if (o.Method != GeodesicMethod::Exact && o.Method != GeodesicMethod::Heat &&
    o.Method != GeodesicMethod::Dijkstra)
  {
    throw Error("ComputeFeaturePoints: unknown GeodesicMethod");
  }
}

/// Mode All: A(p) = sum_q w_q d_p(q) / sum_q w_q with one solve per vertex;
/// the i-th vertex of every component is solved in the same call.
void AverageAll(GeodesicSolver& solver, const ComponentLists& cl, FeaturePointResult& out,
  const ProgressCallback& progress)
{
  const TriMeshTopology& topo = solver.Topology();
  const Eigen::VectorXd& area = topo.VertexAreas();
  Index rounds = 0;
  for (Index c = 0; c < cl.NumComponents; ++c)
  {
    if (cl.HasFaces[c])
    {
      rounds = std::max(rounds, cl.Size(c));
      out.SampleVertices.insert(out.SampleVertices.end(), cl.Begin(c), cl.Begin(c) + cl.Size(c));
    }
  }
  std::sort(out.SampleVertices.begin(), out.SampleVertices.end());
  std::vector<Index> sources;
  std::vector<Index> sourceComp;
  std::vector<double> d;
  for (Index i = 0; i < rounds; ++i)
  {
    ReportProgress(progress, static_cast<double>(i) / rounds);
    sources.clear();
    sourceComp.clear();
    for (Index c = 0; c < cl.NumComponents; ++c)
    {
      if (cl.HasFaces[c] && i < cl.Size(c))
      {
        sources.push_back(cl.Begin(c)[i]);
        sourceComp.push_back(c);
      }
    }
    solver.Compute(sources, d);
    for (size_t j = 0; j < sources.size(); ++j)
    {
      const Index c = sourceComp[j];
      double sum = 0.0, wsum = 0.0;
      for (const Index* q = cl.Begin(c); q != cl.Begin(c) + cl.Size(c); ++q)
      {
        if (std::isfinite(d[*q])) // see FeaturePoints.h: non-finite terms left out
        {
          const double w = Weight(area, cl, c, *q);
          sum += w * d[*q];
          wsum += w;
        }
      }
      out.AverageGeodesicDistance[sources[j]] = wsum > 0.0 ? sum / wsum : 0.0;
    }
  }
}

/// Edge-graph distances for farthest-point sampling, updated incrementally:
/// each new source relaxes only the vertices it is nearer to than every
/// source before it, so k samples cost about #V log k relaxations in all.
class IncrementalDijkstra
{
public:
  explicit IncrementalDijkstra(const TriMeshTopology& topo)
    : Topo(topo)
    , Graph(ArcGraph::OneRings(topo))
    , Search(topo.NumVertices())
  {
  }
  void Add(Index source)
  {
    this->Search.AddSource(source);
    const std::vector<Index>& ringEdges = this->Topo.OneRingEdgeIds();
    this->Search.Run(
      this->Graph, [&](Index, Index arc) { return this->Topo.EdgeLength(ringEdges[arc]); },
      [](Index, const PathCost&) { return true; });
  }
  const std::vector<double>& Distances() const { return this->Search.Costs(); }

private:
  const TriMeshTopology& Topo;
  ArcGraph Graph;
  ShortestPathSearch Search;
};

/// Mode Sampled: farthest-point samples, Voronoi-area weights, symmetry.
void AverageSampled(GeodesicSolver& solver, const Points& V, const ComponentLists& cl, int k,
  FeaturePointResult& out, const ProgressCallback& progress)
{
  const TriMeshTopology& topo = solver.Topology();
  const Eigen::VectorXd& area = topo.VertexAreas();
  const Index nv = topo.NumVertices();
  const std::vector<Index>& comp = topo.VertexComponents();

  // argmax over a component of a field, ties by id; -1 when the maximum is
  // not > 0 (every vertex is on a sample).
  auto farthest = [&](Index c, const std::vector<double>& f) {
    double best = -1.0;
    Index arg = -1;
    for (const Index* q = cl.Begin(c); q != cl.Begin(c) + cl.Size(c); ++q)
    {
      if (f[*q] > best)
      {
        best = f[*q];
        arg = *q;
      }
    }
    return best > 0.0 ? arg : Index(-1);
  };

  // 1. Farthest-point sampling by edge-graph distance (see FeaturePoints.h):
  //    start per component at the vertex nearest to its area-weighted
  //    centroid, first sample = farthest from it, then farthest from all.
  std::vector<Index> want(cl.NumComponents, 0);
  Index rounds = 0;
  IncrementalDijkstra fromStart(topo);
  for (Index c = 0; c < cl.NumComponents; ++c)
  {
    if (!cl.HasFaces[c])
    {
      continue;
    }
    want[c] = std::min<Index>(k, cl.Size(c));
    rounds = std::max(rounds, want[c]);
    Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
    double wsum = 0.0;
    for (const Index* q = cl.Begin(c); q != cl.Begin(c) + cl.Size(c); ++q)
    {
      const double w = Weight(area, cl, c, *q);
      centroid += w * V.row(*q);
      wsum += w;
    }
    centroid /= wsum;
    double best = kInf;
    Index start = -1;
    for (const Index* q = cl.Begin(c); q != cl.Begin(c) + cl.Size(c); ++q)
    {
      const double e = (V.row(*q) - centroid).squaredNorm();
      if (e < best)
      {
        best = e;
        start = *q;
      }
    }
    fromStart.Add(start);
  }
  if (rounds == 0)
  {
    return; // only isolated vertices
  }
  ReportProgress(progress, 0.0);
  // sets[i]: the samples of round i, one per component that still samples;
  // sampleOf[i * nc + c]: the vertex of sample i of component c (-1 if none).
  std::vector<std::vector<Index>> sets;
  std::vector<Index> sampleOf;
  {
    IncrementalDijkstra fromSamples(topo);
    std::vector<Index> next(cl.NumComponents, -1);
    for (Index c = 0; c < cl.NumComponents; ++c)
    {
      if (want[c] > 0)
      {
        next[c] = farthest(c, fromStart.Distances());
        if (next[c] < 0)
        {
          next[c] = cl.Begin(c)[0]; // all at distance 0 from the start
        }
      }
    }
    for (Index i = 0; i < rounds; ++i)
    {
      ReportProgress(progress, kSamplingShare * i / rounds);
      std::vector<Index> set;
      sampleOf.resize(sampleOf.size() + cl.NumComponents, -1);
      for (Index c = 0; c < cl.NumComponents; ++c)
      {
        if (next[c] >= 0)
        {
          set.push_back(next[c]);
          sampleOf[static_cast<std::size_t>(i) * cl.NumComponents + c] = next[c];
          out.SampleVertices.push_back(next[c]);
          fromSamples.Add(next[c]);
        }
      }
      if (set.empty())
      {
        sampleOf.resize(sampleOf.size() - cl.NumComponents);
        break;
      }
      sets.push_back(std::move(set));
      for (Index c = 0; c < cl.NumComponents; ++c)
      {
        next[c] = (next[c] >= 0 && i + 1 < want[c]) ? farthest(c, fromSamples.Distances()) : -1;
      }
    }
  }
  const Index roundsRun = static_cast<Index>(sets.size());

  // 2. The samples' distance fields with the solver's method, all at once
  //    (Heat solves them in blocks). label: index of the nearest sample
  //    (strict improvement, so ties go to the earlier sample).
  const std::size_t fieldBytes = sizeof(float) * static_cast<std::size_t>(roundsRun) * nv;
  const bool keepFields = fieldBytes <= kFieldBudgetBytes;
  std::vector<double> minDist(nv, kInf);
  std::vector<Index> label(nv, -1);
  std::vector<float> fields;
  if (keepFields)
  {
    fields.resize(static_cast<std::size_t>(roundsRun) * nv);
  }
  auto inSet = [&](std::size_t i, Index v) {
    return !topo.IsIsolated(v) && sampleOf[i * cl.NumComponents + comp[v]] >= 0;
  };
  // Progress: sampling, then the fields (two passes when not kept).
  const double share = (1.0 - kSamplingShare) * (keepFields ? 1.0 : 0.5);
  solver.ComputeMany(
    sets,
    [&](std::size_t i, const std::vector<double>& d) {
      for (Index v = 0; v < nv; ++v)
      {
        if (!inSet(i, v))
        {
          continue;
        }
        if (keepFields)
        {
          fields[i * nv + v] = static_cast<float>(d[v]);
        }
        if (d[v] < minDist[v])
        {
          minDist[v] = d[v];
          label[v] = static_cast<Index>(i);
        }
      }
    },
    [&progress, share](double x) { return progress ? progress(kSamplingShare + share * x) : true; });

  // 3. Voronoi-cell weights w[i * nc + c].
  std::vector<double> w(static_cast<std::size_t>(roundsRun) * cl.NumComponents, 0.0);
  for (Index v = 0; v < nv; ++v)
  {
    if (!topo.IsIsolated(v) && label[v] >= 0)
    {
      w[static_cast<std::size_t>(label[v]) * cl.NumComponents + comp[v]] +=
        Weight(area, cl, comp[v], v);
    }
  }

  // 4. A(p) = sum_s w_s d_s(p) / sum_s w_s (non-finite terms left out).
  std::vector<double> sum(nv, 0.0), wsum(nv, 0.0);
  auto accumulate = [&](std::size_t i, const float* f, const double* d) {
    for (Index v = 0; v < nv; ++v)
    {
      if (!inSet(i, v))
      {
        continue;
      }
      const std::size_t key = i * cl.NumComponents + comp[v];
      const double dv = f ? static_cast<double>(f[v]) : d[v];
      if (std::isfinite(dv))
      {
        sum[v] += w[key] * dv;
        wsum[v] += w[key];
      }
    }
  };
  if (keepFields)
  {
    for (Index i = 0; i < roundsRun; ++i)
    {
      accumulate(static_cast<std::size_t>(i), fields.data() + static_cast<std::size_t>(i) * nv, nullptr);
    }
  }
  else
  {
    solver.ComputeMany(
      sets,
      [&](std::size_t i, const std::vector<double>& d) { accumulate(i, nullptr, d.data()); },
      [&progress, share](double x) {
        return progress ? progress(kSamplingShare + share * (1.0 + x)) : true;
      });
  }
  for (Index v = 0; v < nv; ++v)
  {
    out.AverageGeodesicDistance[v] = wsum[v] > 0.0 ? sum[v] / wsum[v] : 0.0;
  }
}

} // namespace

bool UsesCoarseProxy(Index numFaces, const FeaturePointOptions& options)
{
  return options.ProxyFaces > 0 && static_cast<long long>(numFaces) > 2LL * options.ProxyFaces;
}

std::vector<double> NormalizedPerComponent(const TriMeshTopology& topo, const std::vector<double>& A)
{
  const Index nv = topo.NumVertices();
  const std::vector<Index>& comp = topo.VertexComponents();
  std::vector<double> lo(topo.NumComponents(), kInf), hi(topo.NumComponents(), -kInf);
  for (Index v = 0; v < nv; ++v)
  {
    if (!topo.IsIsolated(v))
    {
      lo[comp[v]] = std::min(lo[comp[v]], A[v]);
      hi[comp[v]] = std::max(hi[comp[v]], A[v]);
    }
  }
  std::vector<double> normalized(static_cast<std::size_t>(nv), 0.0);
  for (Index v = 0; v < nv; ++v)
  {
    const Index c = comp[v];
    if (!topo.IsIsolated(v) && hi[c] > lo[c])
    {
      normalized[v] = (A[v] - lo[c]) / (hi[c] - lo[c]);
    }
  }
  return normalized;
}

std::vector<unsigned char> StrictLocalMaxima(const TriMeshTopology& topo, const std::vector<double>& A)
{
  const Index nv = topo.NumVertices();
  std::vector<unsigned char> maxima(static_cast<std::size_t>(nv), 0);
  std::vector<char> visited(static_cast<std::size_t>(nv), 0);
  std::vector<Index> plateau;
  for (Index v = 0; v < nv; ++v)
  {
    if (topo.IsIsolated(v) || visited[v])
    {
      continue;
    }
    bool isMax = true;
    bool tie = false;
    for (Index u : topo.OneRing(v))
    {
      if (A[u] > A[v])
      {
        isMax = false;
        break;
      }
      tie = tie || A[u] == A[v];
    }
    if (!isMax || !tie)
    {
      maxima[v] = isMax ? 1 : 0;
      continue;
    }
    // Flood the plateau of A[v] from v (its smallest id, as v is the first
    // of its vertices met); it is a maximum if no neighbour is larger.
    plateau.assign(1, v);
    visited[v] = 1;
    for (std::size_t i = 0; i < plateau.size(); ++i)
    {
      for (Index u : topo.OneRing(plateau[i]))
      {
        if (A[u] > A[v])
        {
          isMax = false;
        }
        else if (A[u] == A[v] && !visited[u])
        {
          visited[u] = 1;
          plateau.push_back(u);
        }
      }
    }
    maxima[v] = isMax ? 1 : 0;
  }
  return maxima;
}

FeaturePointResult ComputeFeaturePoints(const Points& V, const Triangles& F,
  const FeaturePointOptions& options, const ProgressCallback& progress)
{
  ValidateOptions(options);
  ReportProgress(progress, 0.0);
  if (UsesCoarseProxy(static_cast<Index>(F.rows()), options))
  {
    const TriMeshTopology topo(V, F);
    return ComputeFeaturePointsOnProxy(topo, V, options, progress);
  }
  // The solver's set-up (the heat method's factorisations) reports the
  // first third.
  GeodesicSolver solver(V, F, options.Method, options.NumberOfThreads, SubRange(progress, 0.0, 1.0 / 3.0));
  return ComputeFeaturePoints(solver, V, options, SubRange(progress, 1.0 / 3.0, 1.0));
}

FeaturePointResult ComputeFeaturePoints(GeodesicSolver& solver, const Points& V,
  const FeaturePointOptions& options, const ProgressCallback& progress)
{
  ValidateOptions(options);
  const TriMeshTopology& topo = solver.Topology();
  const Index nv = topo.NumVertices();
  if (V.rows() != nv)
  {
    throw Error("ComputeFeaturePoints: V has " + std::to_string(V.rows()) +
      " rows but the solver was built for " + std::to_string(nv) + " vertices");
  }
  if (!V.allFinite())
  {
    throw Error("ComputeFeaturePoints: V has non-finite coordinates");
  }
  FeaturePointResult out;
  out.AverageGeodesicDistance.assign(nv, 0.0);
  out.NormalizedAverageGeodesicDistance.assign(nv, 0.0);
  out.FeaturePoint.assign(nv, 0);
  const ComponentLists cl = BuildComponentLists(topo);

  if (options.Mode == AverageGeodesicMode::All)
  {
    AverageAll(solver, cl, out, progress);
  }
  else
  {
    AverageSampled(solver, V, cl, options.NumberOfSamples, out, progress);
  }

  out.NormalizedAverageGeodesicDistance = NormalizedPerComponent(topo, out.AverageGeodesicDistance);
  out.FeaturePoint = StrictLocalMaxima(topo, out.AverageGeodesicDistance);
  ReportProgress(progress, 1.0);
  return out;
}

} // namespace meshseg
