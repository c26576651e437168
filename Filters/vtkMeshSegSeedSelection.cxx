// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegSeedSelection.h"

#include "vtkMeshSegInternal.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include "meshseg/FeaturePoints.h"
#include "meshseg/Seeds.h"
#include "meshseg/Topology.h"

#include <algorithm>
#include <unordered_set>

vtkStandardNewMacro(vtkMeshSegSeedSelection);

namespace
{
const char* RoleName(meshseg::SeedRole role)
{
  switch (role)
  {
    case meshseg::SeedRole::Centre:
      return "centre";
    case meshseg::SeedRole::Basic:
      return "basic";
    case meshseg::SeedRole::Lucky:
      return "lucky";
    case meshseg::SeedRole::User:
      break;
  }
  return "user";
}
}

//------------------------------------------------------------------------------
vtkMeshSegSeedSelection::vtkMeshSegSeedSelection()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  // The defaults live in the core, in one place.
  const meshseg::SeedOptions seeds;
  this->MaximumNumberOfSeeds = seeds.MaximumNumberOfSeeds;
  this->Radius = seeds.Radius;
  this->RadiusFactor = seeds.RadiusFactor;
  this->CentreRule = seeds.CentreRule;
  const meshseg::FeaturePointOptions features;
  this->FeaturePointMode = features.Mode == meshseg::AverageGeodesicMode::All ? 0 : 1;
  this->NumberOfSamples = features.NumberOfSamples;
  this->GeodesicMethod = vtkMeshSegInternal::ToVTKMethod(features.Method);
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
  std::unordered_set<meshseg::Index> seen;
  for (vtkIdType id : this->SeedIds)
  {
    const vtkIdType meshId = this->PreparedMesh().ToMeshPoint(id);
    if (meshId < 0)
    {
      vtkErrorMacro("Seed point id " << id << " is out of range [0, "
                                     << this->PreparedMesh().NumberOfInputPoints << ").");
      return 0;
    }
    if (seen.insert(static_cast<meshseg::Index>(meshId)).second)
    {
      result.Seeds.push_back(static_cast<meshseg::Index>(meshId));
    }
  }
  std::vector<meshseg::Index> pickedIds;
  vtkMeshSegInternal::NearestVertices(input, picked, pickedIds);
  for (meshseg::Index id : pickedIds)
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
        meshseg::FeaturePointOptions fo;
        fo.Mode = this->FeaturePointMode == 0 ? meshseg::AverageGeodesicMode::All
                                              : meshseg::AverageGeodesicMode::Sampled;
        fo.NumberOfSamples = this->NumberOfSamples;
        fo.Method = vtkMeshSegInternal::ToCoreMethod(this->GeodesicMethod);
        meshseg::FeaturePointResult fp =
          meshseg::ComputeFeaturePoints(V, F, fo, vtkMeshSegInternal::MakeProgress(this, 0.0, 0.8));
        agd = std::move(fp.AverageGeodesicDistance);
        feature = std::move(fp.FeaturePoint);
      }
      const meshseg::TriMeshTopology topology(V, F);
      meshseg::SeedOptions so;
      so.MaximumNumberOfSeeds = this->MaximumNumberOfSeeds;
      so.Radius = this->Radius;
      so.RadiusFactor = this->RadiusFactor;
      so.CentreRule = this->CentreRule;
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
  vtkNew<vtkIntArray> seedId;
  seedId->SetName("SeedId");
  seedId->SetNumberOfTuples(n);
  seedId->FillValue(-1);
  vtkNew<vtkIdTypeArray> seedPointIds;
  seedPointIds->SetName("SeedPointIds");
  vtkNew<vtkStringArray> seedRoles;
  seedRoles->SetName("SeedRoles");

  vtkNew<vtkPoints> seedPoints;
  seedPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> seedIdOut;
  seedIdOut->SetName("SeedId");
  vtkNew<vtkIntArray> roleOut;
  roleOut->SetName("SeedRole");
  vtkNew<vtkIdTypeArray> original;
  original->SetName("vtkOriginalPointIds");
  for (std::size_t k = 0; k < result.Seeds.size(); ++k)
  {
    const vtkIdType id = result.Seeds[k];
    seedId->SetValue(id, static_cast<int>(k));
    seedPointIds->InsertNextValue(id);
    seedRoles->InsertNextValue(RoleName(result.Roles[k]));
    double p[3];
    input->GetPoint(id, p);
    verts->InsertNextCell(1);
    verts->InsertCellPoint(seedPoints->InsertNextPoint(p));
    seedIdOut->InsertNextValue(static_cast<int>(k));
    roleOut->InsertNextValue(static_cast<int>(result.Roles[k]));
    original->InsertNextValue(id);
  }
  output->GetPointData()->AddArray(seedId);
  output->GetFieldData()->AddArray(seedPointIds);
  output->GetFieldData()->AddArray(seedRoles);

  seedsOutput->SetPoints(seedPoints);
  seedsOutput->SetVerts(verts);
  seedsOutput->GetPointData()->AddArray(seedIdOut);
  seedsOutput->GetPointData()->AddArray(roleOut);
  seedsOutput->GetPointData()->AddArray(original);
  seedsOutput->GetPointData()->SetActiveScalars("SeedRole");
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMeshSegSeedSelection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumNumberOfSeeds: " << this->MaximumNumberOfSeeds << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent << "CentreRule: " << (this->CentreRule ? "On" : "Off") << "\n";
  os << indent << "FeaturePointMode: " << (this->FeaturePointMode == 0 ? "All" : "Sampled") << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  os << indent << "GeodesicMethod: " << this->GeodesicMethod << "\n";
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
