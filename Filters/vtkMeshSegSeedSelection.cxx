// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegSeedSelection.h"

#include "vtkMeshSegCoreMesh.h"
#include "vtkMeshSegFilterSupport.h"
#include "vtkMeshSegOutputArrays.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "meshseg/FeaturePoints.h"
#include "meshseg/Seeds.h"
#include "meshseg/Topology.h"

#include <algorithm>
#include <string>
#include <unordered_set>

vtkStandardNewMacro(vtkMeshSegSeedSelection);

//------------------------------------------------------------------------------
vtkMeshSegSeedSelection::vtkMeshSegSeedSelection()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  // The defaults live in the core, in one place.
  vtkMeshSegInternal::SetSeedOptions(this, meshseg::SeedOptions());
  const meshseg::FeaturePointOptions features;
  this->FeaturePointMode = vtkMeshSegInternal::FromCore(features.Mode);
  this->NumberOfSamples = features.NumberOfSamples;
  this->ProxyFaces = features.ProxyFaces;
  this->GeodesicMethod = vtkMeshSegInternal::FromCore(features.Method);
}

//------------------------------------------------------------------------------
void vtkMeshSegSeedSelection::AddSeedId(vtkIdType id)
{
  this->SeedIds.push_back(id);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMeshSegSeedSelection::RemoveAllSeedIds()
{
  if (!this->SeedIds.empty())
  {
    this->SeedIds.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPolyData* vtkMeshSegSeedSelection::GetSeedsOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkMeshSegSeedSelection::FillInputPortInformation(int port, vtkInformation* info)
{
  return vtkMeshSegInternal::FillMeshAndPointsPorts(port, info);
}

//------------------------------------------------------------------------------
int vtkMeshSegSeedSelection::ExecuteMesh(
  vtkPolyData* input, vtkDataSet* picked, vtkPolyData* output, vtkPolyData* seedsOutput)
{
  const meshseg::Points& V = this->PreparedMesh().V;
  const meshseg::Triangles& F = this->PreparedMesh().F;
  const vtkIdType n = input->GetNumberOfPoints();

  // User seeds skip the automatic selection.
  meshseg::SeedResult result;
  std::vector<meshseg::Index> given;
  std::string error;
  if (!vtkMeshSegInternal::GivenMeshPoints(
        this->PreparedMesh(), this->SeedIds, input, picked, given, error))
  {
    vtkErrorMacro("Seed " << error << ".");
    return 0;
  }
  std::unordered_set<meshseg::Index> seen;
  for (meshseg::Index id : given)
  {
    if (seen.insert(id).second)
    {
      result.Seeds.push_back(id);
    }
  }
  result.Roles.assign(result.Seeds.size(), meshseg::SeedRole::User);

  if (result.Seeds.empty())
  {
    try
    {
      std::vector<double> agd;
      std::vector<unsigned char> feature;
      vtkDataArray* agdArray = input->GetPointData()->GetArray("AverageGeodesicDistance");
      vtkDataArray* featureArray = input->GetPointData()->GetArray("FeaturePoint");
      if (agdArray && featureArray && agdArray->GetNumberOfComponents() == 1 &&
        featureArray->GetNumberOfComponents() == 1)
      {
        agd.resize(static_cast<std::size_t>(n));
        feature.resize(static_cast<std::size_t>(n));
        for (vtkIdType i = 0; i < n; ++i)
        {
          agd[static_cast<std::size_t>(i)] = agdArray->GetTuple1(i);
          feature[static_cast<std::size_t>(i)] = featureArray->GetTuple1(i) != 0.0 ? 1 : 0;
        }
        this->UpdateProgress(0.5);
      }
      else
      {
        const meshseg::FeaturePointOptions fo = vtkMeshSegInternal::FeaturePointOptionsOf(
          this->FeaturePointMode, this->NumberOfSamples, this->GeodesicMethod,
          meshseg::FeaturePointOptions().NumberOfThreads, this->ProxyFaces);
        meshseg::FeaturePointResult fp =
          meshseg::ComputeFeaturePoints(V, F, fo, vtkMeshSegInternal::MakeProgress(this, 0.0, 0.8));
        agd = std::move(fp.AverageGeodesicDistance);
        feature = std::move(fp.FeaturePoint);
      }
      const meshseg::TriMeshTopology topology(V, F);
      const meshseg::SeedOptions so = vtkMeshSegInternal::SeedOptionsOf(this);
      // The curvatures of the pipeline (vtkMeshSegCurvatures) when present:
      // the centre rule then uses the same fit as the segmentation.
      std::vector<double> kmin;
      vtkDataArray* kminArray = input->GetPointData()->GetArray("MinimumCurvature");
      if (kminArray && kminArray->GetNumberOfComponents() == 1)
      {
        kmin.resize(static_cast<std::size_t>(n));
        for (vtkIdType i = 0; i < n; ++i)
        {
          kmin[static_cast<std::size_t>(i)] = kminArray->GetTuple1(i);
        }
      }
      result = meshseg::SelectSeeds(topology, V, agd, feature, so,
        vtkMeshSegInternal::MakeProgress(this, 0.8, 1.0), kmin.empty() ? nullptr : &kmin);
    }
    catch (const meshseg::Aborted&)
    {
      output->Initialize();
      return 1;
    }
    catch (const std::exception& e)
    {
      output->Initialize();
      vtkErrorMacro("Cannot select seeds: " << e.what());
      return 0;
    }
  }

  output->ShallowCopy(input);
  vtkMeshSegInternal::AddSeedArrays(output, seedsOutput, result);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegSeedSelection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  vtkMeshSegInternal::PrintSeedOptions(this, os, indent);
  vtkMeshSegInternal::PrintFeaturePointOptions(this, "FeaturePointMode", this->FeaturePointMode, os, indent);
  os << indent << "SeedIds:";
  for (vtkIdType id : this->SeedIds)
  {
    os << " " << id;
  }
  os << "\n";
}

//------------------------------------------------------------------------------
const char* vtkMeshSegSeedSelection::GetActionDescription() const
{
  return "select seeds";
}
