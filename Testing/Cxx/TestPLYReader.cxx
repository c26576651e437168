// SPDX-License-Identifier: BSD-3-Clause
// Tests vtkMeshSegPLYReader: ascii and binary in both byte orders, every
// value type (both spellings) as coordinates and as extra properties, list
// count types, triangle strips (order and orientation), properties kept as
// arrays, and bad files (each gives one error naming the problem and an
// empty output). Also vtkMeshSegValidateMesh on hand-made broken polydata.
#include "vtkMeshSegPLYReader.h"
#include "vtkMeshSegValidateMesh.h"

#include "MeshSegTestCheck.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// The bytes of a PLY file: a header, then values in ascii or binary.
class PLYBytes
{
public:
  PLYBytes(const std::string& format)
    : Ascii(format == "ascii")
    , BigEndian(format == "binary_big_endian")
  {
    this->Bytes = "ply\nformat " + format + " 1.0\n";
  }
  void Line(const std::string& line) { this->Bytes += line + "\n"; }
  /// Writes `value` as the PLY type `type` (either spelling).
  void Put(const std::string& type, double value)
  {
    if (this->Ascii)
    {
      std::ostringstream os;
      os.precision(17);
      os << value << " ";
      this->Bytes += os.str();
      return;
    }
    if (type == "char" || type == "int8")
      this->Raw<std::int8_t>(value);
    else if (type == "uchar" || type == "uint8")
      this->Raw<std::uint8_t>(value);
    else if (type == "short" || type == "int16")
      this->Raw<std::int16_t>(value);
    else if (type == "ushort" || type == "uint16")
      this->Raw<std::uint16_t>(value);
    else if (type == "int" || type == "int32")
      this->Raw<std::int32_t>(value);
    else if (type == "uint" || type == "uint32")
      this->Raw<std::uint32_t>(value);
    else if (type == "float" || type == "float32")
      this->Raw<float>(value);
    else
      this->Raw<double>(value);
  }
  void EndRecord()
  {
    if (this->Ascii)
    {
      this->Bytes += "\n";
    }
  }
  std::string Bytes;

private:
  template <typename T>
  void Raw(double value)
  {
    const T x = static_cast<T>(value);
    char bytes[sizeof(T)];
    std::memcpy(bytes, &x, sizeof(T));
    const std::uint16_t one = 1;
    const bool littleMachine = *reinterpret_cast<const char*>(&one) == 1;
    if (this->BigEndian == littleMachine)
    {
      std::reverse(bytes, bytes + sizeof(T));
    }
    this->Bytes.append(bytes, sizeof(T));
  }
  bool Ascii;
  bool BigEndian;
};

struct Result
{
  vtkSmartPointer<vtkPolyData> Mesh;
  bool Error = false;
  std::string Message;
};

Result Read(const std::string& bytes)
{
  vtkNew<vtkMeshSegPLYReader> reader;
  reader->ReadFromInputStringOn();
  reader->SetInputString(bytes);
  vtkNew<vtkTest::ErrorObserver> observer;
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->Update();
  Result result;
  result.Mesh = reader->GetOutput();
  result.Error = observer->GetError();
  result.Message = observer->GetErrorMessage();
  if (result.Error)
  {
    CHECK(reader->GetErrorCode() == vtkErrorCode::FileFormatError, "an error code with the error");
    CHECK(result.Mesh->GetNumberOfPoints() == 0 && result.Mesh->GetNumberOfCells() == 0,
      "an empty output after an error: " << result.Message);
  }
  return result;
}

std::vector<vtkIdType> CellIds(vtkPolyData* mesh, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  mesh->GetCellPoints(cell, ids);
  return std::vector<vtkIdType>(ids->begin(), ids->end());
}

const double tetra[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
const int tetraFaces[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };

/// A tetrahedron with coordinates of `coordType`, a vertex property of
/// `extraType` ("quality", values 10 + i), indices of `indexType` counted by
/// `countType`, and a face property "label" of `extraType` (values 3 - f).
std::string Tetrahedron(const std::string& format, const std::string& coordType, const std::string& extraType,
  const std::string& countType, const std::string& indexType)
{
  PLYBytes ply(format);
  ply.Line("comment made by TestPLYReader");
  ply.Line("element vertex 4");
  for (const char* axis : { "x", "y", "z" })
  {
    ply.Line("property " + coordType + " " + axis);
  }
  ply.Line("property " + extraType + " quality");
  ply.Line("element face 4");
  ply.Line("property list " + countType + " " + indexType + " vertex_indices");
  ply.Line("property " + extraType + " label");
  ply.Line("end_header");
  for (int i = 0; i < 4; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      ply.Put(coordType, tetra[i][a]);
    }
    ply.Put(extraType, 10 + i);
    ply.EndRecord();
  }
  for (int f = 0; f < 4; ++f)
  {
    ply.Put(countType, 3);
    for (int k = 0; k < 3; ++k)
    {
      ply.Put(indexType, tetraFaces[f][k]);
    }
    ply.Put(extraType, 3 - f);
    ply.EndRecord();
  }
  return ply.Bytes;
}

void CheckTetrahedron(const Result& r, const std::string& what)
{
  CHECK(!r.Error, what << ": no error (" << r.Message << ")");
  vtkPolyData* mesh = r.Mesh;
  CHECK(mesh->GetNumberOfPoints() == 4 && mesh->GetNumberOfPolys() == 4, what << ": 4 points, 4 faces");
  if (mesh->GetNumberOfPoints() != 4 || mesh->GetNumberOfPolys() != 4)
  {
    return;
  }
  for (int i = 0; i < 4; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    CHECK(p[0] == tetra[i][0] && p[1] == tetra[i][1] && p[2] == tetra[i][2], what << ": point " << i);
  }
  for (int f = 0; f < 4; ++f)
  {
    const std::vector<vtkIdType> ids = CellIds(mesh, f);
    CHECK(ids == std::vector<vtkIdType>(tetraFaces[f], tetraFaces[f] + 3), what << ": face " << f << " in order");
  }
  vtkDataArray* quality = mesh->GetPointData()->GetArray("quality");
  vtkDataArray* label = mesh->GetCellData()->GetArray("label");
  CHECK(quality && quality->GetNumberOfTuples() == 4 && quality->GetTuple1(3) == 13,
    what << ": point array quality");
  CHECK(label && label->GetNumberOfTuples() == 4 && label->GetTuple1(0) == 3 && label->GetTuple1(3) == 0,
    what << ": cell array label");
}

void TestFormatsAndTypes()
{
  const std::vector<std::string> types = { "char", "int8", "uchar", "uint8", "short", "int16", "ushort",
    "uint16", "int", "int32", "uint", "uint32", "float", "float32", "double", "float64" };
  for (const char* format : { "ascii", "binary_little_endian", "binary_big_endian" })
  {
    for (const std::string& type : types)
    {
      const std::string what = std::string(format) + " " + type;
      CheckTetrahedron(Read(Tetrahedron(format, type, type, "uchar", "int")), what + " coordinates and properties");
    }
    for (const char* count : { "uchar", "ushort", "int", "uint", "char" })
    {
      for (const char* index : { "int", "uint", "ushort", "int32" })
      {
        CheckTetrahedron(Read(Tetrahedron(format, "float", "float", count, index)),
          std::string(format) + " list " + count + " " + index);
      }
    }
  }
  // Point precision follows the file's coordinates.
  CHECK(Read(Tetrahedron("binary_little_endian", "float", "uchar", "uchar", "int")).Mesh->GetPoints()->GetDataType() ==
      VTK_FLOAT,
    "float coordinates give float points");
  CHECK(Read(Tetrahedron("binary_little_endian", "double", "uchar", "uchar", "int")).Mesh->GetPoints()->GetDataType() ==
      VTK_DOUBLE,
    "double coordinates give double points");
  // CRLF header lines.
  std::string crlf = Tetrahedron("ascii", "float", "float", "uchar", "int");
  std::string withCR;
  for (char c : crlf)
  {
    withCR += c == '\n' ? std::string("\r\n") : std::string(1, c);
  }
  CheckTetrahedron(Read(withCR), "CRLF line ends");
}

void TestAttributes()
{
  PLYBytes ply("ascii");
  for (const char* line : { "element vertex 3", "property float x", "property float y", "property float z",
         "property float nx", "property float ny", "property float nz", "property uchar red",
         "property uchar green", "property uchar blue", "property uchar alpha", "property float u",
         "property float v", "property list uchar int extra_list", "property int label", "element edge 1",
         "property int vertex1", "property int vertex2", "element face 1", "property list uchar int vertex_index",
         "property float red", "property float green", "property float blue", "end_header" })
  {
    ply.Line(line);
  }
  ply.Line("0 0 0 0 0 1 255 0 0 128 0.5 0.25 2 7 7 4");
  ply.Line("1 0 0 0 0 1 0 255 0 128 0.5 0.25 0 5");
  ply.Line("0 1 0 0 0 1 0 0 255 128 0.5 0.25 1 9 6");
  ply.Line("0 1");
  ply.Line("3 0 1 2 1 0.5 0");
  const Result r = Read(ply.Bytes);
  CHECK(!r.Error, "attributes: no error (" << r.Message << ")");
  vtkPointData* pd = r.Mesh->GetPointData();
  vtkDataArray* rgba = pd->GetArray("RGBA");
  CHECK(rgba && rgba->GetDataType() == VTK_UNSIGNED_CHAR && rgba->GetNumberOfComponents() == 4 &&
      rgba->GetComponent(1, 1) == 255 && rgba->GetComponent(2, 3) == 128,
    "vertex colours are an unsigned char RGBA array");
  CHECK(pd->GetScalars() == rgba, "the colours are the active point scalars");
  CHECK(pd->GetNormals() && pd->GetNormals()->GetComponent(2, 2) == 1, "nx ny nz are the point normals");
  CHECK(pd->GetTCoords() && pd->GetTCoords()->GetComponent(0, 1) == 0.25, "u v are the texture coordinates");
  CHECK(pd->GetArray("label") && pd->GetArray("label")->GetDataType() == VTK_INT &&
      pd->GetArray("label")->GetTuple1(2) == 6,
    "another property keeps its name and type");
  CHECK(!pd->GetArray("extra_list") && !pd->GetArray("red"), "no array for lists or colour channels");
  vtkDataArray* faceRGB = r.Mesh->GetCellData()->GetArray("RGB");
  CHECK(faceRGB && faceRGB->GetComponent(0, 0) == 255 && faceRGB->GetComponent(0, 1) == 128 &&
      faceRGB->GetComponent(0, 2) == 0,
    "float face colours become unsigned char RGB cell data, scaled from 0..1");
  CHECK(r.Mesh->GetNumberOfPolys() == 1 && r.Mesh->GetNumberOfLines() == 0, "the edge element is read past");
}

void TestStrips()
{
  // A 3 x 2 grid of vertices, one strip of its two rows, then a second strip
  // after -1 over the same vertices, reversed; and a face element first.
  PLYBytes ply("binary_big_endian");
  for (const char* line : { "element vertex 6", "property double x", "property double y", "property double z",
         "element face 1", "property list uchar int vertex_indices", "element tristrips 1",
         "property list int int vertex_indices", "end_header" })
  {
    ply.Line(line);
  }
  for (int j = 0; j < 2; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      ply.Put("double", i);
      ply.Put("double", j);
      ply.Put("double", 0);
    }
  }
  ply.Put("uchar", 3);
  for (int id : { 0, 1, 4 })
  {
    ply.Put("int", id);
  }
  const std::vector<int> strip = { 0, 3, 1, 4, 2, 5, -1, 5, 5, 2, 4 };
  ply.Put("int", static_cast<double>(strip.size()));
  for (int id : strip)
  {
    ply.Put("int", id);
  }
  const Result r = Read(ply.Bytes);
  CHECK(!r.Error, "strips: no error (" << r.Message << ")");
  const std::vector<std::vector<vtkIdType>> expected = { { 0, 1, 4 }, { 0, 3, 1 }, { 1, 3, 4 }, { 1, 4, 2 },
    { 2, 4, 5 }, { 2, 5, 4 } };
  CHECK(r.Mesh->GetNumberOfPolys() == static_cast<vtkIdType>(expected.size()),
    "strips: the face, then 4 + 1 triangles (the join left out), got " << r.Mesh->GetNumberOfPolys());
  for (vtkIdType c = 0; c < std::min<vtkIdType>(r.Mesh->GetNumberOfPolys(), 6); ++c)
  {
    CHECK(CellIds(r.Mesh, c) == expected[c], "strips: triangle " << c << " in order and orientation");
  }
}

void TestBadFiles()
{
  const std::string good = Tetrahedron("binary_little_endian", "float", "float", "uchar", "int");
  const std::string header = good.substr(0, good.find("end_header\n") + 11);
  struct Case
  {
    const char* Name;
    std::string Bytes;
    const char* Message;
  };
  std::string badIndex = good, negative = good, nan = good;
  // Face 2's second index (bytes after header: 4 x 16 vertex bytes, then
  // faces of 1 + 12 + 4 bytes).
  const std::size_t face2 = header.size() + 4 * 16 + 2 * 17 + 1 + 4;
  const std::int32_t big = 40012, minus = -7;
  std::memcpy(&badIndex[face2], &big, 4);
  std::memcpy(&negative[face2], &minus, 4);
  const float notNumber = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan[header.size() + 16 + 4], &notNumber, 4);
  std::string ascii = Tetrahedron("ascii", "float", "float", "uchar", "int");
  std::string asciiWord = ascii;
  asciiWord.replace(asciiWord.rfind("3 1 2 3"), 7, "3 1 x 3");
  const std::string hugeCount = "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float "
                                "x\nproperty float y\nproperty float z\nend_header\n" +
    std::string(48, '\0');
  const std::string hugeList = header + good.substr(header.size(), 64) + std::string("\xff\xff\xff\xff\xff", 5);
  std::string hugeUIntList = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty "
                             "float y\nproperty float z\nelement face 1\nproperty list uint int "
                             "vertex_indices\nend_header\n" +
    std::string(36, '\0') + std::string("\xff\xff\xff\x7f", 4) + std::string(12, '\0');
  const char nulHeader[] = "ply\nformat ascii 1.0\n\0element vertex 1\nend_header\n";
  const std::string withNul(nulHeader, sizeof(nulHeader) - 1);
  const std::vector<Case> cases = {
    { "index out of range", badIndex, "face 2: vertex index 40012 is outside 0..3" },
    { "negative index", negative, "face 2: vertex index -7 is outside 0..3" },
    { "ascii index out of range", [&] {
        std::string s = ascii;
        s.replace(s.rfind("3 1 2 3"), 7, "3 1 2 4");
        return s;
      }(),
      "face 3: vertex index 4 is outside 0..3" },
    { "NaN coordinate", nan, "vertex 1: coordinate y is nan" },
    { "ascii inf coordinate", [&] {
        std::string s = ascii;
        s.replace(s.find("\n1 0 0 ") + 1, 1, "inf");
        return s;
      }(),
      "vertex 1: coordinate x is inf" },
    { "not a number", asciiWord, "'x' (property vertex_indices) is not a number" },
    { "truncated binary", good.substr(0, good.size() - 10), "face 3: the data ends inside this record" },
    { "truncated in the vertices", good.substr(0, header.size() + 20), "element 'vertex' announces 4 records" },
    { "truncated ascii", ascii.substr(0, ascii.size() - 4), "face 3: the data ends inside this record" },
    { "huge vertex count", hugeCount, "element 'vertex' announces 4000000000 records" },
    { "list past the end", hugeList, "element 'face' announces 4 records" },
    { "huge uint list count", hugeUIntList, "face 0: the data ends inside this record" },
    { "short face", [&] {
        std::string s = ascii;
        s.replace(s.rfind("3 1 2 3"), 7, "2 1 2  ");
        return s;
      }(),
      "face 3: the face has 2 vertices" },
    { "no magic", "plx\n" + good.substr(4), "not a PLY file" },
    { "empty", "", "not a PLY file" },
    { "no end_header", header.substr(0, header.size() - 11), "no end_header" },
    { "unknown format", "ply\nformat binary_middle_endian 1.0\nend_header\n", "unknown format" },
    { "unknown type", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n",
      "header line 4" },
    { "negative count", "ply\nformat ascii 1.0\nelement vertex -3\nend_header\n", "a count of 0 or more" },
    { "property first", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", "before any element" },
    { "float list count", "ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\nend_header\n",
      "not an integer type" },
    { "no vertices", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n3 0 1 2\n",
      "no vertex element" },
    { "no z", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
      "no scalar property z" },
    { "float indices", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float "
                       "z\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n0 0 0\n0 0 0\n0 0 0\n3 0 1 2\n",
      "not of an integer type" },
    { "fractional ascii index", [&] {
        std::string s = ascii;
        s.replace(s.rfind("3 1 2 3"), 7, "3 1 2.5");
        return s;
      }(),
      "vertex index 2.5 is not an integer" },
    { "NUL in the header", withNul, "no end_header" },
  };
  for (const Case& c : cases)
  {
    const Result r = Read(c.Bytes);
    CHECK(r.Error, c.Name << ": an error");
    CHECK(r.Message.find(c.Message) != std::string::npos,
      c.Name << ": the message names the problem ('" << c.Message << "' in '" << r.Message << "')");
  }
  // An element without properties reads no bytes, whatever its count.
  const Result empty = Read(header.substr(0, header.size() - 11) + "element nothing 9000000000000\nend_header\n" +
    good.substr(header.size()));
  CHECK(!empty.Error, "an element without properties and a huge count is read past: " << empty.Message);
}

void TestValidateMesh()
{
  auto make = []() {
    vtkNew<vtkPoints> points;
    for (int i = 0; i < 4; ++i)
    {
      points->InsertNextPoint(tetra[i]);
    }
    vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->SetPoints(points);
    vtkNew<vtkCellArray> polys;
    for (const auto& f : tetraFaces)
    {
      const vtkIdType ids[3] = { f[0], f[1], f[2] };
      polys->InsertNextCell(3, ids);
    }
    mesh->SetPolys(polys);
    return mesh;
  };
  auto validate = [](vtkPolyData* mesh, std::string& message) {
    vtkNew<vtkMeshSegValidateMesh> check;
    check->SetInputData(mesh);
    vtkNew<vtkTest::ErrorObserver> observer;
    check->AddObserver(vtkCommand::ErrorEvent, observer);
    check->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
    check->Update();
    message = observer->GetErrorMessage();
    const bool ok = !observer->GetError();
    CHECK(ok ? check->GetOutput()->GetNumberOfCells() == mesh->GetNumberOfCells()
             : check->GetOutput()->GetNumberOfPoints() == 0 && check->GetOutput()->GetNumberOfCells() == 0,
      "validate: the mesh passed through, or an empty output");
    return ok;
  };
  std::string message;
  CHECK(validate(make(), message), "validate: a sound tetrahedron passes");

  auto outOfRange = make();
  outOfRange->GetPolys()->ReplaceCellAtId(2, { 0, 9, 2 });
  CHECK(!validate(outOfRange, message) && message.find("polygon 2: point id 9 is outside 0..3") != std::string::npos,
    "validate: an id out of range: " << message);

  auto nan = make();
  nan->GetPoints()->SetPoint(3, 0, std::nan(""), 0);
  CHECK(!validate(nan, message) && message.find("point 3: coordinate y") != std::string::npos,
    "validate: a NaN coordinate: " << message);

  auto shortLine = make();
  vtkNew<vtkCellArray> lines;
  const vtkIdType one = 1;
  lines->InsertNextCell(1, &one);
  shortLine->SetLines(lines);
  CHECK(!validate(shortLine, message) && message.find("line 0 has 1 points") != std::string::npos,
    "validate: a line of one point: " << message);

  auto shortArray = make();
  vtkSmartPointer<vtkDataArray> values = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(VTK_FLOAT));
  values->SetName("quality");
  values->SetNumberOfTuples(2);
  shortArray->GetPointData()->AddArray(values);
  CHECK(!validate(shortArray, message) && message.find("'quality' has 2 tuples for 4 points") != std::string::npos,
    "validate: a point array too short: " << message);
  values->SetNumberOfTuples(5);
  CHECK(!validate(shortArray, message) && message.find("'quality' has 5 tuples for 4 points") != std::string::npos,
    "validate: a point array too long: " << message);
}
}

int TestPLYReader(int, char*[])
{
  TestFormatsAndTypes();
  TestAttributes();
  TestStrips();
  TestBadFiles();
  TestValidateMesh();
  if (MeshSegTestCheck::Failures() > 0)
  {
    std::cerr << MeshSegTestCheck::Failures() << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
