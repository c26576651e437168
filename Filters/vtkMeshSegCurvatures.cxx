// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegCurvatures.h"

#include "vtkMeshSegCoreMesh.h"
#include "vtkMeshSegFilterSupport.h"
#include "vtkMeshSegOutputArrays.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "meshseg/Curvature.h"
#include "meshseg/Topology.h"

vtkStandardNewMacro(vtkMeshSegCurvatures);

//------------------------------------------------------------------------------
vtkMeshSegCurvatures::vtkMeshSegCurvatures()
{
  vtkMeshSegInternal::SetCurvatureOptions(this, meshseg::CurvatureOptions());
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
    meshseg::CurvatureOptions options = vtkMeshSegInternal::CurvatureOptionsOf(this);
    options.ComputeDirections = this->ComputePrincipalDirections;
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
  vtkMeshSegInternal::AddCurvatureArrays(output, result, this->ComputePrincipalDirections);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegCurvatures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkMeshSegInternal::PrintCurvatureOptions(this, os, indent);
  os << indent << "ComputePrincipalDirections: " << (this->ComputePrincipalDirections ? "On" : "Off")
     << "\n";
}

//------------------------------------------------------------------------------
const char* vtkMeshSegCurvatures::GetActionDescription() const
{
  return "compute curvatures";
}
