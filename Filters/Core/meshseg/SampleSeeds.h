// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SampleSeeds.h
 * @brief Beyond the paper: farthest-point samples added to the seeds, so that
 *        the segmentation starts from an over-segmentation which the merging
 *        of SegmentMesh (Segmentation.h, SegmentHierarchy.h) then reduces.
 *
 * The paper's seeds are feature points, the tips of protrusions, and the
 * centre; a body between protrusions (the trunk of an animal, the seat of a
 * chair) gets a seed only through the centre rule, so its faces are shared
 * out among the protrusions' segments. Samples spread over the whole surface
 * give every part regions of its own; the merging joins the regions whose
 * common boundary is not concave and keeps apart those separated by a
 * concave crease or a neck.
 *
 * The samples are placed by farthest-point sampling along the edges
 * (shortest edge paths), starting from the seeds already chosen: each sample
 * is the vertex of its component farthest from every seed and sample so far
 * (ties by position, so that the samples do not depend on the vertices'
 * numbering); a component without a seed starts from its centre.
 * Each component with faces gets the count of its own, as if it were alone
 * (a body is not starved of samples by the eyes and buttons around it), at
 * most one sample per FacesPerSampleSeed of its faces; a component smaller
 * than SeedOptions::SmallComponentAreaFraction of the mesh gets none.
 */
#ifndef meshseg_SampleSeeds_h
#define meshseg_SampleSeeds_h

#include "meshseg/SeedOptions.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/**
 * The fewest faces per sample of a component: on a coarse mesh, fine
 * segments of a handful of faces have boundaries too jagged to tell a neck
 * from a smooth seam (an 80-face sphere cut into 30 of them stays in 30
 * segments), so such a mesh gets fewer samples.
 */
constexpr Index FacesPerSampleSeed = 40;

/**
 * Per connected component: whether its area is below `fraction` of the
 * mesh's (SeedOptions::SmallComponentAreaFraction). Such a component gets
 * one seed and no samples: the one rule of SelectSeeds and AddSampleSeeds.
 */
std::vector<char> SmallComponents(const TriMeshTopology& topo, double fraction);

/**
 * Appends `count` farthest-point samples per component with faces to
 * `seeds` (role SeedRole::Sample; see SampleSeeds.h). Fewer on a component
 * with fewer than FacesPerSampleSeed faces per sample, or with fewer
 * vertices than the count; none on a small component.
 * @param topo      the mesh topology.
 * @param V         the vertex positions (for ties).
 * @param count     the number of samples per component (>= 0).
 * @param seeds     the seeds so far (Seeds, Roles, Centres); the samples are
 *                  appended.
 * @param progress  optional; returning false throws meshseg::Aborted.
 * @param smallComponentAreaFraction  components with less than this
 *                  fraction of the mesh's area get no samples.
 */
void AddSampleSeeds(const TriMeshTopology& topo, const Points& V, int count, SeedResult& seeds,
  const ProgressCallback& progress = {}, double smallComponentAreaFraction = 0.0);

} // namespace meshseg

#endif
