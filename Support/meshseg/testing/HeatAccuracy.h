// SPDX-License-Identifier: BSD-3-Clause
// The accuracy of the heat method against exact polyhedral geodesics on one
// mesh, as the test HeatGeodesic.BenchmarkMeshesAgainstExactGeodesics and
// the measurement program Benchmarks/MeasureHeatAccuracy.cxx report it.
#ifndef meshseg_testing_HeatAccuracy_h
#define meshseg_testing_HeatAccuracy_h

#include "meshseg/ExactGeodesic.h"
#include "meshseg/HeatGeodesic.h"
#include "meshseg/Topology.h"

#include "meshseg/testing/Meshes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace meshseg
{
namespace testing
{

/// Heat against exact distances on one mesh.
struct HeatAccuracy
{
  /// Mean relative error of the default heat solver (intrinsic Delaunay,
  /// long edges refined), averaged over the two sources.
  double MeanRelativeError = 0.0;
  /// The same without the intrinsic triangulation and the refinement.
  double MeanRelativeErrorPlain = 0.0;
  Index Flips = 0;
  Index AddedVertices = 0;
};

/**
 * Sources: vertices 0 and #V/2. Vertices closer to the source than 1% of the
 * largest exact distance are left out (relative errors there measure the
 * O(h) smoothing at the source, not the method's accuracy).
 */
inline HeatAccuracy MeasureHeatAccuracy(const Mesh& m)
{
  const TriMeshTopology topology(m.V, m.F);
  ExactGeodesicSolver exact(topology, m.V);
  HeatGeodesicSolver heat(m.V, m.F);
  HeatGeodesicOptions plainOptions;
  plainOptions.IntrinsicDelaunay = false;
  plainOptions.RefineLongEdges = 0.0;
  HeatGeodesicSolver plain(m.V, m.F, plainOptions);
  const Index nv = static_cast<Index>(m.V.rows());
  const std::vector<Index> sources = { 0, nv / 2 };
  // Mean of |d - exact| / exact over the vertices with exact > floor.
  auto meanRelative = [nv](const std::vector<double>& d, const std::vector<double>& e, double floor) {
    double sum = 0.0;
    Index count = 0;
    for (Index i = 0; i < nv; ++i)
    {
      const double x = std::isfinite(e[i]) ? e[i] : 0.0;
      if (x > floor)
      {
        sum += std::abs(d[i] - x) / x;
        ++count;
      }
    }
    return count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
  };
  HeatAccuracy a;
  for (Index s : sources)
  {
    std::vector<double> de, dh, dp;
    exact.Compute({ s }, std::numeric_limits<double>::infinity(), de);
    heat.Compute({ s }, dh);
    plain.Compute({ s }, dp);
    double dmax = 0.0;
    for (double x : de)
    {
      dmax = std::isfinite(x) ? std::max(dmax, x) : dmax;
    }
    a.MeanRelativeError += meanRelative(dh, de, 0.01 * dmax) / sources.size();
    a.MeanRelativeErrorPlain += meanRelative(dp, de, 0.01 * dmax) / sources.size();
  }
  a.Flips = heat.NumberOfFlips();
  a.AddedVertices = heat.NumberOfAddedVertices();
  return a;
}

} // namespace testing
} // namespace meshseg

#endif
