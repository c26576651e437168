// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/Curvature.h"

#include "meshseg/Parallel.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>

namespace meshseg
{

namespace
{

constexpr double kPi = 3.14159265358979323846;

/// Relative eigenvalue threshold below which the normal equations of the fit
/// are considered rank deficient (coordinates are scaled to O(1) first).
constexpr double kRankTolerance = 1e-9;

/// Below this value of |k| * (neighbourhood size) both curvatures count as
/// zero for the shape index (planar point, shape index 0).
constexpr double kFlatTolerance = 1e-9;

/// Deterministic orthonormal tangent pair for a unit normal n.
void TangentFrame(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2)
{
  // Use the coordinate axis least aligned with n (ties: lowest axis index).
  int axis = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(n[k]) < std::abs(n[axis]))
    {
      axis = k;
    }
  }
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e[axis] = 1.0;
  t1 = (e - e.dot(n) * n).normalized();
  t2 = n.cross(t1);
}

/// Local coordinates of the neighbourhood (x, y, z per point), reused.
struct Neighbourhood
{
  std::vector<double> X, Y, Z;
  double Scale = 0.0; ///< RMS tangential distance of the points to p
};

/**
 * Least-squares fit of z = a x^2 + b x y + c y^2 [+ d x + e y] and principal
 * curvatures of the fitted surface at the origin. Returns false when the
 * system is rank deficient or the result is not finite.
 * Output curvatures follow the outward convention (sphere: +1/r).
 */
bool FitQuadric(const Neighbourhood& nb, bool linear, const Eigen::Vector3d& t1,
  const Eigen::Vector3d& t2, const Eigen::Vector3d& n, double& kmin, double& kmax,
  Eigen::Vector3d& dmin, Eigen::Vector3d& dmax)
{
  const int cols = linear ? 5 : 3;
  const double h = nb.Scale;
  if (!(h > 0.0))
  {
    return false;
  }
  // Normal equations in coordinates scaled by h (u = x/h, w = y/h, zeta = z/h),
  // so that all columns are O(1) and the rank test is scale invariant.
  Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> r = Eigen::Matrix<double, 5, 1>::Zero();
  int usable = 0;
  for (std::size_t i = 0; i < nb.X.size(); ++i)
  {
    const double u = nb.X[i] / h, w = nb.Y[i] / h, zeta = nb.Z[i] / h;
    if (u == 0.0 && w == 0.0)
    {
      continue; // a point at p's tangential position carries no information
    }
    ++usable;
    Eigen::Matrix<double, 5, 1> row;
    row << u * u, u * w, w * w, u, w;
    M.noalias() += row * row.transpose();
    r += zeta * row;
  }
  if (usable < cols)
  {
    return false;
  }
  Eigen::Matrix<double, 5, 1> coef = Eigen::Matrix<double, 5, 1>::Zero();
  if (linear)
  {
    // Pivoted LDL^T: its pivots measure the rank as the eigenvalues do, for
    // much less work than an eigen decomposition.
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>> ldlt(M);
    const auto d = ldlt.vectorD().cwiseAbs();
    if (ldlt.info() != Eigen::Success || !(d.minCoeff() > kRankTolerance * d.maxCoeff()))
    {
      return false;
    }
    coef = ldlt.solve(r);
  }
  else
  {
    const Eigen::Matrix3d M3 = M.topLeftCorner<3, 3>();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M3);
    const auto& ev = es.eigenvalues();
    if (!(ev[0] > kRankTolerance * ev[2]))
    {
      return false;
    }
    const Eigen::Vector3d r3 = r.head<3>();
    coef.head<3>() =
      es.eigenvectors() * ((es.eigenvectors().transpose() * r3).array() / ev.array()).matrix();
  }
  const double a = coef[0] / h, b = coef[1] / h, c = coef[2] / h;
  const double d = coef[3], e = coef[4];

  // First and second fundamental forms of (x, y, f(x, y)) at the origin with
  // the upward (+n) normal (-d, -e, 1)/sqrt(g).
  const double g = 1.0 + d * d + e * e;
  const double sg = std::sqrt(g);
  // Cholesky factor of I = [[1+d^2, de], [de, 1+e^2]] (always SPD).
  const double l11 = std::sqrt(1.0 + d * d);
  const double l21 = d * e / l11;
  const double l22 = std::sqrt(std::max(1.0 + e * e - l21 * l21, 1e-300));
  Eigen::Matrix2d L;
  L << l11, 0.0, l21, l22;
  Eigen::Matrix2d II;
  II << 2.0 * a / sg, b / sg, b / sg, 2.0 * c / sg;
  // Generalised problem II v = lambda I v  <=>  (L^-1 II L^-T) u = lambda u,
  // v = L^-T u.
  const Eigen::Matrix2d Linv = L.inverse();
  const Eigen::Matrix2d S = Linv * II * Linv.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es2;
  es2.computeDirect(0.5 * (S + S.transpose()));
  const Eigen::Vector2d lambda = es2.eigenvalues(); // ascending
  const Eigen::Matrix2d U = Linv.transpose() * es2.eigenvectors();
  // Tangent vectors of the fitted surface in 3D.
  const Eigen::Vector3d Xu = t1 + d * n;
  const Eigen::Vector3d Xv = t2 + e * n;
  // Outward convention: kappa = -lambda (the surface bends away from +n on a
  // convex bump, where lambda < 0). So the smallest lambda gives kmax.
  kmax = -lambda[0];
  kmin = -lambda[1];
  dmax = (U(0, 0) * Xu + U(1, 0) * Xv).normalized();
  dmin = (U(0, 1) * Xu + U(1, 1) * Xv).normalized();
  return std::isfinite(kmin) && std::isfinite(kmax) && dmin.allFinite() && dmax.allFinite() &&
    dmin.squaredNorm() > 0.5 && dmax.squaredNorm() > 0.5;
}

/// One worker's ring search state: visited stamps (#V, the vertex whose
/// rings stamped them), the ring buffer, the neighbourhood, and the counts
/// of the fallbacks it took.
struct FitScratch
{
  std::vector<Index> Stamp;
  std::vector<Index> Ring;
  Neighbourhood Nb;
  Index Widened = 0, Reduced = 0, Failed = 0;
};

/// The curvatures of vertex v into `res` (its entries only), with the
/// caller's scratch `s` (no stamp equal to v on entry).
void FitVertex(const TriMeshTopology& topo, const Points& V, const CurvatureOptions& options, Index v,
  FitScratch& s, CurvatureResult& res)
{
  std::vector<Index>& stamp = s.Stamp;
  std::vector<Index>& ring = s.Ring;
  Neighbourhood& nb = s.Nb;
  const Points& normals = topo.VertexNormals();
  Eigen::Vector3d n = normals.row(v).transpose();
  const bool hasNormal = n.allFinite() && n.squaredNorm() > 0.25;
  if (hasNormal)
  {
    n.normalize();
  }
  else
  {
    n = Eigen::Vector3d::UnitZ(); // only used for the fallback directions
  }
  Eigen::Vector3d t1, t2;
  TangentFrame(n, t1, t2);
  const Eigen::Vector3d p = V.row(v).transpose();

  // Ring collection by BFS over mesh edges; `levelEnd` marks where the
  // current ring ends so that one more ring can be appended if needed.
  ring.clear();
  stamp[v] = v;
  std::size_t levelBegin = 0;
  ring.push_back(v);
  std::size_t levelEnd = 1;
  auto addRing = [&]() {
    for (std::size_t i = levelBegin; i < levelEnd; ++i)
    {
      for (Index w : topo.OneRing(ring[i]))
      {
        if (stamp[w] != v)
        {
          stamp[w] = v;
          ring.push_back(w);
        }
      }
    }
    levelBegin = levelEnd;
    levelEnd = ring.size();
  };
  auto buildNeighbourhood = [&]() {
    nb.X.clear();
    nb.Y.clear();
    nb.Z.clear();
    double s2 = 0.0;
    for (std::size_t i = 1; i < ring.size(); ++i) // ring[0] is v itself
    {
      const Eigen::Vector3d q = V.row(ring[i]).transpose() - p;
      const double x = q.dot(t1), y = q.dot(t2), z = q.dot(n);
      nb.X.push_back(x);
      nb.Y.push_back(y);
      nb.Z.push_back(z);
      s2 += x * x + y * y;
    }
    nb.Scale = nb.X.empty() ? 0.0 : std::sqrt(s2 / static_cast<double>(nb.X.size()));
  };
  for (int k = 0; k < options.NumberOfRings; ++k)
  {
    addRing();
  }

  double kmin = 0.0, kmax = 0.0;
  Eigen::Vector3d dmin = t1, dmax = t2;
  bool ok = false;
  if (hasNormal)
  {
    buildNeighbourhood();
    ok = FitQuadric(nb, options.FitLinearTerms, t1, t2, n, kmin, kmax, dmin, dmax);
    if (!ok)
    {
      // Too few neighbours or a degenerate configuration: widen by one ring.
      addRing();
      buildNeighbourhood();
      ok = FitQuadric(nb, options.FitLinearTerms, t1, t2, n, kmin, kmax, dmin, dmax);
      if (ok)
      {
        ++s.Widened;
      }
      else if (options.FitLinearTerms)
      {
        // Last resort: trust the vertex normal, fit 3 terms only.
        ok = FitQuadric(nb, false, t1, t2, n, kmin, kmax, dmin, dmax);
        if (ok)
        {
          ++s.Reduced;
        }
      }
    }
  }
  if (!ok)
  {
    ++s.Failed;
    kmin = kmax = 0.0;
    dmin = t1;
    dmax = t2;
  }
  res.MinCurvature[v] = kmin;
  res.MaxCurvature[v] = kmax;
  res.Mean[v] = 0.5 * (kmin + kmax);
  res.Gauss[v] = kmin * kmax;
  res.Absolute[v] = std::abs(kmin) + std::abs(kmax);
  const double h = nb.Scale;
  const bool flat = !ok ||
    (std::abs(kmin) * h < kFlatTolerance && std::abs(kmax) * h < kFlatTolerance);
  // atan2 form of (2/pi) atan((kmax+kmin)/(kmax-kmin)); kmax - kmin >= 0.
  res.ShapeIndex[v] = flat ? 0.0 : (2.0 / kPi) * std::atan2(kmax + kmin, kmax - kmin);
  if (options.ComputeDirections)
  {
    res.MinDirection.row(v) = dmin.transpose();
    res.MaxDirection.row(v) = dmax.transpose();
  }
}

} // namespace

CurvatureResult ComputeCurvatures(const TriMeshTopology& topo, const Points& V,
  const CurvatureOptions& options, const ProgressCallback& progress)
{
  const Index nv = topo.NumVertices();
  if (V.rows() != nv)
  {
    throw Error("ComputeCurvatures: the point array has " + std::to_string(V.rows()) +
      " vertices but the topology was built for " + std::to_string(nv));
  }
  if (options.NumberOfRings < 1 || options.NumberOfRings > 8)
  {
    throw Error("ComputeCurvatures: NumberOfRings must be between 1 and 8 (got " +
      std::to_string(options.NumberOfRings) + ")");
  }
  if (!V.allFinite())
  {
    throw Error("ComputeCurvatures: vertex coordinates contain NaN or infinity");
  }

  CurvatureResult res;
  res.MinCurvature.assign(nv, 0.0);
  res.MaxCurvature.assign(nv, 0.0);
  res.Mean.assign(nv, 0.0);
  res.Gauss.assign(nv, 0.0);
  res.Absolute.assign(nv, 0.0);
  res.ShapeIndex.assign(nv, 0.0);
  if (options.ComputeDirections)
  {
    res.MinDirection.setZero(nv, 3);
    res.MaxDirection.setZero(nv, 3);
  }

  ReportProgress(progress, 0.0);
  std::vector<FitScratch> scratch(static_cast<std::size_t>(ResolveThreadCount(options.NumberOfThreads)));
  ParallelFor(nv, 4096, options.NumberOfThreads, [&](const ParallelChunk& chunk) {
    FitScratch& s = scratch[static_cast<std::size_t>(chunk.Worker)];
    if (s.Stamp.empty())
    {
      s.Stamp.assign(static_cast<std::size_t>(nv), -1);
    }
    for (Index v = chunk.Begin; v < chunk.End; ++v)
    {
      FitVertex(topo, V, options, v, s, res);
    }
  }, progress);
  for (const FitScratch& s : scratch)
  {
    res.NumWidened += s.Widened;
    res.NumReducedFit += s.Reduced;
    res.NumFailed += s.Failed;
  }
  ReportProgress(progress, 1.0);
  return res;
}

} // namespace meshseg
