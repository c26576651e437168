// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file KnownParts.h
 * @brief The parts of the toy animal and the cup of Data/ (Data/make_meshes.py
 *        builds them as unions of simple solids) as distance functions, the
 *        labels they give any triangulation of those shapes, and the checks
 *        of a segmentation against them.
 */
#ifndef meshseg_testing_KnownParts_h
#define meshseg_testing_KnownParts_h

#include "meshseg/SegmentationMetrics.h"
#include "meshseg/Types.h"
#include "meshseg/testing/ImplicitSurfaces.h"
#include "meshseg/testing/Meshes.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace meshseg
{
namespace testing
{

using PartDistances = std::function<std::vector<double>(const Eigen::Vector3d&)>;

inline double Ellipsoid(const Eigen::Vector3d& p, const Eigen::Vector3d& c, const Eigen::Vector3d& radii)
{
  return ((p - c).cwiseQuotient(radii).norm() - 1.0) * radii.minCoeff();
}

/// The parts of Data/animal.off (Data/make_meshes.py): body, head with neck,
/// tail, four legs.
inline std::vector<double> AnimalParts(const Eigen::Vector3d& p)
{
  std::vector<double> d;
  d.push_back(Ellipsoid(p, { 0, 0, 0 }, { 1.4, 0.7, 0.6 }));
  d.push_back(std::min(CapsuleSdf(p, { 1.1, 0, 0.2 }, { 1.5, 0, 0.5 }, 0.22),
    Ellipsoid(p, { 1.75, 0, 0.6 }, { 0.45, 0.38, 0.36 })));
  d.push_back(CapsuleSdf(p, { -1.2, 0, 0.1 }, { -2.0, 0, 0.9 }, 0.1));
  for (double sx : { -0.85, 0.85 })
  {
    for (double sy : { -0.4, 0.4 })
    {
      d.push_back(CapsuleSdf(p, { sx, sy, -0.2 }, { sx * 1.1, sy * 1.3, -1.45 }, 0.17));
    }
  }
  return d;
}

/// The parts of Data/cup.off: the body (wall and bottom) and the handle.
inline std::vector<double> CupParts(const Eigen::Vector3d& p)
{
  const double r = std::hypot(p.x(), p.y());
  const double wall = std::max(std::abs(r - 0.9) - 0.08, std::abs(p.z()) - 1.0);
  const double bottom = std::max(r - 0.98, std::abs(p.z() + 0.92) - 0.08);
  const Eigen::Vector3d q = p - Eigen::Vector3d(1.0, 0.0, 0.05);
  const double ring = std::hypot(q.x(), q.z()) - 0.55;
  const double handle = std::max(std::hypot(ring, q.y()) - 0.11, 0.86 - r);
  return { std::min(wall, bottom), handle };
}

/// The union of the solids of `parts` meshed by marching tetrahedra at cell
/// size `h` over the box [lo, hi].
inline Mesh SolidsAt(const PartDistances& parts, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double h)
{
  return MarchingTetrahedra(
    [&parts](const Eigen::Vector3d& p) {
      const std::vector<double> d = parts(p);
      return *std::min_element(d.begin(), d.end());
    },
    lo, hi, h);
}

/// Each face's part: the one whose surface is nearest to the face's centre.
inline std::vector<int> TruthLabels(const Mesh& m, const PartDistances& parts)
{
  std::vector<int> labels;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const Eigen::Vector3d c = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3.0;
    const std::vector<double> d = parts(c);
    std::vector<double> a(d.size());
    std::transform(d.begin(), d.end(), a.begin(), [](double x) { return std::abs(x); });
    labels.push_back(static_cast<int>(std::min_element(a.begin(), a.end()) - a.begin()));
  }
  return labels;
}

inline double RandError(const Mesh& m, const std::vector<Index>& labels, const std::vector<int>& truth)
{
  return CompareSegmentations(m.V, m.F, std::vector<int>(labels.begin(), labels.end()), truth)
    .RandIndexComplement;
}

/// True when every part of `truth` is mostly (by face count) in a segment
/// of its own: no two parts share the segment that holds most of each.
inline bool PartsInDistinctSegments(const std::vector<Index>& labels, const std::vector<int>& truth)
{
  const int parts = *std::max_element(truth.begin(), truth.end()) + 1;
  const Index segments = *std::max_element(labels.begin(), labels.end()) + 1;
  std::vector<std::vector<int>> count(static_cast<std::size_t>(parts), std::vector<int>(segments, 0));
  for (std::size_t f = 0; f < labels.size(); ++f)
  {
    ++count[truth[f]][labels[f]];
  }
  std::vector<Index> major;
  for (const std::vector<int>& c : count)
  {
    major.push_back(std::max_element(c.begin(), c.end()) - c.begin());
  }
  std::sort(major.begin(), major.end());
  return std::adjacent_find(major.begin(), major.end()) == major.end();
}

} // namespace testing
} // namespace meshseg

#endif
