// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Seeds.h
 * @brief Seed point selection of Jiao, Zhang, Wu 2015 ("Mesh segmentation
 *        guided by points", sections 3.2 and 3.3): centre, basic point,
 *        lucky points by Hausdorff diversity, and the centre rule.
 *
 * Input: the average geodesic distance A and the candidates T of
 * FeaturePoints.h. Per connected component (with faces):
 *  1. Centre v_c = argmin A (eq. 3; ties by smallest vertex id).
 *  2. Basic point v_b = the candidate farthest from v_c in Euclidean distance
 *     (eq. 4; ties by id). S = {v_b}, T' = T.
 *  3. Repeat: filter T' by the newest seed s_new, dropping every t with
 *     ||s_new - t|| < R (eq. 6, Euclidean; the seed itself is always dropped,
 *     also when R = 0); then add the lucky point (eq. 5, reading below).
 *     Stop when the seed budget is used or T' is empty.
 *  4. Centre rule: v_c is added as a seed when it "resides in a different
 *     component from each seed point" (test below).
 *
 * Reading of eq. (5), v_l = arg max_{t in T'} H(S, T'), with H of eqs. 7-9.
 * H(S, T') is a number that does not depend on a chosen t, so "arg" must name
 * the element of T' that attains it. The paper says "Hausdorff distance
 * selects the most mismatched point of T' ... which has the greatest
 * difference from the seed points". We take the witness of the backward
 * directed distance (eq. 9):
 *     v_l = arg max_{t in T'} min_{s in S} ||t - s||,
 * ties by smallest vertex id, i.e. Euclidean farthest-point sampling of the
 * filtered candidates. Rejected readings: (i) the witness of the symmetric H
 * when the forward term h(S, T') of eq. 8 is the larger one is a seed, not a
 * candidate, and mapping it to its nearest candidate would pick the candidate
 * *closest* to the seeds, contradicting "greatest difference"; (ii)
 * arg max_t H(S u {t}, T' \ {t}) is dominated by the forward term (seeds far
 * from all remaining candidates), i.e. by points already chosen, and again
 * does not measure how different t is. Note that after filtering every t in
 * T' is at distance >= R from every seed, so the chosen score is >= R.
 * HausdorffLuckyPoint() exposes this step; the tests compare it with a
 * brute-force evaluation of eqs. 7-9.
 *
 * Radius R (eq. 6): Options::Radius when > 0, else Options::RadiusFactor
 * times the size D_c of the component, where D_c = 2 max_v ||v - g_c|| with
 * g_c the area-weighted centroid of the component (the diameter of the
 * smallest ball centred at g_c that contains the component). For a box this
 * is exactly the bounding-box diagonal; unlike the axis-aligned bounding-box
 * diagonal it is invariant under rotation (and numbering), and it is defined
 * per component so that each component is treated as an object of its own.
 *
 * Several components (the paper's meshes have one): each component is
 * given its seeds as if it were alone, MaximumNumberOfSeeds = M basic and
 * lucky points each, so that small pieces (eyes, buttons, teeth) cannot use
 * up the budget of the body they belong to. A component with less than
 * SmallComponentAreaFraction of the mesh's area gets exactly one seed (its
 * basic point, or its centre when it has no candidate) and so exactly one
 * segment. The basic points come first in the list, largest component area
 * first (ties by component label), then the lucky points by decreasing
 * score min_{s in S_c} ||t - s|| over all components (each component
 * measured against its own seeds; ties by component label). The centre
 * seeds come on top of M, as in the paper (the threshold stops the
 * lucky-point loop, then the centre rule is applied). A component without
 * candidates gets its centre as its only seed when CentreRule is on (it is
 * vacuously "in a different component from each seed").

 * Centre rule test (the paper does not say how "different component" is
 * decided). v_c is separated from a seed s when every surface path between
 * them crosses concave bending of at least CentreConcavity radians:
 *     cost(v_c, s) = min over edge paths of sum_e |e| (c_u + c_v) / 2,
 *     c_v = max(0, -kmin(v) - CentreCurvatureFloor / D_c),
 * with kmin the minimum principal curvature (Curvature.h, two-ring quadric
 * fit; negative = concave with outward normals). The sum approximates the
 * integral of the concave curvature along the path, i.e. the total concave
 * turning angle, whatever the tessellation: a sharp crease of exterior angle
 * theta and a smooth fillet with the same bend both cost about theta. kmin is
 * used rather than the normal curvature along the edge, because a saddle
 * (the usual shape of a junction) can be crossed along its asymptotic
 * directions with zero normal curvature. The floor ignores gentle concavity
 * (radius of curvature > D_c / CentreCurvatureFloor) so that long paths over
 * slightly wavy surfaces do not add up. v_c becomes a seed when
 * min_s cost(v_c, s) >= CentreConcavity (one Dijkstra from v_c per component).
 *
 * Determinism and invariance: all ties are broken by vertex id, so results
 * are reproducible; every quantity used (A, Euclidean distances, D_c,
 * curvatures) is invariant under rotation, translation and renumbering, and
 * scales consistently under uniform scaling (with RadiusFactor), so the seeds
 * are invariant up to the renumbering on generic shapes (exact ties on
 * symmetric shapes are broken by id and then depend on the numbering).
 *
 * The options and the result are in SeedOptions.h; how the defaults were
 * chosen is in Documentation/PaperMapping.md (Benchmarks/MeasureSeeds.cxx
 * measures them).
 */
#ifndef meshseg_Seeds_h
#define meshseg_Seeds_h

#include "meshseg/SeedOptions.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/**
 * Selects the seeds (sections 3.2-3.3; see Seeds.h).
 * @param[in] topo            topology of the mesh.
 * @param[in] V               #V by 3 vertex positions (those of topo).
 * @param[in] averageGeodesic #V values of A (FeaturePointResult), finite.
 * @param[in] featurePoint    #V flags of the candidates T (nonzero = candidate;
 *                            flags on isolated vertices are ignored).
 * @param[in] options         see SeedOptions.
 * @param[in] progress        optional; returning false throws meshseg::Aborted.
 * @param[in] minCurvature    optional #V minimum principal curvatures for the
 *                            centre rule (e.g. those a pipeline computed
 *                            already); null: computed here with the default
 *                            CurvatureOptions when the rule needs them.
 * @return seeds, roles, centres and the number of candidates.
 * @throws meshseg::Error on size mismatches, non-finite A or absurd options.
 *
 * Complexity: O(|T| * #seeds) for the selection, plus (CentreRule) one
 * curvature fit over the mesh (unless given) and one Dijkstra per component.
 */
SeedResult SelectSeeds(const TriMeshTopology& topo, const Points& V,
  const std::vector<double>& averageGeodesic, const std::vector<unsigned char>& featurePoint,
  const SeedOptions& options = {}, const ProgressCallback& progress = {},
  const std::vector<double>* minCurvature = nullptr);

/**
 * One lucky-point step (eq. 5 as read in Seeds.h): the candidate of T'
 * farthest from the seed set, arg max_{t in T'} min_{s in S} ||t - s||,
 * ties by smallest vertex id.
 * @param[in]  P          #P by 3 points (vertex positions).
 * @param[in]  seeds      S, indices into P, non-empty.
 * @param[in]  candidates T', indices into P.
 * @param[out] score      optional: min_{s} ||v_l - s|| (= h(T', S), eq. 9).
 * @return the chosen index, or -1 when T' is empty.
 * @throws meshseg::Error for an empty S or out-of-range indices.
 */
Index HausdorffLuckyPoint(const Points& P, const std::vector<Index>& seeds,
  const std::vector<Index>& candidates, double* score = nullptr);

/**
 * Directed Hausdorff distance h(X, Y) = max_{x in X} min_{y in Y} ||x - y||
 * (eqs. 8, 9); 0 for empty X, +infinity for non-empty X and empty Y.
 */
double DirectedHausdorffDistance(const Points& P, const std::vector<Index>& X,
  const std::vector<Index>& Y);

/// Hausdorff distance H(X, Y) = max(h(X, Y), h(Y, X)) (eq. 7).
double HausdorffDistance(const Points& P, const std::vector<Index>& X, const std::vector<Index>& Y);

} // namespace meshseg

#endif
