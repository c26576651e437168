// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/IntrinsicDelaunay.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace meshseg
{

namespace
{
inline Index Next(Index h)
{
  return (h % 3 == 2) ? h - 2 : h + 1;
}
inline Index Prev(Index h)
{
  return (h % 3 == 0) ? h + 2 : h - 1;
}
} // namespace

//------------------------------------------------------------------------------
double IntrinsicTriangulation::TriangleArea(double a, double b, double c)
{
  // Kahan's formula: sort a >= b >= c, then
  // A = 1/4 sqrt((a+(b+c)) (c-(a-b)) (c+(a-b)) (a+(b-c))).
  if (a < b)
  {
    std::swap(a, b);
  }
  if (b < c)
  {
    std::swap(b, c);
  }
  if (a < b)
  {
    std::swap(a, b);
  }
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0.0 ? 0.25 * std::sqrt(p) : 0.0;
}

//------------------------------------------------------------------------------
void IntrinsicTriangulation::Validate(const Points& V, const Triangles& F)
{
  const Index nv = static_cast<Index>(V.rows());
  const Index nf = static_cast<Index>(F.rows());
  for (Index i = 0; i < nv; ++i)
  {
    if (!std::isfinite(V(i, 0)) || !std::isfinite(V(i, 1)) || !std::isfinite(V(i, 2)))
    {
      throw Error("IntrinsicTriangulation: vertex " + std::to_string(i) +
        " has a non-finite coordinate (NaN or infinity).");
    }
  }
  for (Index f = 0; f < nf; ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (F(f, c) < 0 || F(f, c) >= nv)
      {
        throw Error("IntrinsicTriangulation: face " + std::to_string(f) + " refers to vertex " +
          std::to_string(F(f, c)) + ", but the mesh has " + std::to_string(nv) + " vertices.");
      }
    }
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 2) == F(f, 0))
    {
      throw Error("IntrinsicTriangulation: face " + std::to_string(f) +
        " uses the same vertex twice (degenerate face).");
    }
  }
}

//------------------------------------------------------------------------------
IntrinsicTriangulation::IntrinsicTriangulation(const Points& V, const Triangles& F)
{
  const Index nv = static_cast<Index>(V.rows());
  const Index nf = static_cast<Index>(F.rows());
  this->NV = nv;
  Validate(V, F);

  // 1. Group the input halfedges by their unordered vertex pair (sort on a
  //    64-bit key; groups come out in (min, max) order, which fixes the edge
  //    ids deterministically).
  const Index nh = 3 * nf;
  std::vector<std::pair<std::uint64_t, Index>> keys(static_cast<size_t>(nh));
  for (Index h = 0; h < nh; ++h)
  {
    const Index f = h / 3;
    const int c = h % 3;
    const std::uint64_t a = static_cast<std::uint64_t>(F(f, c));
    const std::uint64_t b = static_cast<std::uint64_t>(F(f, (c + 1) % 3));
    keys[h] = { (std::min(a, b) << 32) | std::max(a, b), h };
  }
  std::sort(keys.begin(), keys.end());

  std::vector<Index> oldEdge(static_cast<size_t>(nh));
  std::vector<Index> groupStart; // CSR over groups into keys
  groupStart.reserve(static_cast<size_t>(nh) / 2 + 2);
  for (Index k = 0; k < nh; ++k)
  {
    if (k == 0 || keys[k].first != keys[k - 1].first)
    {
      groupStart.push_back(k);
    }
    oldEdge[keys[k].second] = static_cast<Index>(groupStart.size()) - 1;
  }
  const Index ne = static_cast<Index>(groupStart.size());
  groupStart.push_back(nh);

  // 2. Orient faces consistently, breadth first over manifold edges (two
  //    faces), lowest face id first. flip[f] = 1 reverses face f.
  //    Face adjacency in CSR form; "same" = both faces traverse the shared
  //    edge in the same direction (inconsistent as given).
  std::vector<Index> adjCount(static_cast<size_t>(nf) + 1, 0);
  for (Index e = 0; e < ne; ++e)
  {
    if (groupStart[e + 1] - groupStart[e] == 2)
    {
      ++adjCount[keys[groupStart[e]].second / 3 + 1];
      ++adjCount[keys[groupStart[e] + 1].second / 3 + 1];
    }
  }
  for (Index f = 0; f < nf; ++f)
  {
    adjCount[f + 1] += adjCount[f];
  }
  std::vector<Index> adjFace(static_cast<size_t>(adjCount[nf]));
  std::vector<unsigned char> adjSame(static_cast<size_t>(adjCount[nf]));
  {
    std::vector<Index> fill(adjCount.begin(), adjCount.end() - 1);
    for (Index e = 0; e < ne; ++e)
    {
      if (groupStart[e + 1] - groupStart[e] == 2)
      {
        const Index h1 = keys[groupStart[e]].second;
        const Index h2 = keys[groupStart[e] + 1].second;
        const Index f1 = h1 / 3;
        const Index f2 = h2 / 3;
        const unsigned char same = F(f1, h1 % 3) == F(f2, h2 % 3) ? 1 : 0;
        adjFace[fill[f1]] = f2;
        adjSame[fill[f1]++] = same;
        adjFace[fill[f2]] = f1;
        adjSame[fill[f2]++] = same;
      }
    }
  }
  std::vector<signed char> flip(static_cast<size_t>(nf), -1);
  std::vector<Index> queue;
  queue.reserve(static_cast<size_t>(nf));
  for (Index seed = 0; seed < nf; ++seed)
  {
    if (flip[seed] >= 0)
    {
      continue;
    }
    flip[seed] = 0;
    queue.clear();
    queue.push_back(seed);
    for (size_t q = 0; q < queue.size(); ++q)
    {
      const Index f = queue[q];
      for (Index k = adjCount[f]; k < adjCount[f + 1]; ++k)
      {
        const Index g = adjFace[k];
        if (flip[g] < 0)
        {
          flip[g] = static_cast<signed char>(flip[f] ^ adjSame[k]);
          queue.push_back(g);
        }
      }
    }
  }

  // 3. Halfedges of the (re-oriented) faces. A reversed face (v0, v2, v1)
  //    has halfedge c equal to the reverse of input halfedge 2 - c.
  this->HeVertex.resize(static_cast<size_t>(nh));
  this->HeLength.resize(static_cast<size_t>(nh));
  this->HeTwin.assign(static_cast<size_t>(nh), -1);
  this->HeEdge.resize(static_cast<size_t>(nh));
  auto newId = [&](Index hOld) -> Index {
    const Index f = hOld / 3;
    const int c = hOld % 3;
    return 3 * f + (flip[f] ? 2 - c : c);
  };
  for (Index f = 0; f < nf; ++f)
  {
    const Index v[3] = { F(f, 0), flip[f] ? F(f, 2) : F(f, 1), flip[f] ? F(f, 1) : F(f, 2) };
    for (int c = 0; c < 3; ++c)
    {
      const Index a = v[c];
      const Index b = v[(c + 1) % 3];
      this->HeVertex[3 * f + c] = a;
      this->HeLength[3 * f + c] = (V.row(a) - V.row(b)).norm();
    }
  }
  for (Index h = 0; h < nh; ++h)
  {
    this->HeEdge[newId(h)] = oldEdge[h];
  }

  this->EdgeHe.assign(static_cast<size_t>(ne), -1);
  this->EdgeType.assign(static_cast<size_t>(ne), Interior);
  for (Index e = 0; e < ne; ++e)
  {
    const Index count = groupStart[e + 1] - groupStart[e];
    Index first = std::numeric_limits<Index>::max();
    for (Index k = groupStart[e]; k < groupStart[e + 1]; ++k)
    {
      first = std::min(first, newId(keys[k].second));
    }
    this->EdgeHe[e] = first;
    if (count == 1)
    {
      this->EdgeType[e] = Boundary;
      ++this->NBoundary;
    }
    else if (count > 2)
    {
      this->EdgeType[e] = Fixed;
      ++this->NFixed;
    }
    else
    {
      const Index h1 = newId(keys[groupStart[e]].second);
      const Index h2 = newId(keys[groupStart[e] + 1].second);
      if (this->HeVertex[h1] != this->HeVertex[h2])
      {
        this->HeTwin[h1] = h2;
        this->HeTwin[h2] = h1;
      }
      else
      {
        // Orientation conflict left by the breadth-first pass: the surface is
        // not orientable around this edge. Keep the edge fixed.
        this->EdgeType[e] = Fixed;
        ++this->NFixed;
      }
    }
  }
}

//------------------------------------------------------------------------------
bool IntrinsicTriangulation::IsFlippable(Index e) const
{
  return this->EdgeType[e] == Interior;
}

//------------------------------------------------------------------------------
void IntrinsicTriangulation::EdgeVertices(Index e, Index& a, Index& b) const
{
  const Index h = this->EdgeHe[e];
  a = this->HeVertex[h];
  b = this->HeVertex[Next(h)];
}

//------------------------------------------------------------------------------
double IntrinsicTriangulation::FaceArea(Index f) const
{
  return TriangleArea(this->HeLength[3 * f], this->HeLength[3 * f + 1], this->HeLength[3 * f + 2]);
}

//------------------------------------------------------------------------------
double IntrinsicTriangulation::TotalArea() const
{
  double sum = 0.0;
  for (Index f = 0; f < this->NumberOfFaces(); ++f)
  {
    sum += this->FaceArea(f);
  }
  return sum;
}

//------------------------------------------------------------------------------
double IntrinsicTriangulation::CornerAngle(Index f, int c) const
{
  // Angle opposite side a between sides b and d: atan2(4A, b^2 + d^2 - a^2)
  // (tan = sin/cos with sin = 2A/(bd), cos = (b^2+d^2-a^2)/(2bd)); stable
  // for needle-like and cap-like triangles, in [0, pi].
  const double b = this->HeLength[3 * f + c];
  const double a = this->HeLength[3 * f + (c + 1) % 3];
  const double d = this->HeLength[3 * f + (c + 2) % 3];
  return std::atan2(4.0 * TriangleArea(a, b, d), b * b + d * d - a * a);
}

//------------------------------------------------------------------------------
double IntrinsicTriangulation::DelaunayIndicator(Index h, double& scale) const
{
  // Edge ij with opposite vertices k (face of h) and l (face of twin).
  // cot(alpha) = n1 / (4 A1), cot(beta) = n2 / (4 A2), so
  // sign(cot alpha + cot beta) = sign(n1 A2 + n2 A1): no division, so that
  // degenerate triangles (A = 0, angle pi) are handled (and get flipped).
  const Index t = this->HeTwin[h];
  const double lij = this->HeLength[h];
  const double ljk = this->HeLength[Next(h)];
  const double lki = this->HeLength[Prev(h)];
  const double lil = this->HeLength[Next(t)];
  const double llj = this->HeLength[Prev(t)];
  const double n1 = ljk * ljk + lki * lki - lij * lij;
  const double n2 = lil * lil + llj * llj - lij * lij;
  const double a1 = TriangleArea(lij, ljk, lki);
  const double a2 = TriangleArea(lij, lil, llj);
  scale = std::abs(n1) * a2 + std::abs(n2) * a1;
  return n1 * a2 + n2 * a1;
}

//------------------------------------------------------------------------------
bool IntrinsicTriangulation::IsDelaunay(Index e, double tolerance) const
{
  if (this->EdgeType[e] != Interior)
  {
    return true;
  }
  double scale = 0.0;
  const double value = this->DelaunayIndicator(this->EdgeHe[e], scale);
  return !(value < -tolerance * scale);
}

//------------------------------------------------------------------------------
double IntrinsicTriangulation::OppositeAngleSum(Index e) const
{
  if (this->EdgeType[e] != Interior)
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const Index h = this->EdgeHe[e];
  const Index t = this->HeTwin[h];
  // Corner opposite to halfedge h is the start of Prev(h).
  const Index ch = Prev(h);
  const Index ct = Prev(t);
  return this->CornerAngle(ch / 3, ch % 3) + this->CornerAngle(ct / 3, ct % 3);
}

//------------------------------------------------------------------------------
bool IntrinsicTriangulation::FlipEdge(Index e)
{
  if (e < 0 || e >= this->NumberOfEdges() || this->EdgeType[e] != Interior)
  {
    return false;
  }
  const Index a0 = this->EdgeHe[e];
  const Index b0 = this->HeTwin[a0];
  const Index a1 = Next(a0);
  const Index a2 = Next(a1);
  const Index b1 = Next(b0);
  const Index b2 = Next(b1);
  // Face A = (i, j, k) on halfedges a0 (i->j), a1 (j->k), a2 (k->i);
  // face B = (j, i, l) on halfedges b0 (j->i), b1 (i->l), b2 (l->j).
  const Index vi = this->HeVertex[a0];
  const Index vj = this->HeVertex[a1];
  const Index vk = this->HeVertex[a2];
  const Index vl = this->HeVertex[b2];
  const double lij = this->HeLength[a0];
  const double ljk = this->HeLength[a1];
  const double lki = this->HeLength[a2];
  const double lil = this->HeLength[b1];
  const double llj = this->HeLength[b2];
  if (!(lij > 0.0))
  {
    return false;
  }

  // Planar layout: i = (0, 0), j = (lij, 0), k above, l below the x axis.
  // Heights from the (stable) areas, abscissae from the law of cosines.
  const double areaA = TriangleArea(lij, ljk, lki);
  const double areaB = TriangleArea(lij, lil, llj);
  const double xk = (lij * lij + lki * lki - ljk * ljk) / (2.0 * lij);
  const double yk = 2.0 * areaA / lij;
  const double xl = (lij * lij + lil * lil - llj * llj) / (2.0 * lij);
  const double yl = -2.0 * areaB / lij;
  const double dy = yk - yl;
  if (!(dy > 0.0))
  {
    return false;
  }
  // The new edge k-l must cross the old edge strictly inside it (convex
  // quadrilateral); otherwise one of the new triangles would be inverted.
  const double xCross = xk + (xl - xk) * (yk / dy);
  if (!(xCross > 0.0 && xCross < lij))
  {
    return false;
  }
  const double lkl = std::hypot(xk - xl, yk - yl);

  // Old data of the four outer halfedges.
  const Index oldSlot[4] = { a1, a2, b1, b2 };
  Index oldTwin[4];
  Index oldEdgeId[4];
  double oldLen[4];
  for (int q = 0; q < 4; ++q)
  {
    oldTwin[q] = this->HeTwin[oldSlot[q]];
    oldEdgeId[q] = this->HeEdge[oldSlot[q]];
    oldLen[q] = this->HeLength[oldSlot[q]];
  }
  // Where each old outer halfedge goes: a1 (j->k) -> b2, a2 (k->i) -> a1,
  // b1 (i->l) -> a2, b2 (l->j) -> b1.
  const Index newSlot[4] = { b2, a1, a2, b1 };
  auto reloc = [&](Index h) -> Index {
    for (int q = 0; q < 4; ++q)
    {
      if (h == oldSlot[q])
      {
        return newSlot[q];
      }
    }
    return h;
  };

  // New faces: A = (l, k, i) on a0 (l->k), a1 (k->i), a2 (i->l);
  //            B = (k, l, j) on b0 (k->l), b1 (l->j), b2 (j->k).
  this->HeVertex[a0] = vl;
  this->HeVertex[a1] = vk;
  this->HeVertex[a2] = vi;
  this->HeVertex[b0] = vk;
  this->HeVertex[b1] = vl;
  this->HeVertex[b2] = vj;
  this->HeLength[a0] = lkl;
  this->HeLength[b0] = lkl;
  for (int q = 0; q < 4; ++q)
  {
    const Index s = newSlot[q];
    this->HeLength[s] = oldLen[q];
    this->HeEdge[s] = oldEdgeId[q];
    this->EdgeHe[oldEdgeId[q]] = s;
  }
  for (int q = 0; q < 4; ++q)
  {
    const Index s = newSlot[q];
    if (oldTwin[q] < 0)
    {
      this->HeTwin[s] = -1;
      continue;
    }
    const Index t = reloc(oldTwin[q]);
    this->HeTwin[s] = t;
    if (t / 3 != a0 / 3 && t / 3 != b0 / 3)
    {
      this->HeTwin[t] = s;
    }
  }
  // a0 and b0 stay twins and keep edge id e.
  // EdgeHe of the outer edges may now point to either of their halfedges;
  // keep the lower id for determinism.
  for (int q = 0; q < 4; ++q)
  {
    const Index s = newSlot[q];
    const Index t = this->HeTwin[s];
    if (t >= 0 && t < s)
    {
      this->EdgeHe[oldEdgeId[q]] = t;
    }
  }
  this->EdgeHe[e] = std::min(a0, b0);
  ++this->NFlips;
  return true;
}

//------------------------------------------------------------------------------
Index IntrinsicTriangulation::FlipToDelaunay(const Options& opts, const ProgressCallback& progress)
{
  if (!(opts.DelaunayTolerance >= 0.0) || !std::isfinite(opts.DelaunayTolerance))
  {
    throw Error("IntrinsicTriangulation: DelaunayTolerance must be a finite number >= 0.");
  }
  if (!(opts.MaximumFlipsPerEdge > 0.0))
  {
    throw Error("IntrinsicTriangulation: MaximumFlipsPerEdge must be > 0.");
  }
  this->FlipLimitHit = false;
  const Index ne = this->NumberOfEdges();
  const double limitD = opts.MaximumFlipsPerEdge * static_cast<double>(ne) + 1000.0;
  const long long limit = limitD > 1e18 ? static_cast<long long>(1e18) : static_cast<long long>(limitD);

  // Stack of edges to check; pushed in decreasing order so the lowest id is
  // examined first (deterministic).
  std::vector<Index> stack;
  stack.reserve(static_cast<size_t>(ne));
  std::vector<unsigned char> queued(static_cast<size_t>(ne), 0);
  for (Index e = ne - 1; e >= 0; --e)
  {
    if (this->EdgeType[e] == Interior)
    {
      stack.push_back(e);
      queued[e] = 1;
    }
  }
  ReportProgress(progress, 0.0);
  long long flips = 0;
  long long processed = 0;
  while (!stack.empty())
  {
    const Index e = stack.back();
    stack.pop_back();
    queued[e] = 0;
    if ((++processed & 0xFFFF) == 0)
    {
      ReportProgress(progress,
        static_cast<double>(processed) / static_cast<double>(processed + stack.size()));
    }
    if (this->IsDelaunay(e, opts.DelaunayTolerance))
    {
      continue;
    }
    if (!this->FlipEdge(e))
    {
      continue;
    }
    if (++flips >= limit)
    {
      this->FlipLimitHit = true;
      break;
    }
    // Re-examine the four outer edges of the quadrilateral.
    const Index h = this->EdgeHe[e];
    const Index t = this->HeTwin[h];
    const Index outer[4] = { Next(h), Prev(h), Next(t), Prev(t) };
    for (Index o : outer)
    {
      const Index oe = this->HeEdge[o];
      if (!queued[oe] && this->EdgeType[oe] == Interior)
      {
        queued[oe] = 1;
        stack.push_back(oe);
      }
    }
  }
  ReportProgress(progress, 1.0);
  return static_cast<Index>(flips);
}

} // namespace meshseg
