// SPDX-License-Identifier: BSD-3-Clause
// A coarse copy of a mesh by connectivity-aware vertex clustering, and the
// transfer of proxy fields back to the mesh. See meshseg/CoarseProxy.h.
#include "meshseg/CoarseProxy.h"

#include "meshseg/Parallel.h"
#include "meshseg/UnionFind.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>

namespace meshseg
{

namespace
{

/// Clusters for cube side h: cluster id per vertex (-1 for isolated ones),
/// numbered by their smallest vertex; returns the number of clusters.
Index Cluster(const TriMeshTopology& topo, const Points& V, const Eigen::RowVector3d& lo, double h,
  std::vector<Index>& cluster)
{
  const Index nv = topo.NumVertices();
  std::vector<std::int64_t> cell(static_cast<std::size_t>(nv), 0);
  for (Index v = 0; v < nv; ++v)
  {
    // 21 bits per axis: at most 2^21 cubes along an axis (h is never below
    // the extent / 2^20, see BuildCoarseProxy).
    const Eigen::RowVector3d q = (V.row(v) - lo) / h;
    cell[v] = (static_cast<std::int64_t>(q[0]) << 42) | (static_cast<std::int64_t>(q[1]) << 21) |
      static_cast<std::int64_t>(q[2]);
  }
  UnionFind sets(nv);
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    const auto& ab = topo.EdgeVertices(e);
    if (cell[ab[0]] == cell[ab[1]])
    {
      sets.Unite(ab[0], ab[1]);
    }
  }
  cluster.assign(static_cast<std::size_t>(nv), -1);
  Index count = 0;
  for (Index v = 0; v < nv; ++v)
  {
    if (topo.IsIsolated(v))
    {
      continue;
    }
    const Index r = sets.Find(v);
    cluster[v] = r == v ? count++ : cluster[r]; // r <= v: numbered already
  }
  return count;
}

/// Closest point of p on triangle (a, b, c) as barycentric weights of a, b,
/// c (the regions of Ericson, Real-Time Collision Detection, 5.1.5); returns
/// the squared distance.
double ClosestOnTriangle(const Eigen::RowVector3d& p, const Eigen::RowVector3d& a,
  const Eigen::RowVector3d& b, const Eigen::RowVector3d& c, std::array<double, 3>& w)
{
  const Eigen::RowVector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  auto result = [&](double wa, double wb, double wc) {
    w = { wa, wb, wc };
    return (p - (wa * a + wb * b + wc * c)).squaredNorm();
  };
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return result(1.0, 0.0, 0.0);
  }
  const Eigen::RowVector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return result(0.0, 1.0, 0.0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double t = d1 / (d1 - d3);
    return result(1.0 - t, t, 0.0);
  }
  const Eigen::RowVector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return result(0.0, 0.0, 1.0);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double t = d2 / (d2 - d6);
    return result(1.0 - t, 0.0, t);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return result(0.0, 1.0 - t, t);
  }
  const double denom = va + vb + vc;
  if (!(denom > 0.0))
  {
    return result(1.0, 0.0, 0.0); // degenerate: the faces kept have area > 0
  }
  const double sv = vb / denom, sw = vc / denom;
  return result(1.0 - sv - sw, sv, sw);
}

} // namespace

CoarseProxy BuildCoarseProxy(
  const TriMeshTopology& topo, const Points& V, Index targetFaces, const ProgressCallback& progress)
{
  if (targetFaces < 8)
  {
    throw Error("BuildCoarseProxy: targetFaces must be >= 8 (got " + std::to_string(targetFaces) + ")");
  }
  const Index nv = topo.NumVertices();
  if (V.rows() != nv)
  {
    throw Error("BuildCoarseProxy: V has " + std::to_string(V.rows()) + " rows for " +
      std::to_string(nv) + " vertices");
  }
  CoarseProxy proxy;
  proxy.ProxyVertexOf.assign(static_cast<std::size_t>(nv), -1);
  Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::RowVector3d hi = -lo;
  for (Index v = 0; v < nv; ++v)
  {
    if (!topo.IsIsolated(v))
    {
      lo = lo.cwiseMin(V.row(v));
      hi = hi.cwiseMax(V.row(v));
    }
  }
  const double area = topo.TotalArea();
  if (!(hi.x() >= lo.x()) || !(area > 0.0))
  {
    return proxy; // no face of positive area: an empty proxy
  }
  ReportProgress(progress, 0.0);
  // A cube crossed by a surface holds on average about 1.5 h^2 of it (the
  // mean projected area of a unit cube), hence the first guess; the count
  // then corrects h (clusters scale as 1 / h^2).
  const double wanted = std::max<double>(4.0, 0.5 * targetFaces);
  const double minSide = (hi - lo).maxCoeff() / double(1 << 20);
  double h = std::max(std::sqrt(1.5 * area / wanted), minSide);
  std::vector<Index> cluster;
  Index count = Cluster(topo, V, lo, h, cluster);
  for (int pass = 0; pass < 5 && std::abs(count - wanted) > 0.05 * wanted; ++pass)
  {
    ReportProgress(progress, 0.1 * (pass + 1));
    h = std::max(h * std::sqrt(count / wanted), minSide);
    count = Cluster(topo, V, lo, h, cluster);
  }
  proxy.CellSize = h;
  ReportProgress(progress, 0.6);

  // Proxy vertices at the members' area-weighted centroids, each standing
  // for the member nearest to it.
  const Eigen::VectorXd& vertexArea = topo.VertexAreas();
  Points centroid = Points::Zero(count, 3);
  std::vector<double> weight(static_cast<std::size_t>(count), 0.0);
  for (Index v = 0; v < nv; ++v)
  {
    if (cluster[v] >= 0)
    {
      // A small floor keeps zero-area vertices from giving 0 / 0.
      const double w = vertexArea[v] + 1e-300;
      centroid.row(cluster[v]) += w * V.row(v);
      weight[cluster[v]] += w;
    }
  }
  std::vector<double> best(static_cast<std::size_t>(count), std::numeric_limits<double>::infinity());
  proxy.MeshVertexOf.assign(static_cast<std::size_t>(count), -1);
  for (Index v = 0; v < nv; ++v)
  {
    const Index c = cluster[v];
    if (c >= 0)
    {
      const double d = (V.row(v) - centroid.row(c) / weight[c]).squaredNorm();
      if (d < best[c]) // increasing v: ties keep the smaller id
      {
        best[c] = d;
        proxy.MeshVertexOf[c] = v;
      }
    }
  }
  proxy.V.resize(count, 3);
  for (Index c = 0; c < count; ++c)
  {
    proxy.V.row(c) = centroid.row(c) / weight[c];
  }
  proxy.ProxyVertexOf = cluster;
  ReportProgress(progress, 0.8);

  // Proxy faces: one per set of three clusters, in face order.
  const Triangles& F = topo.OrientedFaces();
  struct Candidate
  {
    std::array<Index, 3> Key;
    Index Face;
  };
  std::vector<Candidate> candidates;
  for (Index f = 0; f < topo.NumFaces(); ++f)
  {
    const Index a = cluster[F(f, 0)], b = cluster[F(f, 1)], c = cluster[F(f, 2)];
    if (a != b && b != c && a != c)
    {
      std::array<Index, 3> key = { a, b, c };
      std::sort(key.begin(), key.end());
      candidates.push_back({ key, f });
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return x.Key != y.Key ? x.Key < y.Key : x.Face < y.Face;
  });
  std::vector<Index> kept;
  const double minArea = 1e-12 * h * h;
  for (std::size_t i = 0; i < candidates.size(); ++i)
  {
    if (i > 0 && candidates[i].Key == candidates[i - 1].Key)
    {
      continue;
    }
    const Index f = candidates[i].Face;
    const Eigen::RowVector3d p0 = proxy.V.row(cluster[F(f, 0)]);
    const Eigen::RowVector3d e1 = proxy.V.row(cluster[F(f, 1)]) - p0;
    const Eigen::RowVector3d e2 = proxy.V.row(cluster[F(f, 2)]) - p0;
    if (0.5 * e1.cross(e2).norm() > minArea)
    {
      kept.push_back(f);
    }
  }
  std::sort(kept.begin(), kept.end());
  proxy.F.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      proxy.F(static_cast<Eigen::Index>(i), k) = cluster[F(kept[i], k)];
    }
  }
  ReportProgress(progress, 1.0);
  return proxy;
}

std::vector<double> TransferToMesh(const CoarseProxy& proxy, const TriMeshTopology& topo,
  const Points& V, const std::vector<double>& values, int threads)
{
  const Index nv = topo.NumVertices();
  const Index np = static_cast<Index>(proxy.V.rows());
  if (V.rows() != nv || static_cast<Index>(proxy.ProxyVertexOf.size()) != nv ||
    static_cast<Index>(values.size()) != np)
  {
    throw Error("TransferToMesh: sizes do not match (mesh " + std::to_string(nv) + " vertices, " +
      std::to_string(V.rows()) + " positions; proxy " + std::to_string(np) + " vertices, " +
      std::to_string(values.size()) + " values)");
  }
  // Proxy faces around each proxy vertex (CSR, in face order).
  std::vector<Index> offsets(static_cast<std::size_t>(np) + 1, 0);
  for (Eigen::Index f = 0; f < proxy.F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++offsets[proxy.F(f, k) + 1];
    }
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<Index> faces(static_cast<std::size_t>(offsets.back()));
  {
    std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
    for (Eigen::Index f = 0; f < proxy.F.rows(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        faces[fill[proxy.F(f, k)]++] = static_cast<Index>(f);
      }
    }
  }
  std::vector<double> out(static_cast<std::size_t>(nv), 0.0);
  std::vector<char> known(static_cast<std::size_t>(nv), 0);
  ParallelFor(nv, 1 << 14, threads, [&](const ParallelChunk& chunk) {
    for (Index v = chunk.Begin; v < chunk.End; ++v)
    {
      const Index p = proxy.ProxyVertexOf[v];
      if (p < 0)
      {
        continue;
      }
      double bestDist = std::numeric_limits<double>::infinity();
      for (Index i = offsets[p]; i < offsets[p + 1]; ++i)
      {
        const Index f = faces[i];
        std::array<double, 3> w;
        const double d = ClosestOnTriangle(V.row(v), proxy.V.row(proxy.F(f, 0)),
          proxy.V.row(proxy.F(f, 1)), proxy.V.row(proxy.F(f, 2)), w);
        if (d < bestDist)
        {
          bestDist = d;
          out[v] = w[0] * values[proxy.F(f, 0)] + w[1] * values[proxy.F(f, 1)] +
            w[2] * values[proxy.F(f, 2)];
        }
      }
      known[v] = offsets[p] < offsets[p + 1] ? 1 : 0;
    }
  });
  std::vector<Index> frontier;
  for (Index v = 0; v < nv; ++v)
  {
    if (known[v])
    {
      frontier.push_back(v);
    }
  }
  // Vertices of clusters without faces: breadth-first from the known ones,
  // in rounds, each taking the value of its smallest known neighbour id.
  std::vector<Index> next;
  while (!frontier.empty())
  {
    next.clear();
    for (Index v : frontier)
    {
      for (Index u : topo.OneRing(v))
      {
        if (!known[u] && proxy.ProxyVertexOf[u] >= 0)
        {
          known[u] = 2; // reached this round
          next.push_back(u);
        }
      }
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    for (Index u : next)
    {
      Index from = -1;
      for (Index w : topo.OneRing(u))
      {
        if (known[w] == 1 && (from < 0 || w < from))
        {
          from = w;
        }
      }
      out[u] = out[from];
    }
    for (Index u : next)
    {
      known[u] = 1;
    }
    frontier.swap(next);
  }
  return out;
}

} // namespace meshseg
