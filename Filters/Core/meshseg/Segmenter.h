// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Segmenter.h
 * @brief The whole method over one mesh, kept so that the mesh can be cut
 *        again at another segment count without computing it again.
 *
 * A Segmenter runs the stages of Pipeline.h once (Run) and holds what does
 * not depend on the segment count or the boundary refinement: the mesh, the
 * geometry every stage measured (the input's, or its smoothing on a noisy
 * mesh), the curvature, feature points and seeds, and the fine segments
 * with their merge hierarchy. Recut then gives the labels of another count
 * (or refinement) in time linear in the mesh size, exactly as a Run with
 * those options would.
 *
 * RunPipeline (Pipeline.h) is a Segmenter used once. The one-shot VTK
 * filter (vtkMeshSegPointGuidedSegmentation), and through it the tool and
 * the Python package, keep one per input, so that a change of
 * NumberOfSegments re-cuts instead of segmenting again.
 */
#ifndef meshseg_Segmenter_h
#define meshseg_Segmenter_h

#include "meshseg/Pipeline.h"
#include "meshseg/SegmentationOptions.h"
#include "meshseg/Topology.h"
#include "meshseg/Types.h"

#include <memory>

namespace meshseg
{

class Segmenter
{
public:
  Segmenter();
  ~Segmenter();
  Segmenter(Segmenter&&) noexcept;
  Segmenter& operator=(Segmenter&&) noexcept;

  /**
   * Runs every stage on the mesh (V, F) with `options` and keeps the mesh
   * and the results, replacing what was held.
   * @param[in] V         #V by 3 vertex positions (finite).
   * @param[in] F         #F by 3 triangles (indices in [0, #V), three distinct).
   * @param[in] options   options of every stage.
   * @param[in] progress  optional; fractions over the whole run (stage
   *                      weights: kPipelineStages); returning false throws
   *                      meshseg::Aborted.
   * @throws meshseg::Error on invalid input or options (from the stage that
   *         detects it); meshseg::Aborted when the callback asks to stop.
   *         Either way the Segmenter then holds no result.
   */
  void Run(Points V, Triangles F, const PipelineOptions& options, const ProgressCallback& progress = {});

  /// The same on a mesh the Segmenter shares with the caller instead of
  /// holding a copy (on millions of faces the copy is hundreds of
  /// megabytes); neither may change it while the Segmenter holds it.
  void Run(std::shared_ptr<const Points> V, std::shared_ptr<const Triangles> F, const PipelineOptions& options,
    const ProgressCallback& progress = {});

  /// Whether a Run succeeded (and so Result and Recut can be used).
  bool HasResult() const;

  /**
   * Cuts the held hierarchy again with the NumberOfSegments,
   * BoundaryRefinementRings and MinimumSegmentAreaFraction of `options`
   * (RecutSegmentation, Segmentation.h): Result().Segmentation's labels
   * become those a Run with these options would give. The topology of the
   * measured geometry, which the refinement needs, is built at the first
   * re-cut (a Run keeps none, to keep its memory peak).
   * @throws meshseg::Error without a result, or on invalid options.
   */
  void Recut(const SegmentationOptions& options);

  /// The results of every stage, and of the last cut.
  const PipelineResult& Result() const;
  /// Moves the results out; the Segmenter then holds no result.
  PipelineResult TakeResult();

  /// The mesh of the last Run, and the geometry its stages measured.
  /// Result, TakeResult and these throw meshseg::Error without a result.
  const Points& InputPoints() const;
  const Triangles& Faces() const;
  const Points& MeasuredPoints() const;

  /// Releases everything held.
  void Clear();

private:
  void Check(const char* what) const;
  struct Held;
  std::unique_ptr<Held> Data;
};

} // namespace meshseg

#endif
