// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegPLYMesh.h"

#include "vtkMeshSegPLYValues.h"
#include "vtkMeshSegPolygonCells.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace vtkMeshSegPLY
{
namespace
{
int ToVTKType(ValueType type)
{
  switch (type)
  {
    case ValueType::Int8:
      return VTK_SIGNED_CHAR;
    case ValueType::UInt8:
      return VTK_UNSIGNED_CHAR;
    case ValueType::Int16:
      return VTK_SHORT;
    case ValueType::UInt16:
      return VTK_UNSIGNED_SHORT;
    case ValueType::Int32:
      return VTK_INT;
    case ValueType::UInt32:
      return VTK_UNSIGNED_INT;
    case ValueType::Float32:
      return VTK_FLOAT;
    case ValueType::Float64:
      return VTK_DOUBLE;
  }
  return VTK_DOUBLE;
}

/// Where the values of one property go.
struct Target
{
  vtkDataArray* Array = nullptr; ///< nullptr: read past
  int Component = 0;
  double Scale = 1.0;       ///< colours stored as 0..1 floats become 0..255
  bool Clamp = false;       ///< an integer array: keep values in its type's range
  double Min = 0.0, Max = 0.0;
  bool MustBeFinite = false; ///< a coordinate
  enum class List : unsigned char
  {
    None,
    FaceIndices,
    StripIndices
  } Indices = List::None;
};

/// The arrays made for an element's scalars and the target of each property.
struct ElementPlan
{
  std::vector<Target> Targets;
  std::vector<vtkSmartPointer<vtkDataArray>> Arrays; ///< one per array made
  vtkDataArray* Scalars = nullptr; ///< the colours
  vtkDataArray* Normals = nullptr;
  vtkDataArray* TCoords = nullptr;
};

vtkDataArray* MakeArray(ElementPlan& plan, int vtkType, const char* name, int components, vtkIdType tuples)
{
  auto array = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(vtkType));
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  array->Fill(0.0);
  plan.Arrays.push_back(array);
  return array;
}

void Aim(Target& target, vtkDataArray* array, int component)
{
  target.Array = array;
  target.Component = component;
  if (array->GetDataType() != VTK_FLOAT && array->GetDataType() != VTK_DOUBLE)
  {
    target.Clamp = true;
    target.Min = array->GetDataTypeMin();
    target.Max = array->GetDataTypeMax();
  }
}

/// Aims the properties `names` of `element`, when all are there, at the
/// components of one new array; true when it was made.
bool AimGroup(const Element& element, ElementPlan& plan, std::vector<const char*> names, int vtkType,
  const char* arrayName, vtkDataArray*& made)
{
  std::vector<int> at;
  for (const char* name : names)
  {
    const int p = element.Find(name);
    if (p < 0 || element.Properties[p].IsList || plan.Targets[p].Array)
    {
      return false;
    }
    at.push_back(p);
  }
  made = MakeArray(plan, vtkType, arrayName, static_cast<int>(names.size()), element.Count);
  for (std::size_t c = 0; c < at.size(); ++c)
  {
    Target& target = plan.Targets[at[c]];
    Aim(target, made, static_cast<int>(c));
    if (vtkType == VTK_UNSIGNED_CHAR && !IsInteger(element.Properties[at[c]].Type))
    {
      target.Scale = 255.0;
    }
  }
  return true;
}

/// Plans the arrays of the vertex or face element: colours, normals,
/// texture coordinates, then every other scalar under its own name.
void PlanAttributes(const Element& element, ElementPlan& plan)
{
  for (const auto& colour : { std::vector<const char*>{ "red", "green", "blue", "alpha" },
         std::vector<const char*>{ "red", "green", "blue" },
         std::vector<const char*>{ "diffuse_red", "diffuse_green", "diffuse_blue" } })
  {
    if (!plan.Scalars &&
      AimGroup(element, plan, colour, VTK_UNSIGNED_CHAR, colour.size() == 4 ? "RGBA" : "RGB", plan.Scalars))
    {
      break;
    }
  }
  AimGroup(element, plan, { "nx", "ny", "nz" }, VTK_FLOAT, "Normals", plan.Normals);
  for (const auto& uv : { std::vector<const char*>{ "u", "v" }, std::vector<const char*>{ "s", "t" },
         std::vector<const char*>{ "texture_u", "texture_v" } })
  {
    if (!plan.TCoords && AimGroup(element, plan, uv, VTK_FLOAT, "TCoords", plan.TCoords))
    {
      break;
    }
  }
  for (std::size_t p = 0; p < element.Properties.size(); ++p)
  {
    const Property& property = element.Properties[p];
    if (!property.IsList && !plan.Targets[p].Array)
    {
      vtkDataArray* array =
        MakeArray(plan, ToVTKType(property.Type), property.Name.c_str(), 1, element.Count);
      Aim(plan.Targets[p], array, 0);
    }
  }
}

bool IsIndexList(const Property& property)
{
  return property.IsList && (property.Name == "vertex_indices" || property.Name == "vertex_index");
}

/// The faces and strip triangles as they are decoded.
struct Cells
{
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;
  std::vector<vtkIdType> Strip; ///< the strip being read
  std::vector<vtkIdType> StripTriangles;

  void EndStrip()
  {
    for (std::size_t k = 0; k + 2 < this->Strip.size(); ++k)
    {
      vtkIdType t[3] = { this->Strip[k], this->Strip[k + 1], this->Strip[k + 2] };
      if (k % 2 == 1)
      {
        std::swap(t[0], t[1]);
      }
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      {
        continue; // a join between strips
      }
      this->StripTriangles.insert(this->StripTriangles.end(), t, t + 3);
    }
    this->Strip.clear();
  }
};

std::string Where(const Element& element, long long record)
{
  return element.Name + " " + std::to_string(record) + ": ";
}

std::string Number(double value)
{
  std::ostringstream os;
  os.precision(17);
  os << value;
  return os.str();
}
}

bool ReadData(const char* data, std::size_t size, const Header& header, vtkPolyData* mesh,
  const std::function<bool(double)>& progress, bool& aborted, std::string& error,
  std::string& warning)
{
  aborted = false;
  const Element* vertex = header.Find("vertex");
  if (!vertex)
  {
    error = "no vertex element (elements: " + header.Describe() + ")";
    return false;
  }
  const int axes[3] = { vertex->Find("x"), vertex->Find("y"), vertex->Find("z") };
  bool allFloat = true;
  for (int a = 0; a < 3; ++a)
  {
    if (axes[a] < 0 || vertex->Properties[axes[a]].IsList)
    {
      error = std::string("the vertex element has no scalar property ") + "xyz"[a];
      return false;
    }
    allFloat = allFloat && vertex->Properties[axes[a]].Type == ValueType::Float32;
  }
  for (const char* name : { "face", "tristrips" })
  {
    const Element* cells = header.Find(name);
    if (!cells)
    {
      continue;
    }
    const auto list = std::find_if(cells->Properties.begin(), cells->Properties.end(), IsIndexList);
    if (list == cells->Properties.end())
    {
      error = std::string("element ") + name + " has no list property vertex_indices";
      return false;
    }
    if (!IsInteger(list->Type))
    {
      error = std::string("the vertex indices of element ") + name + " are not of an integer type";
      return false;
    }
  }
  const vtkIdType vertexCount = static_cast<vtkIdType>(vertex->Count);
  const Element* faceElement = header.Find("face");
  const bool hasStrips = header.Find("tristrips") != nullptr;

  vtkNew<vtkPoints> points;
  points->SetDataType(allFloat ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(vertexCount);
  Cells cells;
  ElementPlan vertexPlan, facePlan;

  long long total = 0;
  for (const Element& element : header.Elements)
  {
    total += element.Properties.empty() ? 0 : element.Count;
  }
  const long long stride = std::max<long long>(1, total / 100);
  long long done = 0;

  ValueReader values(data, size, header.DataOffset, header.DataFormat);
  for (const Element& element : header.Elements)
  {
    if (element.Properties.empty())
    {
      continue; // nothing stored, whatever the count
    }
    ElementPlan skipPlan;
    ElementPlan* plan = &skipPlan;
    skipPlan.Targets.resize(element.Properties.size());
    if (&element == vertex || &element == faceElement)
    {
      plan = &element == vertex ? &vertexPlan : &facePlan;
      plan->Targets.resize(element.Properties.size());
      if (&element == vertex)
      {
        for (int a = 0; a < 3; ++a)
        {
          Aim(plan->Targets[axes[a]], points->GetData(), a);
          plan->Targets[axes[a]].MustBeFinite = true;
        }
      }
      PlanAttributes(element, *plan);
    }
    const bool isFace = &element == faceElement;
    const bool isStrip = element.Name == "tristrips";
    for (std::size_t p = 0; p < element.Properties.size(); ++p)
    {
      if ((isFace || isStrip) && IsIndexList(element.Properties[p]))
      {
        plan->Targets[p].Indices = isFace ? Target::List::FaceIndices : Target::List::StripIndices;
      }
    }
    if (isFace)
    {
      const auto reserve = static_cast<std::size_t>(std::min<long long>(element.Count, 1 << 22));
      cells.Offsets.reserve(reserve + 1);
      cells.Connectivity.reserve(3 * reserve);
    }

    for (long long record = 0; record < element.Count; ++record, ++done)
    {
      if (done % stride == 0 && !progress(static_cast<double>(done) / static_cast<double>(total)))
      {
        aborted = true;
        return false;
      }
      for (std::size_t p = 0; p < element.Properties.size(); ++p)
      {
        const Property& property = element.Properties[p];
        const Target& target = plan->Targets[p];
        auto next = [&](ValueType type, double& value) {
          const ValueReader::Status status = values.Next(type, value);
          if (status == ValueReader::Status::End)
          {
            error = Where(element, record) + "the data ends inside this record (property " + property.Name +
              "; the element has " + std::to_string(element.Count) + " records)";
            return false;
          }
          if (status == ValueReader::Status::NotNumber)
          {
            error = Where(element, record) + "'" + values.GetBadToken() + "' (property " + property.Name +
              ") is not a number";
            return false;
          }
          return true;
        };
        double value = 0.0;
        if (!property.IsList)
        {
          if (!next(property.Type, value))
          {
            return false;
          }
          if (target.MustBeFinite && !std::isfinite(value))
          {
            error = Where(element, record) + "coordinate " + property.Name + " is " + Number(value) +
              ", not a finite number";
            return false;
          }
          if (target.Array)
          {
            value *= target.Scale;
            if (target.Clamp)
            {
              value = std::isnan(value) ? 0.0 : std::round(std::min(target.Max, std::max(target.Min, value)));
            }
            target.Array->SetComponent(static_cast<vtkIdType>(record), target.Component, value);
          }
          continue;
        }
        if (!next(property.CountType, value))
        {
          return false;
        }
        if (!(value >= 0.0) || value != std::floor(value))
        {
          error = Where(element, record) + "the count " + Number(value) + " of list " + property.Name +
            " is not a count";
          return false;
        }
        // Each value takes at least one byte: a larger count (up to infinity
        // in ascii) cannot be read, nor converted to an integer.
        if (value > static_cast<double>(values.Remaining()))
        {
          error = Where(element, record) + "the data ends inside this record (list " + property.Name +
            " announces " + Number(value) + " values; the element has " + std::to_string(element.Count) +
            " records)";
          return false;
        }
        const auto count = static_cast<long long>(value);
        if (target.Indices == Target::List::FaceIndices && count < 3)
        {
          error = Where(element, record) + "the face has " + std::to_string(count) +
            " vertices; a face needs at least 3";
          return false;
        }
        for (long long k = 0; k < count; ++k)
        {
          if (!next(property.Type, value))
          {
            return false;
          }
          if (target.Indices == Target::List::None)
          {
            continue;
          }
          const bool separator = target.Indices == Target::List::StripIndices && value == -1.0;
          if (!separator && value != std::floor(value))
          {
            error = Where(element, record) + "vertex index " + Number(value) + " is not an integer";
            return false;
          }
          if (!separator && (value < 0.0 || value >= static_cast<double>(vertexCount)))
          {
            error = Where(element, record) + "vertex index " + Number(value) +
              (vertexCount > 0 ? " is outside 0.." + std::to_string(vertexCount - 1)
                               : std::string(" but the file has no vertices"));
            return false;
          }
          if (separator)
          {
            cells.EndStrip();
          }
          else if (target.Indices == Target::List::StripIndices)
          {
            cells.Strip.push_back(static_cast<vtkIdType>(value));
          }
          else
          {
            cells.Connectivity.push_back(static_cast<vtkIdType>(value));
          }
        }
        if (target.Indices == Target::List::FaceIndices)
        {
          cells.Offsets.push_back(static_cast<vtkIdType>(cells.Connectivity.size()));
        }
        else if (target.Indices == Target::List::StripIndices)
        {
          cells.EndStrip(); // a list ends its last strip
        }
      }
    }
  }

  // The strip triangles after the faces.
  for (std::size_t t = 0; t < cells.StripTriangles.size(); t += 3)
  {
    cells.Connectivity.insert(
      cells.Connectivity.end(), cells.StripTriangles.begin() + t, cells.StripTriangles.begin() + t + 3);
    cells.Offsets.push_back(static_cast<vtkIdType>(cells.Connectivity.size()));
  }
  mesh->SetPoints(points);
  mesh->SetPolys(vtkMeshSegInternal::PolygonCells(cells.Offsets, cells.Connectivity));
  for (const auto& array : vertexPlan.Arrays)
  {
    mesh->GetPointData()->AddArray(array);
  }
  mesh->GetPointData()->SetScalars(vertexPlan.Scalars);
  mesh->GetPointData()->SetNormals(vertexPlan.Normals);
  mesh->GetPointData()->SetTCoords(vertexPlan.TCoords);
  if (faceElement && hasStrips && !facePlan.Arrays.empty() && !cells.StripTriangles.empty())
  {
    // The strips' triangles have no values of the face element's properties.
    warning = "the properties of element face were left out: the file also has triangle strips";
  }
  else
  {
    for (const auto& array : facePlan.Arrays)
    {
      mesh->GetCellData()->AddArray(array);
    }
    mesh->GetCellData()->SetScalars(facePlan.Scalars);
    mesh->GetCellData()->SetNormals(facePlan.Normals);
  }
  return true;
}
}
