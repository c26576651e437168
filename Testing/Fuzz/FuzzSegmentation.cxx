// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the bytes decode into a tiny mesh and a few parameters, run
// through vtkMeshSegPointGuidedSegmentation. The filter either reports an
// error and gives an empty output, or labels every input cell: cell array
// SegmentId with one value per cell, every polygon's label in
// [0, NumberOfSegments). An input without points is passed through with a
// warning. The decoding (all reads past the end give 0):
//   byte 0   flags: bits 0-1 geodesic method (mod 3), bit 2 the paper's
//            literal setting, bit 3 raw coordinates, bit 4 quads allowed,
//            bit 5 a vertex and a line cell too, bit 6 seeds given by id,
//            bit 7 sampled feature points
//   byte 1   maximum number of seeds, 1 + b % 8
//   byte 2   radius factor, b / 255
//   byte 3   number of vertices, b % 41
//   byte 4   number of faces, b % 81
//   vertices 3 coordinates each. Grid mode: one byte, (b % 16) / 4 - 2.
//            Raw mode: a selector byte s; s % 8 == 7: a special value
//            (NaN, +-inf, +-1e300, 1e-300, -0, 0) chosen by the next byte;
//            s % 8 == 6: the next 8 bytes as a double; else the grid value
//            of s / 8.
//   faces    when quads are allowed a byte h first (4 vertices when h is
//            odd, else 3), then one byte per vertex id v: v < 240 gives
//            v % nv, 240.. give -1, nv, nv + 100, 2^31, -2^40, or the
//            previous id again
//   seeds    (bit 6) a count byte (1 + b % 3), then ids b % (nv + 3) - 1
#include "FuzzSupport.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMeshSegPointGuidedSegmentation.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cstring>
#include <limits>

namespace
{
class ByteReader
{
public:
  ByteReader(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::uint8_t Byte() { return this->At < this->Size ? this->Data[this->At++] : 0; }
  double Raw()
  {
    std::uint8_t bytes[8];
    for (auto& b : bytes)
    {
      b = this->Byte();
    }
    double x = 0.0;
    std::memcpy(&x, bytes, sizeof(x));
    return x;
  }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
};

double Grid(std::uint8_t b)
{
  return (b % 16) / 4.0 - 2.0;
}

double Coordinate(ByteReader& in, bool raw)
{
  if (!raw)
  {
    return Grid(in.Byte());
  }
  const std::uint8_t s = in.Byte();
  if (s % 8 == 7)
  {
    const double special[8] = { std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 1e300,
      -1e300, 1e-300, -0.0, 0.0 };
    return special[in.Byte() % 8];
  }
  if (s % 8 == 6)
  {
    return in.Raw();
  }
  return Grid(static_cast<std::uint8_t>(s / 8));
}

vtkIdType VertexId(std::uint8_t v, vtkIdType nv, vtkIdType previous)
{
  if (v < 240)
  {
    return nv > 0 ? v % nv : v;
  }
  switch (v)
  {
    case 240:
      return -1;
    case 241:
      return nv;
    case 242:
      return nv + 100;
    case 243:
      return vtkIdType(1) << 31;
    case 244:
      return -(vtkIdType(1) << 40);
    default:
      return previous;
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = MeshSegFuzz::SilenceVTK();
  (void)quiet;
  ByteReader in(data, size);
  const std::uint8_t flags = in.Byte();
  const int method = (flags & 3) % 3;
  const bool paper = flags & 4;
  const bool raw = flags & 8;
  const bool quads = flags & 16;
  const bool otherCells = flags & 32;
  const bool seedIds = flags & 64;
  const bool sampled = flags & 128;
  const int maxSeeds = 1 + in.Byte() % 8;
  const double radiusFactor = in.Byte() / 255.0;
  const vtkIdType nv = in.Byte() % 41;
  const int nf = in.Byte() % 81;

  vtkNew<vtkPolyData> mesh;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  for (vtkIdType i = 0; i < nv; ++i)
  {
    const double x = Coordinate(in, raw);
    const double y = Coordinate(in, raw);
    const double z = Coordinate(in, raw);
    points->SetPoint(i, x, y, z);
  }
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  vtkIdType previous = 0;
  for (int f = 0; f < nf; ++f)
  {
    const int n = quads && (in.Byte() & 1) ? 4 : 3;
    vtkIdType ids[4];
    for (int k = 0; k < n; ++k)
    {
      ids[k] = previous = VertexId(in.Byte(), nv, previous);
    }
    polys->InsertNextCell(n, ids);
  }
  mesh->SetPolys(polys);
  if (otherCells)
  {
    vtkNew<vtkCellArray> verts;
    const vtkIdType v0 = 0;
    verts->InsertNextCell(1, &v0);
    mesh->SetVerts(verts);
    vtkNew<vtkCellArray> lines;
    const vtkIdType l[2] = { 0, 1 };
    lines->InsertNextCell(2, l);
    mesh->SetLines(lines);
  }

  vtkNew<vtkMeshSegPointGuidedSegmentation> filter;
  filter->SetInputData(mesh);
  filter->SetNumberOfThreads(1);
  filter->SetGeodesicMethod(method);
  filter->SetFeaturePointMode(sampled ? 1 : 0);
  filter->SetNumberOfSamples(8);
  filter->SetMaximumNumberOfSeeds(maxSeeds);
  filter->SetRadiusFactor(radiusFactor);
  if (paper)
  {
    filter->SetToPaperLiteral();
  }
  if (seedIds)
  {
    const int count = 1 + in.Byte() % 3;
    for (int s = 0; s < count; ++s)
    {
      filter->AddSeedId(static_cast<vtkIdType>(in.Byte() % (nv + 3)) - 1);
    }
  }
  int errors = 0;
  {
    MeshSegFuzz::ErrorWatcher watcher(filter);
    filter->Update();
    errors = watcher.Errors;
  }

  vtkPolyData* output = filter->GetOutput();
  if (errors > 0)
  {
    MESHSEG_FUZZ_CHECK(output->GetNumberOfPoints() == 0 && output->GetNumberOfCells() == 0,
      "an error was reported but the output is not empty");
    return 0;
  }
  if (nv == 0)
  {
    // Nothing to segment: the input is passed through (with a warning).
    MESHSEG_FUZZ_CHECK(output->GetNumberOfPoints() == 0, "points made up from an empty input");
    return 0;
  }
  MESHSEG_FUZZ_CHECK(output->GetNumberOfPoints() == nv, "the output's points are not the input's");
  MESHSEG_FUZZ_CHECK(
    output->GetNumberOfCells() == mesh->GetNumberOfCells(), "the output's cells are not the input's");
  auto* labels = vtkIntArray::SafeDownCast(output->GetCellData()->GetArray("SegmentId"));
  MESHSEG_FUZZ_CHECK(labels, "no error but no int cell array SegmentId");
  MESHSEG_FUZZ_CHECK(labels->GetNumberOfComponents() == 1 &&
      labels->GetNumberOfTuples() == mesh->GetNumberOfCells(),
    "SegmentId does not hold one value per input cell");
  vtkDataArray* segments = output->GetFieldData()->GetArray("NumberOfSegments");
  MESHSEG_FUZZ_CHECK(segments && segments->GetNumberOfTuples() == 1,
    "no error but no field value NumberOfSegments");
  const double k = segments->GetTuple1(0);
  MESHSEG_FUZZ_CHECK(k >= 1, "no segment");
  const vtkIdType firstPoly = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  for (vtkIdType c = firstPoly; c < firstPoly + mesh->GetNumberOfPolys(); ++c)
  {
    const int label = labels->GetValue(c);
    MESHSEG_FUZZ_CHECK(label >= 0 && label < k, "a polygon's label is out of [0, NumberOfSegments)");
  }
  return 0;
}
