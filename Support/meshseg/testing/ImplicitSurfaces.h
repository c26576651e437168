// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ImplicitSurfaces.h
 * @brief Surfaces of signed distance functions, meshed by marching
 *        tetrahedra, for the tests (shapes such as the toy animal and the cup
 *        made of spheres, capsules and cylinders).
 */
#ifndef meshseg_testing_ImplicitSurfaces_h
#define meshseg_testing_ImplicitSurfaces_h

#include "meshseg/testing/Meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <unordered_map>
#include <vector>

namespace meshseg
{
namespace testing
{

/// Signed distance function (negative inside).
using Sdf = std::function<double(const Eigen::Vector3d&)>;

inline double SphereSdf(const Eigen::Vector3d& p, const Eigen::Vector3d& c, double r)
{
  return (p - c).norm() - r;
}

inline double CapsuleSdf(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r)
{
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm() - r;
}

/// Capped cylinder around the z axis, radius r, z in [z0, z1].
inline double CylinderSdf(const Eigen::Vector3d& p, double r, double z0, double z1)
{
  const double dx = std::hypot(p.x(), p.y()) - r;
  const double dz = std::abs(p.z() - 0.5 * (z0 + z1)) - 0.5 * (z1 - z0);
  const double inside = std::min(std::max(dx, dz), 0.0);
  const double ox = std::max(dx, 0.0), oz = std::max(dz, 0.0);
  return inside + std::hypot(ox, oz);
}

/// Marching tetrahedra of {f < 0} on a regular grid of cell size h over the
/// box [lo, hi]; faces oriented outward (towards f > 0). Every cube is split
/// into six tetrahedra around its main diagonal, consistently across cubes,
/// so the surface is watertight.
inline Mesh MarchingTetrahedra(const Sdf& f, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double h)
{
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h)) + 1;
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h)) + 1;
  const int nz = static_cast<int>(std::ceil((hi.z() - lo.z()) / h)) + 1;
  auto gid = [&](int i, int j, int k) { return (static_cast<int64_t>(k) * ny + j) * nx + i; };
  auto gpos = [&](int64_t g) {
    const int i = static_cast<int>(g % nx), j = static_cast<int>((g / nx) % ny),
              k = static_cast<int>(g / (static_cast<int64_t>(nx) * ny));
    return Eigen::Vector3d(lo.x() + i * h, lo.y() + j * h, lo.z() + k * h);
  };
  std::vector<double> val(static_cast<size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
      {
        double v = f(gpos(gid(i, j, k)));
        if (std::abs(v) < 1e-9)
        {
          v = 1e-9; // keep the surface off grid points
        }
        val[gid(i, j, k)] = v;
      }
  std::vector<Eigen::Vector3d> pts;
  std::vector<Eigen::Vector3i> tris;
  std::unordered_map<uint64_t, int> edgeVertex;
  auto cut = [&](int64_t a, int64_t b) {
    if (a > b)
    {
      std::swap(a, b);
    }
    const uint64_t k2 = (static_cast<uint64_t>(a) << 32) | static_cast<uint64_t>(b);
    auto it = edgeVertex.find(k2);
    if (it != edgeVertex.end())
    {
      return it->second;
    }
    const double fa = val[a], fb = val[b];
    const double t = fa / (fa - fb);
    pts.push_back(gpos(a) + t * (gpos(b) - gpos(a)));
    const int id = static_cast<int>(pts.size()) - 1;
    edgeVertex.emplace(k2, id);
    return id;
  };
  auto emit = [&](int a, int b, int c, const Eigen::Vector3d& outDir) {
    const Eigen::Vector3d n = (pts[b] - pts[a]).cross(pts[c] - pts[a]);
    if (n.dot(outDir) >= 0)
    {
      tris.emplace_back(a, b, c);
    }
    else
    {
      tris.emplace_back(a, c, b);
    }
  };
  static const int corner[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  static const int tets[6][4] = { { 0, 5, 1, 6 }, { 0, 1, 2, 6 }, { 0, 2, 3, 6 }, { 0, 3, 7, 6 },
    { 0, 7, 4, 6 }, { 0, 4, 5, 6 } };
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i)
      {
        int64_t g[8];
        for (int c = 0; c < 8; ++c)
        {
          g[c] = gid(i + corner[c][0], j + corner[c][1], k + corner[c][2]);
        }
        for (const auto& t : tets)
        {
          int64_t in[4], out[4];
          int nin = 0, nout = 0;
          for (int c = 0; c < 4; ++c)
          {
            const int64_t v = g[t[c]];
            if (val[v] < 0)
            {
              in[nin++] = v;
            }
            else
            {
              out[nout++] = v;
            }
          }
          if (nin == 0 || nout == 0)
          {
            continue;
          }
          Eigen::Vector3d ci = Eigen::Vector3d::Zero(), co = Eigen::Vector3d::Zero();
          for (int c = 0; c < nin; ++c)
          {
            ci += gpos(in[c]) / nin;
          }
          for (int c = 0; c < nout; ++c)
          {
            co += gpos(out[c]) / nout;
          }
          const Eigen::Vector3d dir = co - ci;
          if (nin == 1)
          {
            emit(cut(in[0], out[0]), cut(in[0], out[1]), cut(in[0], out[2]), dir);
          }
          else if (nin == 3)
          {
            emit(cut(in[0], out[0]), cut(in[1], out[0]), cut(in[2], out[0]), dir);
          }
          else
          {
            const int ac = cut(in[0], out[0]), ad = cut(in[0], out[1]), bd = cut(in[1], out[1]),
                      bc = cut(in[1], out[0]);
            emit(ac, ad, bd, dir);
            emit(ac, bd, bc, dir);
          }
        }
      }
  return meshseg::testing::MakeMesh(pts, tris);
}

} // namespace testing
} // namespace meshseg

#endif
