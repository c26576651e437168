// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegCurvatures
 * @brief   Principal curvatures of a triangle mesh from a two-ring quadric fit.
 *
 * For every vertex, a quadric z = a x^2 + b x y + c y^2 + d x + e y is fitted
 * by least squares to the vertices of its neighbourhood (two edge rings by
 * default, as Jiao, Zhang and Wu 2015 do) in a local frame whose z axis is
 * the area-weighted vertex normal, oriented outward on closed meshes. The
 * principal curvatures kmin <= kmax and directions come from the shape
 * operator of the fitted surface. Signs follow the outward normal: a convex
 * bump has positive mean curvature; on a sphere of radius r, kmin = kmax = 1/r.
 *
 * Output: the input mesh (shallow copy, every array passed through) with the
 * point arrays (double) `MinimumCurvature`, `MaximumCurvature`,
 * `MeanCurvature` ((kmin + kmax) / 2), `GaussCurvature` (kmin kmax),
 * `AbsoluteCurvature` (|kmin| + |kmax|), `ShapeIndex`
 * ((2/pi) atan((kmax + kmin) / (kmax - kmin)) in [-1, 1]: +1 convex cap,
 * -1 concave cup, 0 saddle; 0 where the surface is flat), and optionally the
 * unit principal directions `MinimumCurvatureDirection` and
 * `MaximumCurvatureDirection` (3 components). `MeanCurvature` becomes the
 * active scalars.
 *
 * The input is cleaned and triangulated first (see vtkMeshSegMeshAlgorithm).
 *
 * @sa vtkCurvatures (which estimates mean and Gaussian curvature from the
 * one-ring) vtkMeshSegGeodesicDistance
 */
#ifndef vtkMeshSegCurvatures_h
#define vtkMeshSegCurvatures_h

#include "MeshSegFiltersModule.h" // for export macro
#include "vtkMeshSegMeshAlgorithm.h"
#include "vtkMeshSegPropertyMacros.h" // for the properties

class MESHSEGFILTERS_EXPORT vtkMeshSegCurvatures : public vtkMeshSegMeshAlgorithm
{
public:
  static vtkMeshSegCurvatures* New();
  vtkTypeMacro(vtkMeshSegCurvatures, vtkMeshSegMeshAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Neighbourhood size in edge rings, 1 to 8 (clamped). Vertices with too
   * few neighbours for the fit use one ring more. Default 2. Meaning:
   * meshseg::CurvatureOptions::NumberOfRings.
   */
  vtkMeshSegNumberOfRingsProperty();
  ///@}

  ///@{
  /**
   * Fit the linear terms d x + e y too, which corrects for a vertex normal
   * that is not exactly the surface normal; off: the normal is taken as exact
   * and only the quadratic terms are fitted. Default on. Meaning:
   * meshseg::CurvatureOptions::FitLinearTerms.
   */
  vtkMeshSegFitLinearTermsProperty();
  ///@}

  ///@{
  /**
   * Also output the principal directions. Default off.
   */
  vtkSetMacro(ComputePrincipalDirections, bool);
  vtkGetMacro(ComputePrincipalDirections, bool);
  vtkBooleanMacro(ComputePrincipalDirections, bool);
  ///@}

protected:
  vtkMeshSegCurvatures();
  ~vtkMeshSegCurvatures() override = default;

  int ExecuteMesh(vtkPolyData* mesh, vtkDataSet* points, vtkPolyData* output,
    vtkPolyData* secondOutput) override;
  const char* GetActionDescription() const override;

  // Zero until the constructor sets the core's defaults (the setters it
  // calls compare with the current value).
  vtkMeshSegCurvatureMembers();
  bool ComputePrincipalDirections = false;

private:
  vtkMeshSegCurvatures(const vtkMeshSegCurvatures&) = delete;
  void operator=(const vtkMeshSegCurvatures&) = delete;
};

#endif
