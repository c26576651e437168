// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Shapes.h
 * @brief Shapes with known parts for the tests and the benchmarks: a sphere
 *        with arms, a mitred elbow.
 */
#ifndef meshseg_testing_Shapes_h
#define meshseg_testing_Shapes_h

#include "meshseg/testing/Meshes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

namespace meshseg
{
namespace testing
{

/// Sphere with k smooth spikes of different lengths: a star-shaped radial
/// function r(u) = 1 + sum_i L_i cos^2(pi/2 theta_i / alpha) (theta_i < alpha,
/// the angle between u and the direction d_i of arm i) on an icosphere.
/// Directions: a golden-angle spiral under a generic rotation (no symmetry);
/// lengths L_i = 1 + 0.17 i. The tip of arm i is the point (1 + L_i) d_i.
struct ArmShape
{
  Mesh M;
  std::vector<Eigen::Vector3d> Dirs;
  std::vector<double> Len;
  double Alpha = 0.45;
  /// Arm containing vertex v (angle to its direction < Alpha), or -1 (body).
  int Region(Index v) const
  {
    const Eigen::Vector3d u = M.V.row(v).transpose().normalized();
    for (size_t i = 0; i < Dirs.size(); ++i)
    {
      if (std::acos(std::min(1.0, u.dot(Dirs[i]))) < Alpha)
      {
        return static_cast<int>(i);
      }
    }
    return -1;
  }
  Eigen::RowVector3d Tip(int i) const { return ((1.0 + Len[i]) * Dirs[i]).transpose(); }
};

inline ArmShape SphereWithArms(int k, int level = 4, bool planar = false)
{
  ArmShape s;
  s.M = Icosphere(1.0, level);
  const Eigen::Matrix3d rot =
    (Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()) *
      Eigen::AngleAxisd(1.1, Eigen::Vector3d(-2, 1, 0.5).normalized()))
      .toRotationMatrix();
  for (int i = 0; i < k; ++i)
  {
    Eigen::Vector3d d;
    if (planar) // a star: arms in one plane, unevenly spaced
    {
      const double ph = 2 * kPi * i / k + 0.2 * std::sin(3.0 * i);
      d = Eigen::Vector3d(std::cos(ph), std::sin(ph), 0.0);
    }
    else
    {
      const double z = 1.0 - (2.0 * i + 1.0) / k, r = std::sqrt(std::max(0.0, 1 - z * z));
      const double ph = i * 2.399963229728653;
      d = Eigen::Vector3d(r * std::cos(ph), r * std::sin(ph), z);
    }
    s.Dirs.push_back(rot * d);
    s.Len.push_back(1.0 + 0.17 * i);
  }
  for (Eigen::Index v = 0; v < s.M.V.rows(); ++v)
  {
    const Eigen::Vector3d u = s.M.V.row(v).transpose().normalized();
    double rad = 1.0;
    for (int i = 0; i < k; ++i)
    {
      const double th = std::acos(std::max(-1.0, std::min(1.0, u.dot(s.Dirs[i]))));
      if (th < s.Alpha)
      {
        const double c = std::cos(0.5 * kPi * th / s.Alpha);
        rad += s.Len[i] * c * c;
      }
    }
    s.M.V.row(v) = rad * u.transpose();
  }
  return s;
}

/// Two tubes meeting at a mitre, each closed by a fan: the crease of the
/// bend lies on mesh edges (the mitre ring, shared by both tubes).
struct Elbow
{
  Mesh M;
  std::vector<char> OnMitre; ///< per vertex: on the mitre ring
  Eigen::Vector3d MitreNormal;
};

/**
 * A tube of radius r along +x up to the mitre at the origin (length len1
 * before it) and one of length len2 after it, turned by `turn` radians in
 * the xy plane; nPhi vertices a ring, rings `spacing` apart.
 */
inline Elbow MitredElbow(double r = 0.3, double len1 = 1.5, double len2 = 1.0, double turn = 1.2, int nPhi = 48)
{
  Elbow out;
  const double spacing = 2.0 * kPi * r / nPhi;
  const Eigen::Vector3d d1(1, 0, 0), d2(std::cos(turn), std::sin(turn), 0);
  out.MitreNormal = (d1 + d2).normalized();
  const Eigen::Vector3d& pn = out.MitreNormal;
  // A ring of the first tube, `back` before the mitre; the second tube's
  // rings are its mirror images in the mitre plane.
  const auto ring = [&](double back, bool second) {
    std::vector<Eigen::Vector3d> R;
    for (int k = 0; k < nPhi; ++k)
    {
      const double phi = 2.0 * kPi * k / nPhi;
      const Eigen::Vector3d off(0, r * std::cos(phi), r * std::sin(phi));
      Eigen::Vector3d p = (-off.dot(pn) / d1.dot(pn) - back) * d1 + off;
      R.push_back(second ? Eigen::Vector3d(p - 2.0 * p.dot(pn) * pn) : p);
    }
    return R;
  };
  std::vector<std::vector<Eigen::Vector3d>> rings;
  const int n1 = static_cast<int>(len1 / spacing), n2 = static_cast<int>(len2 / spacing);
  for (int i = n1; i >= 0; --i)
  {
    rings.push_back(ring(i * spacing, false));
  }
  const int mitre = n1;
  for (int i = 1; i <= n2; ++i)
  {
    rings.push_back(ring(i * spacing, true));
  }
  std::vector<Eigen::Vector3d> P;
  std::vector<Eigen::Vector3i> T;
  for (const auto& R : rings)
  {
    P.insert(P.end(), R.begin(), R.end());
  }
  out.OnMitre.assign(P.size() + 2, 0);
  for (int k = 0; k < nPhi; ++k)
  {
    out.OnMitre[mitre * nPhi + k] = 1;
  }
  for (int i = 0; i + 1 < static_cast<int>(rings.size()); ++i)
  {
    for (int k = 0; k < nPhi; ++k)
    {
      const int a = i * nPhi + k, b = i * nPhi + (k + 1) % nPhi, c = a + nPhi, d = b + nPhi;
      T.push_back({ a, c, b });
      T.push_back({ b, c, d });
    }
  }
  Eigen::Vector3d c0 = Eigen::Vector3d::Zero(), c1 = Eigen::Vector3d::Zero();
  for (int k = 0; k < nPhi; ++k)
  {
    c0 += rings.front()[k];
    c1 += rings.back()[k];
  }
  const int i0 = static_cast<int>(P.size()), i1 = i0 + 1, last = (static_cast<int>(rings.size()) - 1) * nPhi;
  P.push_back(c0 / nPhi);
  P.push_back(c1 / nPhi);
  for (int k = 0; k < nPhi; ++k)
  {
    T.push_back({ i0, k, (k + 1) % nPhi });
    T.push_back({ i1, last + (k + 1) % nPhi, last + k });
  }
  out.M = MakeMesh(P, T);
  return out;
}

} // namespace testing
} // namespace meshseg

#endif
