// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Smoothing.h
 * @brief Beyond the paper, for noisy meshes (scans): an estimate of the
 *        vertex noise and Taubin's lambda|mu smoothing of the geometry the
 *        method measures, the faces and their labels unchanged.
 *
 * The paper notes that its method does not suit noisy models: curvature and
 * dihedral angles at the scale of one ring see the noise, not the shape, and
 * every bump becomes a concave crease. Taubin's smoothing (G. Taubin, "A
 * signal processing approach to fair surface design", SIGGRAPH 1995)
 * alternates a shrinking step x += lambda L(x) and an inflating step
 * x += mu L(x), mu < -lambda < 0, with the umbrella operator L(x)_v = mean of
 * the one-ring neighbours - x_v: a low-pass filter that removes the noise
 * without the shrinking of plain Laplacian smoothing. Vertices on a boundary
 * (or non-manifold) edge stay where they are, so that holes and rims keep
 * their place.
 *
 * The noise estimate is the median over interior vertices of the distance
 * from each vertex to the plane through its one-ring mean with the vertex
 * normal, |(x_v - mean of one ring) . n_v|, divided by the mean edge length.
 * On a smooth surface it is the curvature's sagitta, about kappa h / 4 for
 * edges of length h, which is small for any mesh fine enough to show its
 * shape; a crease moves few vertices and so not the median. Gaussian noise
 * of sigma mean edge lengths gives about 0.7 sigma.
 */
#ifndef meshseg_Smoothing_h
#define meshseg_Smoothing_h

#include "meshseg/Topology.h"
#include "meshseg/Types.h"

namespace meshseg
{

/// The noise of the vertices, in mean edge lengths (see Smoothing.h); 0 for
/// a mesh without interior vertices or with flat faces split into triangles.
double EstimateNoise(const TriMeshTopology& topo, const Points& V);

/**
 * `V` after `iterations` Taubin steps (each a lambda = 0.5 and a mu = -0.53
 * step, Taubin's own example: pass-band 0.11) with umbrella weights;
 * boundary and isolated vertices stay.
 * `progress` (optional) is told after each step; returning false throws
 * meshseg::Aborted. Linear in the mesh size per step.
 */
Points TaubinSmooth(const TriMeshTopology& topo, const Points& V, int iterations,
  const ProgressCallback& progress = {});

} // namespace meshseg

#endif
