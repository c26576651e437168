// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SeedOptions.h
 * @brief The options and the result of the seed selection (SelectSeeds,
 *        Seeds.h) and of its farthest-point samples (SampleSeeds.h).
 */
#ifndef meshseg_SeedOptions_h
#define meshseg_SeedOptions_h

#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Why a vertex is a seed.
enum class SeedRole : int
{
  Centre = 0, ///< v_c added by the centre rule
  Basic = 1,  ///< basic point v_b (eq. 4)
  Lucky = 2,  ///< lucky point (eq. 5)
  User = 3,   ///< given by the user (not produced by SelectSeeds)
  Sample = 4  ///< a farthest-point sample (SeedOptions::NumberOfSampleSeeds)
};

/// The role's name as the outputs give it: "centre", "basic", "lucky",
/// "user" or "sample" (the filters' SeedRoles array, meshseg_core's seed_roles).
const char* SeedRoleName(SeedRole role);

/// Options of SelectSeeds (defaults documented per field).
struct SeedOptions
{
  /// Budget of basic + lucky seeds of each connected component (>= 1; see
  /// Seeds.h); centre seeds come on top. Larger budgets mostly add seeds on
  /// meshes with many small features. Default 10.
  int MaximumNumberOfSeeds = 10;
  /// Absolute filter radius R of eq. (6) when > 0 (must be finite, >= 0).
  double Radius = 0.0;
  /// When Radius == 0: R = RadiusFactor * D_c, D_c the size of the component
  /// (see Seeds.h). Must be finite and >= 0. Default 0.1.
  double RadiusFactor = 0.1;
  /// Add v_c when it lies in a part of its own (see Seeds.h). Default true.
  bool CentreRule = true;
  /// Centre rule: minimal concave turning (radians) between v_c and every
  /// seed for v_c to be separated. Finite, > 0. Default 0.5 (about 30
  /// degrees).
  double CentreConcavity = 0.5;
  /// Centre rule: concavity with -kmin * D_c below this value is ignored
  /// (finite, >= 0). Default 2 (radius of curvature > D_c / 2 is ignored).
  double CentreCurvatureFloor = 2.0;
  /**
   * Beyond the paper: farthest-point samples added after the other seeds
   * (SampleSeeds.h), that many on each connected component, so that the
   * segmentation starts from an over-segmentation that its merging reduces
   * (SegmentationOptions::MergeConcavityThreshold, MergeNeckRatio). Must be
   * >= 0; 0: the paper's seeds only. Default 32 (see SampleSeeds.h and
   * Documentation/PaperMapping.md for the measurements).
   */
  int NumberOfSampleSeeds = 32;
  /**
   * A connected component with less than this fraction of the mesh's area
   * gets one seed and no samples: it is one segment, as the eyes, teeth and
   * buttons of a character made of many pieces, or the debris of a scan,
   * are one part each to a person. In [0, 1); 0: every component is
   * segmented. Default 0.01. Single-component meshes do not depend on it.
   */
  double SmallComponentAreaFraction = 0.01;

  /// The paper's seeds only (NumberOfSampleSeeds 0), else the defaults.
  static SeedOptions PaperLiteral();
};

/// Output of SelectSeeds.
struct SeedResult
{
  /// Seed vertex ids in selection order: basic points, lucky points (both in
  /// global greedy order), centres (in component order), then samples.
  std::vector<Index> Seeds;
  /// Parallel to Seeds.
  std::vector<SeedRole> Roles;
  /// v_c of every component that has faces, in component label order
  /// (whether or not it became a seed); isolated vertices have none.
  std::vector<Index> Centres;
  /// Number of candidates used (flagged vertices that belong to a face).
  Index NumberOfCandidates = 0;
};

} // namespace meshseg

#endif
