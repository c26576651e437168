// SPDX-License-Identifier: BSD-3-Clause
// Seed point selection (Jiao, Zhang, Wu 2015, sections 3.2-3.3). See
// meshseg/Seeds.h for the definitions and the choices made.
#include "meshseg/Seeds.h"

#include "meshseg/Curvature.h"
#include "meshseg/SampleSeeds.h"
#include "meshseg/ShortestPaths.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace meshseg
{

namespace
{

constexpr double kInf = std::numeric_limits<double>::infinity();

void CheckIndices(const std::vector<Index>& ids, Index n, const char* what)
{
  for (Index i : ids)
  {
    if (i < 0 || i >= n)
    {
      throw Error(std::string("Hausdorff: ") + what + " index " + std::to_string(i) +
        " is out of range [0, " + std::to_string(n) + ")");
    }
  }
}

void ValidateOptions(const SeedOptions& o)
{
  if (o.MaximumNumberOfSeeds < 1)
  {
    throw Error("SelectSeeds: MaximumNumberOfSeeds must be >= 1 (got " +
      std::to_string(o.MaximumNumberOfSeeds) + ")");
  }
  if (!std::isfinite(o.Radius) || o.Radius < 0.0)
  {
    throw Error("SelectSeeds: Radius must be finite and >= 0 (got " + std::to_string(o.Radius) + ")");
  }
  if (!std::isfinite(o.RadiusFactor) || o.RadiusFactor < 0.0)
  {
    throw Error("SelectSeeds: RadiusFactor must be finite and >= 0 (got " +
      std::to_string(o.RadiusFactor) + ")");
  }
  if (!std::isfinite(o.CentreConcavity) || o.CentreConcavity <= 0.0)
  {
    throw Error("SelectSeeds: CentreConcavity must be finite and > 0 (got " +
      std::to_string(o.CentreConcavity) + ")");
  }
  if (!std::isfinite(o.CentreCurvatureFloor) || o.CentreCurvatureFloor < 0.0)
  {
    throw Error("SelectSeeds: CentreCurvatureFloor must be finite and >= 0 (got " +
      std::to_string(o.CentreCurvatureFloor) + ")");
  }
  if (!(o.SmallComponentAreaFraction >= 0.0 && o.SmallComponentAreaFraction < 1.0))
  {
    throw Error("SelectSeeds: SmallComponentAreaFraction must be in [0, 1) (got " +
      std::to_string(o.SmallComponentAreaFraction) + ")");
  }
  if (o.NumberOfSampleSeeds < 0)
  {
    throw Error("SelectSeeds: NumberOfSampleSeeds must be >= 0 (got " +
      std::to_string(o.NumberOfSampleSeeds) + ")");
  }
}

/// Per-component selection before the budget is applied.
struct ComponentRun
{
  Index Label = -1;
  double Area = 0.0;
  double Size = 0.0; // D_c
  bool Small = false; // below SmallComponentAreaFraction: one seed only
  Index Centre = -1;
  Index NumCandidates = 0;
  std::vector<Index> Sequence; // basic point, then lucky points
  std::vector<double> Score;   // parallel; +inf for the basic point
};

/**
 * Minimal concave-turning cost from `source` to the nearest vertex flagged in
 * `isTarget` (Dijkstra, edge cost |e| (c_u + c_v) / 2), stopping once the
 * cost reaches `limit`. Returns the cost (>= limit means "separated").
 */
double ConcaveCostToTargets(const TriMeshTopology& topo, const std::vector<double>& concavity,
  Index source, const std::vector<char>& isTarget, double limit, ShortestPathSearch& search)
{
  const std::vector<Index>& ringEdges = topo.OneRingEdgeIds();
  const std::vector<Index>& ringVerts = topo.OneRingVertices();
  double result = kInf;
  search.AddSource(source);
  search.Run(
    ArcGraph::OneRings(topo),
    [&](Index v, Index arc) {
      return topo.EdgeLength(ringEdges[arc]) * 0.5 * (concavity[v] + concavity[ringVerts[arc]]);
    },
    [&](Index v, const PathCost& cost) {
      if (cost.Primary >= limit || isTarget[v])
      {
        result = cost.Primary;
        return false;
      }
      return true;
    });
  search.Reset();
  return result;
}

/// Throws meshseg::Error for input SelectSeeds cannot use.
void CheckInput(const TriMeshTopology& topo, const Points& V,
  const std::vector<double>& averageGeodesic, const std::vector<unsigned char>& featurePoint,
  const SeedOptions& options, const std::vector<double>* minCurvature)
{
  ValidateOptions(options);
  if (minCurvature && static_cast<Index>(minCurvature->size()) != topo.NumVertices())
  {
    throw Error("SelectSeeds: minCurvature has " + std::to_string(minCurvature->size()) +
      " values for " + std::to_string(topo.NumVertices()) + " vertices");
  }
  const Index nv = topo.NumVertices();
  if (V.rows() != nv)
  {
    throw Error("SelectSeeds: V has " + std::to_string(V.rows()) + " rows, the topology " +
      std::to_string(nv) + " vertices");
  }
  if (static_cast<Index>(averageGeodesic.size()) != nv)
  {
    throw Error("SelectSeeds: averageGeodesic has " + std::to_string(averageGeodesic.size()) +
      " values for " + std::to_string(nv) + " vertices");
  }
  if (static_cast<Index>(featurePoint.size()) != nv)
  {
    throw Error("SelectSeeds: featurePoint has " + std::to_string(featurePoint.size()) +
      " values for " + std::to_string(nv) + " vertices");
  }
  for (Index v = 0; v < nv; ++v)
  {
    if (!std::isfinite(averageGeodesic[v]))
    {
      throw Error("SelectSeeds: averageGeodesic[" + std::to_string(v) + "] is not finite");
    }
  }
  if (!V.allFinite())
  {
    throw Error("SelectSeeds: V has non-finite coordinates");
  }
}

/// The vertices of each component, sorted by id: Vertices[Offsets[c] ..
/// Offsets[c + 1]).
struct ComponentVertices
{
  std::vector<Index> Offsets;
  std::vector<Index> Vertices;
};

ComponentVertices GroupByComponent(const TriMeshTopology& topo)
{
  const Index nv = topo.NumVertices();
  const Index nc = topo.NumComponents();
  const std::vector<Index>& comp = topo.VertexComponents();
  std::vector<Index> off(static_cast<size_t>(nc) + 1, 0);
  for (Index v = 0; v < nv; ++v)
  {
    ++off[comp[v] + 1];
  }
  for (Index c = 0; c < nc; ++c)
  {
    off[c + 1] += off[c];
  }
  std::vector<Index> verts(nv);
  {
    std::vector<Index> fill(off.begin(), off.end() - 1);
    for (Index v = 0; v < nv; ++v)
    {
      verts[fill[comp[v]]++] = v;
    }
  }

  return { std::move(off), std::move(verts) };
}

/// Scratch arrays of ComponentSequence, kept between components.
struct SequenceScratch
{
  std::vector<double> MinDist; // per candidate of the current component
  std::vector<char> Alive;
  std::vector<Index> Candidates;
};

/// One component [b, e) (with faces): its size, centre (eq. 3), basic point
/// (eq. 4) and lucky points (eqs. 5, 6), before the budget is applied.
ComponentRun ComponentSequence(Index c, const Index* b, const Index* e, const Points& V,
  const Eigen::VectorXd& area, const std::vector<double>& averageGeodesic,
  const std::vector<unsigned char>& featurePoint, const SeedOptions& options,
  SequenceScratch& scratch)
{
  std::vector<double>& minDist = scratch.MinDist;
  std::vector<char>& alive = scratch.Alive;
  std::vector<Index>& cand = scratch.Candidates;
  ComponentRun run;
  run.Label = c;
  // Area-weighted centroid (uniform weights if all areas vanish) and D_c.
  double wsum = 0.0;
  for (const Index* q = b; q != e; ++q)
  {
    wsum += area[*q];
  }
  run.Area = wsum;
  const bool uniform = !(wsum > 0.0);
  Eigen::RowVector3d g = Eigen::RowVector3d::Zero();
  for (const Index* q = b; q != e; ++q)
  {
    g += (uniform ? 1.0 : area[*q]) * V.row(*q);
  }
  g /= uniform ? static_cast<double>(e - b) : wsum;
  double r2 = 0.0;
  for (const Index* q = b; q != e; ++q)
  {
    r2 = std::max(r2, (V.row(*q) - g).squaredNorm());
  }
  run.Size = 2.0 * std::sqrt(r2);
  const double R = options.Radius > 0.0 ? options.Radius : options.RadiusFactor * run.Size;

  // Centre (eq. 3), ties by id.
  Index vc = *b;
  for (const Index* q = b; q != e; ++q)
  {
    if (averageGeodesic[*q] < averageGeodesic[vc])
    {
      vc = *q;
    }
  }
  run.Centre = vc;

  cand.clear();
  for (const Index* q = b; q != e; ++q)
  {
    if (featurePoint[*q])
    {
      cand.push_back(*q);
    }
  }
  run.NumCandidates = static_cast<Index>(cand.size());
  if (!cand.empty())
  {
    // Basic point (eq. 4): farthest candidate from v_c, ties by id.
    Index vb = -1;
    double best = -1.0;
    for (Index t : cand)
    {
      const double d = (V.row(t) - V.row(vc)).norm();
      if (d > best)
      {
        best = d;
        vb = t;
      }
    }
    run.Sequence.push_back(vb);
    run.Score.push_back(kInf);
    // Lucky points: filter by the newest seed (eq. 6), then the candidate
    // farthest from the seeds (eq. 5, see Seeds.h), incrementally.
    const size_t nt = cand.size();
    minDist.assign(nt, kInf);
    alive.assign(nt, 1);
    Index newest = vb;
    while (static_cast<int>(run.Sequence.size()) < options.MaximumNumberOfSeeds)
    {
      size_t arg = nt;
      double score = -1.0;
      for (size_t i = 0; i < nt; ++i)
      {
        if (!alive[i])
        {
          continue;
        }
        const double d = (V.row(cand[i]) - V.row(newest)).norm();
        if (cand[i] == newest || d < R)
        {
          alive[i] = 0;
          continue;
        }
        minDist[i] = std::min(minDist[i], d);
        if (minDist[i] > score) // cand is sorted by id: ties keep the smaller id
        {
          score = minDist[i];
          arg = i;
        }
      }
      if (arg == nt)
      {
        break;
      }
      newest = cand[arg];
      run.Sequence.push_back(newest);
      run.Score.push_back(score);
    }
  }
  return run;
}

/// The budget: basic points by decreasing component area (ties by label),
/// then lucky points by decreasing score (ties by label, then selection
/// order), MaximumNumberOfSeeds per component. Returns the seeds taken per
/// run.
std::vector<Index> ApplyBudget(
  const std::vector<ComponentRun>& runs, const SeedOptions& options, SeedResult& out)
{
  const int M = options.MaximumNumberOfSeeds;
  std::vector<size_t> order;
  for (size_t r = 0; r < runs.size(); ++r)
  {
    if (!runs[r].Sequence.empty())
    {
      order.push_back(r);
    }
  }
  std::stable_sort(order.begin(), order.end(),
    [&runs](size_t a, size_t b) { return runs[a].Area > runs[b].Area; });
  std::vector<Index> taken(runs.size(), 0); // seeds kept per run
  for (size_t r : order)
  {
    out.Seeds.push_back(runs[r].Sequence[0]); // M >= 1, and a small component's only seed
    out.Roles.push_back(SeedRole::Basic);
    taken[r] = 1;
  }
  struct Entry
  {
    double Score;
    size_t Run;
    size_t Pos;
  };
  std::vector<Entry> lucky;
  for (size_t r = 0; r < runs.size(); ++r)
  {
    if (taken[r])
    {
      for (size_t i = 1; i < runs[r].Sequence.size(); ++i)
      {
        lucky.push_back({ runs[r].Score[i], r, i });
      }
    }
  }
  std::sort(lucky.begin(), lucky.end(), [](const Entry& a, const Entry& b) {
    if (a.Score != b.Score)
    {
      return a.Score > b.Score;
    }
    if (a.Run != b.Run)
    {
      return a.Run < b.Run;
    }
    return a.Pos < b.Pos;
  });
  for (const Entry& en : lucky)
  {
    if (taken[en.Run] >= M || runs[en.Run].Small)
    {
      continue;
    }
    out.Seeds.push_back(runs[en.Run].Sequence[en.Pos]);
    out.Roles.push_back(SeedRole::Lucky);
    ++taken[en.Run];
  }
  return taken;
}

/// The centre rule (see Seeds.h): each component's centre becomes a seed
/// when a concave crease separates it from every seed of its component.
void ApplyCentreRule(const TriMeshTopology& topo, const Points& V,
  const std::vector<ComponentRun>& runs, const std::vector<Index>& taken,
  const ComponentVertices& groups, const SeedOptions& options,
  const std::vector<double>* minCurvature, const ProgressCallback& progress, SeedResult& out)
{
  const Index nv = topo.NumVertices();
  const std::vector<Index>& off = groups.Offsets;
  const std::vector<Index>& verts = groups.Vertices;
  std::vector<char> isSeed(nv, 0);
  for (Index s : out.Seeds)
  {
    isSeed[s] = 1;
  }
  bool needCurvature = false;
  for (size_t r = 0; r < runs.size(); ++r)
  {
    needCurvature = needCurvature || (taken[r] > 0 && !runs[r].Small && !isSeed[runs[r].Centre]);
  }
  // The given curvatures, else fitted here (only when the rule needs them).
  std::vector<double> fitted;
  const std::vector<double>* kmin = minCurvature;
  if (needCurvature && !kmin)
  {
    fitted = ComputeCurvatures(topo, V, CurvatureOptions{}, SubRange(progress, 0.4, 0.9)).MinCurvature;
    kmin = &fitted;
  }
  std::vector<double> concavity(nv, 0.0);
  ShortestPathSearch search(nv);
  std::vector<char> target(nv, 0);
  std::vector<Index> centreSeeds;
  for (size_t r = 0; r < runs.size(); ++r)
  {
    const ComponentRun& run = runs[r];
    if (run.NumCandidates == 0)
    {
      centreSeeds.push_back(run.Centre); // vacuously separated (see Seeds.h)
      continue;
    }
    if (taken[r] == 0 || run.Small || isSeed[run.Centre])
    {
      continue;
    }
    const Index* b = verts.data() + off[run.Label];
    const Index* e = verts.data() + off[run.Label + 1];
    const double floor = run.Size > 0.0 ? options.CentreCurvatureFloor / run.Size : 0.0;
    for (const Index* q = b; q != e; ++q)
    {
      concavity[*q] = std::max(0.0, -(*kmin)[*q] - floor);
      target[*q] = isSeed[*q];
    }
    const double cost =
      ConcaveCostToTargets(topo, concavity, run.Centre, target, options.CentreConcavity, search);
    if (cost >= options.CentreConcavity)
    {
      centreSeeds.push_back(run.Centre);
    }
    ReportProgress(progress, 0.9 + 0.05 * static_cast<double>(r + 1) / runs.size());
  }
  for (Index v : centreSeeds)
  {
    out.Seeds.push_back(v);
    out.Roles.push_back(SeedRole::Centre);
  }
}

} // namespace

double DirectedHausdorffDistance(const Points& P, const std::vector<Index>& X, const std::vector<Index>& Y)
{
  CheckIndices(X, static_cast<Index>(P.rows()), "X");
  CheckIndices(Y, static_cast<Index>(P.rows()), "Y");
  double h = 0.0;
  for (Index x : X)
  {
    double m = kInf;
    for (Index y : Y)
    {
      m = std::min(m, (P.row(x) - P.row(y)).norm());
    }
    h = std::max(h, m);
  }
  return h;
}

double HausdorffDistance(const Points& P, const std::vector<Index>& X, const std::vector<Index>& Y)
{
  return std::max(DirectedHausdorffDistance(P, X, Y), DirectedHausdorffDistance(P, Y, X));
}

Index HausdorffLuckyPoint(const Points& P, const std::vector<Index>& seeds,
  const std::vector<Index>& candidates, double* score)
{
  if (seeds.empty())
  {
    throw Error("HausdorffLuckyPoint: the seed set is empty");
  }
  CheckIndices(seeds, static_cast<Index>(P.rows()), "seed");
  CheckIndices(candidates, static_cast<Index>(P.rows()), "candidate");
  Index best = -1;
  double bestScore = -1.0;
  for (Index t : candidates)
  {
    double m = kInf;
    for (Index s : seeds)
    {
      m = std::min(m, (P.row(t) - P.row(s)).norm());
    }
    if (m > bestScore || (m == bestScore && t < best))
    {
      bestScore = m;
      best = t;
    }
  }
  if (score)
  {
    *score = best >= 0 ? bestScore : 0.0;
  }
  return best;
}

SeedResult SelectSeeds(const TriMeshTopology& topo, const Points& V,
  const std::vector<double>& averageGeodesic, const std::vector<unsigned char>& featurePoint,
  const SeedOptions& options, const ProgressCallback& progress,
  const std::vector<double>* minCurvature)
{
  CheckInput(topo, V, averageGeodesic, featurePoint, options, minCurvature);
  ReportProgress(progress, 0.0);

  // Per component: centre, basic point, lucky points.
  const ComponentVertices groups = GroupByComponent(topo);
  SeedResult out;
  std::vector<ComponentRun> runs;
  SequenceScratch scratch;
  for (Index c = 0; c < topo.NumComponents(); ++c)
  {
    const Index* b = groups.Vertices.data() + groups.Offsets[c];
    const Index* e = groups.Vertices.data() + groups.Offsets[c + 1];
    if (topo.IsIsolated(*b))
    {
      continue; // a component with faces has no isolated vertex
    }
    runs.push_back(ComponentSequence(
      c, b, e, V, topo.VertexAreas(), averageGeodesic, featurePoint, options, scratch));
    out.Centres.push_back(runs.back().Centre);
    out.NumberOfCandidates += runs.back().NumCandidates;
  }
  const std::vector<char> small = SmallComponents(topo, options.SmallComponentAreaFraction);
  for (ComponentRun& run : runs)
  {
    run.Small = small[run.Label] != 0;
  }
  ReportProgress(progress, 0.3);

  const std::vector<Index> taken = ApplyBudget(runs, options, out);
  ReportProgress(progress, 0.4);
  if (options.CentreRule)
  {
    ApplyCentreRule(topo, V, runs, taken, groups, options, minCurvature, progress, out);
  }
  if (options.NumberOfSampleSeeds > 0)
  {
    AddSampleSeeds(topo, V, options.NumberOfSampleSeeds, out, SubRange(progress, 0.95, 1.0),
      options.SmallComponentAreaFraction);
  }
  ReportProgress(progress, 1.0);
  return out;
}

const char* SeedRoleName(SeedRole role)
{
  switch (role)
  {
    case SeedRole::Centre:
      return "centre";
    case SeedRole::Basic:
      return "basic";
    case SeedRole::Lucky:
      return "lucky";
    case SeedRole::Sample:
      return "sample";
    case SeedRole::User:
      break;
  }
  return "user";
}

SeedOptions SeedOptions::PaperLiteral()
{
  SeedOptions o;
  o.NumberOfSampleSeeds = 0;
  return o;
}

} // namespace meshseg
