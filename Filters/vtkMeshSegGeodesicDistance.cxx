// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegGeodesicDistance.h"

#include "vtkMeshSegCoreMesh.h"
#include "vtkMeshSegFilterSupport.h"

#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "meshseg/Geodesic.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkMeshSegGeodesicDistance);

//------------------------------------------------------------------------------
vtkMeshSegGeodesicDistance::vtkMeshSegGeodesicDistance()
{
  this->SetNumberOfInputPorts(2);
  this->SetDistanceArrayName("GeodesicDistance");
}

//------------------------------------------------------------------------------
vtkMeshSegGeodesicDistance::~vtkMeshSegGeodesicDistance()
{
  this->SetDistanceArrayName(nullptr);
}

//------------------------------------------------------------------------------
void vtkMeshSegGeodesicDistance::AddSourceId(vtkIdType id)
{
  this->SourceIds.push_back(id);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMeshSegGeodesicDistance::RemoveAllSourceIds()
{
  if (!this->SourceIds.empty())
  {
    this->SourceIds.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkMeshSegGeodesicDistance::FillInputPortInformation(int port, vtkInformation* info)
{
  return vtkMeshSegInternal::FillMeshAndPointsPorts(port, info);
}

//------------------------------------------------------------------------------
int vtkMeshSegGeodesicDistance::ExecuteMesh(
  vtkPolyData* input, vtkDataSet* picked, vtkPolyData* output, vtkPolyData*)
{
  if (std::isnan(this->MaximumDistance))
  {
    vtkErrorMacro("MaximumDistance is NaN: give a distance, or 0 for no limit.");
    return 0;
  }
  const meshseg::Points& V = this->PreparedMesh().V;
  const meshseg::Triangles& F = this->PreparedMesh().F;

  std::vector<meshseg::Index> sources;
  std::string error;
  if (!vtkMeshSegInternal::GivenMeshPoints(
        this->PreparedMesh(), this->SourceIds, input, picked, sources, error))
  {
    vtkErrorMacro("Source " << error << ".");
    return 0;
  }
  if (sources.empty())
  {
    vtkErrorMacro("No source: add source point ids or connect source points to port 1.");
    return 0;
  }

  const meshseg::GeodesicMethod method =
    vtkMeshSegInternal::ToCore(static_cast<GeodesicMethods>(this->Method));
  std::vector<double> distance;
  std::vector<meshseg::Index> nearest;
  try
  {
    this->UpdateProgress(0.0);
    meshseg::GeodesicSolver solver(V, F, method);
    this->UpdateProgress(0.1);
    const double cap = this->MaximumDistance > 0.0 ? this->MaximumDistance
                                                   : std::numeric_limits<double>::infinity();
    solver.Compute(sources, distance, this->ComputeNearestSource ? &nearest : nullptr, cap,
      vtkMeshSegInternal::MakeProgress(this, 0.1, 1.0));
  }
  catch (const meshseg::Aborted&)
  {
    output->Initialize();
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot compute geodesic distance: " << e.what());
    return 0;
  }

  output->ShallowCopy(input);
  vtkNew<vtkDoubleArray> d;
  d->SetName(this->DistanceArrayName ? this->DistanceArrayName : "GeodesicDistance");
  d->SetNumberOfTuples(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    const double v = distance[static_cast<std::size_t>(i)];
    d->SetValue(i, std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN());
  }
  output->GetPointData()->AddArray(d);
  output->GetPointData()->SetActiveScalars(d->GetName());
  if (this->ComputeNearestSource)
  {
    vtkNew<vtkIntArray> n;
    n->SetName("NearestSource");
    n->SetNumberOfTuples(input->GetNumberOfPoints());
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      n->SetValue(i, nearest[static_cast<std::size_t>(i)]);
    }
    output->GetPointData()->AddArray(n);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegGeodesicDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << GetGeodesicMethodName(this->Method) << "\n";
  os << indent << "SourceIds:";
  for (vtkIdType id : this->SourceIds)
  {
    os << " " << id;
  }
  os << "\n";
  os << indent << "MaximumDistance: " << this->MaximumDistance << "\n";
  os << indent << "ComputeNearestSource: " << (this->ComputeNearestSource ? "On" : "Off") << "\n";
  os << indent << "DistanceArrayName: " << (this->DistanceArrayName ? this->DistanceArrayName : "(none)")
     << "\n";
}

//------------------------------------------------------------------------------
const char* vtkMeshSegGeodesicDistance::GetActionDescription() const
{
  return "compute geodesic distance";
}
