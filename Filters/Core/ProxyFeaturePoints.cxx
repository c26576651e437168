// SPDX-License-Identifier: BSD-3-Clause
// Average geodesic distance and candidates of a large mesh from its coarse
// proxy. See ComputeFeaturePointsOnProxy in meshseg/FeaturePoints.h.
#include "meshseg/CoarseProxy.h"
#include "meshseg/FeaturePoints.h"

#include <vector>

namespace meshseg
{

namespace
{
constexpr int kSmoothingSteps = 2;

/// `steps` Jacobi steps of the one-ring mean of f (weight 1/2 kept).
void SmoothOverRings(const TriMeshTopology& topo, std::vector<double>& f, int steps)
{
  std::vector<double> next(f.size());
  for (int s = 0; s < steps; ++s)
  {
    for (Index v = 0; v < topo.NumVertices(); ++v)
    {
      double sum = 0.0;
      Index n = 0;
      for (Index u : topo.OneRing(v))
      {
        sum += f[u];
        ++n;
      }
      next[v] = n > 0 ? 0.5 * f[v] + 0.5 * sum / n : f[v];
    }
    f.swap(next);
  }
}
} // namespace

FeaturePointResult ComputeFeaturePointsOnProxy(const TriMeshTopology& topo, const Points& V,
  const FeaturePointOptions& options, const ProgressCallback& progress)
{
  // The proxy costs a few linear passes; its heat method the rest.
  constexpr double kBuildShare = 0.05;
  ReportProgress(progress, 0.0);
  const CoarseProxy proxy =
    BuildCoarseProxy(topo, V, options.ProxyFaces, SubRange(progress, 0.0, kBuildShare));
  FeaturePointOptions onProxy = options;
  onProxy.ProxyFaces = 0;
  const TriMeshTopology proxyTopo(proxy.V, proxy.F);
  // The proxy's heat method: its set-up a third, its fields the rest.
  const double setUp = kBuildShare + (0.98 - kBuildShare) / 3.0;
  GeodesicSolver solver(proxyTopo, proxy.V, proxy.F, options.Method, options.NumberOfThreads,
    SubRange(progress, kBuildShare, setUp));
  FeaturePointResult coarse = ComputeFeaturePoints(solver, proxy.V, onProxy, SubRange(progress, setUp, 0.98));
  // The heat method's error on the proxy's uneven triangles puts ripples of
  // about one edge into A, and with them local maxima on flat parts (28
  // candidates instead of 6 on the four-arm sphere at 328k faces); two
  // smoothing steps remove them and leave the part-sized maxima.
  SmoothOverRings(proxyTopo, coarse.AverageGeodesicDistance, kSmoothingSteps);
  coarse.FeaturePoint = StrictLocalMaxima(proxyTopo, coarse.AverageGeodesicDistance);

  FeaturePointResult out;
  out.ProxyFaces = static_cast<Index>(proxy.F.rows());
  out.AverageGeodesicDistance = TransferToMesh(proxy, topo, V, coarse.AverageGeodesicDistance, options.NumberOfThreads);
  out.NormalizedAverageGeodesicDistance = NormalizedPerComponent(topo, out.AverageGeodesicDistance);
  out.FeaturePoint.assign(static_cast<std::size_t>(topo.NumVertices()), 0);
  for (std::size_t p = 0; p < coarse.FeaturePoint.size(); ++p)
  {
    if (coarse.FeaturePoint[p])
    {
      out.FeaturePoint[proxy.MeshVertexOf[p]] = 1;
    }
  }
  out.SampleVertices.reserve(coarse.SampleVertices.size());
  for (Index p : coarse.SampleVertices)
  {
    out.SampleVertices.push_back(proxy.MeshVertexOf[p]);
  }
  ReportProgress(progress, 1.0);
  return out;
}

} // namespace meshseg
