// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegLegacySizes.h"

#include "vtkMeshSegLegacyInput.h"
#include "vtkMeshSegLegacyTypes.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <locale>

namespace vtkMeshSegLegacySizes
{
namespace
{
using vtkMeshSegLegacyTypes::StartsWith;

std::string Upper(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

/// vtkPolyDataReader's walk over the sections after the header. Each
/// method returns false when the walk ends: a section refused (the input's
/// Problem) or the file no longer read by VTK either.
class Sections
{
public:
  Sections(vtkMeshSegLegacyInput& input, int majorVersion)
    : Input(input)
    , MajorVersion(majorVersion)
  {
  }

  /// DATASET POLYDATA and its geometry, or attributes without geometry.
  bool DataSet()
  {
    std::string word;
    if (!this->Input.LowerWord(word))
    {
      return false;
    }
    if (!StartsWith(word, "dataset"))
    {
      return this->AttributesAfter(word);
    }
    if (!this->Input.LowerWord(word) || !StartsWith(word, "polydata"))
    {
      return false;
    }
    while (this->Input.LowerWord(word))
    {
      const char* const cells[] = { "vertices", "lines", "polygons", "triangle_strips" };
      bool isCells = false;
      for (const char* kind : cells)
      {
        isCells = isCells || StartsWith(word, kind);
      }
      long long points = 0;
      std::string type;
      if (StartsWith(word, "field"))
      {
        // vtkPolyDataReader deletes the field it failed to read (SIGSEGV).
        if (!this->Field())
        {
          if (this->Input.Problem.empty())
          {
            this->Input.Refuse("its dataset's FIELD cannot be read, and VTK 9.2's "
                               "vtkPolyDataReader crashes on such a field");
          }
          return false;
        }
      }
      else if (StartsWith(word, "points"))
      {
        // Past points of a type it does not know, VTK reads on: their data
        // as keywords.
        if (!this->Input.Number(points) || !this->Input.Word(type))
        {
          return false;
        }
        const std::string what = "POINTS " + std::to_string(points) + " " + type;
        if (vtkMeshSegLegacyInput::IsKnownType(type) &&
          (!this->Input.CheckNumeric(what, type) || !this->Input.SkipArray(what, points, 3, type)))
        {
          return false;
        }
      }
      else if (isCells)
      {
        if (!this->Cells(word))
        {
          return false;
        }
      }
      else
      {
        return this->AttributesAfter(word);
      }
    }
    return true;
  }

private:
  /// POINT_DATA or CELL_DATA (in `word`) and the attributes after it.
  bool AttributesAfter(const std::string& word)
  {
    long long count = 0;
    const bool point = StartsWith(word, "point_data");
    if ((!point && !StartsWith(word, "cell_data")) || !this->Input.Number(count))
    {
      return false;
    }
    return this->Attributes(count, point, 1);
  }

  bool Cells(const std::string& kind)
  {
    const std::string keyword = Upper(kind);
    long long first = 0;
    long long second = 0;
    if (!this->Input.Number(first) || !this->Input.Number(second))
    {
      return false;
    }
    const std::string what = keyword + " " + std::to_string(first) + " " + std::to_string(second);
    if (this->MajorVersion < 5)
    {
      return this->Input.SkipLegacyCells(what, second);
    }
    if (first < 1)
    {
      return true;
    }
    std::string word;
    std::string type;
    return this->Input.LowerWord(word) && word == "offsets" && this->Input.Word(type) &&
      this->Input.SkipArray(what + " OFFSETS", first, 1, type) && this->Input.LowerWord(word) &&
      word == "connectivity" && this->Input.Word(type) &&
      this->Input.SkipArray(what + " CONNECTIVITY", second, 1, type);
  }

  /// FIELD NAME N and its N arrays.
  bool Field()
  {
    std::string name;
    int arrays = 0;
    if (!this->Input.Word(name) || !this->Input.Number(arrays))
    {
      return false;
    }
    if (!this->Input.CheckCount("FIELD " + name, arrays, "arrays"))
    {
      return false;
    }
    for (int a = 0; a < arrays; ++a)
    {
      // VTK reads an array's name, sizes and type unchecked, and past one
      // that fails, reads the array with what it had: a stale type, and a
      // size of 0 or the largest.
      const std::string header = "the header of array " + std::to_string(a) + " of FIELD " + name +
        " does not read, and VTK 9.2 reads on with what it failed to read";
      std::string array;
      long long components = 0;
      long long tuples = 0;
      std::string type;
      if (!this->Input.Word(array))
      {
        return this->Input.Refuse(header);
      }
      if (array == "NULL_ARRAY")
      {
        continue;
      }
      if (!this->Input.Number(components) || !this->Input.Number(tuples) || !this->Input.Word(type))
      {
        return this->Input.Refuse(header);
      }
      if (!this->Input.SkipArray("FIELD " + name + " array " + array, tuples, components, type))
      {
        return false;
      }
    }
    return true;
  }

  /// The attributes of `count` points (or cells), as ReadPointData (or
  /// ReadCellData) reads them: up to the end of the file, or up to an
  /// attribute it cannot read, which ends this level. CELL_DATA among point
  /// attributes (POINT_DATA among cell ones) is read a level deeper, and this
  /// level goes on after it, whatever became of it.
  bool Attributes(long long count, bool point, int depth)
  {
    // VTK goes a call deeper for each level; its stack overflows after
    // thousands, where files written by VTK have two.
    if (depth > 256)
    {
      return this->Input.Refuse(
        "the file switches between POINT_DATA and CELL_DATA more than 256 times, and VTK "
        "9.2's vtkPolyDataReader reads each switch a call deeper, until its stack overflows");
    }
    std::string word;
    while (this->Input.LowerWord(word))
    {
      long long inner = 0;
      if (!StartsWith(word, point ? "cell_data" : "point_data"))
      {
        if (!this->Attribute(word, count, point))
        {
          this->Understood = false;
          return false;
        }
      }
      else if (!this->Input.Number(inner) ||
        (!this->Attributes(inner, !point, depth + 1) && !this->Input.Problem.empty()))
      {
        return false;
      }
    }
    return true;
  }

  /// The attribute of keyword `word` of `count` points (or cells).
  bool Attribute(const std::string& word, long long count, bool point)
  {
    std::string name;
    int components = 0;
    if (StartsWith(word, "field"))
    {
      return this->Field();
    }
    if (StartsWith(word, "lookup_table"))
    {
      return this->Input.Word(name) && this->Input.Number(components) &&
        this->Input.SkipLookupTable("LOOKUP_TABLE " + name, components);
    }
    // Known keywords only: VTK reads nothing after one it does not know.
    const bool scalars = StartsWith(word, "scalars");
    const bool colours = StartsWith(word, "color_scalars");
    const bool coordinates = StartsWith(word, "texture_coordinates");
    if (StartsWith(word, "vectors") || StartsWith(word, "normals"))
    {
      components = 3;
    }
    else if (StartsWith(word, "tensors"))
    {
      components = StartsWith(word, "tensors6") ? 6 : 9;
    }
    else if (StartsWith(word, "global_ids") || StartsWith(word, "pedigree_ids") ||
      (point && StartsWith(word, "edge_flags")))
    {
      components = 1;
    }
    else if (!scalars && !colours && !coordinates)
    {
      return false;
    }
    if (!this->Input.Word(name))
    {
      return false;
    }
    const std::string what = (point ? "POINT_DATA " : "CELL_DATA ") + Upper(word) + " " + name;
    if (scalars)
    {
      return this->Scalars(what, count);
    }
    if (colours)
    {
      return this->Input.Number(components) &&
        this->Input.SkipArray(
          what, count, components, this->Input.IsBinary() ? "unsigned_char" : "float");
    }
    if (coordinates && (!this->Input.Number(components) || components < 1 || components > 3))
    {
      return false;
    }
    // Pedigree ids and edge flags may be strings; the others must be numbers.
    std::string type;
    const bool anyType = StartsWith(word, "pedigree_ids") || StartsWith(word, "edge_flags");
    return this->Input.Word(type) && (anyType || this->Input.CheckNumeric(what, type)) &&
      this->Input.SkipArray(what, count, components, type);
  }

  /// SCALARS NAME TYPE [COMPONENTS] LOOKUP_TABLE TABLE and its data.
  bool Scalars(const std::string& what, long long count)
  {
    std::string type;
    std::string key;
    int components = 1;
    if (!this->Input.Word(type) || !this->Input.LowerWord(key))
    {
      return false;
    }
    if (key != "lookup_table")
    {
      // As atoi reads it.
      components = static_cast<int>(std::strtol(key.c_str(), nullptr, 10));
      if (components < 1 || !this->Input.LowerWord(key))
      {
        return false;
      }
    }
    std::string table;
    return key == "lookup_table" && this->Input.Word(table) &&
      this->Input.CheckNumeric(what, type) && this->Input.SkipArray(what, count, components, type);
  }

public:
  /// Whether every level of attributes read to its end.
  bool Understood = true;

private:
  vtkMeshSegLegacyInput& Input;
  int MajorVersion;
};
} // namespace

//------------------------------------------------------------------------------
Walk Check(const std::string& path)
{
  Walk walk;
  std::ifstream file(path, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  std::string line;
  if (ec || !std::getline(file, line) || !StartsWith(line, "# vtk DataFile Version"))
  {
    return walk;
  }
  int major = 0;
  int minor = 0;
  if (std::sscanf(line.c_str() + 22, "%d.%d", &major, &minor) != 2)
  {
    major = 0;
  }
  std::string type;
  if (!std::getline(file, line) || !(file >> std::setw(255) >> type))
  {
    return walk;
  }
  std::transform(
    type.begin(), type.end(), type.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!StartsWith(type, "ascii") && !StartsWith(type, "binary"))
  {
    return walk;
  }
  file.imbue(std::locale::classic());
  vtkMeshSegLegacyInput input(file, StartsWith(type, "binary"), size);
  Sections sections(input, major);
  walk.Complete = sections.DataSet() && sections.Understood;
  walk.Problem = input.Problem;
  return walk;
}

//------------------------------------------------------------------------------
std::string Problem(const std::string& path)
{
  return Check(path).Problem;
}
}
