// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/HeatGeodesic.h"

#include "meshseg/BlockLDLT.h"
#include "meshseg/UnionFind.h"
#include "meshseg/LongEdgeRefinement.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>
#include <utility>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace meshseg
{

namespace
{
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

} // namespace

//------------------------------------------------------------------------------
HeatGeodesicSolver::~HeatGeodesicSolver() = default;

//------------------------------------------------------------------------------
HeatGeodesicSolver::HeatGeodesicSolver(
  const Points& V, const Triangles& F, const Options& opts, ProgressCallback progress)
  : Opts(opts)
{
  if (!std::isfinite(opts.TimeStep) || !(opts.TimeStep > 0.0))
  {
    throw Error("HeatGeodesicSolver: the time step factor must be a finite number > 0 (got " +
      std::to_string(opts.TimeStep) + ").");
  }
  ReportProgress(progress, 0.0);
  if (!(opts.RefineLongEdges >= 0.0) || !std::isfinite(opts.RefineLongEdges) ||
    (opts.RefineLongEdges > 0.0 && opts.RefineLongEdges < 1.0))
  {
    throw Error("HeatGeodesicSolver: RefineLongEdges must be 0 (off) or a finite number >= 1 (got " +
      std::to_string(opts.RefineLongEdges) + ").");
  }
  IntrinsicTriangulation::Validate(V, F);
  this->NV = static_cast<Index>(V.rows());

  // 0. Optional refinement of long edges (extrinsic, on the surface).
  auto start = Clock::now();
  std::vector<double> refinedP;
  std::vector<Index> refinedT;
  // Only together with the iDT: the split triangles can be poor, and only
  // the flips repair them (without flips, refinement makes results worse).
  if (opts.IntrinsicDelaunay && opts.RefineLongEdges > 0.0)
  {
    RefineLongEdges(V, F, opts.RefineLongEdges, this->NV, refinedP, refinedT);
  }
  const bool refined = !refinedP.empty() && refinedP.size() / 3 > static_cast<size_t>(this->NV);
  const Index nv = refined ? static_cast<Index>(refinedP.size() / 3) : this->NV;
  this->NVI = nv;

  // 1. Intrinsic triangulation and Delaunay flips.
  IntrinsicTriangulation tri = refined
    ? IntrinsicTriangulation(Eigen::Map<const Points>(refinedP.data(), nv, 3),
        Eigen::Map<const Triangles>(refinedT.data(), static_cast<Eigen::Index>(refinedT.size() / 3), 3))
    : IntrinsicTriangulation(V, F);
  refinedP = std::vector<double>();
  refinedT = std::vector<Index>();
  this->NEdges = tri.NumberOfEdges();
  this->NBoundaryEdges = tri.NumberOfBoundaryEdges();
  this->NFixedEdges = tri.NumberOfFixedEdges();
  if (opts.IntrinsicDelaunay)
  {
    this->NFlips = tri.FlipToDelaunay(opts.Delaunay, SubRange(progress, 0.0, 0.3));
    this->FlipLimit = tri.HitFlipLimit();
  }
  {
    // h = mean edge length of the triangulation the operators are built on
    // (the iDT by default): it measures the resolution of that mesh, which
    // the long edges of sliver triangles in the input would overstate.
    double sum = 0.0;
    for (Index e = 0; e < tri.NumberOfEdges(); ++e)
    {
      sum += tri.EdgeLength(e);
    }
    this->H = tri.NumberOfEdges() > 0 ? sum / tri.NumberOfEdges() : 0.0;
  }
  this->T = opts.TimeStep * this->H * this->H;
  this->SecondsDelaunay = SecondsSince(start);
  ReportProgress(progress, 0.3);

  // 2. Per-face data, components and boundary; 3. the systems, factorised.
  start = Clock::now();
  const std::vector<double> mass = this->BuildFaceData(tri);
  this->Factorize(mass, start, progress);
  ReportProgress(progress, 1.0);
}

//------------------------------------------------------------------------------
std::vector<double> HeatGeodesicSolver::BuildFaceData(const IntrinsicTriangulation& tri)
{
  const Index nv = this->NVI;
  const Options& opts = this->Opts;
  // 2. Per-face data on the intrinsic triangles. Corner c has the cotangent
  //    cot_c = (l_c^2 + l_{c+2}^2 - l_{c+1}^2) / (4A), l_c being the length
  //    of the edge from corner c to corner c+1 (law of cosines / area).
  const Index nf = tri.NumberOfFaces();
  this->FaceV.reserve(3 * static_cast<size_t>(nf));
  this->FaceCot.reserve(3 * static_cast<size_t>(nf));
  this->FaceInv2A.reserve(static_cast<size_t>(nf));
  std::vector<double> mass(static_cast<size_t>(nv), 0.0);
  UnionFind sets(nv);
  for (Index f = 0; f < nf; ++f)
  {
    const double l[3] = { tri.FaceEdgeLength(f, 0), tri.FaceEdgeLength(f, 1),
      tri.FaceEdgeLength(f, 2) };
    const double lmax = std::max(l[0], std::max(l[1], l[2]));
    const double area = IntrinsicTriangulation::TriangleArea(l[0], l[1], l[2]);
    // Zero-area triangles have undefined cotangents: skip them (documented).
    if (!(area > 1e-12 * lmax * lmax))
    {
      ++this->NDegenerate;
      continue;
    }
    const Index v[3] = { tri.FaceVertex(f, 0), tri.FaceVertex(f, 1), tri.FaceVertex(f, 2) };
    for (int c = 0; c < 3; ++c)
    {
      const double a = l[(c + 1) % 3];
      const double b = l[c];
      const double d = l[(c + 2) % 3];
      this->FaceV.push_back(v[c]);
      this->FaceCot.push_back((b * b + d * d - a * a) / (4.0 * area));
      mass[v[c]] += area / 3.0; // barycentric lumping
    }
    this->FaceInv2A.push_back(1.0 / (2.0 * area));
    // Components (roots: the smallest vertex of each).
    for (int c = 1; c < 3; ++c)
    {
      sets.Unite(v[0], v[c]);
    }
  }

  // Components numbered in the order of their smallest vertex; the pinned
  // vertex of a component is its smallest vertex. A vertex without mass
  // (in no non-degenerate face) is a component of its own and not pinned
  // (its rows are identity rows anyway).
  this->Component.assign(static_cast<size_t>(nv), -1);
  for (Index i = 0; i < nv; ++i)
  {
    const Index r = sets.Find(i);
    if (r == i)
    {
      this->Component[i] = this->NComponents++;
      this->Pinned.push_back(mass[i] > 0.0 ? i : -1);
    }
    else
    {
      this->Component[i] = this->Component[r]; // r < i is already numbered
    }
  }

  // Boundary vertices (for the Dirichlet heat system): ends of boundary edges.
  if (opts.Boundary == BoundaryCondition::Average)
  {
    this->OnBoundary.assign(static_cast<size_t>(nv), 0);
    for (Index e = 0; e < tri.NumberOfEdges(); ++e)
    {
      if (tri.IsBoundaryEdge(e))
      {
        Index a = 0;
        Index b = 0;
        tri.EdgeVertices(e, a, b);
        this->OnBoundary[a] = 1;
        this->OnBoundary[b] = 1;
      }
    }
  }
  return mass;
}

//------------------------------------------------------------------------------
void HeatGeodesicSolver::Factorize(const std::vector<double>& mass,
  std::chrono::steady_clock::time_point start, const ProgressCallback& progress)
{
  const Index nv = this->NVI;
  const Options& opts = this->Opts;
  const Index nGood = static_cast<Index>(this->FaceInv2A.size());
  // 3. Assembly. L_ij = -(cot a + cot b)/2 summed per face corner: the edge
  //    from corner c to c+1 has weight cot_{c+2}/2. Self-edges of the
  //    intrinsic mesh (i == j) add +w-w+w-w = 0, as they should.
  std::vector<Eigen::Triplet<double>> lap;
  lap.reserve(12 * static_cast<size_t>(nGood));
  for (Index g = 0; g < nGood; ++g)
  {
    for (int c = 0; c < 3; ++c)
    {
      const Index i = this->FaceV[3 * g + c];
      const Index j = this->FaceV[3 * g + (c + 1) % 3];
      const double w = 0.5 * this->FaceCot[3 * g + (c + 2) % 3];
      lap.emplace_back(i, j, -w);
      lap.emplace_back(j, i, -w);
      lap.emplace_back(i, i, w);
      lap.emplace_back(j, j, w);
    }
  }
  // Rows/columns that are replaced by identity rows: 'identity[i]' = 1 for
  // vertices without mass (both systems), 2 for pinned vertices (Poisson),
  // 4 for boundary vertices (Dirichlet heat system).
  std::vector<unsigned char> identity(static_cast<size_t>(nv), 0);
  for (Index i = 0; i < nv; ++i)
  {
    if (!(mass[i] > 0.0))
    {
      identity[i] |= 1;
    }
    if (!this->OnBoundary.empty() && this->OnBoundary[i])
    {
      identity[i] |= 4;
    }
  }
  for (Index p : this->Pinned)
  {
    if (p >= 0)
    {
      identity[p] |= 2;
    }
  }
  auto buildMatrix = [&](double lapScale, bool withMass, unsigned char mask) {
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(lap.size() + static_cast<size_t>(nv));
    for (const auto& tr : lap)
    {
      if ((identity[tr.row()] & mask) || (identity[tr.col()] & mask))
      {
        continue;
      }
      trip.emplace_back(tr.row(), tr.col(), lapScale * tr.value());
    }
    for (Index i = 0; i < nv; ++i)
    {
      if (identity[i] & mask)
      {
        trip.emplace_back(i, i, 1.0);
      }
      else if (withMass)
      {
        trip.emplace_back(i, i, mass[i]);
      }
    }
    SpMat m(nv, nv);
    m.setFromTriplets(trip.begin(), trip.end());
    return m;
  };
  auto factorize = [&](const SpMat& m, const char* what) {
    auto chol = std::make_unique<Cholesky>();
    chol->compute(m);
    if (chol->info() != Eigen::Success)
    {
      throw Error(std::string("HeatGeodesicSolver: the sparse Cholesky factorisation of the ") +
        what + " failed (the mesh may be too degenerate).");
    }
    return chol;
  };
  // The systems are independent: with threads != 1 they are factorised
  // concurrently (each by one thread, so the factors do not depend on it).
  std::vector<std::pair<SpMat, const char*>> systems;
  systems.emplace_back(buildMatrix(this->T, true, 1), "heat system");
  if (opts.Boundary == BoundaryCondition::Average)
  {
    systems.emplace_back(buildMatrix(this->T, true, 1 | 4), "Dirichlet heat system");
  }
  systems.emplace_back(buildMatrix(1.0, false, 1 | 2), "Poisson system");
  lap = std::vector<Eigen::Triplet<double>>();
  this->SecondsAssembly = SecondsSince(start);
  ReportProgress(progress, 0.35);

  start = Clock::now();
  std::vector<std::unique_ptr<Cholesky>> factors(systems.size());
  const bool parallel = ResolveThreadCount(opts.NumberOfThreads) > 1;
  if (parallel)
  {
    std::vector<std::exception_ptr> failed(systems.size());
    std::vector<std::thread> workers;
    for (std::size_t k = 1; k < systems.size(); ++k)
    {
      workers.emplace_back([&, k]() {
        try
        {
          factors[k] = factorize(systems[k].first, systems[k].second);
        }
        catch (...)
        {
          failed[k] = std::current_exception();
        }
      });
    }
    try
    {
      factors[0] = factorize(systems[0].first, systems[0].second);
    }
    catch (...)
    {
      failed[0] = std::current_exception();
    }
    for (std::thread& w : workers)
    {
      w.join();
    }
    for (const std::exception_ptr& e : failed)
    {
      if (e)
      {
        std::rethrow_exception(e);
      }
    }
  }
  else
  {
    for (std::size_t k = 0; k < systems.size(); ++k)
    {
      factors[k] = factorize(systems[k].first, systems[k].second);
      systems[k].first = SpMat();
      ReportProgress(progress, 0.35 + 0.6 * static_cast<double>(k + 1) / systems.size());
    }
  }
  this->HeatNeumann = std::move(factors.front());
  this->Poisson = std::move(factors.back());
  if (systems.size() == 3)
  {
    this->HeatDirichlet = std::move(factors[1]);
  }
  this->SecondsFactor = SecondsSince(start);
}

//------------------------------------------------------------------------------
void HeatGeodesicSolver::Compute(const std::vector<Index>& sources, std::vector<double>& distance) const
{
  std::vector<std::vector<double>> out;
  this->ComputeMany({ sources }, out);
  distance.swap(out[0]);
}

//------------------------------------------------------------------------------
void HeatGeodesicSolver::ComputeMany(const std::vector<std::vector<Index>>& sourceSets,
  std::vector<std::vector<double>>& distances) const
{
  for (const std::vector<Index>& sources : sourceSets)
  {
    if (sources.empty())
    {
      throw Error("HeatGeodesicSolver: at least one source vertex is needed.");
    }
    for (Index s : sources)
    {
      if (s < 0 || s >= this->NV)
      {
        throw Error("HeatGeodesicSolver: source vertex " + std::to_string(s) +
          " is out of range (the mesh has " + std::to_string(this->NV) + " vertices).");
      }
    }
  }
  distances.resize(sourceSets.size());
  const Index nv = this->NVI; // internal vertices (input ones first)
  // Blocks of up to kBlock right-hand sides, stored row-major (vertex i's
  // values of the block's sets are contiguous). 16 keeps a block's rows in
  // cache lines while the factors stream by; beyond it the gain is small.
  constexpr Index kBlock = 16;
  std::vector<double> rhs, u, tmp, b;
  for (std::size_t first = 0; first < sourceSets.size(); first += kBlock)
  {
    const Index m = static_cast<Index>(std::min<std::size_t>(kBlock, sourceSets.size() - first));
    const std::size_t size = static_cast<std::size_t>(nv) * m;

    // Heat step (M + tL) u = delta.
    rhs.assign(size, 0.0);
    for (Index j = 0; j < m; ++j)
    {
      for (Index s : sourceSets[first + j])
      {
        rhs[static_cast<std::size_t>(s) * m + j] = 1.0;
      }
    }
    u = rhs;
    SolveLDLT(*this->HeatNeumann, u, nv, m, tmp);
    if (this->HeatDirichlet)
    {
      for (Index i = 0; i < nv; ++i)
      {
        if (this->OnBoundary[i])
        {
          std::fill_n(rhs.begin() + static_cast<std::ptrdiff_t>(i) * m, m, 0.0);
        }
      }
      SolveLDLT(*this->HeatDirichlet, rhs, nv, m, tmp);
      for (std::size_t k = 0; k < size; ++k)
      {
        u[k] = 0.5 * (u[k] + rhs[k]);
      }
    }

    // Right-hand side -div X of the Poisson step, X = -grad u / |grad u|, per
    // face with vertices i, j, k (corners 0, 1, 2) and cotangents ci, cj, ck:
    //   |grad u|^2 = (ck (uj-ui)^2 + ci (uk-uj)^2 + cj (ui-uk)^2) / (2A)
    //   (Dirichlet energy identity), and, since grad u . (pj - pi) = uj - ui,
    //   -div_i X = 1/(2|grad u|) (ck (uj - ui) + cj (uk - ui))   (CACM eq. 4).
    b.assign(size, 0.0);
    const Index nGood = static_cast<Index>(this->FaceInv2A.size());
    const Index* fv = this->FaceV.data();
    const double* fc = this->FaceCot.data();
    for (Index g = 0; g < nGood; ++g, fv += 3, fc += 3)
    {
      const double* ui = u.data() + static_cast<std::size_t>(fv[0]) * m;
      const double* uj = u.data() + static_cast<std::size_t>(fv[1]) * m;
      const double* uk = u.data() + static_cast<std::size_t>(fv[2]) * m;
      double* bi = b.data() + static_cast<std::size_t>(fv[0]) * m;
      double* bj = b.data() + static_cast<std::size_t>(fv[1]) * m;
      double* bk = b.data() + static_cast<std::size_t>(fv[2]) * m;
      for (Index c = 0; c < m; ++c)
      {
        // Differences scaled by their largest magnitude: X is invariant
        // under this scaling, and it keeps |grad u|^2 from underflowing when
        // u itself is tiny (u ~ 1e-160 squared would be 0 in double precision).
        double dij = uj[c] - ui[c];
        double djk = uk[c] - uj[c];
        double dki = ui[c] - uk[c];
        const double dmax = std::max(std::abs(dij), std::max(std::abs(djk), std::abs(dki)));
        if (!(dmax > 0.0) || !std::isfinite(dmax))
        {
          continue; // flat heat (e.g. a component without source): X = 0
        }
        dij /= dmax;
        djk /= dmax;
        dki /= dmax;
        const double g2 =
          this->FaceInv2A[g] * (fc[2] * dij * dij + fc[0] * djk * djk + fc[1] * dki * dki);
        if (!(g2 > 0.0) || !std::isfinite(g2))
        {
          continue; // round-off on a badly shaped triangle (without iDT)
        }
        const double s = 0.5 / std::sqrt(g2);
        bi[c] += s * (fc[2] * dij - fc[1] * dki);
        bj[c] += s * (fc[0] * djk - fc[2] * dij);
        bk[c] += s * (fc[1] * dki - fc[0] * djk);
      }
    }
    for (Index i = 0; i < nv; ++i)
    {
      // Pinned vertices (right-hand side 0) and massless ones (identity rows).
      const Index p = this->Pinned[this->Component[i]];
      if (p < 0 || p == i)
      {
        std::fill_n(b.begin() + static_cast<std::ptrdiff_t>(i) * m, m, 0.0);
      }
    }
    SolveLDLT(*this->Poisson, b, nv, m, tmp);

    for (Index j = 0; j < m; ++j)
    {
      this->ShiftToDistance(sourceSets[first + j], b.data() + j, m, distances[first + j]);
    }
  }
}

//------------------------------------------------------------------------------
void HeatGeodesicSolver::ShiftToDistance(const std::vector<Index>& sources, const double* phi,
  Index stride, std::vector<double>& distance) const
{
  // Shift per component: mean of phi over its sources -> 0.
  std::vector<double> shift(static_cast<size_t>(this->NComponents), 0.0);
  std::vector<Index> count(static_cast<size_t>(this->NComponents), 0);
  std::vector<unsigned char> isSource(static_cast<size_t>(this->NVI), 0);
  for (Index s : sources)
  {
    if (!isSource[s])
    {
      isSource[s] = 1;
      shift[this->Component[s]] += phi[static_cast<std::size_t>(s) * stride];
      ++count[this->Component[s]];
    }
  }
  for (Index c = 0; c < this->NComponents; ++c)
  {
    if (count[c] > 0)
    {
      shift[c] /= count[c];
    }
  }
  distance.resize(static_cast<size_t>(this->NV));
  const double inf = std::numeric_limits<double>::infinity();
  for (Index i = 0; i < this->NV; ++i)
  {
    const Index c = this->Component[i];
    if (count[c] == 0)
    {
      distance[i] = inf;
    }
    else if (isSource[i])
    {
      distance[i] = 0.0;
    }
    else
    {
      distance[i] = std::max(0.0, phi[static_cast<std::size_t>(i) * stride] - shift[c]);
    }
  }
}

} // namespace meshseg
