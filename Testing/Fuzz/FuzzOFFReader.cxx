// SPDX-License-Identifier: BSD-3-Clause
// Fuzz target: the bytes are an OFF file, read from memory by
// vtkMeshSegOFFReader (ReadFromInputString). A read either fails with an
// error, an error code and an empty output, or gives a mesh whose counts are
// the ones the file announces, whose cells are polygons with ids in range
// and whose coordinates are finite.
#include "FuzzReaderChecks.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkErrorCode.h"
#include "vtkMeshSegOFFReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
/// The vertex and face counts the text announces, found independently of the
/// reader: whitespace-separated tokens without `#` comments, an optional
/// keyword ending in OFF (followed by the dimension for nOFF), then the
/// counts. False when they cannot be found.
bool AnnouncedCounts(const std::string& text, long long& nv, long long& nf)
{
  std::vector<std::string> tokens;
  std::string token;
  bool comment = false;
  for (char c : text)
  {
    if (c == '\n')
    {
      comment = false;
    }
    if (comment || c == '#' || std::isspace(static_cast<unsigned char>(c)))
    {
      comment = comment || c == '#';
      if (!token.empty())
      {
        tokens.push_back(token);
        token.clear();
      }
      if (tokens.size() >= 4)
      {
        break;
      }
      continue;
    }
    token += c;
  }
  if (!token.empty())
  {
    tokens.push_back(token);
  }
  std::size_t at = 0;
  if (!tokens.empty() && tokens[0].size() >= 3 &&
    tokens[0].compare(tokens[0].size() - 3, 3, "OFF") == 0)
  {
    at = tokens[0].find('n') != std::string::npos ? 2 : 1;
  }
  if (tokens.size() < at + 2)
  {
    return false;
  }
  // The whole token must be the number (a NUL byte inside ends nothing).
  auto parse = [](const std::string& tok, long long& value) {
    char* end = nullptr;
    value = std::strtoll(tok.c_str(), &end, 10);
    return end == tok.c_str() + tok.size();
  };
  return parse(tokens[at], nv) && parse(tokens[at + 1], nf);
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = MeshSegFuzz::SilenceVTK();
  (void)quiet;
  const std::string text(reinterpret_cast<const char*>(data), size);

  vtkNew<vtkMeshSegOFFReader> reader;
  if (!MeshSegFuzz::ReadChecked(reader.GetPointer(), text))
  {
    return 0;
  }
  vtkPolyData* mesh = reader->GetOutput();

  long long nv = -1, nf = -1;
  MESHSEG_FUZZ_CHECK(AnnouncedCounts(text, nv, nf), "read, but the text announces no counts");
  const vtkIdType np = mesh->GetNumberOfPoints();
  MESHSEG_FUZZ_CHECK(np == nv, "the point count is not the announced one");
  MESHSEG_FUZZ_CHECK(mesh->GetNumberOfCells() == nf, "the cell count is not the announced one");
  MESHSEG_FUZZ_CHECK(mesh->GetNumberOfPolys() == nf, "a cell is not a polygon");
  if (np > 0)
  {
    MESHSEG_FUZZ_CHECK(mesh->GetPoints()->GetDataType() == VTK_DOUBLE, "points are not double");
  }
  MeshSegFuzz::CheckFinitePolygons(mesh);
  return 0;
}
