// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/BoundaryWidening.h"

#include <algorithm>
#include <cmath>

namespace meshseg
{

BoundaryWidening::BoundaryWidening(const TriMeshTopology& topo, const Points& V, const std::vector<Index>& faceLabels,
  Index labels, double widening)
  : Topo(topo)
  , V(V)
  , FaceLabels(faceLabels)
  , Widening(widening)
  , Regions(static_cast<std::size_t>(labels), -1)
{
}

bool BoundaryWidening::Thin(Index p, Index q, double length, const RegionOf& region)
{
  const std::pair<Index, Index> key = std::minmax(p, q);
  const auto known = this->Measured.find(key);
  if (known != this->Measured.end())
  {
    return known->second;
  }
  if (this->Stamp.empty())
  {
    // Gathered at the first question: the automatic cut asks none.
    for (Index e = 0; e < this->Topo.NumEdges(); ++e)
    {
      const IndexRange ef = this->Topo.EdgeFaces(e);
      for (Index k = 1; k < ef.size(); ++k)
      {
        const Index a = this->FaceLabels[ef[0]], b = this->FaceLabels[ef[k]];
        if (a != b)
        {
          this->FinePairEdges[std::minmax(a, b)].push_back(e);
          break;
        }
      }
    }
    this->Stamp.assign(static_cast<std::size_t>(this->Topo.NumFaces()), -1);
  }
  // Each fine label's region, looked up once for what follows.
  for (std::size_t label = 0; label < this->Regions.size(); ++label)
  {
    this->Regions[label] = region(static_cast<Index>(label));
  }
  std::vector<Index> edges;
  for (const auto& [pair, pairEdges] : this->FinePairEdges)
  {
    const Index a = this->Regions[pair.first], b = this->Regions[pair.second];
    if ((a == p && b == q) || (a == q && b == p))
    {
      edges.insert(edges.end(), pairEdges.begin(), pairEdges.end());
    }
  }
  const double reach = length / M_PI;
  const double limit = this->Widening * length * reach;
  const bool thin = reach > 0.0 && this->SideArea(edges, p, q, reach, limit) < limit &&
    this->SideArea(edges, q, p, reach, limit) < limit;
  this->Measured[key] = thin;
  return thin;
}

void BoundaryWidening::Forget(Index region)
{
  for (auto it = this->Measured.begin(); it != this->Measured.end();)
  {
    it = it->first.first == region || it->first.second == region ? this->Measured.erase(it) : std::next(it);
  }
}

double BoundaryWidening::SideArea(
  const std::vector<Index>& edges, Index side, Index other, double reach, double limit)
{
  // A breadth-first walk from the side's faces at the boundary through
  // every face not of the other region, each face carrying the boundary
  // point it was reached from: the distance to that point stands for the
  // distance to the boundary. It stops once the area reaches `limit`.
  const Index walk = this->Walk++;
  std::vector<Index> faces;
  std::vector<Eigen::RowVector3d> from;
  for (Index e : edges)
  {
    const auto& ev = this->Topo.EdgeVertices(e);
    const Eigen::RowVector3d middle = 0.5 * (this->V.row(ev[0]) + this->V.row(ev[1]));
    for (Index f : this->Topo.EdgeFaces(e))
    {
      if (this->Stamp[f] != walk && this->Regions[this->FaceLabels[f]] == side)
      {
        this->Stamp[f] = walk;
        faces.push_back(f);
        from.push_back(middle);
      }
    }
  }
  const Triangles& F = this->Topo.OrientedFaces();
  const auto centroid = [&](Index f) {
    return ((this->V.row(F(f, 0)) + this->V.row(F(f, 1)) + this->V.row(F(f, 2))) / 3.0).eval();
  };
  const double r2 = reach * reach;
  double area = 0.0;
  for (std::size_t next = 0; next < faces.size() && area < limit; ++next)
  {
    const Index f = faces[next];
    area += this->Topo.FaceAreas()[f];
    for (int k = 0; k < 3; ++k)
    {
      for (Index g : this->Topo.EdgeFaces(this->Topo.FaceEdge(f, k)))
      {
        if (this->Stamp[g] != walk && this->Regions[this->FaceLabels[g]] != other &&
          (centroid(g) - from[next]).squaredNorm() <= r2)
        {
          this->Stamp[g] = walk;
          faces.push_back(g);
          from.push_back(from[next]);
        }
      }
    }
  }
  return area;
}

} // namespace meshseg
