// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Pipeline.h
 * @brief The whole segmentation method of Jiao, Zhang, Wu 2015 ("Mesh
 *        segmentation guided by points") in one call.
 *
 * Stages, in order (each one the core function of its own header):
 *  1. topology: a meshseg::TriMeshTopology of (V, F), used by every later
 *     stage, so the mesh is analysed once;
 *  2. curvature: ComputeCurvatures (Curvature.h), two-ring quadric fit;
 *  3. feature points: a meshseg::GeodesicSolver on that topology with
 *     PipelineOptions::FeaturePoints.Method (for the heat method: its
 *     factorisations), then ComputeFeaturePoints (FeaturePoints.h, section
 *     3.1), the average geodesic distance and its local maxima;
 *  4. seeds: SelectSeeds (Seeds.h, sections 3.2-3.3);
 *  5. segmentation: SegmentMesh (Segmentation.h, section 4).
 * With seeds given (PipelineOptions::UserSeeds), stages 3 and 4 are
 * skipped and those vertices are the seeds.
 *
 * RunPipeline runs them once; a meshseg::Segmenter (Segmenter.h) runs them
 * and keeps what a cut at another segment count needs. Deterministic.
 */
#ifndef meshseg_Pipeline_h
#define meshseg_Pipeline_h

#include "meshseg/Curvature.h"
#include "meshseg/FeaturePoints.h"
#include "meshseg/Seeds.h"
#include "meshseg/Segmentation.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <vector>

namespace meshseg
{

/// Options of every stage (each documented in its own header).
struct PipelineOptions
{
  CurvatureOptions Curvature;
  /// Also selects the geodesic method and threads of stage 3's solver.
  FeaturePointOptions FeaturePoints;
  SeedOptions Seeds;
  SegmentationOptions Segmentation;
  /// Seeds given instead of selected: vertex ids in [0, #V), in this order
  /// (repeats ignored). When any is given, stages 3 and 4 are skipped.
  std::vector<Index> UserSeeds;
  /**
   * Beyond the paper, for noisy meshes (scans): every stage measures the
   * geometry after this many Taubin smoothing steps (Smoothing.h); the
   * faces and their labels are the input's. 0: off; -1 (default):
   * automatic, NoiseSmoothingScale * n^2 steps (rounded up) when the noise
   * estimate n (EstimateNoise) exceeds NoiseThreshold, else none.
   */
  int SmoothingIterations = -1;
  /// The automatic smoothing's threshold: above the estimate of clean meshes,
  /// below that of meshes with Gaussian noise of a tenth of the mean edge
  /// length (the estimates of the benchmark models are in
  /// Documentation/PaperMapping.md). Default 0.035.
  double NoiseThreshold = 0.035;
  /// The automatic smoothing's steps per squared estimate: the counts that
  /// measured best for noise of 0.3 and 0.6 mean edge lengths. Default 3000.
  double NoiseSmoothingScale = 3000.0;
  /// Threads of the topology (ResolveThreadCount: 0 automatic, 1 none);
  /// the other stages take theirs from their own options (Curvature,
  /// FeaturePoints, Segmentation). No result depends on them.
  int NumberOfThreads = 0;
};

/// A stage of RunPipeline and where its share of the progress range starts
/// (it ends where the next one starts, the last at 1).
struct PipelineStage
{
  const char* Name;
  double ProgressStart;
};

/// The stages in order, with the names the filters' StageSeconds use.
inline constexpr PipelineStage kPipelineStages[] = { { "topology", 0.0 }, { "curvature", 0.05 },
  { "feature points", 0.15 }, { "seeds", 0.75 }, { "segmentation", 0.8 } };

/// Results of every stage plus wall-clock seconds per stage.
struct PipelineResult
{
  CurvatureResult Curvature;
  /// Empty (no arrays) when the seeds were given.
  FeaturePointResult FeaturePoints;
  /// The seeds used, with their roles (SeedRole::User for given seeds).
  SeedResult Seeds;
  SegmentationResult Segmentation;
  /// The smoothing steps applied (SmoothingIterationsFor), and when there
  /// were any, the smoothed vertex positions every stage measured.
  int SmoothingIterations = 0;
  Points SmoothedPoints;
  double SecondsTopology = 0.0;
  double SecondsCurvature = 0.0;
  /// Stage 3, the geodesic solver's set-up included (0 with given seeds).
  double SecondsFeaturePoints = 0.0;
  double SecondsSeeds = 0.0;
  double SecondsSegmentation = 0.0;
  double SecondsTotal = 0.0;
};

/// The smoothing steps RunPipeline applies to the mesh of `topo` and `V`
/// with `options`.
int SmoothingIterationsFor(const TriMeshTopology& topo, const Points& V, const PipelineOptions& options);

/**
 * Runs the whole method.
 * @param[in] V         #V by 3 vertex positions (finite).
 * @param[in] F         #F by 3 triangles (indices in [0, #V), three distinct).
 * @param[in] options   options of every stage.
 * @param[in] progress  optional; fractions over the whole run (stage weights:
 *                      kPipelineStages: topology 0-5%, curvature 5-15%,
 *                      feature points 15-75%, seeds 75-80%, segmentation
 *                      80-100%); returning false throws meshseg::Aborted.
 * @return the results of every stage.
 * @throws meshseg::Error on invalid input or options (from the stage that
 *         detects it; a given seed out of range); meshseg::Aborted when the
 *         callback asks to stop.
 */
PipelineResult RunPipeline(const Points& V, const Triangles& F, const PipelineOptions& options = {},
  const ProgressCallback& progress = {});

} // namespace meshseg

#endif
