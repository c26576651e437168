// SPDX-License-Identifier: BSD-3-Clause
// Tests vtkMeshSegOFFReader: round trips (face order, counts, exact
// coordinates, polygons), header variants and comments, and malformed files
// (each must give an error event and an empty output).
#include "vtkMeshSegOFFReader.h"

#include "MeshSegTestCheck.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{

std::string TempDir(int argc, char* argv[])
{
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      return argv[i + 1];
    }
  }
  const char* env = std::getenv("MESHSEG_TEMP_DIR");
  return env ? env : ".";
}

std::string WriteFile(const std::string& dir, const std::string& name, const std::string& text)
{
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

struct ReadResult
{
  vtkSmartPointer<vtkPolyData> Mesh;
  bool Error = false;
  bool Warning = false;
  std::string Message;
};

ReadResult Read(vtkMeshSegOFFReader* reader, const std::string& path)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  const unsigned long e1 = reader->AddObserver(vtkCommand::ErrorEvent, observer);
  const unsigned long e2 = reader->AddObserver(vtkCommand::WarningEvent, observer);
  // Executive errors ("Algorithm ... returned failure") come through the executive.
  const unsigned long e3 = reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->SetFileName(path.c_str());
  reader->Modified();
  reader->Update();
  reader->RemoveObserver(e1);
  reader->RemoveObserver(e2);
  reader->GetExecutive()->RemoveObserver(e3);
  ReadResult r;
  r.Mesh = reader->GetOutput();
  r.Error = observer->GetError();
  r.Warning = observer->GetWarning();
  r.Message = observer->GetErrorMessage() + observer->GetWarningMessage();
  return r;
}

ReadResult Read(const std::string& path)
{
  vtkNew<vtkMeshSegOFFReader> reader;
  return Read(reader, path);
}

/// A random mesh with triangles, quads and pentagons, written as OFF with
/// comments, then read back: every coordinate bit and every face in order.
void TestRoundTrip(const std::string& dir)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> coord(-1e3, 1e3);
  std::uniform_int_distribution<int> size(3, 5);
  const int nv = 500, nf = 1200;
  std::vector<double> pts(3 * nv);
  for (double& x : pts)
  {
    x = coord(rng);
  }
  pts[0] = 1e-310; // a denormal survives the round trip
  std::vector<std::vector<vtkIdType>> faces(nf);
  std::uniform_int_distribution<int> vid(0, nv - 1);
  for (auto& f : faces)
  {
    f.resize(size(rng));
    for (auto& v : f)
    {
      v = vid(rng);
    }
  }
  std::ostringstream os;
  os.precision(17);
  os << "# leading comment\nOFF # header comment\n\n" << nv << " " << nf << " 0\n";
  for (int i = 0; i < nv; ++i)
  {
    os << pts[3 * i] << " " << pts[3 * i + 1] << " " << pts[3 * i + 2] << (i % 7 == 0 ? " # c\n" : "\n");
    if (i % 50 == 0)
    {
      os << "# a comment line between vertices\n\n";
    }
  }
  for (int f = 0; f < nf; ++f)
  {
    os << faces[f].size();
    for (auto v : faces[f])
    {
      os << " " << v;
    }
    os << (f % 5 == 0 ? " 0.5 0.2 0.1\n" : "\n"); // some faces carry a colour
  }
  const ReadResult r = Read(WriteFile(dir, "roundtrip.off", os.str()));
  CHECK(!r.Error && !r.Warning, "round trip reads cleanly: " << r.Message);
  CHECK(r.Mesh->GetNumberOfPoints() == nv, "point count");
  CHECK(r.Mesh->GetNumberOfCells() == nf, "cell count");
  CHECK(r.Mesh->GetNumberOfPolys() == nf, "all cells are polygons");
  CHECK(r.Mesh->GetPoints()->GetDataType() == VTK_DOUBLE, "points are double precision");
  if (r.Mesh->GetNumberOfPoints() == nv)
  {
    for (int i = 0; i < nv; ++i)
    {
      double p[3];
      r.Mesh->GetPoint(i, p);
      for (int k = 0; k < 3; ++k)
      {
        CHECK(p[k] == pts[3 * i + k], "coordinate " << i << "," << k << " is bit exact");
      }
    }
  }
  if (r.Mesh->GetNumberOfCells() == nf)
  {
    vtkNew<vtkIdList> ids;
    for (int f = 0; f < nf; ++f)
    {
      r.Mesh->GetCellPoints(f, ids);
      CHECK(ids->GetNumberOfIds() == static_cast<vtkIdType>(faces[f].size()), "face " << f << " size");
      for (vtkIdType k = 0; k < ids->GetNumberOfIds() && k < static_cast<vtkIdType>(faces[f].size()); ++k)
      {
        CHECK(ids->GetId(k) == faces[f][k], "face " << f << " vertex " << k << " in file order");
      }
    }
  }
}

/// Accepted variants: each has 4 vertices and 2 triangles (0 1 2), (0 2 3).
void TestVariants(const std::string& dir)
{
  const std::string body = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
  const std::vector<std::pair<std::string, std::string>> variants = {
    { "plain", "OFF\n4 2 0\n" + body },
    { "counts-on-header", "OFF 4 2 5\n" + body },
    { "no-header", "4 2 0\n" + body },
    { "no-edge-count", "OFF\n4 2\n" + body },
    { "crlf", "OFF\r\n4 2 0\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n3 0 1 2\r\n3 0 2 3\r\n" },
    { "coff", "COFF\n4 2 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n"
              "3 0 1 2\n3 0 2 3\n" },
    { "noff", "NOFF\n4 2 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n3 0 2 3\n" },
    { "stoff", "STOFF\n4 2 0\n0 0 0 0 0\n1 0 0 1 0\n1 1 0 1 1\n0 1 0 0 1\n3 0 1 2\n3 0 2 3\n" },
    { "noff-dim3", "nOFF\n3\n4 2 0\n" + body },
    { "comments", "# c\n\nOFF\n# c\n4 2 0 # counts\n\n0 0 0\n1 0 0 # v\n1 1 0\n0 1 0\n# faces\n3 0 1 2\n\n"
                  "3 0 2 3 # last\n# trailing comment\n" },
    { "tabs-and-exponents", "OFF\n4\t2\t0\n0e0 0 0\n1.0E+00 0 0\n1 1 0\n0 1 0\n3\t0 1 2\n3 0 2 3\n" },
  };
  for (const auto& v : variants)
  {
    const ReadResult r = Read(WriteFile(dir, "variant-" + v.first + ".off", v.second));
    CHECK(!r.Error && !r.Warning, "variant " << v.first << " reads cleanly: " << r.Message);
    CHECK(r.Mesh->GetNumberOfPoints() == 4, "variant " << v.first << " points");
    CHECK(r.Mesh->GetNumberOfCells() == 2, "variant " << v.first << " cells");
    if (r.Mesh->GetNumberOfCells() == 2)
    {
      vtkNew<vtkIdList> ids;
      r.Mesh->GetCellPoints(1, ids);
      CHECK(ids->GetNumberOfIds() == 3 && ids->GetId(0) == 0 && ids->GetId(1) == 2 && ids->GetId(2) == 3,
        "variant " << v.first << " second face");
      double p[3];
      r.Mesh->GetPoint(2, p);
      CHECK(p[0] == 1 && p[1] == 1 && p[2] == 0, "variant " << v.first << " third vertex");
    }
  }
  // An empty mesh (0 0 0) is valid and empty, without error.
  const ReadResult empty = Read(WriteFile(dir, "zero.off", "OFF\n0 0 0\n"));
  CHECK(!empty.Error && empty.Mesh->GetNumberOfPoints() == 0, "0-vertex file is valid and empty");
  // Data after the last face: a warning, the mesh itself is read.
  const ReadResult extra = Read(WriteFile(dir, "extra.off", "OFF\n4 2 0\n" + body + "3 1 2 3\n"));
  CHECK(!extra.Error && extra.Warning, "trailing data gives a warning");
  CHECK(extra.Mesh->GetNumberOfCells() == 2, "trailing data is not read as faces");
}

void TestMalformed(const std::string& dir)
{
  const std::string v4 = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
    { "empty", "" },
    { "only-comments", "# nothing\n\n# here\n" },
    { "garbage-header", "PLY\n4 2 0\n" + v4 + "3 0 1 2\n3 0 2 3\n" },
    { "binary", "OFF BINARY\n4 2 0\n" },
    { "four-d", "4OFF\n4 2 0\n" },
    { "ndim-2", "nOFF\n2\n4 2 0\n" },
    { "no-counts", "OFF\n" },
    { "one-count", "OFF\n4\n" + v4 },
    { "negative-vertices", "OFF\n-4 2 0\n" + v4 },
    { "negative-faces", "OFF\n4 -2 0\n" + v4 },
    { "non-numeric-count", "OFF\nfour 2 0\n" + v4 },
    { "non-numeric-edge-count", "OFF\n4 2 x\n" + v4 + "3 0 1 2\n3 0 2 3\n" },
    { "huge-count", "OFF\n99999999999 2 0\n" + v4 },
    { "truncated-vertices", "OFF\n4 2 0\n0 0 0\n1 0 0\n" },
    { "truncated-faces", "OFF\n4 2 0\n" + v4 + "3 0 1 2\n" },
    { "huge-count-truncated", "OFF\n1000000000 1000000000 0\n0 0 0\n" },
    { "two-coordinates", "OFF\n4 2 0\n0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n" },
    { "non-numeric-coordinate", "OFF\n4 2 0\n0 0 0\n1 zero 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n" },
    { "nan", "OFF\n4 2 0\n0 0 0\n1 nan 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n" },
    { "inf", "OFF\n4 2 0\n0 0 0\n1 0 inf\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n" },
    { "overflow", "OFF\n4 2 0\n0 0 0\n1 0 1e999\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n" },
    { "index-out-of-range", "OFF\n4 2 0\n" + v4 + "3 0 1 2\n3 0 2 4\n" },
    { "negative-index", "OFF\n4 2 0\n" + v4 + "3 0 1 2\n3 0 -2 3\n" },
    { "non-numeric-index", "OFF\n4 2 0\n" + v4 + "3 0 1 2\n3 0 b 3\n" },
    { "fractional-index", "OFF\n4 2 0\n" + v4 + "3 0 1 2\n3 0 2.5 3\n" },
    { "two-vertex-face", "OFF\n4 2 0\n" + v4 + "3 0 1 2\n2 0 2\n" },
    { "zero-vertex-face", "OFF\n4 2 0\n" + v4 + "3 0 1 2\n0\n" },
    { "short-face", "OFF\n4 2 0\n" + v4 + "3 0 1 2\n4 0 2 3\n" },
    { "non-numeric-face-size", "OFF\n4 2 0\n" + v4 + "3 0 1 2\nx 0 2 3\n" },
    // NUL bytes (binary data) inside numbers: not read as the digits before.
    { "nul-in-count", std::string("OFF\n4\0x 2 0\n", 12) + v4 + "3 0 1 2\n3 0 2 3\n" },
    { "nul-counts", std::string("\0\0 \0\0\n", 6) + v4 },
    { "nul-in-coordinate", std::string("OFF\n4 2 0\n0 0 0\n1\0z 0 0\n", 24) + "1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n" },
    { "nul-in-index", "OFF\n4 2 0\n" + v4 + "3 0 1 2\n" + std::string("3 0 2\0 3\n", 9) },
  };
  vtkNew<vtkMeshSegOFFReader> shared; // one reader for all: state must reset
  const std::string good = WriteFile(dir, "good.off", "OFF\n4 2 0\n" + v4 + "3 0 1 2\n3 0 2 3\n");
  for (const auto& b : bad)
  {
    const ReadResult r = Read(shared, WriteFile(dir, "bad-" + b.first + ".off", b.second));
    CHECK(r.Error, "malformed '" << b.first << "' gives an error");
    CHECK(r.Mesh->GetNumberOfPoints() == 0 && r.Mesh->GetNumberOfCells() == 0,
      "malformed '" << b.first << "' gives an empty output");
    CHECK(shared->GetErrorCode() != 0, "malformed '" << b.first << "' sets the error code");
    if (r.Error)
    {
      std::cout << "ok: " << b.first << ": " << r.Message.substr(0, r.Message.find('\n')) << "\n";
    }
    // The same reader then reads a good file.
    const ReadResult g = Read(shared, good);
    CHECK(!g.Error && g.Mesh->GetNumberOfCells() == 2, "reader recovers after '" << b.first << "'");
    CHECK(shared->GetErrorCode() == 0, "error code reset after '" << b.first << "'");
  }
  const ReadResult missing = Read(dir + "/does-not-exist.off");
  CHECK(missing.Error && missing.Mesh->GetNumberOfPoints() == 0, "missing file gives an error");
  vtkNew<vtkMeshSegOFFReader> noName;
  vtkNew<vtkTest::ErrorObserver> observer;
  noName->AddObserver(vtkCommand::ErrorEvent, observer);
  noName->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  noName->Update();
  CHECK(observer->GetError(), "no file name gives an error");

  CHECK(vtkMeshSegOFFReader::CanReadFile(good.c_str()) == 1, "CanReadFile on OFF");
  CHECK(vtkMeshSegOFFReader::CanReadFile((dir + "/bad-garbage-header.off").c_str()) == 0,
    "CanReadFile on non-OFF");
  CHECK(vtkMeshSegOFFReader::CanReadFile(nullptr) == 0, "CanReadFile(nullptr)");
}

/// ReadFromInputString: the same parsing from memory, errors naming the
/// input string, a new string re-executes, and off reads the file again.
void TestInputString(const std::string& dir)
{
  const std::string tet = "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  vtkNew<vtkMeshSegOFFReader> reader;
  CHECK(!reader->GetReadFromInputString() && reader->GetInputString().empty(), "defaults");
  reader->ReadFromInputStringOn();
  reader->SetInputString(tet);
  vtkNew<vtkTest::ErrorObserver> observer;
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->Update();
  CHECK(!observer->GetError(), "a string reads cleanly: " << observer->GetErrorMessage());
  CHECK(reader->GetOutput()->GetNumberOfPoints() == 4 && reader->GetOutput()->GetNumberOfPolys() == 4,
    "the tetrahedron from a string");

  reader->SetInputString("OFF\n4 4 6\n0 0 0\n");
  reader->Update();
  CHECK(observer->GetError(), "a truncated string gives an error");
  CHECK(observer->GetErrorMessage().find("input string") != std::string::npos,
    "the error names the input string: " << observer->GetErrorMessage());
  CHECK(reader->GetOutput()->GetNumberOfPoints() == 0 && reader->GetErrorCode() != 0,
    "a truncated string gives an empty output and an error code");
  observer->Clear();

  // Off: the file is read, whatever the string holds.
  reader->SetFileName(WriteFile(dir, "string-off.off", tet).c_str());
  reader->ReadFromInputStringOff();
  reader->Update();
  CHECK(!observer->GetError() && reader->GetOutput()->GetNumberOfPolys() == 4,
    "ReadFromInputString off reads the file");
}

void TestBundled()
{
  const char* data = std::getenv("MESHSEG_DATA_DIR");
  if (!data)
  {
    std::cout << "MESHSEG_DATA_DIR not set: bundled-mesh check skipped\n";
    return;
  }
  const ReadResult r = Read(std::string(data) + "/quadcube.off");
  CHECK(!r.Error && r.Mesh->GetNumberOfPoints() == 8 && r.Mesh->GetNumberOfCells() == 6, "quadcube");
  vtkNew<vtkIdList> ids;
  r.Mesh->GetCellPoints(3, ids);
  CHECK(ids->GetNumberOfIds() == 4 && ids->GetId(0) == 2 && ids->GetId(3) == 3, "quadcube face 3 is a quad");
  const ReadResult a = Read(std::string(data) + "/animal.off");
  CHECK(!a.Error && a.Mesh->GetNumberOfPoints() > 1000 && a.Mesh->GetNumberOfPolys() > 2000, "animal");
}
} // namespace

int TestOFFReader(int argc, char* argv[])
{
  const std::string dir = TempDir(argc, argv);
  TestRoundTrip(dir);
  TestVariants(dir);
  TestMalformed(dir);
  TestInputString(dir);
  TestBundled();
  if (MeshSegTestCheck::Failures())
  {
    std::cerr << MeshSegTestCheck::Failures() << " check(s) failed\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
