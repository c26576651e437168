// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/ExactGeodesic.h"

#include "meshseg/DijkstraGeodesic.h" // ValidateGeodesicQuery

#include <algorithm>
#include <cmath>
#include <string>

namespace meshseg
{

namespace
{
constexpr double kTwoPi = 6.283185307179586476925286766559;
const double kInf = std::numeric_limits<double>::infinity();

inline bool Later(double ka, std::uint32_t kinda, std::uint32_t ida, double kb, std::uint32_t kindb,
  std::uint32_t idb)
{
  if (ka != kb)
  {
    return ka > kb;
  }
  if (kinda != kindb)
  {
    return kinda > kindb;
  }
  return ida > idb;
}
} // namespace

ExactGeodesicSolver::ExactGeodesicSolver(
  const TriMeshTopology& topology, const Points& V, const Options& options)
  : Opts(options)
{
  if (V.rows() != topology.NumVertices())
  {
    throw Error("ExactGeodesicSolver: the points do not match the topology");
  }
  if (!(Opts.flatAngleTolerance >= 0.0) || !(Opts.filterTolerance >= 0.0) ||
    !(Opts.degenerateTolerance >= 0.0) || !(Opts.minWindowWidth >= 0.0) ||
    !(Opts.windowBudgetPerFace > 0.0))
  {
    throw Error("ExactGeodesicSolver: tolerances must be >= 0 and the window budget > 0");
  }
  NV = topology.NumVertices();
  NF = topology.NumFaces();
  P = V;
  // Input face order (OrientedFaces swaps corners 1 and 2 of flipped faces);
  // the per-face edge ids refer to the input order.
  const Triangles& of = topology.OrientedFaces();
  FaceVerts.resize(3 * static_cast<size_t>(NF));
  FaceEdgeIds.resize(3 * static_cast<size_t>(NF));
  for (Index f = 0; f < NF; ++f)
  {
    const bool flip = topology.IsFaceFlipped(f);
    FaceVerts[3 * f + 0] = of(f, 0);
    FaceVerts[3 * f + 1] = flip ? of(f, 2) : of(f, 1);
    FaceVerts[3 * f + 2] = flip ? of(f, 1) : of(f, 2);
    for (int k = 0; k < 3; ++k)
    {
      FaceEdgeIds[3 * f + k] = topology.FaceEdge(f, k);
    }
  }
  // Duplicated triangles (the same three corners, in any order) are one piece
  // of surface: windows enter, and vertices emit into, only the first of them.
  // A window entering a copy across an edge it shares with another copy only
  // folds paths back onto the same surface (never shorter), and exactly tied
  // windows are not filtered, so copies multiplied windows until the window
  // budget stopped the query (found by fuzzing).
  {
    std::vector<std::pair<std::array<Index, 3>, Index>> sorted(static_cast<size_t>(NF));
    for (Index f = 0; f < NF; ++f)
    {
      std::array<Index, 3> key{ FaceVerts[3 * f], FaceVerts[3 * f + 1], FaceVerts[3 * f + 2] };
      std::sort(key.begin(), key.end());
      sorted[static_cast<size_t>(f)] = { key, f };
    }
    std::sort(sorted.begin(), sorted.end());
    CanonicalFace.resize(static_cast<size_t>(NF));
    for (size_t i = 0; i < sorted.size(); ++i)
    {
      const bool copy = i > 0 && sorted[i].first == sorted[i - 1].first;
      CanonicalFace[static_cast<size_t>(sorted[i].second)] =
        copy ? CanonicalFace[static_cast<size_t>(sorted[i - 1].second)] : sorted[i].second;
    }
  }
  const Index ne = topology.NumEdges();
  EdgeV.resize(ne);
  EdgeLen.resize(ne);
  EFOffsets.resize(static_cast<size_t>(ne) + 1);
  EFOffsets[0] = 0;
  EFFaces.clear();
  for (Index e = 0; e < ne; ++e)
  {
    EdgeV[e] = topology.EdgeVertices(e);
    EdgeLen[e] = topology.EdgeLength(e);
    for (Index f : topology.EdgeFaces(e))
    {
      EFFaces.push_back(f);
    }
    EFOffsets[e + 1] = static_cast<Index>(EFFaces.size());
  }
  VFOffsets.resize(static_cast<size_t>(NV) + 1);
  VFOffsets[0] = 0;
  VFFaces.clear();
  for (Index v = 0; v < NV; ++v)
  {
    for (Index f : topology.VertexFaces(v))
    {
      VFFaces.push_back(f);
    }
    VFOffsets[v + 1] = static_cast<Index>(VFFaces.size());
  }

  // Degenerate faces: height over the longest side below degenerateTolerance
  // times that side (this includes faces with a zero-length side).
  DegenerateFace.assign(NF, 0);
  Emitter.assign(NV, 0);
  std::vector<double> angle(NV, 0.0);
  for (Index f = 0; f < NF; ++f)
  {
    double lmax = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      lmax = std::max(lmax, EdgeLen[FaceEdgeIds[3 * f + k]]);
    }
    const Eigen::RowVector3d p0 = P.row(FaceVerts[3 * f]);
    const Eigen::RowVector3d e1 = P.row(FaceVerts[3 * f + 1]) - p0;
    const Eigen::RowVector3d e2 = P.row(FaceVerts[3 * f + 2]) - p0;
    const double twiceArea = e1.cross(e2).norm();
    if (!(lmax > 0.0) || twiceArea <= Opts.degenerateTolerance * lmax * lmax)
    {
      DegenerateFace[f] = 1;
      for (int k = 0; k < 3; ++k)
      {
        Emitter[FaceVerts[3 * f + k]] = 1;
      }
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const Index v = FaceVerts[3 * f + k];
      const Eigen::RowVector3d u = P.row(FaceVerts[3 * f + (k + 1) % 3]) - P.row(v);
      const Eigen::RowVector3d w = P.row(FaceVerts[3 * f + (k + 2) % 3]) - P.row(v);
      angle[v] += std::atan2(u.cross(w).norm(), u.dot(w));
    }
  }
  for (Index v = 0; v < NV; ++v)
  {
    const IndexRange edges = topology.OneRingEdges(v);
    bool manifoldFan = edges.size() == topology.VertexFaces(v).size();
    for (Index e : edges)
    {
      manifoldFan = manifoldFan && topology.EdgeFaces(e).size() == 2;
    }
    if (!manifoldFan || angle[v] > kTwoPi + Opts.flatAngleTolerance)
    {
      Emitter[v] = 1;
    }
  }
}

void ExactGeodesicSolver::Push(double key, std::uint32_t id, std::uint32_t kind)
{
  Heap.push_back(HeapItem{ key, id, kind });
  std::push_heap(Heap.begin(), Heap.end(), [](const HeapItem& a, const HeapItem& b) {
    return Later(a.key, a.kind, a.id, b.key, b.kind, b.id);
  });
}

void ExactGeodesicSolver::UpdateVertex(Index v, double d, Index label)
{
  if (d < D[v] || (d == D[v] && label < Label[v]))
  {
    if (D[v] == kInf)
    {
      ++Reached;
    }
    D[v] = d;
    Label[v] = label;
    if (Emitter[v] && d <= MaxDist)
    {
      Push(d, static_cast<std::uint32_t>(v), 0);
    }
  }
}

void ExactGeodesicSolver::EmitFromVertex(Index v)
{
  Emitted[v] = D[v];
  const double sigma = D[v];
  const Index label = Label[v];
  for (Index i = VFOffsets[v]; i < VFOffsets[v + 1]; ++i)
  {
    const Index f = VFFaces[i];
    if (CanonicalFace[f] != f)
    {
      continue; // a copy of another face emits nothing of its own
    }
    int j = 0;
    while (FaceVerts[3 * f + j] != v)
    {
      ++j;
    }
    const Index e = FaceEdgeIds[3 * f + (j + 1) % 3];      // opposite side
    const Index ej = FaceEdgeIds[3 * f + j];               // v - corner j+1
    const Index ek = FaceEdgeIds[3 * f + (j + 2) % 3];     // corner j+2 - v
    const Index cj = FaceVerts[3 * f + (j + 1) % 3];
    const double lj = EdgeLen[ej], lk = EdgeLen[ek];
    const Index a = EdgeV[e][0];
    const double la = (a == cj) ? lj : lk; // |v a|
    const double lb = (a == cj) ? lk : lj; // |v b|
    if (DegenerateFace[f])
    {
      // Do not unfold a degenerate face: propagate along its sides only.
      UpdateVertex(EdgeV[e][0], sigma + la, label);
      UpdateVertex(EdgeV[e][1], sigma + lb, label);
      continue;
    }
    const double L = EdgeLen[e];
    const double sx = (L * L + la * la - lb * lb) / (2.0 * L);
    const double sy = -std::sqrt(std::max(0.0, la * la - sx * sx));
    CreateWindow(e, f, 0.0, L, sx, sy, sigma, label);
  }
}

bool ExactGeodesicSolver::Trim(Window& w) const
{
  // Vertex filter with trimming (see header). With r(x) = |I - (x, 0)|:
  //  - A dominates x where D(A) + x < r(x) + sigma. f(x) = r(x) - x is
  //    non-increasing with range (-sx, inf), so this is x < xa, xa the root
  //    of r(x) = x + c, c = D(A) - sigma: xa = (|I|^2 - c^2) / (2 (c + sx));
  //    if c <= -sx every x is dominated.
  //  - B dominates x where D(B) + (L - x) < r(x) + sigma. r(x) + x is
  //    non-decreasing with range (sx, inf), so this is x > xb, the root of
  //    r(x) = K - x, K = L + D(B) - sigma: xb = (K^2 - |I|^2) / (2 (K - sx));
  //    if K <= sx every x is dominated.
  // The tolerance shifts c and K up, so only strictly dominated parts go.
  const double L = EdgeLen[w.edge];
  const Index a = EdgeV[w.edge][0], b = EdgeV[w.edge][1];
  const double r2 = w.sx * w.sx + w.sy * w.sy;
  if (D[a] < kInf)
  {
    const double c = D[a] - w.sigma + Tol * (D[a] + L);
    if (c <= -w.sx)
    {
      return true;
    }
    w.b0 = std::max(w.b0, (r2 - c * c) / (2.0 * (c + w.sx)));
  }
  if (D[b] < kInf)
  {
    const double K = L + D[b] - w.sigma + Tol * (D[b] + L);
    if (K <= w.sx)
    {
      return true;
    }
    w.b1 = std::min(w.b1, (K * K - r2) / (2.0 * (K - w.sx)));
  }
  return !(w.b1 - w.b0 > Opts.minWindowWidth * L);
}

void ExactGeodesicSolver::CreateWindow(Index edge, Index fromFace, double t0, double t1, double sx,
  double sy, double sigma, Index label)
{
  const double L = EdgeLen[edge];
  t0 = std::max(0.0, t0);
  t1 = std::min(L, t1);
  sy = std::min(sy, 0.0);
  const double eps = Opts.minWindowWidth * L;
  // A window touching an endpoint of its edge gives a path to that vertex.
  if (t0 <= eps)
  {
    UpdateVertex(EdgeV[edge][0], std::hypot(sx, sy) + sigma, label);
  }
  if (t1 >= L - eps)
  {
    UpdateVertex(EdgeV[edge][1], std::hypot(L - sx, sy) + sigma, label);
  }
  if (!(t1 - t0 > eps))
  {
    return; // empty or negligible window (also rejects NaN)
  }
  Window w{ t0, t1, sx, sy, sigma, edge, fromFace, label };
  if (Trim(w))
  {
    return;
  }
  const double key = (sx >= w.b0 && sx <= w.b1)
    ? -sy + sigma
    : std::min(std::hypot(w.b0 - sx, sy), std::hypot(w.b1 - sx, sy)) + sigma;
  if (key > MaxDist)
  {
    return;
  }
  std::uint32_t id;
  if (!FreeList.empty())
  {
    id = FreeList.back();
    FreeList.pop_back();
    Pool[id] = w;
  }
  else
  {
    id = static_cast<std::uint32_t>(Pool.size());
    Pool.push_back(w);
  }
  ++WindowsCreated;
  ++LiveWindows;
  PeakWindows = std::max(PeakWindows, LiveWindows);
  if (WindowsCreated > Budget)
  {
    throw Error("exact geodesic: window budget exceeded (" + std::to_string(Budget) +
      " windows); the mesh is probably badly degenerate");
  }
  Push(key, id, 1);
}

void ExactGeodesicSolver::Propagate(const Window& w, Index g)
{
  if (DegenerateFace[g])
  {
    return; // its vertices are pseudo-sources (see constructor)
  }
  const Index e = w.edge;
  int k = 0;
  while (k < 3 && FaceEdgeIds[3 * g + k] != e)
  {
    ++k;
  }
  if (k == 3)
  {
    return; // cannot happen with a consistent topology
  }
  const Index a = EdgeV[e][0], b = EdgeV[e][1];
  const Index C = FaceVerts[3 * g + (k + 2) % 3];
  const bool kIsA = FaceVerts[3 * g + k] == a;
  const Index eA = FaceEdgeIds[3 * g + (kIsA ? (k + 2) % 3 : (k + 1) % 3)]; // a - C
  const Index eB = FaceEdgeIds[3 * g + (kIsA ? (k + 1) % 3 : (k + 2) % 3)]; // C - b
  const double L = EdgeLen[e], la = EdgeLen[eA], lb = EdgeLen[eB];
  const double cx = (L * L + la * la - lb * lb) / (2.0 * L);
  const double cy = std::sqrt(std::max(0.0, la * la - cx * cx));
  if (!(cy > Opts.degenerateTolerance * L))
  {
    return;
  }
  const double sx = w.sx, sy = w.sy, sigma = w.sigma;
  // Where the ray from the source image through C crosses the edge.
  const double xC = sx + (cx - sx) * (-sy) / (cy - sy);
  bool left = false, right = false;
  double lx0 = w.b0, lx1 = w.b1, rx0 = w.b0, rx1 = w.b1;
  bool hitsC = false;
  if (xC >= w.b0 && xC <= w.b1)
  {
    hitsC = true;
    const double dC = std::hypot(cx - sx, cy - sy) + sigma;
    UpdateVertex(C, dC, w.label);
    left = right = true;
    lx1 = xC;
    rx0 = xC;
    // One angle, one split (see header).
    SplitRecord& r = Splits[3 * static_cast<size_t>(g) + k];
    if (dC < r.d)
    {
      r = SplitRecord{ dC, xC, w.fromFace };
    }
    else if (r.fromFace == w.fromFace && dC > r.d * (1.0 + Tol))
    {
      if (xC < r.x)
      {
        right = false;
      }
      else if (xC > r.x)
      {
        left = false;
      }
    }
  }
  else if (xC < w.b0)
  {
    right = true;
  }
  else
  {
    left = true;
  }

  // Child frame: edge (u0 -> u1) with the face g on the y < 0 side.
  auto emit = [&](Index ce, double p0x, double p0y, double p1x, double p1y, double refx, double refy,
                double tStart, double tEnd, double len) {
    // tStart/tEnd: positions along the child edge measured from (p0x, p0y).
    const double dx = (p1x - p0x) / len, dy = (p1y - p0y) / len;
    const double ix = sx - p0x, iy = sy - p0y;
    double nsx = ix * dx + iy * dy;
    double nsy = dx * iy - dy * ix;
    const double ry = dx * (refy - p0y) - dy * (refx - p0x);
    if (ry > 0.0)
    {
      nsy = -nsy;
    }
    CreateWindow(ce, g, std::min(tStart, tEnd), std::max(tStart, tEnd), nsx, nsy, sigma, w.label);
  };
  if (left)
  {
    // Ray through (x, 0) meets a + t (C - a) at t = -sy x / (-sy cx - cy (x - sx)).
    auto tAt = [&](double x) {
      const double den = -sy * cx - cy * (x - sx);
      if (!(den > 0.0))
      {
        return 1.0;
      }
      return std::min(1.0, std::max(0.0, -sy * x / den));
    };
    const double t0 = tAt(lx0);
    const double t1 = hitsC ? 1.0 : tAt(lx1);
    if (EdgeV[eA][0] == a)
    {
      emit(eA, 0.0, 0.0, cx, cy, L, 0.0, t0 * la, t1 * la, la);
    }
    else
    {
      emit(eA, cx, cy, 0.0, 0.0, L, 0.0, (1.0 - t0) * la, (1.0 - t1) * la, la);
    }
  }
  if (right)
  {
    // Ray through (x, 0) meets b + t (C - b) at
    // t = sy (L - x) / ((cx - L)(-sy) - cy (x - sx)).
    auto tAt = [&](double x) {
      const double den = (cx - L) * (-sy) - cy * (x - sx);
      if (!(den < 0.0))
      {
        return 1.0;
      }
      return std::min(1.0, std::max(0.0, sy * (L - x) / den));
    };
    const double t0 = hitsC ? 1.0 : tAt(rx0);
    const double t1 = tAt(rx1);
    if (EdgeV[eB][0] == b)
    {
      emit(eB, L, 0.0, cx, cy, 0.0, 0.0, t0 * lb, t1 * lb, lb);
    }
    else
    {
      emit(eB, cx, cy, L, 0.0, 0.0, 0.0, (1.0 - t0) * lb, (1.0 - t1) * lb, lb);
    }
  }
}

void ExactGeodesicSolver::Compute(const std::vector<Index>& sources, double maxDistance,
  std::vector<double>& distance, std::vector<Index>* nearestSource, const ProgressCallback& progress)
{
  ValidateGeodesicQuery(sources, NV, maxDistance);
  ReportProgress(progress, 0.0);
  MaxDist = maxDistance;
  Tol = Opts.filterTolerance;
  D.assign(NV, kInf);
  Label.assign(NV, -1);
  Emitted.assign(NV, kInf);
  Splits.assign(3 * static_cast<size_t>(NF), SplitRecord{ kInf, 0.0, -1 });
  Pool.clear();
  FreeList.clear();
  Heap.clear();
  Reached = 0;
  WindowsCreated = PeakWindows = LiveWindows = 0;
  Budget = static_cast<std::int64_t>(std::min(4e18, Opts.windowBudgetPerFace * NF + 1e5));

  for (size_t i = 0; i < sources.size(); ++i)
  {
    const Index s = sources[i];
    if (Label[s] < 0)
    {
      if (D[s] == kInf)
      {
        ++Reached;
      }
      D[s] = 0.0;
      Label[s] = static_cast<Index>(i);
      Push(0.0, static_cast<std::uint32_t>(s), 0);
    }
  }
  const auto later = [](const HeapItem& x, const HeapItem& y) {
    return Later(x.key, x.kind, x.id, y.key, y.kind, y.id);
  };
  std::int64_t pops = 0;
  while (!Heap.empty())
  {
    std::pop_heap(Heap.begin(), Heap.end(), later);
    const HeapItem top = Heap.back();
    Heap.pop_back();
    if ((++pops & 8191) == 0)
    {
      ReportProgress(progress, std::min(0.99, static_cast<double>(Reached) / std::max<Index>(NV, 1)));
    }
    if (top.key > MaxDist)
    {
      break;
    }
    if (top.kind == 0)
    {
      const Index v = static_cast<Index>(top.id);
      if (top.key == D[v] && D[v] < Emitted[v])
      {
        EmitFromVertex(v);
      }
      continue;
    }
    Window w = Pool[top.id];
    FreeList.push_back(top.id);
    --LiveWindows;
    if (Trim(w))
    {
      continue;
    }
    for (Index i = EFOffsets[w.edge]; i < EFOffsets[w.edge + 1]; ++i)
    {
      const Index g = EFFaces[i];
      if (g != w.fromFace && CanonicalFace[g] == g)
      {
        Propagate(w, g);
      }
    }
  }

  distance.resize(NV);
  for (Index v = 0; v < NV; ++v)
  {
    if (D[v] <= MaxDist)
    {
      distance[v] = D[v];
    }
    else
    {
      distance[v] = kInf;
      Label[v] = -1;
    }
  }
  if (nearestSource)
  {
    *nearestSource = Label;
  }
  // Release the queue memory of large queries (keeps the solver small).
  Heap.clear();
  Heap.shrink_to_fit();
  Pool.clear();
  Pool.shrink_to_fit();
  FreeList.clear();
  FreeList.shrink_to_fit();
  ReportProgress(progress, 1.0);
}

} // namespace meshseg
