// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/EdgeCost.h"

#include "meshseg/Parallel.h"

#include <algorithm>
#include <cmath>

namespace meshseg
{

namespace
{
constexpr double kPi = 3.14159265358979323846;
}

EdgeCosts ComputeEdgeCosts(const TriMeshTopology& topo, const Points& V,
  const CurvatureResult& curvature, const SegmentationOptions& options)
{
  const Index nv = topo.NumVertices();
  const Index ne = topo.NumEdges();
  const Points& N = topo.VertexNormals();
  const Eigen::VectorXd& lbar = topo.MeanEdgeLengths();
  const std::vector<Index>& comp = topo.VertexComponents();

  // Component areas: the length scale of LengthTerm::ScaledEdgeLength.
  std::vector<double> compArea(static_cast<size_t>(topo.NumComponents()), 0.0);
  for (Index v = 0; v < nv; ++v)
  {
    compArea[comp[v]] += topo.VertexAreas()[v];
  }

  // Per-vertex quantities: the kmin / kabs ratio of eq. 13 and convexity.
  const auto ratio = [&curvature](Index v) {
    const double kabs = curvature.Absolute[v];
    return kabs > 0.0 ? curvature.MinCurvature[v] / kabs : 0.0;
  };
  const auto vertexConvex = [&curvature, &options](Index v) {
    return options.Convexity == ConvexityTest::MeanCurvature ? curvature.Mean[v] >= 0.0
      : options.Convexity == ConvexityTest::ShapeIndex       ? curvature.ShapeIndex[v] >= 0.0
                                                              : true;
  };

  EdgeCosts out;
  out.Cost.resize(static_cast<size_t>(ne));
  ParallelFor(ne, 1 << 16, options.NumberOfThreads, [&](const ParallelChunk& chunk) {
    for (Index e = chunk.Begin; e < chunk.End; ++e)
    {
      const Index p = topo.EdgeVertices(e)[0], q = topo.EdgeVertices(e)[1];
      const Eigen::Vector3d np = N.row(p).transpose(), nq = N.row(q).transpose();
      const Eigen::Vector3d pq = (V.row(q) - V.row(p)).transpose();
      const double normalDiff = (np - nq).norm();
      const double theta = std::acos(std::clamp(np.dot(nq), -1.0, 1.0));
      // Edge convexity along the edge: the normals diverge ((n_q - n_p).(q - p)
      // >= 0) on a convex or flat bend and converge on a concave one. This is
      // the discrete dihedral bend of the surface measured along the edge
      // (the dihedral angle of the two faces *at* the edge measures the bend
      // across it, which is flat for edges crossing a crease transversally, so
      // it would not see the creases a path runs across).
      const bool bendConvex = (nq - np).dot(pq) >= 0.0;
      const bool convex = options.Convexity == ConvexityTest::DihedralAngle
        ? bendConvex
        : vertexConvex(p) && vertexConvex(q);
      const double w1 = convex ? options.ConvexLengthWeight : options.ConcaveLengthWeight;
      const double w2 = convex ? options.ConvexAngleWeight : options.ConcaveAngleWeight;

      double dlen = 0.0;
      if (options.Length == LengthTerm::Printed)
      {
        // Eq. 11 literally (absolute units of the mesh for |lbar_p - lbar_q|).
        dlen = (1.0 + std::abs(lbar[p] - lbar[q])) * normalDiff;
      }
      else
      {
        const double area = compArea[comp[p]];
        const double scale = area > 0.0 ? std::sqrt(area) : 1.0;
        dlen = (topo.EdgeLength(e) / scale) * (1.0 + normalDiff);
      }
      // Eq. 12 read as log(1 + theta / pi).
      const double dangle = std::log1p(theta / kPi);
      // Eqs. 13, 14 (magnitude form of the second branch, see Segmentation.h).
      const double fcur = ratio(p) - ratio(q);
      const double corr = curvature.ShapeIndex[p] * curvature.ShapeIndex[q] < 0.0
        ? std::exp(std::abs(fcur)) + 1.0
        : std::abs(fcur) / (1.0 + std::abs(fcur));
      double c = w1 * dlen + w2 * dangle + options.CurvatureWeight * corr;
      if (options.ConcaveCreaseFactor > 0.0 && options.Path == PathMode::CostAsEdgeWeight && !bendConvex)
      {
        c *= 1.0 + options.ConcaveCreaseFactor * (1.0 - std::cos(theta));
      }
      out.Cost[e] = c;
    }
  });
  return out;
}

} // namespace meshseg
