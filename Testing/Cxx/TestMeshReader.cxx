// SPDX-License-Identifier: BSD-3-Clause
// Tests vtkMeshSegMeshReader, the read path by extension: a tetrahedron in
// each of the six formats (and an upper-case extension, and binary STL with
// the right triangle count or 0) reads with its 4 points and 4 faces through
// the reader of its format; bad files give one error with the message and
// error code the header states and an empty output; after an error the same
// reader reads a good file; under MPI piece 0 reads the file and the other
// pieces are empty.
#include "vtkMeshSegMeshReader.h"

#include "MeshSegTestCheck.h"
#include "MeshSegTestMeshReader.h"

#include "vtkErrorCode.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

namespace
{
const char* const OFF = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const char* const PLY = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                        "property float z\nproperty float quality\nelement face 4\n"
                        "property list uchar int vertex_indices\nend_header\n"
                        "0 0 0 5\n1 0 0 6\n0 1 0 7\n0 0 1 8\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
const char* const OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
const char* const STL = "solid t\n"
                        "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
                        "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                        "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
                        "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
                        "endsolid t\n";

using namespace MeshSegTestMeshReader;

std::string Folder()
{
  return TestFolder("TestMeshReader");
}

std::string Write(const std::string& name, const std::string& text)
{
  return WriteFile(Folder() + "/" + name, text);
}

/// The tetrahedron as binary STL (little-endian floats): `count` in the
/// header (4 is right), then the 4 triangles.
std::string BinarySTL(std::uint32_t count)
{
  const float facets[4][12] = { { 0, 0, -1, 0, 0, 0, 0, 1, 0, 1, 0, 0 },
    { 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 }, { -1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0 },
    { 1, 1, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  std::string bytes(80, '\x01'); // not text, so VTK reads it as binary
  auto put = [&bytes](std::uint32_t v) {
    for (int b = 0; b < 4; ++b)
    {
      bytes += static_cast<char>((v >> (8 * b)) & 0xff);
    }
  };
  put(count);
  for (const auto& facet : facets)
  {
    for (const float x : facet)
    {
      std::uint32_t v;
      std::memcpy(&v, &x, sizeof(v));
      put(v);
    }
    bytes += std::string(2, '\0');
  }
  return bytes;
}

} // namespace

int TestMeshReader(int, char*[])
{
  // Every format, each by the reader of its extension.
  CheckTetrahedron(Write("tetra.off", OFF));
  CheckTetrahedron(Write("tetra.ply", PLY));
  CheckTetrahedron(Write("tetra.obj", OBJ));
  CheckTetrahedron(Write("tetra.stl", STL));
  CheckTetrahedron(Write("tetra-binary.stl", BinarySTL(4)));
  CheckTetrahedron(Write("tetra-binary-count0.stl", BinarySTL(0)));
  CheckTetrahedron(Write("tetra.vtp", VTP));
  CheckTetrahedron(Write("tetra.vtk", Legacy + LegacyFaces));
  CheckTetrahedron(Write("TETRA-UPPER.OFF", OFF));
  {
    // .off by vtkMeshSegOFFReader (double points), .ply by
    // vtkMeshSegPLYReader (an extra property kept as a point array).
    vtkNew<vtkMeshSegMeshReader> reader;
    Read(reader, Folder() + "/tetra.off");
    CHECK(reader->GetOutput()->GetPoints()->GetDataType() == VTK_DOUBLE, ".off: double points");
    Read(reader, Folder() + "/tetra.ply");
    vtkDataArray* quality = reader->GetOutput()->GetPointData()->GetArray("quality");
    CHECK(quality && quality->GetNumberOfTuples() == 4 && quality->GetTuple1(3) == 8.0,
      ".ply: the vertex property 'quality' is a point array");
  }

  // Bad files and names.
  const std::string folder = Folder();
  CheckRefused(folder + "/missing.off", "cannot open '" + folder + "/missing.off'",
    vtkErrorCode::CannotOpenFileError);
  std::filesystem::create_directories(folder + "/folder.off");
  CheckRefused(folder + "/folder.off", "cannot open", vtkErrorCode::CannotOpenFileError);
  CheckRefused(Write("mesh.xyz", OFF), "unknown mesh format '.xyz' of '" + folder + "/mesh.xyz' (known: .off .ply .obj .stl .vtp .vtk)",
    vtkErrorCode::UnrecognizedFileTypeError);
  CheckRefused(Write("no-extension", OFF), "unknown mesh format '.'", vtkErrorCode::UnrecognizedFileTypeError);
  CheckRefused(folder + "/missing.xyz", "unknown mesh format '.xyz'", vtkErrorCode::UnrecognizedFileTypeError);
  CheckRefused(Write("index.vtk", Legacy + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 7\n"),
    "cannot read '" + folder + "/index.vtk': Invalid mesh: polygon 3: point id 7 is outside 0..3",
    vtkErrorCode::FileFormatError);
  // vtkPolyDataReader's own errors: vtkGenericDataObjectReader, the .vtk
  // reader before, only printed those of the reader inside it.
  CheckRefused(Write("attribute.vtk", Legacy + LegacyFaces + "POINT_DATA 4\nBOGUS b float\n1 2 3 4\n"),
    "cannot read '" + folder + "/attribute.vtk': Unsupported point attribute type: bogus",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("image.vtk",
                 "# vtk DataFile Version 3.0\nimage\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 1 1\n"
                 "SPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 2\nSCALARS s float 1\nLOOKUP_TABLE default\n0 1\n"),
    "is a legacy VTK file but not polydata", vtkErrorCode::FileFormatError);
  CheckRefused(Write("cloud.ply",
                 "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                 "element range_grid 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 1 1\n0\n"),
    "has no faces: its elements are vertex (2), range_grid (1)", vtkErrorCode::FileFormatError);
  std::string badIndex = PLY;
  badIndex.replace(badIndex.rfind("3 1 2 3"), 7, "3 1 2 9");
  CheckRefused(Write("index.ply", badIndex), "Malformed PLY file", vtkErrorCode::FileFormatError);
  CheckRefused(Write("cut.off", std::string(OFF).substr(0, 40)), "Malformed OFF file",
    vtkErrorCode::FileFormatError);
  // VTK 9.2's vtkOBJReader crashes on texture indices without texture coordinates.
  const std::string textured = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1/1 3/1 2/1\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  CheckRefused(Write("texture.obj", textured),
    "the face at line 5 gives texture coordinate indices, but the file has no texture coordinates (vt)",
    vtkErrorCode::FileFormatError);
  std::string emptyTexture = textured;
  emptyTexture.replace(emptyTexture.find("f 1/1 3/1 2/1"), 13, "f 1 3/ 2");
  CheckRefused(Write("empty-texture.obj", emptyTexture),
    "the face at line 5 gives texture coordinate indices, but the file has no texture coordinates (vt)",
    vtkErrorCode::FileFormatError);
  {
    vtkNew<vtkMeshSegMeshReader> reader;
    const Errors errors = Read(reader, Write("texture-coordinates.obj", "vt 0 0\n" + textured));
    CHECK(errors.Count == 0 && reader->GetOutput()->GetNumberOfPolys() == 4,
      "an OBJ file with texture coordinates reads");
  }
  std::string nan = STL;
  nan.replace(nan.find("vertex 1 0 0"), 12, "vertex 1 nan 0");
  CheckRefused(Write("nan.stl", nan), "coordinate y is nan, not a finite number", vtkErrorCode::FileFormatError);
  // Binary STL: VTK's reader allocates for the header's count unchecked.
  CheckRefused(Write("count.stl", BinarySTL(0x7fffffff)),
    "the binary STL header announces 2147483647 triangles, but the file's 284 bytes hold 4",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("cut.stl", BinarySTL(4).substr(0, 233)),
    "the binary STL header announces 4 triangles, but the file's 233 bytes hold 2",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("short.stl", std::string(40, '\x01')),
    "a binary STL file starts with an 80-byte header and a 4-byte triangle count, but the file has 40 bytes",
    vtkErrorCode::FileFormatError);
  CheckRefused(Write("empty.stl", ""), "the file has 0 bytes", vtkErrorCode::FileFormatError);
  // A .vtp file whose points have 1 component (VTK 9.2 leaked the array).
  std::string components = VTP;
  components.replace(components.find(" NumberOfComponents=\"3\""), 23, "");
  CheckRefused(Write("components.vtp", components), "piece 0: the Points array has 1 components; points have 3",
    vtkErrorCode::FileFormatError);
  // The fuzzer's .vtp file whose offsets decode to garbage, for which VTK 9.2
  // allocated the last offset's connectivity (regressions/FuzzMeshReader/
  // vtp_offsets_unchecked_connectivity_size): refused for its cut points, and
  // with its points whole, for its offsets.
  const std::string fuzzed = "<?x?><VTKFile>\n<PolyData><Piece NumberOfPoints=\"4\" NumberOfPolys=\"2\">\n<Points>"
                             "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"binary\">MAAAAPw="
                             "</DataArray>\n</Points>\n<Polys>\n<DataArray type=\"Int32\" Name=\"connectivity\">M"
                             "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">"
                             "EAAAAAMAAAAGDatr</DataArray></Polys>\n</Piece>\n</PolyData>\n</VTKFile>";
  CheckRefused(Write("fuzzed-offsets.vtp", fuzzed),
    "piece 0: the Points array must hold 12 values (4 tuples of 3 components), but its data holds at most 0",
    vtkErrorCode::FileFormatError);
  std::string wholePoints = fuzzed;
  wholePoints.replace(wholePoints.find("MAAAAPw="), 8,
    "MAAAAAAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAAAAAACAPw==");
  CheckRefused(Write("fuzzed-offsets-whole-points.vtp", wholePoints),
    "piece 0: the Polys offsets end at 1806372102, so the connectivity array must hold 1806372102 values, but "
    "its data holds at most 1",
    vtkErrorCode::FileFormatError);
  {
    vtkNew<vtkMeshSegMeshReader> reader;
    const Errors errors = Read(reader, "");
    CHECK(errors.Count > 0 && reader->GetErrorCode() == vtkErrorCode::NoFileNameError, "no file name: an error");
  }

  // The same reader: an error, then a good file, then pieces.
  vtkNew<vtkMeshSegMeshReader> reader;
  Read(reader, folder + "/index.vtk");
  const Errors again = Read(reader, folder + "/tetra.vtk");
  CHECK(again.Count == 0 && reader->GetErrorCode() == vtkErrorCode::NoError &&
      reader->GetOutput()->GetNumberOfCells() == 4,
    "after an error the same reader reads a good file");
  const Errors other = Read(reader, folder + "/tetra.vtk", 1, 2);
  CHECK(other.Count == 0 && reader->GetOutput()->GetNumberOfPoints() == 0, "piece 1 of 2 is empty");
  Read(reader, folder + "/tetra.vtk", 0, 2);
  CHECK(reader->GetOutput()->GetNumberOfCells() == 4, "piece 0 of 2 is the whole mesh");

  return MeshSegTestCheck::Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
