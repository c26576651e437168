// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/LongEdgeRefinement.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace meshseg
{

namespace
{
// Splits edges longer than maxLength at their midpoints, in passes, until
// none is left or more than maxAdded vertices would be added. In a pass every
// long edge gets one midpoint (shared by all its faces, so the mesh stays
// conforming, also at non-manifold edges); a face with k split edges becomes
// k + 1 triangles (k = 2: the quadrilateral left over is cut along its shorter
// diagonal), keeping the face's orientation. Input vertices keep their ids.
void SplitLongEdges(const Points& V, const Triangles& F, double maxLength, Index maxAdded,
  std::vector<double>& P, std::vector<Index>& T)
{
  const Index nv0 = static_cast<Index>(V.rows());
  P.assign(V.data(), V.data() + 3 * V.rows());
  T.assign(F.data(), F.data() + 3 * F.rows());
  auto dist = [&P](Index a, Index b) {
    const double dx = P[3 * a] - P[3 * b];
    const double dy = P[3 * a + 1] - P[3 * b + 1];
    const double dz = P[3 * a + 2] - P[3 * b + 2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  };
  std::vector<std::pair<std::uint64_t, Index>> keys;
  std::vector<Index> mid;
  std::vector<Index> next;
  for (int pass = 0; pass < 64; ++pass)
  {
    const size_t nh = T.size();
    keys.resize(nh);
    for (size_t h = 0; h < nh; ++h)
    {
      const std::uint64_t a = static_cast<std::uint64_t>(T[h]);
      const std::uint64_t b = static_cast<std::uint64_t>(T[h % 3 == 2 ? h - 2 : h + 1]);
      keys[h] = { (std::min(a, b) << 32) | std::max(a, b), static_cast<Index>(h) };
    }
    std::sort(keys.begin(), keys.end());
    // Count the long edges first, to respect the vertex budget.
    Index nLong = 0;
    for (size_t k = 0; k < nh; ++k)
    {
      if ((k == 0 || keys[k].first != keys[k - 1].first) &&
        dist(static_cast<Index>(keys[k].first >> 32), static_cast<Index>(keys[k].first & 0xFFFFFFFFu)) > maxLength)
      {
        ++nLong;
      }
    }
    const Index added = static_cast<Index>(P.size() / 3) - nv0;
    if (nLong == 0 || added + nLong > maxAdded)
    {
      break;
    }
    mid.assign(nh, -1);
    for (size_t k = 0; k < nh;)
    {
      size_t e = k;
      while (e < nh && keys[e].first == keys[k].first)
      {
        ++e;
      }
      const Index a = static_cast<Index>(keys[k].first >> 32);
      const Index b = static_cast<Index>(keys[k].first & 0xFFFFFFFFu);
      if (dist(a, b) > maxLength)
      {
        const Index id = static_cast<Index>(P.size() / 3);
        for (int c = 0; c < 3; ++c)
        {
          P.push_back(0.5 * (P[3 * a + c] + P[3 * b + c]));
        }
        for (size_t q = k; q < e; ++q)
        {
          mid[keys[q].second] = id;
        }
      }
      k = e;
    }
    next.clear();
    next.reserve(2 * T.size());
    auto tri = [&next](Index a, Index b, Index c) {
      next.push_back(a);
      next.push_back(b);
      next.push_back(c);
    };
    for (size_t f = 0; 3 * f < T.size(); ++f)
    {
      const Index v[3] = { T[3 * f], T[3 * f + 1], T[3 * f + 2] };
      const Index m[3] = { mid[3 * f], mid[3 * f + 1], mid[3 * f + 2] }; // m[c] on edge v[c] v[c+1]
      const int k = (m[0] >= 0) + (m[1] >= 0) + (m[2] >= 0);
      if (k == 0)
      {
        tri(v[0], v[1], v[2]);
        continue;
      }
      if (k == 3)
      {
        tri(v[0], m[0], m[2]);
        tri(m[0], v[1], m[1]);
        tri(m[2], m[1], v[2]);
        tri(m[0], m[1], m[2]);
        continue;
      }
      // Rotate: k = 1 -> the split edge is edge 0; k = 2 -> the unsplit
      // edge is edge 2.
      int r = 0;
      if (k == 1)
      {
        while (m[r] < 0)
        {
          ++r;
        }
      }
      else
      {
        while (m[(r + 2) % 3] >= 0)
        {
          ++r;
        }
      }
      const Index a = v[r];
      const Index b = v[(r + 1) % 3];
      const Index c = v[(r + 2) % 3];
      const Index mab = m[r];
      if (k == 1)
      {
        tri(a, mab, c);
        tri(mab, b, c);
        continue;
      }
      const Index mbc = m[(r + 1) % 3];
      tri(mab, b, mbc);
      if (dist(a, mbc) <= dist(mab, c))
      {
        tri(a, mab, mbc);
        tri(a, mbc, c);
      }
      else
      {
        tri(a, mab, c);
        tri(mab, mbc, c);
      }
    }
    T.swap(next);
  }
}
} // namespace

bool RefineLongEdges(const Points& V, const Triangles& F, double factor, Index maxAdded,
  std::vector<double>& P, std::vector<Index>& T)
{
  if (F.rows() == 0)
  {
    return false;
  }
  // Median over the face edges (interior edges counted twice: immaterial).
  std::vector<double> lengths(3 * static_cast<size_t>(F.rows()));
  for (Index f = 0; f < static_cast<Index>(F.rows()); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      lengths[3 * f + c] = (V.row(F(f, c)) - V.row(F(f, (c + 1) % 3))).norm();
    }
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  const double median = lengths[lengths.size() / 2];
  if (!(median > 0.0))
  {
    return false;
  }
  std::vector<double> points;
  std::vector<Index> triangles;
  SplitLongEdges(V, F, factor * median, maxAdded, points, triangles);
  if (points.size() / 3 <= static_cast<size_t>(V.rows()))
  {
    return false;
  }
  P.swap(points);
  T.swap(triangles);
  return true;
}

} // namespace meshseg
