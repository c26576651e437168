// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Meshes.h
 * @brief Synthetic meshes for the tests and the benchmarks (not part of the
 *        product): grids, spheres, cubes, cylinders, tori, capsules, and
 *        operations on them (subdivision, soups, unions, flips, renumbering).
 *
 * All generators return a meshseg::testing::Mesh {V, F} with faces oriented
 * counter-clockwise seen from outside (closed shapes) or from +z (patches).
 * Random choices use std::mt19937 with the given seed and our own mapping to
 * [0, 1), so results are identical on every platform.
 */
#ifndef meshseg_testing_Meshes_h
#define meshseg_testing_Meshes_h

#include "meshseg/Types.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <unordered_map>
#include <utility>
#include <vector>

namespace meshseg
{
namespace testing
{

struct Mesh
{
  Points V;
  Triangles F;
};

constexpr double kPi = 3.14159265358979323846;

/// Uniform double in [0, 1) from a mt19937 (platform independent).
inline double Uniform01(std::mt19937& rng)
{
  return static_cast<double>(rng() >> 5) * (1.0 / 134217728.0); // 27 bits
}

/// Builds a mesh from vectors of vertices and triangles.
inline Mesh MakeMesh(const std::vector<Eigen::Vector3d>& pts, const std::vector<Eigen::Vector3i>& tris)
{
  Mesh m;
  m.V.resize(static_cast<Eigen::Index>(pts.size()), 3);
  m.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t i = 0; i < pts.size(); ++i)
  {
    m.V.row(static_cast<Eigen::Index>(i)) = pts[i].transpose();
  }
  for (size_t i = 0; i < tris.size(); ++i)
  {
    m.F.row(static_cast<Eigen::Index>(i)) = tris[i].transpose();
  }
  return m;
}

/**
 * Planar grid in z = 0 over [0, sx] x [0, sy] with nx by ny cells.
 * @param jitter interior vertices move by up to jitter * cell size (uniform)
 *        in x and y; jitter < 0.25 keeps every triangle positively oriented
 *        (larger values may fold triangles over).
 * @param randomDiagonals each cell picks one of its two diagonals at random.
 * Vertex (i, j) has index j * (nx + 1) + i.
 */
inline Mesh PlanarGrid(int nx, int ny, double sx = 1.0, double sy = 1.0, double jitter = 0.0,
  bool randomDiagonals = false, unsigned seed = 1)
{
  std::mt19937 rng(seed);
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3i> t;
  const double hx = sx / nx, hy = sy / ny;
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      double x = i * hx, y = j * hy;
      if (jitter > 0.0 && i > 0 && j > 0 && i < nx && j < ny)
      {
        x += (2.0 * Uniform01(rng) - 1.0) * jitter * hx;
        y += (2.0 * Uniform01(rng) - 1.0) * jitter * hy;
      }
      p.emplace_back(x, y, 0.0);
    }
  }
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const bool other = randomDiagonals && (Uniform01(rng) < 0.5);
      if (!other)
      {
        t.emplace_back(a, b, c);
        t.emplace_back(a, c, d);
      }
      else
      {
        t.emplace_back(a, b, d);
        t.emplace_back(b, c, d);
      }
    }
  }
  return MakeMesh(p, t);
}

/// 1-to-4 midpoint subdivision (each edge split at its midpoint).
inline Mesh SubdivideMidpoint(const Mesh& m)
{
  std::vector<Eigen::Vector3d> p;
  p.reserve(static_cast<size_t>(m.V.rows() + 2 * m.F.rows()));
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
  {
    p.push_back(m.V.row(i).transpose());
  }
  std::unordered_map<std::uint64_t, int> mid;
  mid.reserve(static_cast<size_t>(3 * m.F.rows()));
  auto midpoint = [&](int a, int b) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
      static_cast<std::uint32_t>(std::max(a, b));
    auto it = mid.find(key);
    if (it != mid.end())
    {
      return it->second;
    }
    const int id = static_cast<int>(p.size());
    p.push_back(0.5 * (p[a] + p[b]));
    mid.emplace(key, id);
    return id;
  };
  std::vector<Eigen::Vector3i> t;
  t.reserve(static_cast<size_t>(4 * m.F.rows()));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    t.emplace_back(a, ab, ca);
    t.emplace_back(ab, b, bc);
    t.emplace_back(ca, bc, c);
    t.emplace_back(ab, bc, ca);
  }
  return MakeMesh(p, t);
}

/// Icosphere of the given radius centred at `center`: an icosahedron
/// subdivided `level` times (20 * 4^level faces), vertices on the sphere.
inline Mesh Icosphere(double radius = 1.0, int level = 2, const Eigen::Vector3d& center = Eigen::Vector3d::Zero())
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> p = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 }, { 1, -g, 0 }, { 0, -1, g },
    { 0, 1, g }, { 0, -1, -g }, { 0, 1, -g }, { g, 0, -1 }, { g, 0, 1 }, { -g, 0, -1 }, { -g, 0, 1 } };
  std::vector<Eigen::Vector3i> t = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 },
    { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 },
    { 9, 8, 1 } };
  Mesh m = MakeMesh(p, t);
  for (int l = 0; l < level; ++l)
  {
    m = SubdivideMidpoint(m);
  }
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
  {
    m.V.row(i) = (radius * m.V.row(i).normalized()) + center.transpose();
  }
  return m;
}

/// UV sphere: nu longitudes, nv latitude bands, two pole vertices.
inline Mesh UVSphere(double radius = 1.0, int nu = 32, int nv = 16)
{
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3i> t;
  p.emplace_back(0, 0, -radius); // south pole: 0
  for (int j = 1; j < nv; ++j)
  {
    const double phi = -kPi / 2 + kPi * j / nv;
    for (int i = 0; i < nu; ++i)
    {
      const double th = 2 * kPi * i / nu;
      p.emplace_back(radius * std::cos(phi) * std::cos(th), radius * std::cos(phi) * std::sin(th),
        radius * std::sin(phi));
    }
  }
  p.emplace_back(0, 0, radius);
  const int north = static_cast<int>(p.size()) - 1;
  auto id = [nu](int ring, int i) { return 1 + ring * nu + ((i % nu) + nu) % nu; };
  for (int i = 0; i < nu; ++i)
  {
    t.emplace_back(0, id(0, i + 1), id(0, i));
    t.emplace_back(north, id(nv - 2, i), id(nv - 2, i + 1));
  }
  for (int r = 0; r + 1 < nv - 1; ++r)
  {
    for (int i = 0; i < nu; ++i)
    {
      t.emplace_back(id(r, i), id(r, i + 1), id(r + 1, i + 1));
      t.emplace_back(id(r, i), id(r + 1, i + 1), id(r + 1, i));
    }
  }
  return MakeMesh(p, t);
}

/// Surface of the cube [0, side]^3, each face an n x n grid (2 n^2 triangles).
inline Mesh CubeSurface(int n = 4, double side = 1.0)
{
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3i> t;
  const int m = n + 1;
  std::vector<int> id(static_cast<size_t>(m) * m * m, -1);
  auto vid = [&](int i, int j, int k) {
    int& r = id[(static_cast<size_t>(k) * m + j) * m + i];
    if (r < 0)
    {
      r = static_cast<int>(p.size());
      p.emplace_back(side * i / n, side * j / n, side * k / n);
    }
    return r;
  };
  // For each axis and side, quads (u, v) in the face; orientation chosen so
  // that the normal points outward.
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int s = 0; s < 2; ++s)
    {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      for (int a = 0; a < n; ++a)
      {
        for (int b = 0; b < n; ++b)
        {
          int c[4];
          const int du[4] = { 0, 1, 1, 0 }, dw[4] = { 0, 0, 1, 1 };
          for (int q = 0; q < 4; ++q)
          {
            int ijk[3];
            ijk[axis] = s * n;
            ijk[u] = a + du[q];
            ijk[w] = b + dw[q];
            c[q] = vid(ijk[0], ijk[1], ijk[2]);
          }
          // (u, w, axis) is right-handed, so CCW in (u, w) faces +axis.
          if (s == 1)
          {
            t.emplace_back(c[0], c[1], c[2]);
            t.emplace_back(c[0], c[2], c[3]);
          }
          else
          {
            t.emplace_back(c[0], c[2], c[1]);
            t.emplace_back(c[0], c[3], c[2]);
          }
        }
      }
    }
  }
  return MakeMesh(p, t);
}

/// Open cylinder around the z axis, z in [0, height], nTheta x nH quads.
inline Mesh Cylinder(double radius = 1.0, double height = 2.0, int nTheta = 32, int nH = 8)
{
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3i> t;
  for (int j = 0; j <= nH; ++j)
  {
    for (int i = 0; i < nTheta; ++i)
    {
      const double th = 2 * kPi * i / nTheta;
      p.emplace_back(radius * std::cos(th), radius * std::sin(th), height * j / nH);
    }
  }
  auto id = [nTheta](int j, int i) { return j * nTheta + (i % nTheta); };
  for (int j = 0; j < nH; ++j)
  {
    for (int i = 0; i < nTheta; ++i)
    {
      t.emplace_back(id(j, i), id(j, i + 1), id(j + 1, i + 1));
      t.emplace_back(id(j, i), id(j + 1, i + 1), id(j + 1, i));
    }
  }
  return MakeMesh(p, t);
}

/// Torus around the z axis with major radius R and minor radius r.
inline Mesh Torus(double R = 2.0, double r = 0.5, int nu = 48, int nv = 16)
{
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3i> t;
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2 * kPi * i / nu;
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2 * kPi * j / nv;
      p.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  }
  auto id = [nu, nv](int i, int j) { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      t.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      t.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  }
  return MakeMesh(p, t);
}

/// Saddle z = x^2 - y^2 over [-extent, extent]^2, n x n cells.
inline Mesh Saddle(int n = 16, double extent = 1.0)
{
  Mesh m = PlanarGrid(n, n, 2 * extent, 2 * extent);
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
  {
    const double x = m.V(i, 0) - extent, y = m.V(i, 1) - extent;
    m.V.row(i) << x, y, x * x - y * y;
  }
  return m;
}

/// Capsule along z: cylinder of the given radius and length (between the
/// hemisphere centres at z = +-length/2) capped by two hemispheres.
inline Mesh Capsule(double radius = 0.5, double length = 2.0, int nTheta = 32, int nCap = 8, int nBody = 8)
{
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Vector3i> t;
  p.emplace_back(0, 0, -length / 2 - radius);
  // Rings: nCap - 1 on the lower cap (excluding pole), nBody + 1 on the body
  // (its end rings are the cap equators), nCap - 1 on the upper cap.
  std::vector<std::pair<double, double>> rings; // (ring radius, z)
  for (int j = 1; j < nCap; ++j)
  {
    const double phi = -kPi / 2 + (kPi / 2) * j / nCap;
    rings.emplace_back(radius * std::cos(phi), -length / 2 + radius * std::sin(phi));
  }
  for (int j = 0; j <= nBody; ++j)
  {
    rings.emplace_back(radius, -length / 2 + length * j / nBody);
  }
  for (int j = 1; j < nCap; ++j)
  {
    const double phi = (kPi / 2) * j / nCap;
    rings.emplace_back(radius * std::cos(phi), length / 2 + radius * std::sin(phi));
  }
  for (const auto& rz : rings)
  {
    for (int i = 0; i < nTheta; ++i)
    {
      const double th = 2 * kPi * i / nTheta;
      p.emplace_back(rz.first * std::cos(th), rz.first * std::sin(th), rz.second);
    }
  }
  p.emplace_back(0, 0, length / 2 + radius);
  const int north = static_cast<int>(p.size()) - 1;
  const int nr = static_cast<int>(rings.size());
  auto id = [nTheta](int ring, int i) { return 1 + ring * nTheta + (i % nTheta); };
  for (int i = 0; i < nTheta; ++i)
  {
    t.emplace_back(0, id(0, i + 1), id(0, i));
    t.emplace_back(north, id(nr - 1, i), id(nr - 1, i + 1));
  }
  for (int r = 0; r + 1 < nr; ++r)
  {
    for (int i = 0; i < nTheta; ++i)
    {
      t.emplace_back(id(r, i), id(r, i + 1), id(r + 1, i + 1));
      t.emplace_back(id(r, i), id(r + 1, i + 1), id(r + 1, i));
    }
  }
  return MakeMesh(p, t);
}

/// Disjoint union of two meshes (b's indices shifted after a's vertices).
/// A triangle soup of m: every face gets its own copies of its vertices
/// (as STL files store meshes).
inline Mesh Soup(const Mesh& m)
{
  Mesh s;
  s.V.resize(3 * m.F.rows(), 3);
  s.F.resize(m.F.rows(), 3);
  for (Index f = 0; f < m.F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      s.V.row(3 * f + k) = m.V.row(m.F(f, k));
      s.F(f, k) = 3 * f + k;
    }
  }
  return s;
}

inline Mesh Concatenate(const Mesh& a, const Mesh& b)
{
  Mesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F.topRows(a.F.rows()) = a.F;
  m.F.bottomRows(b.F.rows()) = b.F.array() + static_cast<Index>(a.V.rows());
  return m;
}

/// Two disjoint components: a unit icosphere at the origin and another one
/// (radius 0.5) centred at (3, 0, 0).
inline Mesh TwoDisjointSpheres(int level = 2)
{
  return Concatenate(Icosphere(1.0, level), Icosphere(0.5, level, Eigen::Vector3d(3, 0, 0)));
}

/// Reverses every face (swaps vertices 1 and 2).
inline Mesh ReverseFaces(Mesh m)
{
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    std::swap(m.F(f, 1), m.F(f, 2));
  }
  return m;
}

/// Reverses each face with probability 1/2.
inline Mesh RandomlyFlipFaces(Mesh m, unsigned seed = 7)
{
  std::mt19937 rng(seed);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    if (Uniform01(rng) < 0.5)
    {
      std::swap(m.F(f, 1), m.F(f, 2));
    }
  }
  return m;
}

/**
 * The same surface under another triangulation: in one pass over the
 * interior edges in random order (seeded), each edge whose two triangles
 * bend by less than `maxBend` radians and are untouched so far is flipped
 * with probability `fraction` (its quad's other diagonal taken instead),
 * unless that diagonal is an edge already or a new triangle would turn over.
 * The vertices, their order and the orientation are kept.
 */
inline Mesh RandomEdgeFlips(const Mesh& m, double fraction, double maxBend, unsigned seed)
{
  Triangles F = m.F;
  const auto key = [](int a, int b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
  };
  std::unordered_map<std::uint64_t, std::vector<std::pair<int, int>>> edgeFaces; // face, corner of the edge's start
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      edgeFaces[key(F(f, k), F(f, (k + 1) % 3))].emplace_back(static_cast<int>(f), k);
    }
  }
  std::vector<std::uint64_t> edges;
  for (const auto& e : edgeFaces)
  {
    if (e.second.size() == 2)
    {
      edges.push_back(e.first);
    }
  }
  std::sort(edges.begin(), edges.end());
  std::mt19937 rng(seed);
  std::shuffle(edges.begin(), edges.end(), rng);
  std::vector<char> touched(static_cast<std::size_t>(F.rows()), 0);
  const auto normal = [&](int a, int b, int c) {
    const Eigen::Vector3d u = (m.V.row(b) - m.V.row(a)).transpose(), v = (m.V.row(c) - m.V.row(a)).transpose();
    return u.cross(v);
  };
  for (std::uint64_t e : edges)
  {
    const auto& faces = edgeFaces[e];
    const int f1 = faces[0].first, f2 = faces[1].first;
    if (touched[f1] || touched[f2] || Uniform01(rng) >= fraction)
    {
      continue;
    }
    // f1 = (a, b, c) and f2 = (b, a, d): the quad a, d, b, c.
    const int k1 = faces[0].second;
    const int a = F(f1, k1), b = F(f1, (k1 + 1) % 3), c = F(f1, (k1 + 2) % 3);
    int d = -1;
    for (int k = 0; k < 3; ++k)
    {
      if (F(f2, k) != a && F(f2, k) != b)
      {
        d = F(f2, k);
      }
    }
    const Eigen::Vector3d n1 = normal(a, b, c), n2 = normal(b, a, d);
    const Eigen::Vector3d m1 = normal(a, d, c), m2 = normal(d, b, c);
    const double bend = std::acos(std::clamp(n1.normalized().dot(n2.normalized()), -1.0, 1.0));
    if (d < 0 || d == c || bend >= maxBend || edgeFaces.count(key(c, d)) || m1.dot(n1 + n2) <= 0.0 ||
      m2.dot(n1 + n2) <= 0.0)
    {
      continue;
    }
    F.row(f1) << a, d, c;
    F.row(f2) << d, b, c;
    edgeFaces[key(c, d)] = { { f1, 2 }, { f2, 1 } };
    touched[f1] = touched[f2] = 1;
  }
  return { m.V, F };
}

/// Total area of a mesh (sum of triangle areas).
inline double MeshArea(const Mesh& m)
{
  double a = 0.0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const Eigen::RowVector3d p0 = m.V.row(m.F(f, 0));
    a += 0.5 * (m.V.row(m.F(f, 1)) - p0).cross(m.V.row(m.F(f, 2)) - p0).norm();
  }
  return a;
}

/// Random permutation of the vertices and the faces; newId[v] is the new id
/// of vertex v.
inline Mesh Renumber(const Mesh& m, std::vector<Index>& newId, unsigned seed)
{
  std::mt19937 rng(seed);
  const Index nv = static_cast<Index>(m.V.rows());
  newId.resize(nv);
  std::iota(newId.begin(), newId.end(), 0);
  std::shuffle(newId.begin(), newId.end(), rng);
  std::vector<Index> faceOrder(m.F.rows());
  std::iota(faceOrder.begin(), faceOrder.end(), 0);
  std::shuffle(faceOrder.begin(), faceOrder.end(), rng);
  Mesh r;
  r.V.resize(nv, 3);
  r.F.resize(m.F.rows(), 3);
  for (Index v = 0; v < nv; ++v)
  {
    r.V.row(newId[v]) = m.V.row(v);
  }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
  {
    const Eigen::Index g = faceOrder[f];
    r.F.row(f) << newId[m.F(g, 0)], newId[m.F(g, 1)], newId[m.F(g, 2)];
  }
  return r;
}

} // namespace testing
} // namespace meshseg

#endif
