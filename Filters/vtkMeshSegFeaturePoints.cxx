// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegFeaturePoints.h"

#include "vtkMeshSegCoreMesh.h"
#include "vtkMeshSegFilterSupport.h"
#include "vtkMeshSegOutputArrays.h"

#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "meshseg/FeaturePoints.h"

vtkStandardNewMacro(vtkMeshSegFeaturePoints);

//------------------------------------------------------------------------------
vtkMeshSegFeaturePoints::vtkMeshSegFeaturePoints()
{
  // The defaults live in the core, in one place.
  const meshseg::FeaturePointOptions defaults;
  this->Mode = vtkMeshSegInternal::FromCore(defaults.Mode);
  this->NumberOfSamples = defaults.NumberOfSamples;
  this->NumberOfThreads = defaults.NumberOfThreads;
  this->GeodesicMethod = vtkMeshSegInternal::FromCore(defaults.Method);
  this->ProxyFaces = defaults.ProxyFaces;
}

//------------------------------------------------------------------------------
int vtkMeshSegFeaturePoints::ExecuteMesh(
  vtkPolyData* input, vtkDataSet* vtkNotUsed(points), vtkPolyData* output, vtkPolyData*)
{
  const meshseg::Points& V = this->PreparedMesh().V;
  const meshseg::Triangles& F = this->PreparedMesh().F;

  const meshseg::FeaturePointOptions options = vtkMeshSegInternal::FeaturePointOptionsOf(
    this->Mode, this->NumberOfSamples, this->GeodesicMethod, this->NumberOfThreads, this->ProxyFaces);
  meshseg::FeaturePointResult result;
  try
  {
    result = meshseg::ComputeFeaturePoints(V, F, options, vtkMeshSegInternal::MakeProgress(this));
  }
  catch (const meshseg::Aborted&)
  {
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot compute feature points: " << e.what());
    return 0;
  }
  output->ShallowCopy(input);
  vtkMeshSegInternal::AddFeaturePointArrays(output, result);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegFeaturePoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkMeshSegInternal::PrintFeaturePointOptions(this, "Mode", this->Mode, os, indent);
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}

//------------------------------------------------------------------------------
const char* vtkMeshSegFeaturePoints::GetActionDescription() const
{
  return "compute feature points";
}
