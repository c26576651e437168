// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegSegmentColors.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkLookupTable.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkVariant.h"

#include <cmath>
#include <algorithm>
#include <map>
#include <set>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkMeshSegSegmentColors);

namespace
{
// Kelly's colours of maximum contrast without white, black and grey (sRGB
// values as usually quoted), with a sky blue, a lime and a bright green for
// the orange yellow, the greenish yellow (too close to the yellow and the
// orange once shaded) and the olive (nearly black); then teal, magenta and
// dark blue.
const unsigned char Palette[][3] = { { 0xF3, 0xC3, 0x00 }, { 0x87, 0x56, 0x92 },
  { 0xF3, 0x84, 0x00 }, { 0xA1, 0xCA, 0xF1 }, { 0xBE, 0x00, 0x32 }, { 0xC2, 0xB2, 0x80 },
  { 0x00, 0x88, 0x56 }, { 0xE6, 0x8F, 0xAC }, { 0x00, 0x67, 0xA5 }, { 0xF9, 0x93, 0x79 },
  { 0x60, 0x4E, 0x97 }, { 0x00, 0xB2, 0xFF }, { 0xB3, 0x44, 0x6C }, { 0xC0, 0xFF, 0x3E },
  { 0x88, 0x2D, 0x17 }, { 0x8D, 0xB6, 0x00 }, { 0x65, 0x45, 0x22 }, { 0xE2, 0x58, 0x22 },
  { 0x2E, 0xCC, 0x40 }, { 0x1B, 0x9E, 0x9E }, { 0xD0, 0x1C, 0xD0 }, { 0x1A, 0x23, 0x7E } };
constexpr int PaletteSize = static_cast<int>(sizeof(Palette) / sizeof(Palette[0]));

long long LabelOf(vtkDataArray* labels, vtkIdType i)
{
  return std::llround(labels->GetComponent(i, 0));
}

/// Pairs of distinct labels that meet across an edge of a polygon or strip
/// (cell labels) or along an edge (point labels).
std::set<std::pair<long long, long long>> Neighbours(vtkPolyData* mesh, vtkDataArray* labels, bool cells)
{
  std::set<std::pair<long long, long long>> pairs;
  // Cell labels: (edge, label of a cell on it), sorted by edge below (a
  // sort, not a map: millions of edges on the meshes users bring).
  struct EdgeLabel
  {
    vtkIdType A, B;
    long long Label;
  };
  std::vector<EdgeLabel> edges;
  const auto meet = [&pairs](long long a, long long b) {
    if (a != b && a >= 0 && b >= 0)
    {
      pairs.insert({ std::min(a, b), std::max(a, b) });
    }
  };
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    const int type = mesh->GetCellType(c);
    if (type != VTK_TRIANGLE && type != VTK_QUAD && type != VTK_POLYGON && type != VTK_TRIANGLE_STRIP)
    {
      continue;
    }
    mesh->GetCellPoints(c, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    for (vtkIdType k = 0; k < n; ++k)
    {
      // A strip's triangles have the edges (k, k+1) and (k, k+2).
      const vtkIdType steps = type == VTK_TRIANGLE_STRIP ? 2 : 1;
      for (vtkIdType s = 1; s <= steps; ++s)
      {
        if (type == VTK_TRIANGLE_STRIP && k + s >= n)
        {
          continue;
        }
        vtkIdType a = ids->GetId(k), b = ids->GetId((k + s) % n);
        if (!cells)
        {
          meet(LabelOf(labels, a), LabelOf(labels, b));
          continue;
        }
        edges.push_back({ std::min(a, b), std::max(a, b), LabelOf(labels, c) });
      }
    }
  }
  std::sort(edges.begin(), edges.end(),
    [](const EdgeLabel& x, const EdgeLabel& y) { return x.A != y.A ? x.A < y.A : x.B < y.B; });
  for (std::size_t i = 0, first = 0; i < edges.size(); ++i)
  {
    if (i > first && edges[i].A == edges[first].A && edges[i].B == edges[first].B)
    {
      meet(edges[first].Label, edges[i].Label); // cells across one edge
    }
    else
    {
      first = i;
    }
  }
  return pairs;
}
}

int vtkMeshSegSegmentColors::GetNumberOfColors()
{
  return PaletteSize;
}

void vtkMeshSegSegmentColors::GetColor(int index, double rgb[3])
{
  const int i = ((index % PaletteSize) + PaletteSize) % PaletteSize;
  for (int k = 0; k < 3; ++k)
  {
    rgb[k] = Palette[i][k] / 255.0;
  }
}

void vtkMeshSegSegmentColors::GetNoSegmentColor(double rgb[3])
{
  rgb[0] = rgb[1] = rgb[2] = 0.8;
}

bool vtkMeshSegSegmentColors::BuildLookupTable(vtkPolyData* mesh, vtkDataArray* labels, vtkLookupTable* lut)
{
  if (!mesh || !labels || !lut)
  {
    return false;
  }
  const bool cells = mesh->GetCellData()->HasArray(labels->GetName()) &&
    mesh->GetCellData()->GetArray(labels->GetName()) == labels;
  const bool points = mesh->GetPointData()->HasArray(labels->GetName()) &&
    mesh->GetPointData()->GetArray(labels->GetName()) == labels;
  if (!cells && !points)
  {
    return false;
  }
  std::set<long long> values;
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
  {
    values.insert(LabelOf(labels, i));
  }
  std::map<long long, std::vector<long long>> adjacent;
  for (const auto& p : Neighbours(mesh, labels, cells))
  {
    adjacent[p.first].push_back(p.second);
    adjacent[p.second].push_back(p.first);
  }
  // Greedy over the labels in increasing order, preferring l mod P.
  std::map<long long, int> colour;
  for (long long l : values)
  {
    if (l < 0)
    {
      continue;
    }
    std::vector<int> used(PaletteSize, 0);
    for (long long n : adjacent[l])
    {
      const auto c = colour.find(n);
      if (c != colour.end())
      {
        ++used[c->second];
      }
    }
    int pick = static_cast<int>(l % PaletteSize);
    if (used[pick] > 0)
    {
      for (int c = 0; c < PaletteSize; ++c)
      {
        if (used[c] < used[pick])
        {
          pick = c; // the first free colour, else the least used
        }
      }
    }
    colour[l] = pick;
  }
  lut->IndexedLookupOn();
  lut->ResetAnnotations();
  lut->SetNumberOfTableValues(static_cast<vtkIdType>(values.size()));
  vtkIdType k = 0;
  for (long long l : values)
  {
    double rgb[3];
    if (l < 0)
    {
      GetNoSegmentColor(rgb);
    }
    else
    {
      GetColor(colour[l], rgb);
    }
    lut->SetTableValue(k++, rgb[0], rgb[1], rgb[2], 1.0);
    lut->SetAnnotation(vtkVariant(l), std::to_string(l));
  }
  return true;
}

void vtkMeshSegSegmentColors::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfColors: " << PaletteSize << "\n";
}
