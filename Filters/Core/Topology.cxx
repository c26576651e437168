// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Topology.h"

#include "meshseg/Parallel.h"
#include "meshseg/UnionFind.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <utility>

namespace meshseg
{

namespace
{
// +1 when a -> b is a side of the (ordered) triangle t, -1 when b -> a is.
int SideDirection(const Index t[3], Index a, Index b)
{
  for (int k = 0; k < 3; ++k)
  {
    if (t[k] == a && t[(k + 1) % 3] == b)
    {
      return 1;
    }
  }
  return -1;
}
} // namespace

TriMeshTopology::TriMeshTopology(const Points& V, const Triangles& F, const ProgressCallback& progress, int threads)
{
  ReportProgress(progress, 0.0);
  Validate(V, F);
  NumV = static_cast<Index>(V.rows());
  NumF = static_cast<Index>(F.rows());
  ReportProgress(progress, 0.1);
  BuildEdges(V, F, threads, SubRange(progress, 0.1, 0.5));
  ReportProgress(progress, 0.5);
  BuildComponents(F);
  ReportProgress(progress, 0.6);
  Orient(V, F, SubRange(progress, 0.6, 0.8));
  ReportProgress(progress, 0.8);
  BuildGeometry(V, threads, SubRange(progress, 0.8, 1.0));
  ReportProgress(progress, 1.0);
}

void TriMeshTopology::Validate(const Points& V, const Triangles& F) const
{
  if (V.rows() > static_cast<Eigen::Index>(1 << 30) || F.rows() > static_cast<Eigen::Index>(1 << 29))
  {
    throw Error("mesh too large: at most 2^30 vertices and 2^29 faces are supported");
  }
  for (Eigen::Index i = 0; i < V.rows(); ++i)
  {
    if (!std::isfinite(V(i, 0)) || !std::isfinite(V(i, 1)) || !std::isfinite(V(i, 2)))
    {
      throw Error("vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or infinity)");
    }
  }
  const Index nv = static_cast<Index>(V.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (F(f, k) < 0 || F(f, k) >= nv)
      {
        throw Error("face " + std::to_string(f) + " references vertex " + std::to_string(F(f, k)) +
          ", outside the valid range [0, " + std::to_string(nv) + ")");
      }
    }
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2))
    {
      throw Error("face " + std::to_string(f) + " is degenerate: it uses vertex " +
        std::to_string(F(f, 0) == F(f, 1) || F(f, 0) == F(f, 2) ? F(f, 0) : F(f, 1)) + " twice");
    }
  }
}

void TriMeshTopology::BuildEdges(const Points& V, const Triangles& F, int threads, const ProgressCallback& progress)
{
  // Order the 3F sides by (min vertex, max vertex, face*3+k): unique edges in
  // lexicographic order and their faces sorted by id. A counting sort by the
  // min vertex (stable, so by side index within a vertex) then a sort of
  // each vertex's few sides: linear time, about 4x faster than one sort of
  // all sides at two million faces. Within the bucket of its min vertex a
  // side is (max vertex << 32 | side index), so a bucket sorts as integers.
  const size_t nh = 3 * static_cast<size_t>(NumF);
  auto side = [&F](Index f, int k) {
    Index a = F(f, k);
    Index b = F(f, (k + 1) % 3);
    return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  };
  std::vector<size_t> start(static_cast<size_t>(NumV) + 1, 0);
  for (Index f = 0; f < NumF; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++start[side(f, k).first + 1];
    }
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  ReportProgress(progress, 0.15);
  std::vector<std::uint64_t> sides(nh);
  {
    std::vector<size_t> next(start.begin(), start.end() - 1);
    for (Index f = 0; f < NumF; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const auto [a, b] = side(f, k);
        sides[next[a]++] = (static_cast<std::uint64_t>(b) << 32) | static_cast<std::uint32_t>(3 * f + k);
      }
    }
  }
  ReportProgress(progress, 0.3);

  // Each chunk of vertices sorts its buckets and counts its edges; the
  // edges are then numbered in vertex order, so in lexicographic order.
  constexpr Index kVertexGrain = 1 << 16;
  const Index chunks = ParallelChunkCount(NumV, kVertexGrain);
  std::vector<Index> chunkEdges(static_cast<size_t>(chunks) + 1, 0);
  ParallelFor(NumV, kVertexGrain, threads, [&](const ParallelChunk& chunk) {
    Index count = 0;
    for (Index v = chunk.Begin; v < chunk.End; ++v)
    {
      std::sort(sides.begin() + start[v], sides.begin() + start[v + 1]);
      for (size_t i = start[v]; i < start[v + 1]; ++i)
      {
        count += (i == start[v] || (sides[i] >> 32) != (sides[i - 1] >> 32));
      }
    }
    chunkEdges[chunk.Number + 1] = count;
  }, SubRange(progress, 0.3, 0.6));
  std::partial_sum(chunkEdges.begin(), chunkEdges.end(), chunkEdges.begin());

  const Index ne = chunkEdges.back();
  // Allocations of this size take a noticeable time of their own.
  FaceEdges.assign(nh, -1);
  EdgeVerts.resize(static_cast<size_t>(ne));
  ReportProgress(progress, 0.65);
  EFOffsets.resize(static_cast<size_t>(ne) + 1);
  EFFaces.resize(nh);
  EdgeLengths.resize(static_cast<size_t>(ne));
  EFOffsets[ne] = static_cast<Index>(nh);
  std::vector<Index> boundary(static_cast<size_t>(chunks), 0), nonManifold(static_cast<size_t>(chunks), 0);
  ParallelFor(NumV, kVertexGrain, threads, [&](const ParallelChunk& chunk) {
    Index e = chunkEdges[chunk.Number] - 1;
    for (Index v = chunk.Begin; v < chunk.End; ++v)
    {
      for (size_t i = start[v]; i < start[v + 1]; ++i)
      {
        const Index b = static_cast<Index>(sides[i] >> 32);
        const std::uint32_t s = static_cast<std::uint32_t>(sides[i]);
        if (i == start[v] || (sides[i - 1] >> 32) != static_cast<std::uint64_t>(b))
        {
          ++e;
          EdgeVerts[e] = { v, b };
          EFOffsets[e] = static_cast<Index>(i);
          EdgeLengths[e] = (V.row(v) - V.row(b)).norm();
        }
        FaceEdges[s] = e;
        EFFaces[i] = static_cast<Index>(s / 3);
      }
    }
    // The faces of this chunk's edges (its last edge's end where the
    // chunk's buckets end).
    const Index last = chunkEdges[chunk.Number + 1] - 1;
    for (Index c = chunkEdges[chunk.Number]; c <= last; ++c)
    {
      const Index end = c < last ? EFOffsets[c + 1] : static_cast<Index>(start[chunk.End]);
      const Index faces = end - EFOffsets[c];
      boundary[chunk.Number] += (faces == 1);
      nonManifold[chunk.Number] += (faces > 2);
    }
  }, SubRange(progress, 0.7, 0.8));
  NumBoundary = std::accumulate(boundary.begin(), boundary.end(), Index(0));
  NumNonManifold = std::accumulate(nonManifold.begin(), nonManifold.end(), Index(0));

  // One-ring CSR. Visiting edges in lexicographic order appends, for every
  // vertex v, first the smaller neighbours (edges (a, v), increasing a) and
  // then the larger ones (edges (v, b), increasing b): rings come out sorted.
  RingOffsets.assign(static_cast<size_t>(NumV) + 1, 0);
  for (const auto& ev : EdgeVerts)
  {
    ++RingOffsets[ev[0] + 1];
    ++RingOffsets[ev[1] + 1];
  }
  std::partial_sum(RingOffsets.begin(), RingOffsets.end(), RingOffsets.begin());
  ReportProgress(progress, 0.82);
  RingVerts.resize(2 * static_cast<size_t>(ne));
  RingEdges.resize(2 * static_cast<size_t>(ne));
  ReportProgress(progress, 0.85);
  std::vector<Index> fill(RingOffsets.begin(), RingOffsets.end() - 1);
  for (Index e = 0; e < ne; ++e)
  {
    const Index a = EdgeVerts[e][0], b = EdgeVerts[e][1];
    RingVerts[fill[a]] = b;
    RingEdges[fill[a]++] = e;
    RingVerts[fill[b]] = a;
    RingEdges[fill[b]++] = e;
  }

  ReportProgress(progress, 0.9);
  // Vertex-face CSR (counting sort: faces come out in increasing id).
  VFOffsets.assign(static_cast<size_t>(NumV) + 1, 0);
  for (Index f = 0; f < NumF; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++VFOffsets[F(f, k) + 1];
    }
  }
  std::partial_sum(VFOffsets.begin(), VFOffsets.end(), VFOffsets.begin());
  ReportProgress(progress, 0.95);
  VFFaces.resize(nh);
  fill.assign(VFOffsets.begin(), VFOffsets.end() - 1);
  for (Index f = 0; f < NumF; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      VFFaces[fill[F(f, k)]++] = f;
    }
  }
}

Index TriMeshTopology::FindEdge(Index a, Index b) const
{
  if (a < 0 || b < 0 || a >= NumV || b >= NumV)
  {
    return -1;
  }
  const IndexRange ring = OneRing(a);
  const Index* it = std::lower_bound(ring.begin(), ring.end(), b);
  if (it == ring.end() || *it != b)
  {
    return -1;
  }
  return RingEdges[static_cast<size_t>(it - RingVerts.data())];
}

void TriMeshTopology::TwoRing(Index v, std::vector<Index>& out) const
{
  out.clear();
  for (Index u : OneRing(v))
  {
    out.push_back(u);
    for (Index w : OneRing(u))
    {
      if (w != v)
      {
        out.push_back(w);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

void TriMeshTopology::BuildComponents(const Triangles& F)
{
  UnionFind sets(NumV);
  for (Index f = 0; f < NumF; ++f)
  {
    for (int k = 1; k < 3; ++k)
    {
      sets.Unite(F(f, 0), F(f, k));
    }
  }
  // Components in the order of their smallest vertex id.
  NumComp = NumberPieces(sets, NumV, VertexComp);
  FaceComp.resize(NumF);
  for (Index f = 0; f < NumF; ++f)
  {
    FaceComp[f] = VertexComp[F(f, 0)];
  }
  // Closed component: has faces, and every edge of it has exactly 2 faces.
  CompClosed.assign(NumComp, 0);
  for (Index f = 0; f < NumF; ++f)
  {
    CompClosed[FaceComp[f]] = 1;
  }
  for (Index e = 0; e < NumEdges(); ++e)
  {
    if (EdgeFaces(e).size() != 2)
    {
      CompClosed[VertexComp[EdgeVerts[e][0]]] = 0;
    }
  }
}

void TriMeshTopology::Orient(const Points& V, const Triangles& F, const ProgressCallback& progress)
{
  OFaces = F;
  FaceFlipped.assign(NumF, 0);
  CompFlipped.assign(NumComp, 0);
  AnyFlipped = false;
  Orientable = true;

  std::vector<Index> patch(NumF, -1);
  std::vector<Index> queue;
  queue.reserve(NumF);
  // Whether the open patch of `faces` is a closed surface with holes: its
  // boundary edges shorter in all than the square root of its area.
  const auto closedWithHoles = [&](const std::vector<Index>& faces) {
    double area = 0.0, rim = 0.0;
    for (Index f : faces)
    {
      const Eigen::RowVector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      area += 0.5 * (b - a).cross(c - a).norm();
      for (int k = 0; k < 3; ++k)
      {
        const Index e = FaceEdge(f, k);
        if (EdgeFaces(e).size() == 1)
        {
          rim += (V.row(EdgeVerts[e][0]) - V.row(EdgeVerts[e][1])).norm();
        }
      }
    }
    return rim * rim < area;
  };
  Index numPatches = 0;
  Index visited = 0;
  for (Index seed = 0; seed < NumF; ++seed)
  {
    if (patch[seed] >= 0)
    {
      continue;
    }
    // Breadth-first traversal of one patch across manifold edges.
    const Index p = numPatches++;
    queue.clear();
    queue.push_back(seed);
    patch[seed] = p;
    bool closed = true;
    for (size_t qi = 0; qi < queue.size(); ++qi)
    {
      const Index f = queue[qi];
      if (++visited % 65536 == 0)
      {
        ReportProgress(progress, static_cast<double>(visited) / static_cast<double>(NumF));
      }
      const Index* tf = OFaces.row(f).data();
      for (int k = 0; k < 3; ++k)
      {
        const Index e = FaceEdge(f, k);
        const IndexRange ef = EdgeFaces(e);
        if (ef.size() != 2)
        {
          closed = false;
          continue;
        }
        const Index g = ef[0] == f ? ef[1] : ef[0];
        const Index a = EdgeVerts[e][0], b = EdgeVerts[e][1];
        const int df = SideDirection(tf, a, b);
        Index* tg = OFaces.row(g).data();
        if (patch[g] < 0)
        {
          if (SideDirection(tg, a, b) == df)
          {
            std::swap(tg[1], tg[2]);
            FaceFlipped[g] ^= 1;
          }
          patch[g] = p;
          queue.push_back(g);
        }
        else if (SideDirection(tg, a, b) == df)
        {
          Orientable = false; // conflict: non-orientable patch
        }
      }
    }
    // A closed patch faces outward: positive signed volume, taken relative
    // to the first vertex of the seed face for accuracy (any origin gives
    // the volume). An open patch keeps the file's orientation, unless it is
    // a closed surface with holes (a scan): its rims shorter in all than the
    // square root of its area (a flat disc's are 3.5 times that, a
    // hemisphere's 2.5). Such a patch faces away from its centroid
    // (positive volume of the cones from it), outward whatever the file
    // says: a scan stored inside out had every fold concave, and none of
    // its segments merged.
    const bool withHoles = !closed && closedWithHoles(queue);
    if (closed || withHoles)
    {
      Eigen::RowVector3d origin = V.row(OFaces(seed, 0));
      if (withHoles)
      {
        origin.setZero();
        for (Index f : queue)
        {
          origin += V.row(OFaces(f, 0)) + V.row(OFaces(f, 1)) + V.row(OFaces(f, 2));
        }
        origin /= 3.0 * static_cast<double>(queue.size());
      }
      double vol = 0.0;
      for (Index f : queue)
      {
        const Eigen::Vector3d p0 = (V.row(OFaces(f, 0)) - origin).transpose();
        const Eigen::Vector3d p1 = (V.row(OFaces(f, 1)) - origin).transpose();
        const Eigen::Vector3d p2 = (V.row(OFaces(f, 2)) - origin).transpose();
        vol += p0.dot(p1.cross(p2));
      }
      if (vol < 0.0)
      {
        for (Index f : queue)
        {
          std::swap(OFaces(f, 1), OFaces(f, 2));
          FaceFlipped[f] ^= 1;
        }
      }
    }
  }
  for (Index f = 0; f < NumF; ++f)
  {
    if (FaceFlipped[f])
    {
      CompFlipped[FaceComp[f]] = 1;
      AnyFlipped = true;
    }
  }
}

void TriMeshTopology::BuildGeometry(const Points& V, int threads, const ProgressCallback& progress)
{
  FNormals.resize(NumF, 3);
  FAreas.resize(NumF);
  VNormals.resize(NumV, 3);
  VAreas.resize(NumV);
  VMeanEdge.resize(NumV);
  // Face f's doubled area vector (|c| = 2 * area).
  const auto cross = [&](Index f) {
    const Eigen::RowVector3d p0 = V.row(OFaces(f, 0));
    return Eigen::RowVector3d((V.row(OFaces(f, 1)) - p0).cross(V.row(OFaces(f, 2)) - p0));
  };
  ParallelFor(NumF, 1 << 16, threads, [&](const ParallelChunk& chunk) {
    for (Index f = chunk.Begin; f < chunk.End; ++f)
    {
      const Eigen::RowVector3d c = cross(f);
      const double n2 = c.norm();
      FAreas[f] = 0.5 * n2;
      FNormals.row(f) = n2 > 0.0 ? Eigen::RowVector3d(c / n2) : Eigen::RowVector3d::Zero();
    }
  }, SubRange(progress, 0.0, 0.5));
  // Each vertex adds its faces' area vectors and areas in increasing face
  // order (VertexFaces): the same sums on any thread count.
  ParallelFor(NumV, 1 << 16, threads, [&](const ParallelChunk& chunk) {
    for (Index v = chunk.Begin; v < chunk.End; ++v)
    {
      Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
      double area = 0.0;
      for (Index f : VertexFaces(v))
      {
        sum += cross(f); // area-weighted
        area += FAreas[f] / 3.0;
      }
      const double n = sum.norm();
      VNormals.row(v) = n > 0.0 ? Eigen::RowVector3d(sum / n) : sum;
      VAreas[v] = area;
      const IndexRange re = OneRingEdges(v);
      double s = 0.0;
      for (Index e : re)
      {
        s += EdgeLengths[e];
      }
      VMeanEdge[v] = re.empty() ? 0.0 : s / re.size();
    }
  }, SubRange(progress, 0.5, 1.0));
}

std::vector<double> ComponentAreas(const TriMeshTopology& topo)
{
  std::vector<double> area(static_cast<std::size_t>(topo.NumComponents()), 0.0);
  for (Index f = 0; f < topo.NumFaces(); ++f)
  {
    area[topo.FaceComponents()[f]] += topo.FaceAreas()[f];
  }
  return area;
}

} // namespace meshseg
