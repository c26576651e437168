// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegFeaturePoints.h"

#include "vtkMeshSegInternal.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkPolyData.h"

#include "meshseg/FeaturePoints.h"

vtkStandardNewMacro(vtkMeshSegFeaturePoints);

// Declared in vtkMeshSegInternal.h (also used by the one-shot filter).
namespace vtkMeshSegInternal
{
void AddFeaturePointArrays(vtkPolyData* output, const meshseg::FeaturePointResult& result)
{
  const vtkIdType n = output->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> agd;
  agd->SetName("AverageGeodesicDistance");
  agd->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> normalized;
  normalized->SetName("NormalizedAverageGeodesicDistance");
  normalized->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> feature;
  feature->SetName("FeaturePoint");
  feature->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto k = static_cast<std::size_t>(i);
    agd->SetValue(i, result.AverageGeodesicDistance[k]);
    normalized->SetValue(i, result.NormalizedAverageGeodesicDistance[k]);
    feature->SetValue(i, result.FeaturePoint[k]);
  }
  output->GetPointData()->AddArray(agd);
  output->GetPointData()->AddArray(normalized);
  output->GetPointData()->AddArray(feature);
  output->GetPointData()->SetActiveScalars("NormalizedAverageGeodesicDistance");
}

}

//------------------------------------------------------------------------------
vtkMeshSegFeaturePoints::vtkMeshSegFeaturePoints()
{
  // The defaults live in the core, in one place.
  const meshseg::FeaturePointOptions defaults;
  this->Mode = defaults.Mode == meshseg::AverageGeodesicMode::All ? ALL : SAMPLED;
  this->NumberOfSamples = defaults.NumberOfSamples;
  this->NumberOfThreads = defaults.NumberOfThreads;
  this->GeodesicMethod = vtkMeshSegInternal::ToVTKMethod(defaults.Method);
}

//------------------------------------------------------------------------------
int vtkMeshSegFeaturePoints::ExecuteMesh(
  vtkPolyData* input, vtkDataSet* vtkNotUsed(points), vtkPolyData* output, vtkPolyData*)
{
  const meshseg::Points& V = this->PreparedMesh().V;
  const meshseg::Triangles& F = this->PreparedMesh().F;

  meshseg::FeaturePointOptions options;
  options.Mode = this->Mode == ALL ? meshseg::AverageGeodesicMode::All : meshseg::AverageGeodesicMode::Sampled;
  options.NumberOfSamples = this->NumberOfSamples;
  options.NumberOfThreads = this->NumberOfThreads;
  options.Method = vtkMeshSegInternal::ToCoreMethod(this->GeodesicMethod);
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
  os << indent << "Mode: " << (this->Mode == ALL ? "All" : "Sampled") << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  const char* methods[] = { "Exact", "Heat", "Dijkstra" };
  os << indent << "GeodesicMethod: " << methods[this->GeodesicMethod] << "\n";
}

//------------------------------------------------------------------------------
const char* vtkMeshSegFeaturePoints::GetActionDescription() const
{
  return "compute feature points";
}
