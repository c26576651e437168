// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Clean.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <sstream>

namespace meshseg
{

std::string CleanMeshResult::Summary() const
{
  if (!this->Changed())
  {
    return std::string();
  }
  std::ostringstream os;
  const char* sep = "";
  if (this->MergedPoints > 0)
  {
    os << "merged " << this->MergedPoints << " duplicated point" << (this->MergedPoints > 1 ? "s" : "");
    sep = ", ";
  }
  if (this->RemovedFaces() > 0)
  {
    os << sep << "removed " << this->RemovedFaces() << " degenerate face"
       << (this->RemovedFaces() > 1 ? "s" : "") << " (";
    const char* inner = "";
    if (this->RepeatedVertexFaces > 0)
    {
      os << this->RepeatedVertexFaces << " using a vertex twice";
      inner = ", ";
    }
    if (this->ZeroAreaFaces > 0)
    {
      os << inner << this->ZeroAreaFaces << " of zero area";
      inner = ", ";
    }
    if (this->DuplicateFaces > 0)
    {
      os << inner << this->DuplicateFaces << " repeating another face";
    }
    os << ")";
  }
  return os.str();
}

namespace
{
using FaceVertices = std::vector<std::array<Index, 3>>;

/// A 64-bit mix of x (the finaliser of splitmix64).
std::uint64_t Mix(std::uint64_t x)
{
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/**
 * For items 0..n-1 taken in order, first[i] = the smallest j <= i with
 * same(i, j), where hash(i) == hash(j) whenever same(i, j): an open
 * addressing table of the first items seen. The result does not depend on
 * the hash, only its speed does.
 */
template <typename Hash, typename Same>
void FirstOccurrence(
  Index n, const Hash& hash, const Same& same, std::vector<Index>& first, const ProgressCallback& progress)
{
  std::size_t capacity = 16;
  while (capacity < 2 * static_cast<std::size_t>(n))
  {
    capacity *= 2;
  }
  std::vector<Index> table(capacity, -1);
  const std::size_t mask = capacity - 1;
  for (Index i = 0; i < n; ++i)
  {
    if (i % (1 << 20) == 0)
    {
      ReportProgress(progress, static_cast<double>(i) / static_cast<double>(n));
    }
    std::size_t slot = static_cast<std::size_t>(hash(i)) & mask;
    for (;;)
    {
      const Index j = table[slot];
      if (j < 0)
      {
        table[slot] = i;
        first[static_cast<std::size_t>(i)] = i;
        break;
      }
      if (same(i, j))
      {
        first[static_cast<std::size_t>(i)] = j;
        break;
      }
      slot = (slot + 1) & mask;
    }
  }
}

/// Throws meshseg::Error for a non-finite point or a face index out of range.
void CheckInput(const Points& V, const Triangles& F)
{
  const Index nv = static_cast<Index>(V.rows());
  const Index nf = static_cast<Index>(F.rows());
  for (Index i = 0; i < nv; ++i)
  {
    if (!std::isfinite(V(i, 0)) || !std::isfinite(V(i, 1)) || !std::isfinite(V(i, 2)))
    {
      std::ostringstream os;
      os << "point " << i << " has a NaN or infinite coordinate (" << V(i, 0) << ", " << V(i, 1)
         << ", " << V(i, 2) << ")";
      throw Error(os.str());
    }
  }
  for (Index f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (F(f, k) < 0 || F(f, k) >= nv)
      {
        std::ostringstream os;
        os << "face " << f << " uses point " << F(f, k) << ", outside [0, " << nv << ")";
        throw Error(os.str());
      }
    }
  }

}

/// Merges points of equal coordinates (MergeDuplicatePoints): the point
/// maps, MergedPoints and r.V.
void MergePoints(const Points& V, const CleanOptions& options, CleanMeshResult& r, const ProgressCallback& progress)
{
  const Index nv = static_cast<Index>(V.rows());
  // Points: merge those of equal coordinates into the smallest id.
  r.PointToClean.assign(static_cast<std::size_t>(nv), -1);
  std::vector<Index> representative(static_cast<std::size_t>(nv));
  std::iota(representative.begin(), representative.end(), 0);
  if (options.MergeDuplicatePoints && nv > 1)
  {
    // +0.0 turns -0 into +0, so both hash and compare as the same value;
    // there is no NaN (CheckInput), so equal bits are equal values.
    const auto bits = [&V](Index i, int k) {
      const double x = V(i, k) + 0.0;
      std::uint64_t b;
      std::memcpy(&b, &x, sizeof b);
      return b;
    };
    const auto hash = [&bits](Index i) {
      return Mix(Mix(Mix(bits(i, 0)) ^ bits(i, 1)) ^ bits(i, 2));
    };
    const auto same = [&bits](Index i, Index j) {
      return bits(i, 0) == bits(j, 0) && bits(i, 1) == bits(j, 1) && bits(i, 2) == bits(j, 2);
    };
    // In id order: each point becomes the first one of its coordinates.
    FirstOccurrence(nv, hash, same, representative, progress);
  }
  for (Index i = 0; i < nv; ++i)
  {
    const Index rep = representative[static_cast<std::size_t>(i)];
    if (rep == i)
    {
      r.PointToClean[static_cast<std::size_t>(i)] = static_cast<Index>(r.CleanToPoint.size());
      r.CleanToPoint.push_back(i);
    }
    else
    {
      r.PointToClean[static_cast<std::size_t>(i)] = r.PointToClean[static_cast<std::size_t>(rep)];
      ++r.MergedPoints;
    }
  }
  const Index ncv = static_cast<Index>(r.CleanToPoint.size());
  r.V.resize(ncv, 3);
  for (Index c = 0; c < ncv; ++c)
  {
    r.V.row(c) = V.row(r.CleanToPoint[static_cast<std::size_t>(c)]);
  }

}

/// Every face in clean vertex ids; faces using a point twice and faces of
/// zero area marked (r.Fates) and counted.
FaceVertices ClassifyFaces(const Triangles& F, const CleanOptions& options, CleanMeshResult& r)
{
  const Index nf = static_cast<Index>(F.rows());
  r.Fates.assign(static_cast<std::size_t>(nf), FaceFate::Kept);
  std::vector<std::array<Index, 3>> faces(static_cast<std::size_t>(nf));
  for (Index f = 0; f < nf; ++f)
  {
    auto& t = faces[static_cast<std::size_t>(f)];
    for (int k = 0; k < 3; ++k)
    {
      t[k] = r.PointToClean[static_cast<std::size_t>(F(f, k))];
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      if (!options.RemoveDegenerateFaces)
      {
        std::ostringstream os;
        os << "face " << f << " uses a point twice (" << F(f, 0) << ", " << F(f, 1) << ", "
           << F(f, 2) << (r.MergedPoints > 0 ? ", after merging duplicated points" : "")
           << "); turn on the removal of degenerate faces";
        throw Error(os.str());
      }
      r.Fates[static_cast<std::size_t>(f)] = FaceFate::RepeatedVertex;
      ++r.RepeatedVertexFaces;
      continue;
    }
    if (options.RemoveDegenerateFaces)
    {
      const Eigen::Vector3d a = r.V.row(t[0]).transpose();
      const Eigen::Vector3d b = r.V.row(t[1]).transpose();
      const Eigen::Vector3d c = r.V.row(t[2]).transpose();
      const double longest =
        std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
      if ((b - a).cross(c - a).norm() <= options.DegenerateAreaTolerance * longest)
      {
        r.Fates[static_cast<std::size_t>(f)] = FaceFate::ZeroArea;
        ++r.ZeroAreaFaces;
      }
    }
  }

  return faces;
}

/// For each kept face repeating an earlier kept face's vertices, that
/// earlier face (-1 otherwise); such faces are marked Duplicate.
std::vector<Index> FindRepeatedFaces(
  const FaceVertices& faces, const CleanOptions& options, CleanMeshResult& r, const ProgressCallback& progress)
{
  const Index nf = static_cast<Index>(faces.size());
  std::vector<Index> repeats(static_cast<std::size_t>(nf), -1);
  if (options.RemoveDegenerateFaces)
  {
    std::vector<Index> kept;
    kept.reserve(static_cast<std::size_t>(nf));
    std::vector<std::array<Index, 3>> sorted(static_cast<std::size_t>(nf));
    for (Index f = 0; f < nf; ++f)
    {
      if (r.Fates[static_cast<std::size_t>(f)] == FaceFate::Kept)
      {
        auto& t = sorted[kept.size()];
        t = faces[static_cast<std::size_t>(f)];
        std::sort(t.begin(), t.end());
        kept.push_back(f);
      }
    }
    const auto hash = [&sorted](Index i) {
      const auto& t = sorted[static_cast<std::size_t>(i)];
      return Mix((static_cast<std::uint64_t>(t[0]) << 32 | static_cast<std::uint32_t>(t[1])) ^
        Mix(static_cast<std::uint64_t>(t[2])));
    };
    const auto same = [&sorted](Index i, Index j) {
      return sorted[static_cast<std::size_t>(i)] == sorted[static_cast<std::size_t>(j)];
    };
    ReportProgress(progress, 0.3);
    std::vector<Index> first(kept.size());
    FirstOccurrence(static_cast<Index>(kept.size()), hash, same, first, SubRange(progress, 0.3, 1.0));
    for (std::size_t i = 0; i < kept.size(); ++i)
    {
      if (first[i] != static_cast<Index>(i))
      {
        const Index f = kept[i];
        repeats[static_cast<std::size_t>(f)] = kept[static_cast<std::size_t>(first[i])];
        r.Fates[static_cast<std::size_t>(f)] = FaceFate::Duplicate;
        ++r.DuplicateFaces;
      }
    }
  }

  return repeats;
}

/// The kept faces as r.F with the face maps; returns, per clean vertex, the
/// first clean face using it (-1 for none).
std::vector<Index> KeepFaces(const FaceVertices& faces, CleanMeshResult& r)
{
  const Index nf = static_cast<Index>(faces.size());
  const Index ncv = static_cast<Index>(r.V.rows());
  r.FaceToClean.assign(static_cast<std::size_t>(nf), -1);
  for (Index f = 0; f < nf; ++f)
  {
    if (r.Fates[static_cast<std::size_t>(f)] == FaceFate::Kept)
    {
      r.FaceToClean[static_cast<std::size_t>(f)] = static_cast<Index>(r.CleanToFace.size());
      r.CleanToFace.push_back(f);
    }
  }
  const Index ncf = static_cast<Index>(r.CleanToFace.size());
  r.F.resize(ncf, 3);
  std::vector<Index> firstFace(static_cast<std::size_t>(ncv), -1);
  for (Index c = 0; c < ncf; ++c)
  {
    const auto& t = faces[static_cast<std::size_t>(r.CleanToFace[static_cast<std::size_t>(c)])];
    for (int k = 0; k < 3; ++k)
    {
      r.F(c, k) = t[k];
      if (firstFace[static_cast<std::size_t>(t[k])] < 0)
      {
        firstFace[static_cast<std::size_t>(t[k])] = c;
      }
    }
  }
  return firstFace;
}

/// Removed faces take their results from the face they repeat, else from a
/// clean face at one of their vertices.
void MapRemovedFaces(const FaceVertices& faces, const std::vector<Index>& repeats,
  const std::vector<Index>& firstFace, CleanMeshResult& r)
{
  const Index nf = static_cast<Index>(faces.size());
  for (Index f = 0; f < nf; ++f)
  {
    const FaceFate fate = r.Fates[static_cast<std::size_t>(f)];
    if (fate == FaceFate::Kept)
    {
      continue;
    }
    if (fate == FaceFate::Duplicate)
    {
      r.FaceToClean[static_cast<std::size_t>(f)] =
        r.FaceToClean[static_cast<std::size_t>(repeats[static_cast<std::size_t>(f)])];
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const Index c = firstFace[static_cast<std::size_t>(faces[static_cast<std::size_t>(f)][k])];
      if (c >= 0)
      {
        r.FaceToClean[static_cast<std::size_t>(f)] = c;
        break;
      }
    }
  }

}

/// Removed faces away from every clean face (a stray sliver, a cluster of
/// degenerate faces) take the face at the clean vertex nearest to their
/// first point, so that every face gets results. Vertices with a face are
/// sorted by x and searched outwards from the query's x until the gap in x
/// exceeds the best distance.
void MapStrayFaces(const FaceVertices& faces, const std::vector<Index>& firstFace, CleanMeshResult& r)
{
  const Index nf = static_cast<Index>(faces.size());
  const Index ncv = static_cast<Index>(r.V.rows());
  const Index ncf = static_cast<Index>(r.F.rows());
  std::vector<Index> stray;
  for (Index f = 0; f < nf; ++f)
  {
    if (r.FaceToClean[static_cast<std::size_t>(f)] < 0)
    {
      stray.push_back(f);
    }
  }
  if (!stray.empty() && ncf > 0)
  {
    std::vector<Index> byX;
    for (Index c = 0; c < ncv; ++c)
    {
      if (firstFace[static_cast<std::size_t>(c)] >= 0)
      {
        byX.push_back(c);
      }
    }
    std::sort(byX.begin(), byX.end(), [&r](Index a, Index b) {
      return r.V(a, 0) != r.V(b, 0) ? r.V(a, 0) < r.V(b, 0) : a < b;
    });
    for (Index f : stray)
    {
      const Eigen::RowVector3d q = r.V.row(faces[static_cast<std::size_t>(f)][0]);
      const auto mid = std::lower_bound(byX.begin(), byX.end(), q(0),
        [&r](Index c, double x) { return r.V(c, 0) < x; });
      double best = std::numeric_limits<double>::infinity();
      Index nearest = -1;
      auto consider = [&](Index c) {
        const double d = (r.V.row(c) - q).squaredNorm();
        // (nearest < 0: distances can overflow to infinity on huge
        // coordinates; the first candidate is then taken.)
        if (nearest < 0 || d < best || (d == best && c < nearest))
        {
          best = d;
          nearest = c;
        }
      };
      for (auto it = mid; it != byX.end(); ++it)
      {
        const double dx = r.V(*it, 0) - q(0);
        if (dx * dx > best)
        {
          break;
        }
        consider(*it);
      }
      for (auto it = mid; it != byX.begin();)
      {
        --it;
        const double dx = q(0) - r.V(*it, 0);
        if (dx * dx > best)
        {
          break;
        }
        consider(*it);
      }
      r.FaceToClean[static_cast<std::size_t>(f)] = firstFace[static_cast<std::size_t>(nearest)];
    }
  }
}
} // namespace

CleanMeshResult CleanMesh(
  const Points& V, const Triangles& F, const CleanOptions& options, const ProgressCallback& progress)
{
  ReportProgress(progress, 0.0);
  CheckInput(V, F);
  ReportProgress(progress, 0.1);
  CleanMeshResult r;
  MergePoints(V, options, r, SubRange(progress, 0.1, 0.3));
  ReportProgress(progress, 0.3);
  const FaceVertices faces = ClassifyFaces(F, options, r);
  ReportProgress(progress, 0.5);
  const std::vector<Index> repeats = FindRepeatedFaces(faces, options, r, SubRange(progress, 0.5, 0.8));
  ReportProgress(progress, 0.8);
  const std::vector<Index> firstFace = KeepFaces(faces, r);
  ReportProgress(progress, 0.9);
  MapRemovedFaces(faces, repeats, firstFace, r);
  MapStrayFaces(faces, firstFace, r);
  ReportProgress(progress, 1.0);
  return r;
}

} // namespace meshseg
