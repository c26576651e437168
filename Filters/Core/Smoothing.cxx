// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Smoothing.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace meshseg
{
namespace
{
/// Per vertex, whether it is on a boundary or non-manifold edge: such
/// vertices stay, so that holes and rims keep their place.
std::vector<char> BoundaryVertices(const TriMeshTopology& topo)
{
  std::vector<char> out(static_cast<std::size_t>(topo.NumVertices()), 0);
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    if (topo.EdgeFaces(e).size() != 2)
    {
      out[topo.EdgeVertices(e)[0]] = 1;
      out[topo.EdgeVertices(e)[1]] = 1;
    }
  }
  return out;
}

/// The mean of the one-ring neighbours of v in x (v must have some).
Eigen::RowVector3d RingMean(const TriMeshTopology& topo, const Points& x, Index v)
{
  const IndexRange ring = topo.OneRing(v);
  Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
  for (Index u : ring)
  {
    mean += x.row(u);
  }
  return mean / static_cast<double>(ring.size());
}

/// x += step * (mean of the one ring - x) at every interior vertex at once.
void UmbrellaStep(const TriMeshTopology& topo, const std::vector<char>& boundary, double step, const Points& x,
  Points& out)
{
  out = x;
  for (Index v = 0; v < topo.NumVertices(); ++v)
  {
    if (topo.OneRing(v).empty() || boundary[v])
    {
      continue;
    }
    out.row(v) = x.row(v) + step * (RingMean(topo, x, v) - x.row(v));
  }
}
} // namespace

double EstimateNoise(const TriMeshTopology& topo, const Points& V)
{
  const std::vector<char> boundary = BoundaryVertices(topo);
  double edges = 0.0;
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    edges += topo.EdgeLength(e);
  }
  const double h = topo.NumEdges() > 0 ? edges / static_cast<double>(topo.NumEdges()) : 0.0;
  // d: each vertex's normal offset from its one-ring mean (NaN where not
  // defined); then its deviation from the neighbours' mean offset.
  const Index nv = topo.NumVertices();
  std::vector<double> d(static_cast<std::size_t>(nv), std::nan(""));
  for (Index v = 0; v < nv; ++v)
  {
    if (topo.OneRing(v).empty() || boundary[v])
    {
      continue;
    }
    d[v] = (V.row(v) - RingMean(topo, V, v)).dot(topo.VertexNormals().row(v));
  }
  // Flat faces split into triangles (CAD meshes) make exactly coplanar
  // neighbours, which noise never does; their creases are no noise.
  Index interior = 0, flat = 0;
  for (Index e = 0; e < topo.NumEdges(); ++e)
  {
    const IndexRange ef = topo.EdgeFaces(e);
    if (ef.size() == 2)
    {
      ++interior;
      flat += topo.FaceNormals().row(ef[0]).dot(topo.FaceNormals().row(ef[1])) > 1.0 - 1e-12 ? 1 : 0;
    }
  }
  if (flat > interior / 100)
  {
    return 0.0;
  }
  std::vector<double> deviation;
  for (Index v = 0; v < nv; ++v)
  {
    if (std::isnan(d[v]))
    {
      continue;
    }
    double sum = 0.0;
    int count = 0;
    for (Index u : topo.OneRing(v))
    {
      if (!std::isnan(d[u]))
      {
        sum += d[u];
        ++count;
      }
    }
    if (count > 0)
    {
      deviation.push_back(std::abs(d[v] - sum / count));
    }
  }
  if (deviation.empty() || !(h > 0.0))
  {
    return 0.0;
  }
  std::nth_element(deviation.begin(), deviation.begin() + deviation.size() / 2, deviation.end());
  return deviation[deviation.size() / 2] / h;
}

Points TaubinSmooth(const TriMeshTopology& topo, const Points& V, int iterations, const ProgressCallback& progress)
{
  if (iterations < 0)
  {
    throw Error("TaubinSmooth: the number of iterations must be >= 0 (got " + std::to_string(iterations) + ")");
  }
  constexpr double lambda = 0.5, mu = -0.53;
  const std::vector<char> boundary = BoundaryVertices(topo);
  Points x = V, y;
  for (int i = 0; i < iterations; ++i)
  {
    UmbrellaStep(topo, boundary, lambda, x, y);
    UmbrellaStep(topo, boundary, mu, y, x);
    ReportProgress(progress, static_cast<double>(i + 1) / iterations);
  }
  return x;
}

} // namespace meshseg
