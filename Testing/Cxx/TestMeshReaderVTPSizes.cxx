// SPDX-License-Identifier: BSD-3-Clause
// Tests that the read path (vtkMeshSegMeshReader) refuses a .vtp file
// announcing more than its data holds, with one error, before VTK 9.2
// allocates for the announced size: the tetrahedron in every encoding
// vtkXMLPolyDataWriter writes (ascii, inline base64, appended raw or base64,
// each plain or zlib) reads whole, and is refused once it announces more
// points, polygons or strings; a raw compressed header cut, of 0-byte blocks,
// or announcing more than its bytes expand to; offsets that decrease, are
// negative, or end past the connectivity, or disagree with its
// NumberOfTuples; point, cell and field data shorter than announced or of
// more components than the file has bytes.
#include "MeshSegTestCheck.h"
#include "MeshSegTestMeshReader.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdint>
#include <cstdlib>
#include <string>

namespace
{
using namespace MeshSegTestMeshReader;

std::string Write(const std::string& name, const std::string& text)
{
  return WriteFile(TestFolder("TestMeshReaderVTPSizes") + "/" + name, text);
}

struct Encoding
{
  std::string Name;
  int DataMode;
  bool ZLib;
  bool EncodeAppended;
};

std::string Written(vtkPolyData* mesh, const Encoding& encoding)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->WriteToOutputStringOn();
  writer->SetDataMode(encoding.DataMode);
  writer->SetEncodeAppendedData(encoding.EncodeAppended);
  if (encoding.ZLib)
  {
    writer->SetCompressorTypeToZLib();
  }
  else
  {
    writer->SetCompressorTypeToNone();
  }
  writer->Write();
  return writer->GetOutputString();
}

/// The writer's tetrahedron, with a point array of 2 components and a field
/// array of 3 strings, in every encoding: read whole, refused when it
/// announces 10^8 times the points, the polygons or the strings.
void CheckEncodings()
{
  vtkNew<vtkMeshSegMeshReader> reader;
  Read(reader, Write("tetra.vtp", VTP));
  vtkNew<vtkPolyData> mesh;
  mesh->ShallowCopy(reader->GetOutput());
  vtkNew<vtkDoubleArray> point;
  point->SetName("p");
  point->SetNumberOfComponents(2);
  for (int i = 0; i < 8; ++i)
  {
    point->InsertNextValue(i);
  }
  mesh->GetPointData()->AddArray(point);
  vtkNew<vtkStringArray> names;
  names->SetName("names");
  for (const char* name : { "apex", "base", "" })
  {
    names->InsertNextValue(name);
  }
  mesh->GetFieldData()->AddArray(names);
  const Encoding encodings[] = { { "ascii", vtkXMLWriter::Ascii, false, false },
    { "binary", vtkXMLWriter::Binary, false, false }, { "binary-zlib", vtkXMLWriter::Binary, true, false },
    { "appended-raw", vtkXMLWriter::Appended, false, false },
    { "appended-raw-zlib", vtkXMLWriter::Appended, true, false },
    { "appended-base64", vtkXMLWriter::Appended, false, true },
    { "appended-base64-zlib", vtkXMLWriter::Appended, true, true } };
  for (const Encoding& encoding : encodings)
  {
    const std::string text = Written(mesh, encoding);
    CheckTetrahedron(Write(encoding.Name + ".vtp", text));
    CheckRefused(Write(encoding.Name + "-points.vtp",
                   Replaced(text, "NumberOfPoints=\"4\"", "NumberOfPoints=\"400000000\"")),
      "piece 0: the Points array must hold 1200000000 values (400000000 tuples of 3 components), but its "
      "data holds at most 12",
      vtkErrorCode::FileFormatError);
    CheckRefused(Write(encoding.Name + "-polys.vtp",
                   Replaced(text, "NumberOfPolys=\"4\"", "NumberOfPolys=\"400000000\"")),
      "piece 0: the Polys offsets array must hold 400000000 values, but its data holds at most 4",
      vtkErrorCode::FileFormatError);
    CheckRefused(Write(encoding.Name + "-strings.vtp",
                   Replaced(text, "NumberOfTuples=\"3\"", "NumberOfTuples=\"300000000\"")),
      "the field data array 'names' must hold 300000000 values, but its data holds at most",
      vtkErrorCode::FileFormatError);
  }
}

/// The raw zlib tetrahedron with word `word` of its Points array's
/// compression header (block count, block size, last block size, the first
/// block's compressed size) set to `value`.
std::string WithPointsHeaderWord(const std::string& text, int word, std::uint32_t value)
{
  const auto points = text.find("offset=\"", text.find("<Points>")) + 8;
  const auto data = text.find('_', text.find("<AppendedData")) + 1 + std::stoul(text.substr(points));
  std::string changed = text;
  for (int b = 0; b < 4; ++b)
  {
    changed[data + 4 * word + b] = static_cast<char>((value >> (8 * b)) & 0xff);
  }
  return changed;
}

void CheckCompressionHeaders()
{
  vtkNew<vtkMeshSegMeshReader> reader;
  Read(reader, Write("tetra.vtp", VTP));
  const std::string text =
    Written(reader->GetOutput(), Encoding{ "appended-raw-zlib", vtkXMLWriter::Appended, true, false });
  CheckRefused(Write("zlib-blocks.vtp", WithPointsHeaderWord(text, 0, 0x3fffffff)),
    "piece 0: the Points array cannot be read: its compression header announces 1073741823 blocks, but the "
    "file has room for the sizes of at most",
    vtkErrorCode::FileFormatError);
  // VTK 9.2 divides by the block size (SIGFPE).
  CheckRefused(Write("zlib-block-size-0.vtp", WithPointsHeaderWord(WithPointsHeaderWord(text, 1, 0), 2, 48)),
    "piece 0: the Points array cannot be read: its compression header announces blocks of 0 bytes",
    vtkErrorCode::FileFormatError);
  // One full block of the block size, which VTK 9.2 allocates to decompress.
  CheckRefused(Write("zlib-block-size.vtp", WithPointsHeaderWord(WithPointsHeaderWord(text, 1, 0x7fffffff), 2, 0)),
    "piece 0: the Points array cannot be read: its blocks announce 2147483647 bytes, more than their",
    vtkErrorCode::FileFormatError);
  // VTK 9.2 reads past its table of blocks for these.
  CheckRefused(Write("zlib-last-block.vtp", WithPointsHeaderWord(WithPointsHeaderWord(text, 1, 16), 2, 48)),
    "piece 0: the Points array cannot be read: its last block of 48 bytes is longer than its blocks of 16",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("zlib-no-blocks.vtp", WithPointsHeaderWord(text, 0, 0)),
    "piece 0: the Points array cannot be read: its compression header announces no blocks, but a last block of 48 "
    "bytes",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("zlib-compressed-size.vtp", WithPointsHeaderWord(text, 3, 0x7fffffff)),
    "piece 0: the Points array cannot be read: its compressed blocks announce 2147483647 bytes, but the file "
    "has at most",
    vtkErrorCode::FileFormatError);
}

void CheckOffsets()
{
  CheckRefused(Write("offsets-decrease.vtp", Replaced(VTP, ">3 6 9 12<", ">3 6 2 12<")),
    "piece 0: the Polys offsets must not decrease from 0, but offset 2 is 2 after 6",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("offsets-negative.vtp", Replaced(VTP, ">3 6 9 12<", ">-3 6 9 12<")),
    "piece 0: the Polys offsets must not decrease from 0, but offset 0 is -3", vtkErrorCode::FileFormatError);
  CheckRefused(Write("offsets-past-connectivity.vtp", Replaced(VTP, ">3 6 9 12<", ">3 6 9 1806372102<")),
    "piece 0: the Polys offsets end at 1806372102, so the connectivity array must hold 1806372102 values, but "
    "its data holds at most 12",
    vtkErrorCode::FileFormatError);
  const std::string connectivity = "Name=\"connectivity\"";
  CheckTetrahedron(
    Write("connectivity-tuples.vtp", Replaced(VTP, connectivity, connectivity + " NumberOfTuples=\"12\"")));
  CheckRefused(Write("connectivity-tuples-13.vtp", Replaced(VTP, connectivity, connectivity + " NumberOfTuples=\"13\"")),
    "piece 0: the Polys connectivity array announces NumberOfTuples 13, but the offsets end at 12",
    vtkErrorCode::FileFormatError);
}

/// The tetrahedron with point data `point`, cell data `cell` and field data
/// `field` (arrays of a DataArray each).
std::string WithData(const std::string& point, const std::string& cell, const std::string& field)
{
  return Replaced(Replaced(Replaced(VTP, "<PolyData>\n", "<PolyData>\n<FieldData>" + field + "</FieldData>\n"),
                    "<Points>", "<PointData>" + point + "</PointData>\n<Points>"),
    "<Polys>", "<CellData>" + cell + "</CellData>\n<Polys>");
}

void CheckAttributes()
{
  const std::string point = "<DataArray type=\"Float64\" Name=\"p\" format=\"ascii\">1 2 3 4</DataArray>";
  const std::string cell = "<DataArray type=\"Int32\" Name=\"c\" format=\"ascii\">5 6 7 8</DataArray>";
  const std::string field =
    "<DataArray type=\"Float32\" Name=\"f\" NumberOfTuples=\"2\" format=\"ascii\">1 2</DataArray>";
  CheckTetrahedron(Write("data.vtp", WithData(point, cell, field)));
  CheckRefused(Write("data-point-components.vtp",
                 WithData(Replaced(point, "Name=", "NumberOfComponents=\"2\" Name="), cell, field)),
    "piece 0: the point data array 'p' must hold 8 values (4 tuples of 2 components), but its data holds at "
    "most 4",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("data-point-many-components.vtp",
                 WithData(Replaced(point, "Name=", "NumberOfComponents=\"2000000000\" Name="), cell, field)),
    "piece 0: the point data array 'p' has 2000000000 components, more than the file's",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("data-cell-short.vtp", WithData(point, Replaced(cell, "5 6 7 8", "5 6 7"), field)),
    "piece 0: the cell data array 'c' must hold 4 values, but its data holds at most 3",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("data-field-tuples.vtp",
                 WithData(point, cell, Replaced(field, "NumberOfTuples=\"2\"", "NumberOfTuples=\"1000000000\""))),
    "the field data array 'f' must hold 1000000000 values, but its data holds at most 2",
    vtkErrorCode::FileFormatError);
}
} // namespace

int TestMeshReaderVTPSizes(int, char*[])
{
  CheckEncodings();
  CheckCompressionHeaders();
  CheckOffsets();
  CheckAttributes();
  return MeshSegTestCheck::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
