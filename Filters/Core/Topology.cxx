// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Topology.h"

#include "meshseg/UnionFind.h"

#include <algorithm>
#include <cmath>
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

TriMeshTopology::TriMeshTopology(const Points& V, const Triangles& F, const ProgressCallback& progress)
{
  ReportProgress(progress, 0.0);
  Validate(V, F);
  NumV = static_cast<Index>(V.rows());
  NumF = static_cast<Index>(F.rows());
  ReportProgress(progress, 0.1);
  BuildEdges(V, F, progress); // reports up to 0.5
  ReportProgress(progress, 0.5);
  BuildComponents(F);
  ReportProgress(progress, 0.6);
  Orient(V, F);
  ReportProgress(progress, 0.8);
  BuildGeometry(V);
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

void TriMeshTopology::BuildEdges(const Points& V, const Triangles& F, const ProgressCallback& progress)
{
  // Order the 3F sides by (min vertex, max vertex, face*3+k): unique edges in
  // lexicographic order and their faces sorted by id. A counting sort by the
  // min vertex (stable, so by side index within a vertex) then a sort of
  // each vertex's few sides: linear time, about 4x faster than one sort of
  // all sides at two million faces.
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
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sides(nh);
  {
    std::vector<size_t> next(start.begin(), start.end() - 1);
    for (Index f = 0; f < NumF; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const auto [a, b] = side(f, k);
        sides[next[a]++] = { (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b),
          static_cast<std::uint32_t>(3 * static_cast<size_t>(f) + k) };
      }
    }
  }
  ReportProgress(progress, 0.2);
  for (Index v = 0; v < NumV; ++v)
  {
    std::sort(sides.begin() + start[v], sides.begin() + start[v + 1]);
  }
  ReportProgress(progress, 0.3);

  FaceEdges.assign(nh, -1);
  EdgeVerts.clear();
  EFOffsets.clear();
  EFFaces.resize(nh);
  EFOffsets.push_back(0);
  for (size_t i = 0; i < nh; ++i)
  {
    if (i == 0 || sides[i].first != sides[i - 1].first)
    {
      if (i != 0)
      {
        EFOffsets.push_back(static_cast<Index>(i));
      }
      EdgeVerts.push_back({ static_cast<Index>(sides[i].first >> 32),
        static_cast<Index>(sides[i].first & 0xffffffffu) });
    }
    const Index e = static_cast<Index>(EdgeVerts.size()) - 1;
    FaceEdges[sides[i].second] = e;
    EFFaces[i] = static_cast<Index>(sides[i].second / 3);
  }
  if (nh != 0)
  {
    EFOffsets.push_back(static_cast<Index>(nh));
  }
  ReportProgress(progress, 0.4);
  const Index ne = static_cast<Index>(EdgeVerts.size());
  NumBoundary = NumNonManifold = 0;
  EdgeLengths.resize(ne);
  for (Index e = 0; e < ne; ++e)
  {
    const Index c = EFOffsets[e + 1] - EFOffsets[e];
    NumBoundary += (c == 1);
    NumNonManifold += (c > 2);
    EdgeLengths[e] = (V.row(EdgeVerts[e][0]) - V.row(EdgeVerts[e][1])).norm();
  }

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
  RingVerts.resize(2 * static_cast<size_t>(ne));
  RingEdges.resize(2 * static_cast<size_t>(ne));
  std::vector<Index> fill(RingOffsets.begin(), RingOffsets.end() - 1);
  for (Index e = 0; e < ne; ++e)
  {
    const Index a = EdgeVerts[e][0], b = EdgeVerts[e][1];
    RingVerts[fill[a]] = b;
    RingEdges[fill[a]++] = e;
    RingVerts[fill[b]] = a;
    RingEdges[fill[b]++] = e;
  }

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

void TriMeshTopology::Orient(const Points& V, const Triangles& F)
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

void TriMeshTopology::BuildGeometry(const Points& V)
{
  FNormals.setZero(NumF, 3);
  FAreas.setZero(NumF);
  VNormals.setZero(NumV, 3);
  VAreas.setZero(NumV);
  VMeanEdge.setZero(NumV);
  for (Index f = 0; f < NumF; ++f)
  {
    const Eigen::RowVector3d p0 = V.row(OFaces(f, 0));
    const Eigen::RowVector3d c = (V.row(OFaces(f, 1)) - p0).cross(V.row(OFaces(f, 2)) - p0);
    const double n2 = c.norm();
    FAreas[f] = 0.5 * n2;
    if (n2 > 0.0)
    {
      FNormals.row(f) = c / n2;
    }
    for (int k = 0; k < 3; ++k)
    {
      VNormals.row(OFaces(f, k)) += c; // area-weighted (|c| = 2 * area)
      VAreas[OFaces(f, k)] += FAreas[f] / 3.0;
    }
  }
  for (Index v = 0; v < NumV; ++v)
  {
    const double n = VNormals.row(v).norm();
    if (n > 0.0)
    {
      VNormals.row(v) /= n;
    }
    const IndexRange re = OneRingEdges(v);
    if (!re.empty())
    {
      double s = 0.0;
      for (Index e : re)
      {
        s += EdgeLengths[e];
      }
      VMeanEdge[v] = s / re.size();
    }
  }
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
