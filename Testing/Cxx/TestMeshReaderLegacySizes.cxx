// SPDX-License-Identifier: BSD-3-Clause
// Tests that the read path (vtkMeshSegMeshReader) refuses a legacy .vtk file
// whose sections announce more than the rest of the file holds, with one
// error, before VTK 9.2's vtkPolyDataReader allocates for them, and the files
// on which that reader loops forever or crashes (blanks after an array, a
// dataset field it cannot read, cells whose point counts run past their
// values, a lookup table whose values fail to read, which it leaks). A tetrahedron with every
// kind of attribute vtkPolyDataWriter writes (scalars with a lookup table,
// vectors with component names and information keys, normals, texture
// coordinates, tensors, global and pedigree ids, colour scalars, bit, string
// and field arrays), in file versions 4.2 and 5.1, ascii and binary, reads
// whole, and the check walks it to its end.
#include "MeshSegTestCheck.h"
#include "MeshSegTestMeshReader.h"

#include "vtkBitArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkLookupTable.h"
#include "vtkMeshSegLegacySizes.h"
#include "vtkPointData.h"
#include "vtkPolyDataWriter.h"
#include "vtkShortArray.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
using namespace MeshSegTestMeshReader;

std::string Write(const std::string& name, const std::string& text)
{
  return WriteFile(TestFolder("TestMeshReaderLegacySizes") + "/" + name, text);
}

template <class Array>
vtkSmartPointer<Array> Values(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  for (vtkIdType v = 0; v < tuples * components; ++v)
  {
    array->SetValue(v, static_cast<typename Array::ValueType>(v % 7));
  }
  return array;
}

vtkSmartPointer<vtkStringArray> Strings(const char* name, const std::string& last, vtkIdType count)
{
  auto strings = vtkSmartPointer<vtkStringArray>::New();
  strings->SetName(name);
  for (vtkIdType s = 0; s + 1 < count; ++s)
  {
    strings->InsertNextValue("s " + std::to_string(s));
  }
  strings->InsertNextValue(last);
  return strings;
}

/// The tetrahedron with an array of every kind vtkPolyDataWriter writes.
vtkSmartPointer<vtkPolyData> Attributed(vtkPolyData* tetrahedron)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(tetrahedron);
  vtkPointData* points = mesh->GetPointData();
  auto scalars = Values<vtkFloatArray>("temperature", 1, 4);
  vtkNew<vtkLookupTable> table;
  table->SetNumberOfTableValues(3);
  table->Build();
  scalars->SetLookupTable(table);
  points->SetScalars(scalars);
  auto vectors = Values<vtkDoubleArray>("velocity", 3, 4);
  vectors->SetComponentName(0, "vx");
  vectors->SetComponentName(2, "vz");
  vectors->GetRange(-1); // stores the L2_NORM_RANGE information key
  vectors->GetInformation()->Set(vtkDataArray::UNITS_LABEL(), "m per s");
  points->SetVectors(vectors);
  points->SetNormals(Values<vtkFloatArray>("normals", 3, 4));
  points->SetTCoords(Values<vtkFloatArray>("uv", 2, 4));
  points->SetTensors(Values<vtkFloatArray>("stress", 9, 4));
  points->SetGlobalIds(Values<vtkIdTypeArray>("ids", 1, 4));
  auto bits = vtkSmartPointer<vtkBitArray>::New();
  bits->SetName("bits");
  bits->SetNumberOfTuples(4);
  bits->SetValue(1, 1);
  points->AddArray(bits);
  points->AddArray(Strings("labels", "last label", 4));
  vtkCellData* cells = mesh->GetCellData();
  cells->SetScalars(Values<vtkUnsignedCharArray>("colours", 3, 4));
  cells->SetNormals(Values<vtkDoubleArray>("cell normals", 3, 4));
  cells->SetPedigreeIds(Strings("pedigree", "", 4));
  mesh->GetFieldData()->AddArray(Strings("notes", std::string(300, 'x'), 3));
  mesh->GetFieldData()->AddArray(Values<vtkShortArray>("pairs", 2, 3));
  return mesh;
}

void CheckWritten()
{
  vtkNew<vtkMeshSegMeshReader> reader;
  Read(reader, Write("tetra.vtk", Legacy + LegacyFaces));
  const vtkSmartPointer<vtkPolyData> mesh = Attributed(reader->GetOutput());
  for (const int version : { 42, 51 })
  {
    for (const bool binary : { false, true })
    {
      const std::string path = TestFolder("TestMeshReaderLegacySizes") + "/written-" + std::to_string(version) +
        (binary ? "-binary.vtk" : "-ascii.vtk");
      vtkNew<vtkPolyDataWriter> writer;
      writer->SetInputData(mesh);
      writer->SetFileName(path.c_str());
      writer->SetFileVersion(version);
      writer->SetFileType(binary ? VTK_BINARY : VTK_ASCII);
      CHECK(writer->Write() == 1, path << " written");
      CheckTetrahedron(path);
      const vtkMeshSegLegacySizes::Walk walk = vtkMeshSegLegacySizes::Check(path);
      CHECK(walk.Complete && walk.Problem.empty(),
        path << ": the check walks to the end without a problem, got " << walk.Complete << " '" << walk.Problem
             << "'");
    }
  }
}

const std::string Header = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n";
const std::string Points = "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n";
const std::string Polygons = "POLYGONS 1 4\n3 0 1 2\n";

/// Vectors of the 4 points with a vector information key whose DATA line
/// goes on with `data`, and a string key.
std::string WithInformation(const std::string& data)
{
  return Header + Points + Polygons +
    "POINT_DATA 4\nVECTORS v float\n1 2 3 4 5 6 7 8 9 10 11 12\nMETADATA\nINFORMATION 2\n"
    "NAME L2_NORM_RANGE LOCATION vtkDataArray\nDATA " +
    data + "\nNAME UNITS_LABEL LOCATION vtkDataArray\nDATA m\n\n";
}

void CheckAscii()
{
  CheckTetrahedron(Write("information-2.vtk", Replaced(WithInformation("2 1 2"), Polygons,
    "POLYGONS 4 16\n" + std::string(LegacyFaces))));
  const struct
  {
    const char* Name;
    std::string Text;
    const char* Error;
  } refused[] = {
    { "points.vtk", Header + "POINTS 4000000000 float\n0 0 0\n",
      "POINTS 4000000000 float needs 12000000000 values, but the 7 bytes left in the file hold at most 4" },
    { "points-negative.vtk", Header + "POINTS -4 float\n0 0 0\n", "POINTS -4 float announces a negative size" },
    { "polygons.vtk", Header + Points + "POLYGONS 2000000000 8000000000\n3 0 1 2\n",
      "POLYGONS 2000000000 8000000000 needs 8000000000 values, but the" },
    // VTK 9.2 reads past the cells' values (SIGSEGV) for a point count past
    // them; a negative one is refused as well (ints read as `>> int` does).
    { "cell-points.vtk", Header + Points + "POLYGONS 1 4\n900000 0 1 2\n",
      "POLYGONS 1 4: the cell at value 0 announces 900000 points, but 3 values follow it" },
    { "cell-points-negative.vtk", Header + Points + "POLYGONS 2 8\n3 0 1 2\n-1 0 1 3\n",
      "POLYGONS 2 8: the cell at value 4 announces -1 points, but 3 values follow it" },
    { "cell-points-dense.vtk", Header + Points + "POLYGONS 1 4\n1 0-900 0\n",
      "POLYGONS 1 4: the cell at value 2 announces -900 points, but 1 values follow it" },
    { "offsets.vtk",
      "# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\n" + Points +
        "POLYGONS 200000000 3\nOFFSETS vtktypeint64\n0 3\nCONNECTIVITY vtktypeint64\n0 1 2\n",
      "POLYGONS 200000000 3 OFFSETS needs 200000000 values, but the" },
    { "scalars-cut.vtk",
      Header + Points + Polygons + "POINT_DATA 4\nSCALARS s float 3\nLOOKUP_TABLE default\n100000 200000 300000 400000\n",
      "POINT_DATA SCALARS s needs 12 values, but the file ends after 4" },
    // VTK 9.2 stops an array at a value it cannot read and reads on from
    // there as keywords (here into a lookup table it leaks).
    { "scalars-not-a-number.vtk",
      Header + Points + Polygons +
        "POINT_DATA 4\nSCALARS s float\nLOOKUP_TABLE default\n1 2 LOOKUP_TABLE t 1\n0 0 0 x\n",
      "POINT_DATA SCALARS s needs 4 values, but value 2 is not a number" },
    { "field-components.vtk", Header + Points + Polygons + "POINT_DATA 4\nFIELD f 1\na 100000000 4 float\n1 2 3 4\n",
      "FIELD f array a announces 100000000 components, more than the" },
    { "field-arrays.vtk", Header + "FIELD f 2000000000\n" + Points + Polygons,
      "FIELD f announces 2000000000 arrays, more than the" },
    // VTK 9.2 reads these strings, cannot use them as numbers, and leaks them.
    { "scalars-strings.vtk",
      Header + Points + Polygons + "POINT_DATA 4\nSCALARS s string\nLOOKUP_TABLE default\na\nb\nc\nd\n",
      "POINT_DATA SCALARS s is of type string, which VTK 9.2 reads, cannot use as numbers, and leaks" },
    { "points-strings.vtk", Header + "POINTS 4 string\na\nb\nc\nd\n" + Polygons,
      "POINTS 4 string is of type string, which VTK 9.2 reads, cannot use as numbers, and leaks" },
    // VTK 9.2 reads this array with its failed size: the largest, as strings.
    { "field-header.vtk",
      Header + Points + Polygons +
        "POINT_DATA 4\nFIELD f 2\nnames 1 4 string\na\nb\nc\nd\nflags 1 99999999999999999999 bit\n",
      "the header of array 1 of FIELD f does not read, and VTK 9.2 reads on with what it failed to read" },
    { "lookup-table.vtk",
      Header + Points + Polygons +
        "POINT_DATA 4\nSCALARS s float\nLOOKUP_TABLE t\n1 2 3 4\nLOOKUP_TABLE t 1000000000\n1 1 1 1\n",
      "LOOKUP_TABLE t needs 4000000000 values, but the" },
    // VTK 9.2 leaks this table.
    { "lookup-table-value.vtk",
      Header + Points + Polygons + "POINT_DATA 4\nSCALARS s float\nLOOKUP_TABLE t\n1 2 3 4\nLOOKUP_TABLE t 2\n"
                                   "0 0 0 1 1 1 1 ME 1 2 3 4\n",
      "LOOKUP_TABLE t needs 8 numbers, but value 7 is not a number" },
    { "information.vtk", WithInformation("2000000000 1 2"),
      "the information key L2_NORM_RANGE of POINT_DATA VECTORS v announces 2000000000 values, but the" },
    { "information-negative.vtk", WithInformation("-1 1 2"),
      "the information key L2_NORM_RANGE of POINT_DATA VECTORS v announces a negative length" },
    // VTK 9.2 loops forever on a key value that fails to read before the last key.
    { "information-value.vtk", WithInformation("2 ] 1"),
      "a value of the information keys of POINT_DATA VECTORS v fails to read, after which VTK 9.2's legacy "
      "reader loops forever" },
    // VTK 9.2 loops forever on these blanks, and crashes on this field.
    { "blanks.vtk", Header + Replaced(Points, "0 0 1\n", "0 0 1" + std::string(300, ' ') + "\n") + Polygons,
      "a run of 256 blanks follows the data of POINTS 4 float, on which VTK 9.2's legacy reader loops forever" },
    { "field-unread.vtk", Header + "FIELD f 1\na 1 1 no_such_type\n1\n" + Points + Polygons,
      "its dataset's FIELD cannot be read, and VTK 9.2's vtkPolyDataReader crashes on such a field" },
    // VTK 9.2 reads on past points of an unknown type, and past attributes
    // it cannot read in a deeper POINT_DATA or CELL_DATA; it recurses into
    // each switch between them until its stack overflows.
    { "points-unknown-type.vtk", Header + "POINTS 4 no_such_type\nPOLYGONS 1 4\n900000 0 1 2\n",
      "POLYGONS 1 4: the cell at value 0 announces 900000 points, but 3 values follow it" },
    { "attributes-after-unknown.vtk",
      Header + Points + Polygons + "CELL_DATA 1\nPOINT_DATA 4\nBOGUS\nLOOKUP_TABLE t 2\n0 0 0 1 1 1 1 ME\n",
      "LOOKUP_TABLE t needs 8 numbers, but value 7 is not a number" },
    { "switches.vtk", Header + Points + Polygons + [] {
        std::string switches;
        for (int s = 0; s < 300; ++s)
        {
          switches += "CELL_DATA 1\nPOINT_DATA 4\n";
        }
        return switches;
      }(),
      "the file switches between POINT_DATA and CELL_DATA more than 256 times" },
  };
  for (const auto& file : refused)
  {
    CheckRefused(Write(file.Name, file.Text), file.Error, vtkErrorCode::FileFormatError);
  }
}

std::string BigEndian(std::uint32_t value)
{
  std::string bytes;
  for (int b = 3; b >= 0; --b)
  {
    bytes += static_cast<char>((value >> (8 * b)) & 0xff);
  }
  return bytes;
}

void CheckBinary()
{
  const std::string header = "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET POLYDATA\n";
  std::string points;
  for (const float x : { 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f })
  {
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof(bits));
    points += BigEndian(bits);
  }
  std::string polygons = "POLYGONS 1 4\n";
  for (const std::uint32_t v : { 3, 0, 1, 2 })
  {
    polygons += BigEndian(v);
  }
  const std::string good = header + "POINTS 4 float\n" + points + "\n" + polygons + "\n";
  // A string of 2^40 bytes: a first byte whose top bits are 0, then 8 bytes.
  CheckRefused(Write("binary-string.vtk",
                 good + "POINT_DATA 4\nFIELD f 1\ns 1 1 string\n" + std::string("\0\0\x01\0\0\0\0\0", 8) + "\n"),
    "FIELD f array s string 0 needs 1099511627776 bytes, but the file has", vtkErrorCode::FileFormatError);
  CheckRefused(Write("binary-points.vtk", header + "POINTS 400000000 float\n" + points + "\n" + polygons + "\n"),
    "POINTS 400000000 float (1200000000 values of float) needs 4800000000 bytes, but the file has",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("binary-cell-points.vtk", good.substr(0, good.size() - 17) + BigEndian(0x7fffffff) +
                   polygons.substr(17) + "\n"),
    "POLYGONS 1 4: the cell at value 0 announces 2147483647 points, but 3 values follow it",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("binary-polygons.vtk", header + "POINTS 4 float\n" + points + "\nPOLYGONS 1 200000000\n" +
                   polygons.substr(13) + "\n"),
    "POLYGONS 1 200000000 (200000000 ints) needs 800000000 bytes, but the file has",
    vtkErrorCode::FileFormatError);
}
} // namespace

int TestMeshReaderLegacySizes(int, char*[])
{
  CheckWritten();
  CheckAscii();
  CheckBinary();
  return MeshSegTestCheck::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
