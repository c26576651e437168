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
 * The paper leaves several points open; each is a property, the default being
 * the setting measured best on the Princeton benchmark (see
 * meshseg/Segmentation.h for the measurements): PathMode, LengthTerm,
 * ConvexityTest, and two additions beyond the paper (ConcaveCreaseFactor,
 * MergeConcavityThreshold; 0 disables them).
 *
 * Input: a surface mesh carrying the point array `SeedId` (from
 * vtkMeshSegSeedSelection: -1 for non-seeds, 0..k-1 for seeds) and, ideally,
 * the curvature arrays of vtkMeshSegCurvatures (computed here when absent).
 * Polygons are triangulated internally; the output keeps the input's cells.
 *
 * Output: the input (shallow copy, every array passed through) with point
 * and cell arrays `SegmentId` (int; the cell array is the active scalars;
 * vertex and line cells get -1), the point array `SegmentCost` (D of each
 * vertex's assignment) and field data `NumberOfSegments`. Each connected
 * component is segmented on its own; a component without a seed is one
 * segment.
 *
 * @sa vtkMeshSegSeedSelection vtkMeshSegPointGuidedSegmentation
 */
#ifndef vtkMeshSegSegmentation_h
#define vtkMeshSegSegmentation_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkMeshSegMeshAlgorithm.h"

class MESHSEGFILTERS_EXPORT vtkMeshSegSegmentation : public vtkMeshSegMeshAlgorithm
{
public:
  static vtkMeshSegSegmentation* New();
  vtkTypeMacro(vtkMeshSegSegmentation, vtkMeshSegMeshAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * How the path of eq. 10 is chosen (shared enumeration PathModes).
   * Meaning and default: meshseg::SegmentationOptions::Path.
   */
  vtkSetClampMacro(PathMode, int, SHORTEST_PATH_THEN_COST, COST_AS_EDGE_WEIGHT);
  vtkGetMacro(PathMode, int);
  void SetPathModeToShortestPathThenCost() { this->SetPathMode(SHORTEST_PATH_THEN_COST); }
  void SetPathModeToCostAsEdgeWeight() { this->SetPathMode(COST_AS_EDGE_WEIGHT); }
  ///@}

  ///@{
  /**
   * Which length term (eq. 11) is used (shared enumeration LengthTerms).
   * Meaning and default: meshseg::SegmentationOptions::Length.
   */
  vtkSetClampMacro(LengthTerm, int, PRINTED, SCALED_EDGE_LENGTH);
  vtkGetMacro(LengthTerm, int);
  void SetLengthTermToPrinted() { this->SetLengthTerm(PRINTED); }
  void SetLengthTermToScaledEdgeLength() { this->SetLengthTerm(SCALED_EDGE_LENGTH); }
  ///@}

  ///@{
  /**
   * What makes an edge convex for the choice of w1, w2 (shared enumeration
   * ConvexityTests). Meaning and default:
   * meshseg::SegmentationOptions::Convexity.
   */
  vtkSetClampMacro(ConvexityTest, int, MEAN_CURVATURE, DIHEDRAL_ANGLE);
  vtkGetMacro(ConvexityTest, int);
  void SetConvexityTestToMeanCurvature() { this->SetConvexityTest(MEAN_CURVATURE); }
  void SetConvexityTestToShapeIndex() { this->SetConvexityTest(SHAPE_INDEX); }
  void SetConvexityTestToDihedralAngle() { this->SetConvexityTest(DIHEDRAL_ANGLE); }
  ///@}

  ///@{
  /**
   * The weights of eq. 10, each 0 to 100: w1 and w2 for convex edges, w1 and
   * w2 for the other edges, and w3. Meanings and defaults (measured against
   * the paper's ranges): meshseg::SegmentationOptions::ConvexLengthWeight and
   * the fields after it.
   */
  vtkSetClampMacro(ConvexLengthWeight, double, 0.0, 100.0);
  vtkGetMacro(ConvexLengthWeight, double);
  vtkSetClampMacro(ConvexAngleWeight, double, 0.0, 100.0);
  vtkGetMacro(ConvexAngleWeight, double);
  vtkSetClampMacro(ConcaveLengthWeight, double, 0.0, 100.0);
  vtkGetMacro(ConcaveLengthWeight, double);
  vtkSetClampMacro(ConcaveAngleWeight, double, 0.0, 100.0);
  vtkGetMacro(ConcaveAngleWeight, double);
  vtkSetClampMacro(CurvatureWeight, double, 0.0, 100.0);
  vtkGetMacro(CurvatureWeight, double);
  ///@}

  ///@{
  /**
   * Segments below this fraction of their component's area are merged into
   * a neighbour, 0 (off) to 0.5. Meaning and default:
   * meshseg::SegmentationOptions::MinimumSegmentAreaFraction.
   */
  vtkSetClampMacro(MinimumSegmentAreaFraction, double, 0.0, 0.5);
  vtkGetMacro(MinimumSegmentAreaFraction, double);
  ///@}

  ///@{
  /**
   * Beyond the paper: the extra cost factor of concave creases (0 off, up to
   * 1000); the concavity (radians, 0 off, up to 3.2) below which the shared
   * boundary of two segments makes them merge; and the neck guard of that
   * merge: a boundary shorter than MergeNeckRatio times the square root of
   * the smaller segment's area merges last (0 off, up to 1000). Meanings
   * and defaults: meshseg::SegmentationOptions::ConcaveCreaseFactor,
   * MergeConcavityThreshold and MergeNeckRatio.
   */
  vtkSetClampMacro(ConcaveCreaseFactor, double, 0.0, 1000.0);
  vtkGetMacro(ConcaveCreaseFactor, double);
  vtkSetClampMacro(MergeConcavityThreshold, double, 0.0, 3.2);
  vtkGetMacro(MergeConcavityThreshold, double);
  vtkSetClampMacro(MergeNeckRatio, double, 0.0, 1000.0);
  vtkGetMacro(MergeNeckRatio, double);
  ///@}

  ///@{
  /**
   * How far from a boundary its bend is measured in that merge, as a
   * fraction of the square root of the connected component's area (0: the
   * faces around each boundary edge only, whose reach shrinks on finer
   * meshes; up to 0.5). Meaning and default:
   * meshseg::SegmentationOptions::MergeBendRadius.
   */
  vtkSetClampMacro(MergeBendRadius, double, 0.0, 0.5);
  vtkGetMacro(MergeBendRadius, double);
  ///@}

  ///@{
  /**
   * At the automatic cut of that merge, a segment that curves outward less
   * than this times the square root of its area (its convex bend: length
   * times dihedral angle over its convex inner edges) is hollow, no part (a
   * cup's floor, a pocket's bottom), and joins its least concave neighbour
   * first (0: off; up to 100). Meaning and default:
   * meshseg::SegmentationOptions::MergeHollowConvexity.
   */
  vtkSetClampMacro(MergeHollowConvexity, double, 0.0, 100.0);
  vtkGetMacro(MergeHollowConvexity, double);
  ///@}

  ///@{
  /**
   * Beyond the paper: each boundary between two segments moves to the
   * minimum cut (short, along concave creases) of the faces within this
   * many face rings of it; 0 off, up to 100, default 4. Meaning:
   * meshseg::SegmentationOptions::BoundaryRefinementRings.
   */
  vtkSetClampMacro(BoundaryRefinementRings, int, 0, 100);
  vtkGetMacro(BoundaryRefinementRings, int);
  ///@}

  ///@{
  /**
   * The number of segments, 0 (default: automatic) to 10000. K > 0 gives
   * exactly max(K, number of connected components) segments (each
   * component gets its share), as long as the seeds grew that many fine
   * segments: a cut of the merge hierarchy, which the output holds in the
   * field arrays SegmentMerges and SegmentMergeScores (any other count is a
   * cut of the same hierarchy, see FineSegmentId). Meaning:
   * meshseg::SegmentationOptions::NumberOfSegments.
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
  int PathMode = 0;
  int LengthTerm = 0;
  int ConvexityTest = 0;
  double ConvexLengthWeight = 0.0;
  double ConvexAngleWeight = 0.0;
  double ConcaveLengthWeight = 0.0;
  double ConcaveAngleWeight = 0.0;
  double CurvatureWeight = 0.0;
  double MinimumSegmentAreaFraction = 0.0;
  double ConcaveCreaseFactor = 0.0;
  double MergeConcavityThreshold = 0.0;
  double MergeNeckRatio = 0.0;
  double MergeBendRadius = 0.0;
  double MergeHollowConvexity = 0.0;
  int BoundaryRefinementRings = 0;
  int NumberOfSegments = 0;

private:
  vtkMeshSegSegmentation(const vtkMeshSegSegmentation&) = delete;
  void operator=(const vtkMeshSegSegmentation&) = delete;
};

#endif
