// SPDX-License-Identifier: BSD-3-Clause
// Tests vtkMeshSegSegmentColors: a palette of at least 20 distinct colours
// none of which is grey, all segments distinct while they fit in it, and
// neighbouring segments never alike beyond, for cell and point labels.
#include "MeshSegTestCheck.h"

#include "vtkMeshSegSegmentColors.h"

#include "vtkCellData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkVariant.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <vector>

namespace
{
using Colour = std::array<double, 3>;

Colour ColourOf(vtkLookupTable* lut, long long label)
{
  double c[4] = { -1, -1, -1, -1 };
  const vtkIdType index = lut->GetAnnotatedValueIndex(vtkVariant(label));
  if (index >= 0)
  {
    lut->GetTableValue(index, c);
  }
  return { c[0], c[1], c[2] };
}

double Distance(const Colour& a, const Colour& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// A grid of 44 x 32 quads in blocks 22 wide, cells and points: a colour
/// per label modulo 22 would give vertical neighbours the same colour.
vtkSmartPointer<vtkPolyData> BlockGrid()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(44, 32);
  plane->Update();
  vtkSmartPointer<vtkPolyData> grid = plane->GetOutput();
  vtkNew<vtkIntArray> cells;
  cells->SetName("SegmentId");
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    const int i = static_cast<int>(c % 44), j = static_cast<int>(c / 44);
    cells->InsertNextValue((j / 4) * 22 + i / 2); // blocks of 2 x 4 quads
  }
  grid->GetCellData()->AddArray(cells);
  vtkNew<vtkIntArray> points;
  points->SetName("SegmentId");
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    const int i = static_cast<int>(p % 45), j = static_cast<int>(p / 45);
    points->InsertNextValue((j / 3) * 22 + std::min(i / 2, 21));
  }
  grid->GetPointData()->AddArray(points);
  grid->BuildLinks(); // for GetCellEdgeNeighbors
  return grid;
}
}

int TestSegmentColors(int, char*[])
{
  // The palette.
  const int n = vtkMeshSegSegmentColors::GetNumberOfColors();
  CHECK(n >= 20, "at least 20 colours (" << n << ")");
  std::vector<Colour> palette;
  for (int i = 0; i < n; ++i)
  {
    Colour c;
    vtkMeshSegSegmentColors::GetColor(i, c.data());
    const double chroma = *std::max_element(c.begin(), c.end()) - *std::min_element(c.begin(), c.end());
    CHECK(chroma >= 0.15, "colour " << i << " is not grey (chroma " << chroma << ")");
    for (const Colour& other : palette)
    {
      CHECK(Distance(c, other) >= 0.12, "colour " << i << " differs from the earlier ones");
    }
    palette.push_back(c);
  }
  Colour none;
  vtkMeshSegSegmentColors::GetNoSegmentColor(none.data());
  CHECK(none[0] == none[1] && none[1] == none[2], "no segment is grey");

  // Up to n segments all differ; -1 is grey and not a segment.
  {
    vtkSmartPointer<vtkPolyData> grid = BlockGrid();
    vtkIntArray* labels = vtkIntArray::SafeDownCast(grid->GetCellData()->GetArray("SegmentId"));
    for (vtkIdType c = 0; c < labels->GetNumberOfTuples(); ++c)
    {
      const int l = labels->GetValue(c);
      labels->SetValue(c, l >= n - 1 ? -1 : l); // labels -1, 0 .. n-2
    }
    vtkNew<vtkLookupTable> lut;
    CHECK(vtkMeshSegSegmentColors::BuildLookupTable(grid, labels, lut), "cell labels coloured");
    CHECK(lut->GetIndexedLookup(), "an indexed lookup table");
    CHECK(lut->GetNumberOfAnnotatedValues() == n, "one annotation per label (" << lut->GetNumberOfAnnotatedValues() << ")");
    std::set<Colour> seen;
    for (int l = 0; l < n - 1; ++l)
    {
      seen.insert(ColourOf(lut, l));
    }
    CHECK(static_cast<int>(seen.size()) == n - 1, "the first " << n - 1 << " segments all differ");
    CHECK(ColourOf(lut, -1) == none, "label -1 is grey");
  }

  // Beyond n, neighbours (sharing an edge) never alike, cells and points.
  for (const bool cells : { true, false })
  {
    vtkSmartPointer<vtkPolyData> grid = BlockGrid();
    vtkDataArray* labels =
      cells ? grid->GetCellData()->GetArray("SegmentId") : grid->GetPointData()->GetArray("SegmentId");
    vtkNew<vtkLookupTable> lut;
    CHECK(vtkMeshSegSegmentColors::BuildLookupTable(grid, labels, lut), "labels coloured");
    int pairs = 0;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
    {
      grid->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % ids->GetNumberOfIds());
        long long la, lb;
        if (cells)
        {
          // The cell across edge (a, b), if any.
          vtkNew<vtkIdList> across;
          grid->GetCellEdgeNeighbors(c, a, b, across);
          if (across->GetNumberOfIds() == 0)
          {
            continue;
          }
          la = static_cast<long long>(labels->GetTuple1(c));
          lb = static_cast<long long>(labels->GetTuple1(across->GetId(0)));
        }
        else
        {
          la = static_cast<long long>(labels->GetTuple1(a));
          lb = static_cast<long long>(labels->GetTuple1(b));
        }
        if (la != lb)
        {
          ++pairs;
          CHECK(ColourOf(lut, la) != ColourOf(lut, lb),
            (cells ? "cell" : "point") << " segments " << la << " and " << lb << " are neighbours of one colour");
        }
      }
    }
    CHECK(pairs > 0, "the grid has neighbouring segments");
    std::set<Colour> used;
    for (vtkIdType i = 0; i < lut->GetNumberOfAnnotatedValues(); ++i)
    {
      double c[4];
      lut->GetTableValue(i, c);
      used.insert({ c[0], c[1], c[2] });
    }
    CHECK(static_cast<int>(used.size()) <= n, "palette colours only");
  }

  // An array that is not the mesh's.
  {
    vtkSmartPointer<vtkPolyData> grid = BlockGrid();
    vtkNew<vtkIntArray> stray;
    stray->SetName("SegmentId");
    stray->SetNumberOfTuples(grid->GetNumberOfCells());
    vtkNew<vtkLookupTable> lut;
    CHECK(!vtkMeshSegSegmentColors::BuildLookupTable(grid, stray, lut), "an array not in the mesh is refused");
    CHECK(lut->GetNumberOfAnnotatedValues() == 0, "and the table is untouched");
  }

  if (MeshSegTestCheck::Failures())
  {
    std::cerr << MeshSegTestCheck::Failures() << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
