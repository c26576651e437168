// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegPluginBehavior.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkLookupTable.h"
#include "vtkMeshSegSegmentColors.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkVariant.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkProcessModule.h"
#include "vtkPVArrayInformation.h"
#include "vtkPVDataInformation.h"
#include "vtkSMInputProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSettings.h"
#include "vtkSMSourceProxy.h"
#include "vtkWeakPointer.h"

#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace
{
// Site settings have priority 1 and user settings the highest: both override
// these defaults.
constexpr double SettingsPriority = 0.5;

// ".standard_presets.<array>" names the preset applied to a new colour map of
// that array, ".array_lookup_tables.<array>.<property>" sets its properties
// (vtkSMTransferFunctionManager::GetColorTransferFunction; ParaView 5.11 does
// not take the Annotations property from there, see OnPropertyModified).
// SegmentId's preset makes its map categorical; AnnotateSegmentIds then
// replaces the preset's colours with those of vtkMeshSegSegmentColors (22,
// no grey, neighbours never alike), the same as `meshseg render`.
const char* const CategoricalSettings = R"json({
  "standard_presets": {
    "SegmentId": "Brewer Qualitative Paired",
    "SeedRole": "Brewer Qualitative Dark2"
  },
  "array_lookup_tables": {
    "SegmentId": { "IndexedLookup": 1 },
    "SeedRole": { "IndexedLookup": 1 }
  }
})json";

// Values of the SeedRole array (meshseg::SeedRole) and their names.
const char* const SeedRoleAnnotations[] = { "0", "centre", "1", "basic", "2", "lucky", "3",
  "user", "4", "sample" };

constexpr double SeedPointSize = 12.0;

std::vector<vtkWeakPointer<vtkSMSessionProxyManager>> ObservedProxyManagers;
vtkNew<vtkCallbackCommand> RegistrationObserver;
vtkNew<vtkCallbackCommand> SessionObserver;
vtkNew<vtkCallbackCommand> PropertyObserver;

bool IsMeshSegFilter(vtkSMProxy* producer)
{
  const char* group = producer ? producer->GetXMLGroup() : nullptr;
  const char* name = producer ? producer->GetXMLName() : nullptr;
  return group && name && std::strcmp(group, "filters") == 0 &&
    std::strncmp(name, "MeshSeg", 7) == 0;
}

bool IsSeedsPort(vtkSMProxy* producer, unsigned int port)
{
  const char* group = producer ? producer->GetXMLGroup() : nullptr;
  const char* name = producer ? producer->GetXMLName() : nullptr;
  return port == 1 && group && name && std::strcmp(group, "filters") == 0 &&
    (std::strcmp(name, "MeshSegPointGuidedSegmentation") == 0 ||
      std::strcmp(name, "MeshSegSeedSelection") == 0);
}

// The colour of each label lo..hi: vtkMeshSegSegmentColors' colouring of
// the data when it is in this process (the built-in session: neighbouring
// segments differ), else its palette in label order (a remote server: the
// first 22 segments differ).
std::vector<double> SegmentColors(vtkSMSourceProxy* producer, unsigned int port, int association,
  long long lo, long long hi)
{
  std::vector<double> rgb;
  auto* algorithm = vtkAlgorithm::SafeDownCast(producer->GetClientSideObject());
  auto* data = algorithm && static_cast<int>(port) < algorithm->GetNumberOfOutputPorts()
    ? vtkPolyData::SafeDownCast(algorithm->GetOutputDataObject(static_cast<int>(port)))
    : nullptr;
  vtkDataArray* labels = nullptr;
  if (data && association == vtkDataObject::FIELD_ASSOCIATION_CELLS)
  {
    labels = data->GetCellData()->GetArray("SegmentId");
  }
  else if (data && association == vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    labels = data->GetPointData()->GetArray("SegmentId");
  }
  vtkNew<vtkLookupTable> colouring;
  const bool local = labels && vtkMeshSegSegmentColors::BuildLookupTable(data, labels, colouring);
  for (long long v = lo; v <= hi; ++v)
  {
    double c[4] = { 0.0, 0.0, 0.0, 1.0 };
    const vtkIdType index = local ? colouring->GetAnnotatedValueIndex(vtkVariant(v)) : -1;
    if (index >= 0)
    {
      colouring->GetTableValue(index, c);
    }
    else if (v < 0)
    {
      vtkMeshSegSegmentColors::GetNoSegmentColor(c);
    }
    else
    {
      vtkMeshSegSegmentColors::GetColor(static_cast<int>(v), c);
    }
    rgb.insert(rgb.end(), c, c + 3);
  }
  return rgb;
}

// Makes the annotations of the colour map exactly the labels in the range of
// the representation's SegmentId array (labels are 0..k-1, -1 for cells off
// the surface), so that the legend lists the segments (a preset may bring
// annotations of its own), in the colours of SegmentColors. Texts already
// given to these labels are kept.
void AnnotateSegmentIds(vtkSMProxy* repr, vtkSMProxy* lut)
{
  vtkSMPropertyHelper input(repr, "Input");
  vtkSMPropertyHelper colorArray(repr, "ColorArrayName");
  auto* producer = vtkSMSourceProxy::SafeDownCast(input.GetAsProxy());
  vtkPVDataInformation* dataInfo =
    producer ? producer->GetDataInformation(input.GetOutputPort()) : nullptr;
  vtkPVArrayInformation* arrayInfo = dataInfo
    ? dataInfo->GetArrayInformation("SegmentId", colorArray.GetInputArrayAssociation())
    : nullptr;
  if (!arrayInfo || arrayInfo->GetNumberOfComponents() != 1)
  {
    return;
  }
  const double* range = arrayInfo->GetComponentRange(0);
  if (!(range[0] <= range[1]) || range[1] - range[0] > 1024.0)
  {
    return; // empty, or not labels
  }
  const auto lo = static_cast<long long>(range[0]);
  const auto hi = static_cast<long long>(range[1]);
  vtkSMPropertyHelper annotations(lut, "Annotations");
  std::map<long long, std::string> labels;
  for (long long v = lo; v <= hi; ++v)
  {
    labels[v] = std::to_string(v);
  }
  for (unsigned int i = 0; i + 1 < annotations.GetNumberOfElements(); i += 2)
  {
    const char* value = annotations.GetAsString(i);
    const long long v = std::atoll(value);
    if (v >= lo && v <= hi && std::to_string(v) == value)
    {
      labels[v] = annotations.GetAsString(i + 1);
    }
  }
  annotations.SetNumberOfElements(static_cast<unsigned int>(2 * labels.size()));
  unsigned int i = 0;
  for (const auto& label : labels)
  {
    annotations.Set(i++, std::to_string(label.first).c_str());
    annotations.Set(i++, label.second.c_str());
  }
  const std::vector<double> rgb =
    SegmentColors(producer, input.GetOutputPort(), colorArray.GetInputArrayAssociation(), lo, hi);
  vtkSMPropertyHelper(lut, "IndexedColors").Set(rgb.data(), static_cast<unsigned int>(rgb.size()));
  lut->UpdateVTKObjects();
}

// A MeshSeg representation got its colour map (Show, or a pick in the colour
// combo box). The GUI's Apply computes the annotations of categorical maps
// afterwards, paraview.simple's Show does not: label the categories here, so
// that every segment appears in the legend in both.
void OnPropertyModified(vtkObject* caller, unsigned long, void*, void* callData)
{
  const char* property = static_cast<const char*>(callData);
  auto* repr = vtkSMProxy::SafeDownCast(caller);
  if (!repr || !property || std::strcmp(property, "LookupTable") != 0 ||
    !repr->GetProperty("ColorArrayName"))
  {
    return;
  }
  vtkSMProxy* lut = vtkSMPropertyHelper(repr, "LookupTable", true).GetAsProxy();
  if (!lut || vtkSMPropertyHelper(lut, "IndexedLookup", true).GetAsInt() != 1)
  {
    return;
  }
  const char* array = vtkSMPropertyHelper(repr, "ColorArrayName").GetInputArrayNameToProcess();
  if (array && std::strcmp(array, "SeedRole") == 0)
  {
    vtkSMPropertyHelper annotations(lut, "Annotations");
    if (annotations.GetNumberOfElements() == 0)
    {
      for (unsigned int i = 0; i < sizeof(SeedRoleAnnotations) / sizeof(SeedRoleAnnotations[0]); ++i)
      {
        annotations.Set(i, SeedRoleAnnotations[i]);
      }
      // The paper's seeds in the qualitative preset's first colours, the
      // many sample seeds in a light grey that does not hide them.
      vtkSMPropertyHelper colors(lut, "IndexedColors");
      if (colors.GetNumberOfElements() >= 12)
      {
        std::vector<double> rgb(colors.GetNumberOfElements());
        for (unsigned int i = 0; i < rgb.size(); ++i)
        {
          rgb[i] = colors.GetAsDouble(i);
        }
        rgb.resize(15);
        rgb[12] = rgb[13] = rgb[14] = 0.78;
        colors.Set(rgb.data(), static_cast<unsigned int>(rgb.size()));
      }
      lut->UpdateVTKObjects();
    }
  }
  else if (array && std::strcmp(array, "SegmentId") == 0)
  {
    AnnotateSegmentIds(repr, lut);
  }
}

void OnProxyRegistered(vtkObject*, unsigned long, void*, void* callData)
{
  auto* info = static_cast<vtkSMProxyManager::RegisteredProxyInformation*>(callData);
  if (!info || info->Type != vtkSMProxyManager::RegisteredProxyInformation::PROXY ||
    !info->Proxy || !info->GroupName || std::strcmp(info->GroupName, "representations") != 0)
  {
    return;
  }
  vtkSMProxy* repr = info->Proxy;
  auto* input = vtkSMInputProperty::SafeDownCast(repr->GetProperty("Input"));
  if (!input || input->GetNumberOfProxies() != 1 || !IsMeshSegFilter(input->GetProxy(0)))
  {
    return;
  }
  if (repr->GetProperty("LookupTable"))
  {
    repr->AddObserver(vtkCommand::PropertyModifiedEvent, PropertyObserver);
  }
  if (!IsSeedsPort(input->GetProxy(0), input->GetOutputPortForConnection(0)) ||
    !repr->GetProperty("PointSize"))
  {
    return;
  }
  // Points as spheres would hide the seeds that face the camera: VTK 9.2
  // draws the sphere impostors behind a surface through the same vertex.
  vtkSMPropertyHelper size(repr, "PointSize");
  if (size.GetAsDouble() != 2.0) // not the default
  {
    return;
  }
  size.Set(SeedPointSize);
  repr->UpdateVTKObjects();
}

void ObserveActiveSession()
{
  vtkSMProxyManager* pm = vtkSMProxyManager::GetProxyManager();
  vtkSMSessionProxyManager* pxm = pm ? pm->GetActiveSessionProxyManager() : nullptr;
  if (!pxm)
  {
    return;
  }
  for (const auto& observed : ObservedProxyManagers)
  {
    if (observed == pxm)
    {
      return;
    }
  }
  ObservedProxyManagers.emplace_back(pxm);
  pxm->AddObserver(vtkCommand::RegisterEvent, RegistrationObserver);
}

void OnActiveSessionChanged(vtkObject*, unsigned long, void*, void*)
{
  ObserveActiveSession();
}
}

//------------------------------------------------------------------------------
void vtkMeshSegPluginInitialize()
{
  static bool initialized = false;
  const auto type = vtkProcessModule::GetProcessType();
  if (initialized ||
    (type != vtkProcessModule::PROCESS_CLIENT && type != vtkProcessModule::PROCESS_BATCH))
  {
    return; // servers make no colour maps or representations of their own
  }
  initialized = true;

  vtkSMSettings::GetInstance()->AddCollectionFromString(CategoricalSettings, SettingsPriority);

  RegistrationObserver->SetCallback(OnProxyRegistered);
  PropertyObserver->SetCallback(OnPropertyModified);
  SessionObserver->SetCallback(OnActiveSessionChanged);
  vtkSMProxyManager::GetProxyManager()->AddObserver(
    vtkSMProxyManager::ActiveSessionChanged, SessionObserver);
  ObserveActiveSession();
}
