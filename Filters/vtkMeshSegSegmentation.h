// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegSegmentation
 * @brief   Seed-guided segmentation of a mesh (Jiao, Zhang, Wu 2015, section 4).
 *
 * Every vertex joins the seed of least path cost
 * D(s, v) = w1 * sum Dlen + w2 * sum Dangle + w3 * sum Corcurv
 * over the adjacent vertex pairs of a path from the seed (paper eqs. 10-14):
 * an arc-length term, an angular term that grows where the normal turns, and
 * a curvature correction that charges concave creases. w1, w2 are taken from
 * the "convex" pair of weights when the edge is convex and from the
 * "concave" pair otherwise; w3 = CurvatureWeight. Then every segment is made
 * edge-connected (stray islands join the neighbour they share the longest
 * boundary with), segments smaller than MinimumSegmentAreaFraction of their
 * component are merged into a neighbour, and labels are numbered 0..k-1.
 * A face takes the label shared by at least two of its vertices (if all three
 * differ, the label of the vertex with the least cost); a polygon that had to
 * be triangulated takes the label covering most of its area.
 *
 * The paper leaves several points open; each is a property whose default
 * is the setting measured best on the Princeton benchmark (the measurements
 * are in Documentation/PaperMapping.md): PathMode, LengthTerm and
 * ConvexityTest. Beyond the paper, each switchable (0 turns it off):
 * ConcaveCreaseFactor, a merge hierarchy of the fine segments
 * (MergeConcavityThreshold with its neck guard MergeNeckRatio, the bend's
 * reach MergeBendRadius, the convex offset MergeConvexWeight and the
 * hollow segments MergeHollowConvexity), an
 * exact count (NumberOfSegments) and the boundary refinement
 * (BoundaryRefinementRings).
 *
 * Input: a surface mesh carrying the point array `SeedId` (from
 * vtkMeshSegSeedSelection: -1 for non-seeds, 0..k-1 for seeds) and, ideally,
 * the curvature arrays of vtkMeshSegCurvatures (computed here when absent).
 * Polygons are triangulated internally; the output keeps the input's cells.
 *
 * Output: the input (shallow copy, every array passed through) with
 * - point and cell arrays `SegmentId` (int, 0..k-1; the cell array is the
 *   active scalars; vertex and line cells, and points of no face, get -1);
 * - the point array `SegmentCost` (D of each vertex's assignment);
 * - the merge hierarchy: the cell array `FineSegmentId` (the fine segment
 *   of each face, before any merge), the field arrays `SegmentMerges` (one
 *   tuple per merge, components Into and From, fine segment ids, in merge
 *   order), `SegmentMergeScores` (the score of each merge) and
 *   `AutomaticNumberOfSegments` (the count of the automatic cut), so that
 *   any count of segments is a cut of one run;
 * - field data `NumberOfSegments`.
 * Each connected component is segmented on its own; a component without a
 * seed is one segment.
 *
 * @sa vtkMeshSegSeedSelection vtkMeshSegPointGuidedSegmentation
 */
#ifndef vtkMeshSegSegmentation_h
#define vtkMeshSegSegmentation_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkMeshSegMeshAlgorithm.h"
#include "vtkMeshSegPropertyMacros.h" // for the properties

class MESHSEGFILTERS_EXPORT vtkMeshSegSegmentation : public vtkMeshSegMeshAlgorithm
{
public:
  static vtkMeshSegSegmentation* New();
  vtkTypeMacro(vtkMeshSegSegmentation, vtkMeshSegMeshAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * How the path of eq. 10 is chosen (shared enumeration PathModes):
   * SHORTEST_PATH_THEN_COST (the paper) or COST_AS_EDGE_WEIGHT. Default
   * COST_AS_EDGE_WEIGHT. Meaning: meshseg::SegmentationOptions::Path.
   */
  vtkMeshSegPathModeProperty();
  ///@}

  ///@{
  /**
   * Which length term (eq. 11) is used (shared enumeration LengthTerms):
   * PRINTED or SCALED_EDGE_LENGTH. Default SCALED_EDGE_LENGTH. Meaning:
   * meshseg::SegmentationOptions::Length.
   */
  vtkMeshSegLengthTermProperty();
  ///@}

  ///@{
  /**
   * What makes an edge convex for the choice of w1, w2 (shared enumeration
   * ConvexityTests): MEAN_CURVATURE, SHAPE_INDEX or DIHEDRAL_ANGLE. Default
   * DIHEDRAL_ANGLE. Meaning: meshseg::SegmentationOptions::Convexity.
   */
  vtkMeshSegConvexityTestProperty();
  ///@}

  ///@{
  /**
   * The weights of eq. 10, each 0 to 100: w1 and w2 for convex edges
   * (default 0.01 each), w1 and w2 for the other edges (default 0.4 each),
   * and w3 (default 0.01). Meanings: meshseg::SegmentationOptions::
   * ConvexLengthWeight and the fields after it.
   */
  vtkMeshSegWeightProperty(ConvexLengthWeight);
  vtkMeshSegWeightProperty(ConvexAngleWeight);
  vtkMeshSegWeightProperty(ConcaveLengthWeight);
  vtkMeshSegWeightProperty(ConcaveAngleWeight);
  vtkMeshSegWeightProperty(CurvatureWeight);
  ///@}

  ///@{
  /**
   * Segments below this fraction of their component's area are merged into
   * a neighbour, 0 (off) to 0.5. Default 0.005. Meaning:
   * meshseg::SegmentationOptions::MinimumSegmentAreaFraction.
   */
  vtkMeshSegMinimumSegmentAreaFractionProperty();
  ///@}

  ///@{
  /**
   * Beyond the paper: the extra cost factor of concave creases, 0 (off,
   * the default) to 1000. Meaning:
   * meshseg::SegmentationOptions::ConcaveCreaseFactor.
   */
  vtkMeshSegConcaveCreaseFactorProperty();
  ///@}

  ///@{
  /**
   * Beyond the paper: the concavity (radians, 0 off, up to 3.2) below which
   * the shared boundary of two segments makes them merge. Default 0.08.
   * Meaning: meshseg::SegmentationOptions::MergeConcavityThreshold.
   */
  vtkMeshSegMergeConcavityThresholdProperty();
  ///@}

  ///@{
  /**
   * The neck guard of that merge: a boundary shorter than MergeNeckRatio
   * times the square root of the smaller segment's area merges last, 0
   * (off) to 1000. Default 1.8. Meaning:
   * meshseg::SegmentationOptions::MergeNeckRatio.
   */
  vtkMeshSegMergeNeckRatioProperty();
  ///@}

  ///@{
  /**
   * How far from a boundary its bend is measured in that merge, as a
   * fraction of the square root of the connected component's area (0: the
   * faces around each boundary edge only, whose reach shrinks on finer
   * meshes; up to 0.5). Default 0.03. Meaning:
   * meshseg::SegmentationOptions::MergeBendRadius.
   */
  vtkMeshSegMergeBendRadiusProperty();
  ///@}

  ///@{
  /**
   * How much of a boundary's convex bend offsets its concave bend in that
   * merge's score, never more than the concave bend and less where the
   * boundary is a crease (0: the concave bend alone; up to 1). Default 1.
   * Meaning: meshseg::SegmentationOptions::MergeConvexWeight.
   */
  vtkMeshSegMergeConvexWeightProperty();
  ///@}

  ///@{
  /**
   * At the automatic cut of that merge, a segment that curves outward less
   * than this times the square root of its area (its net convex bend:
   * length times dihedral angle over its inner edges, concave ones
   * negative) is hollow, no part (a
   * cup's floor, a pocket's bottom), and joins its least concave neighbour
   * first (0: off; up to 100). Default 1.5. Meaning:
   * meshseg::SegmentationOptions::MergeHollowConvexity.
   */
  vtkMeshSegMergeHollowConvexityProperty();
  ///@}

  ///@{
  /**
   * Beyond the paper: each boundary between two segments moves to the
   * minimum cut (short, along concave creases) of the faces within this
   * many face rings of it; 0 off, up to 100. Default 4. Meaning:
   * meshseg::SegmentationOptions::BoundaryRefinementRings.
   */
  vtkMeshSegBoundaryRefinementRingsProperty();
  ///@}

  ///@{
  /**
   * The number of segments, 0 (default: automatic) to 10000. K > 0 gives
   * exactly max(K, number of connected components) segments (each
   * component gets its share), as long as the seeds grew that many fine
   * segments: a cut of the merge hierarchy, which the output holds (any
   * other count is a cut of the same hierarchy, see FineSegmentId and
   * SegmentMerges). Meaning: meshseg::SegmentationOptions::NumberOfSegments.
   */
  vtkSetClampMacro(NumberOfSegments, int, 0, 10000);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  /**
   * Sets every option to the paper's literal reading (no additions);
   * NumberOfSegments is kept.
   */
  void SetToPaperLiteral();

protected:
  vtkMeshSegSegmentation();
  ~vtkMeshSegSegmentation() override = default;

  int ExecuteMesh(vtkPolyData* mesh, vtkDataSet* points, vtkPolyData* output,
    vtkPolyData* secondOutput) override;
  const char* GetActionDescription() const override;

  // Zero until the constructor sets the core's defaults (the setters it
  // calls compare with the current value).
  vtkMeshSegSegmentationMembers();
  int NumberOfSegments = 0;

private:
  vtkMeshSegSegmentation(const vtkMeshSegSegmentation&) = delete;
  void operator=(const vtkMeshSegSegmentation&) = delete;
};

#endif
