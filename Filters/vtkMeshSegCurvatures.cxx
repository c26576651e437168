// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegCurvatures.h"

#include "vtkMeshSegInternal.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "meshseg/Curvature.h"
#include "meshseg/Topology.h"

vtkStandardNewMacro(vtkMeshSegCurvatures);

namespace
{
void AddScalar(vtkPolyData* output, const char* name, const std::vector<double>& values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  std::copy(values.begin(), values.end(), a->GetPointer(0));
  output->GetPointData()->AddArray(a);
}

void AddVector(vtkPolyData* output, const char* name, const meshseg::Points& values)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(values.rows());
  std::copy(values.data(), values.data() + values.size(), a->GetPointer(0));
  output->GetPointData()->AddArray(a);
}
}

//------------------------------------------------------------------------------
int vtkMeshSegCurvatures::ExecuteMesh(
  vtkPolyData* input, vtkDataSet* vtkNotUsed(points), vtkPolyData* output, vtkPolyData*)
{
  const meshseg::Points& V = this->PreparedMesh().V;
  const meshseg::Triangles& F = this->PreparedMesh().F;

  meshseg::CurvatureResult result;
  try
  {
    this->UpdateProgress(0.0);
    const meshseg::TriMeshTopology topology(V, F);
    this->UpdateProgress(0.1);
    meshseg::CurvatureOptions options;
    options.Rings = this->NumberOfRings;
    options.LinearTerms = this->FitLinearTerms;
    result = meshseg::ComputeCurvatures(
      topology, V, options, vtkMeshSegInternal::MakeProgress(this, 0.1, 1.0));
  }
  catch (const meshseg::Aborted&)
  {
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot compute curvatures: " << e.what());
    return 0;
  }

  output->ShallowCopy(input);
  AddScalar(output, "MinimumCurvature", result.MinCurvature);
  AddScalar(output, "MaximumCurvature", result.MaxCurvature);
  AddScalar(output, "MeanCurvature", result.Mean);
  AddScalar(output, "GaussCurvature", result.Gauss);
  AddScalar(output, "AbsoluteCurvature", result.Absolute);
  AddScalar(output, "ShapeIndex", result.ShapeIndex);
  if (this->ComputePrincipalDirections)
  {
    AddVector(output, "MinimumCurvatureDirection", result.MinDirection);
    AddVector(output, "MaximumCurvatureDirection", result.MaxDirection);
  }
  output->GetPointData()->SetActiveScalars("MeanCurvature");
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegCurvatures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfRings: " << this->NumberOfRings << "\n";
  os << indent << "FitLinearTerms: " << (this->FitLinearTerms ? "On" : "Off") << "\n";
  os << indent << "ComputePrincipalDirections: " << (this->ComputePrincipalDirections ? "On" : "Off")
     << "\n";
}

//------------------------------------------------------------------------------
const char* vtkMeshSegCurvatures::GetActionDescription() const
{
  return "compute curvatures";
}
