// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegLegacySizes.h"

#include "vtkMeshSegLegacyInput.h"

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
bool StartsWith(const std::string& text, const char* prefix)
{
  return text.compare(0, std::char_traits<char>::length(prefix), prefix) == 0;
}

std::string Upper(std::string text)
{
  std::transform(
    text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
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
            this->Input.Refuse(
              "its dataset's FIELD cannot be read, and VTK 9.2's vtkPolyDataReader crashes on such a field");
          }
          return false;
        }
      }
      else if (StartsWith(word, "points"))
      {
        if (!this->Input.Number(points) || !this->Input.Word(type) ||
          !this->Input.SkipArray("POINTS " + std::to_string(points) + " " + type, points, 3, type))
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
    return this->Attributes(count, point);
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
      std::string array;
      long long components = 0;
      long long tuples = 0;
      std::string type;
      if (!this->Input.Word(array))
      {
        return false;
      }
      if (array == "NULL_ARRAY")
      {
        continue;
      }
      if (!this->Input.Number(components) || !this->Input.Number(tuples) || !this->Input.Word(type) ||
        !this->Input.SkipArray("FIELD " + name + " array " + array, tuples, components, type))
      {
        return false;
      }
    }
    return true;
  }

  /// The attributes of `count` points (or cells) and what follows them.
  bool Attributes(long long count, bool point)
  {
    std::string word;
    while (this->Input.LowerWord(word))
    {
      std::string name;
      std::string type;
      int components = 0;
      const std::string data = point ? "POINT_DATA " : "CELL_DATA ";
      if (StartsWith(word, "point_data") || StartsWith(word, "cell_data"))
      {
        point = StartsWith(word, "point_data");
        if (!this->Input.Number(count))
        {
          return false;
        }
        continue;
      }
      if (StartsWith(word, "field"))
      {
        if (!this->Field())
        {
          return false;
        }
        continue;
      }
      if (StartsWith(word, "lookup_table"))
      {
        if (!this->Input.Word(name) || !this->Input.Number(components) ||
          !this->Input.SkipLookupTable("LOOKUP_TABLE " + name, components))
        {
          return false;
        }
        continue;
      }
      if (!this->Input.Word(name))
      {
        return false;
      }
      const std::string what = data + Upper(word) + " " + name;
      if (StartsWith(word, "scalars"))
      {
        if (!this->Scalars(what, count))
        {
          return false;
        }
        continue;
      }
      if (StartsWith(word, "color_scalars"))
      {
        if (!this->Input.Number(components) ||
          !this->Input.SkipArray(what, count, components, this->Input.IsBinary() ? "unsigned_char" : "float"))
        {
          return false;
        }
        continue;
      }
      if (StartsWith(word, "texture_coordinates"))
      {
        if (!this->Input.Number(components) || components < 1 || components > 3)
        {
          return false;
        }
      }
      else if (StartsWith(word, "vectors") || StartsWith(word, "normals"))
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
      else
      {
        return false;
      }
      if (!this->Input.Word(type) || !this->Input.SkipArray(what, count, components, type))
      {
        return false;
      }
    }
    return true;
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
      this->Input.SkipArray(what, count, components, type);
  }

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
  std::transform(type.begin(), type.end(), type.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!StartsWith(type, "ascii") && !StartsWith(type, "binary"))
  {
    return walk;
  }
  file.imbue(std::locale::classic());
  vtkMeshSegLegacyInput input(file, StartsWith(type, "binary"), size);
  walk.Complete = Sections(input, major).DataSet();
  walk.Problem = input.Problem;
  return walk;
}

//------------------------------------------------------------------------------
std::string Problem(const std::string& path)
{
  return Check(path).Problem;
}
}
