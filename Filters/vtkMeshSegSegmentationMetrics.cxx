// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegSegmentationMetrics.h"

#include "vtkMeshSegCoreMesh.h"

#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "meshseg/SegmentationMetrics.h"

#include <cmath>

vtkStandardNewMacro(vtkMeshSegSegmentationMetrics);

struct vtkMeshSegSegmentationMetrics::Internals
{
  std::unique_ptr<meshseg::SegmentationEvaluator> Evaluator;
};

//------------------------------------------------------------------------------
vtkMeshSegSegmentationMetrics::vtkMeshSegSegmentationMetrics()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkMeshSegSegmentationMetrics::~vtkMeshSegSegmentationMetrics() = default;

//------------------------------------------------------------------------------
bool vtkMeshSegSegmentationMetrics::SetMesh(vtkPolyData* mesh)
{
  this->Internal->Evaluator.reset();
  if (!mesh)
  {
    vtkErrorMacro("No mesh.");
    return false;
  }
  meshseg::Points V;
  meshseg::Triangles F;
  std::string error;
  if (mesh->GetNumberOfVerts() > 0 || mesh->GetNumberOfLines() > 0)
  {
    vtkErrorMacro("The mesh has vertex or line cells: labels are per triangle, so the mesh must "
                  "hold triangles only.");
    return false;
  }
  if (!vtkMeshSegInternal::ToCoreMesh(mesh, V, F, error))
  {
    vtkErrorMacro("Cannot use the mesh: " << error);
    return false;
  }
  try
  {
    this->Internal->Evaluator = std::make_unique<meshseg::SegmentationEvaluator>(V, F);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot use the mesh: " << e.what());
    return false;
  }
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegSegmentationMetrics::Compare(vtkDataArray* computed, vtkDataArray* reference)
{
  if (!this->Internal->Evaluator)
  {
    vtkErrorMacro("No mesh: call SetMesh first.");
    return false;
  }
  const vtkIdType n = this->Internal->Evaluator->NumberOfFaces();
  if (!computed || !reference || computed->GetNumberOfTuples() != n ||
    reference->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("Both label arrays must have one value per triangle (" << n << ").");
    return false;
  }
  std::vector<int> a(static_cast<std::size_t>(n)), b(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double x = computed->GetComponent(i, 0), y = reference->GetComponent(i, 0);
    if (!std::isfinite(x) || !std::isfinite(y))
    {
      vtkErrorMacro("Label of cell " << i << " is not a finite number.");
      return false;
    }
    a[static_cast<std::size_t>(i)] = static_cast<int>(std::llround(x));
    b[static_cast<std::size_t>(i)] = static_cast<int>(std::llround(y));
  }
  meshseg::MetricsOptions options;
  options.MatchReferenceQuirks = this->MatchReferenceQuirks;
  try
  {
    const meshseg::SegmentationMetrics m = this->Internal->Evaluator->Compare(a, b, options);
    this->CDDefined = m.CDDefined;
    const double values[9] = { m.CD, m.HD, m.Rm, m.Rf, m.RandIndexComplement, m.GCE, m.LCE,
      m.GCEFaces, m.LCEFaces };
    std::copy(values, values + 9, this->Values);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot compare: " << e.what());
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkMeshSegSegmentationMetrics::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MatchReferenceQuirks: " << (this->MatchReferenceQuirks ? "On" : "Off") << "\n";
  os << indent << "CutDiscrepancy: " << this->Values[0] << (this->CDDefined ? "" : " (undefined)") << "\n";
  os << indent << "HammingDistance: " << this->Values[1] << "\n";
  os << indent << "RandIndexComplement: " << this->Values[4] << "\n";
  os << indent << "GlobalConsistencyError: " << this->Values[5] << "\n";
  os << indent << "LocalConsistencyError: " << this->Values[6] << "\n";
}
