// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TestMeshes.h
 * @brief Header-only synthetic test meshes for the MeshSeg core tests and
 * benchmarks (not part of the product).
 *
 * All generators return a meshseg::testing::Mesh {V, F} with faces oriented
 * counter-clockwise seen from outside (closed shapes) or from +z (patches).
 * Random choices use std::mt19937 with the given seed and our own mapping to
 * [0, 1), so results are identical on every platform.
 */
#ifndef meshseg_TestMeshes_h
#define meshseg_TestMeshes_h

#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <fstream>
#include <functional>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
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

/**
 * Minimal OFF reader for tests: "OFF", counts, vertices, then polygons; only
 * triangles are kept (polygons with more sides are fan-triangulated). Returns
 * false when the file cannot be read.
 */
inline bool LoadOFF(const std::string& path, Mesh& out)
{
  std::ifstream file(path);
  if (!file)
  {
    return false;
  }
  // Comments run from '#' to the end of the line.
  std::string text, line;
  while (std::getline(file, line))
  {
    text += line.substr(0, line.find('#')) + "\n";
  }
  std::istringstream in(text);
  std::string tok;
  if (!(in >> tok))
  {
    return false;
  }
  long nv = 0, nf = 0, ne = 0;
  if (tok == "OFF")
  {
    if (!(in >> nv >> nf >> ne))
    {
      return false;
    }
  }
  else if (tok.rfind("OFF", 0) == 0)
  {
    std::istringstream s(tok.substr(3));
    if (!(s >> nv) || !(in >> nf >> ne))
    {
      return false;
    }
  }
  else
  {
    return false;
  }
  if (nv <= 0 || nf < 0)
  {
    return false;
  }
  std::vector<Eigen::Vector3d> p(static_cast<size_t>(nv));
  for (auto& q : p)
  {
    if (!(in >> q[0] >> q[1] >> q[2]))
    {
      return false;
    }
  }
  std::vector<Eigen::Vector3i> t;
  t.reserve(static_cast<size_t>(nf));
  for (long f = 0; f < nf; ++f)
  {
    int k = 0;
    if (!(in >> k) || k < 3)
    {
      return false;
    }
    std::vector<int> ids(static_cast<size_t>(k));
    for (int& i : ids)
    {
      if (!(in >> i))
      {
        return false;
      }
    }
    std::string rest;
    std::getline(in, rest); // optional colour
    for (int j = 1; j + 1 < k; ++j)
    {
      t.emplace_back(ids[0], ids[j], ids[j + 1]);
    }
  }
  out = MakeMesh(p, t);
  return true;
}

/// Directory with shared data: $MESHSEG_SHARED_DIR, else "../shared"
/// relative to the repository root, i.e. "/work/shared" layout.
inline std::string SharedDataDir()
{
  if (const char* env = std::getenv("MESHSEG_SHARED_DIR"))
  {
    return env;
  }
#ifdef MESHSEG_SOURCE_DIR
  return std::string(MESHSEG_SOURCE_DIR) + "/../shared";
#else
  return "../shared";
#endif
}

/// A file of the repository's Data/ folder (the toy animal, the cup).
inline std::string RepositoryDataFile(const std::string& name)
{
#ifdef MESHSEG_SOURCE_DIR
  return std::string(MESHSEG_SOURCE_DIR) + "/Data/" + name;
#else
  return "Data/" + name;
#endif
}

/**
 * Ids of the benchmark models that the slow tests (exact geodesics, heat
 * against exact, curvature) loop over: ids 1 and 2 of each of the 19
 * categories, the 38 models the data folder first held and on which those
 * tests' bounds were set. A fixed list, so that the tests' time does not grow
 * with the data folder (Benchmarks/MeasureHeatAccuracy.cxx measures every
 * model of the folder).
 */
inline std::vector<std::string> SlowTestModelIds()
{
  std::vector<std::string> ids;
  for (int first = 1; first <= 381; first += 20)
  {
    if (first == 261)
    {
      continue; // 261-280 (Spring) is not in the benchmark
    }
    ids.push_back(std::to_string(first));
    ids.push_back(std::to_string(first + 1));
  }
  return ids;
}

/// Number of face-connected pieces of each label.
inline std::vector<int> PiecesPerLabel(const TriMeshTopology& topo, const std::vector<Index>& flab, Index labels)
{
  std::vector<int> pieces(static_cast<size_t>(labels), 0);
  std::vector<char> seen(flab.size(), 0);
  for (Index f0 = 0; f0 < static_cast<Index>(flab.size()); ++f0)
  {
    if (seen[f0])
    {
      continue;
    }
    ++pieces[flab[f0]];
    std::vector<Index> stack{ f0 };
    seen[f0] = 1;
    while (!stack.empty())
    {
      const Index f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        for (Index g : topo.EdgeFaces(topo.FaceEdge(f, k)))
        {
          if (!seen[g] && flab[g] == flab[f])
          {
            seen[g] = 1;
            stack.push_back(g);
          }
        }
      }
    }
  }
  return pieces;
}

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
