// SPDX-License-Identifier: BSD-3-Clause
#include "PLYStrips.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace meshsegapp
{
namespace
{
/// Size in bytes of a PLY value type; 0 when unknown.
int TypeSize(const std::string& t)
{
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
  {
    return 1;
  }
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
  {
    return 2;
  }
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
  {
    return 4;
  }
  if (t == "double" || t == "float64")
  {
    return 8;
  }
  return 0;
}

/// Reads values of the file's data part one at a time, ascii or binary.
class ValueReader
{
public:
  ValueReader(std::string data, const std::string& format)
    : Data(std::move(data))
    , Ascii(format == "ascii")
    , Swap(format == "binary_big_endian")
    , Text(Ascii ? Data : std::string())
  {
  }

  /// The next value of type `type`; false at the end of the data or on a
  /// value that is not a number.
  bool Next(const std::string& type, double& value)
  {
    if (this->Ascii)
    {
      return static_cast<bool>(this->Text >> value);
    }
    const int size = TypeSize(type);
    if (size == 0 || this->Position + size > this->Data.size())
    {
      return false;
    }
    unsigned char bytes[8];
    std::memcpy(bytes, this->Data.data() + this->Position, size);
    this->Position += size;
    if (this->Swap)
    {
      std::reverse(bytes, bytes + size);
    }
    value = Decode(type, bytes);
    return true;
  }

private:
  static double Decode(const std::string& t, const unsigned char* b)
  {
    const auto as = [b](auto x) {
      std::memcpy(&x, b, sizeof(x));
      return static_cast<double>(x);
    };
    if (t == "char" || t == "int8")
      return as(std::int8_t());
    if (t == "uchar" || t == "uint8")
      return as(std::uint8_t());
    if (t == "short" || t == "int16")
      return as(std::int16_t());
    if (t == "ushort" || t == "uint16")
      return as(std::uint16_t());
    if (t == "int" || t == "int32")
      return as(std::int32_t());
    if (t == "uint" || t == "uint32")
      return as(std::uint32_t());
    if (t == "float" || t == "float32")
      return as(float());
    return as(double());
  }

  std::string Data;
  bool Ascii;
  bool Swap;
  std::istringstream Text;
  std::size_t Position = 0;
};
}

const PLYElement* PLYHeader::Find(const std::string& name) const
{
  for (const PLYElement& e : this->Elements)
  {
    if (e.Name == name)
    {
      return &e;
    }
  }
  return nullptr;
}

std::string PLYHeader::Describe() const
{
  std::string s;
  for (const PLYElement& e : this->Elements)
  {
    s += (s.empty() ? "" : ", ") + e.Name + " (" + std::to_string(e.Count) + ")";
  }
  return s.empty() ? "none" : s;
}

bool ReadPLYHeader(const std::string& path, PLYHeader& header, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
  {
    error = "'" + path + "' is not a PLY file (it does not start with 'ply')";
    return false;
  }
  header = PLYHeader();
  while (std::getline(in, line))
  {
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "end_header")
    {
      header.DataOffset = static_cast<std::size_t>(in.tellg());
      if (header.Format.empty())
      {
        error = "'" + path + "': the PLY header has no format line";
        return false;
      }
      return true;
    }
    if (word == "format")
    {
      words >> header.Format;
      if (header.Format != "ascii" && header.Format != "binary_little_endian" &&
        header.Format != "binary_big_endian")
      {
        error = "'" + path + "': unknown PLY format '" + header.Format + "'";
        return false;
      }
    }
    else if (word == "element")
    {
      PLYElement e;
      if (!(words >> e.Name >> e.Count) || e.Count < 0)
      {
        error = "'" + path + "': malformed PLY line '" + line + "'";
        return false;
      }
      header.Elements.push_back(e);
    }
    else if (word == "property")
    {
      PLYProperty p;
      words >> p.Type;
      if (p.Type == "list")
      {
        words >> p.CountType >> p.Type;
      }
      words >> p.Name;
      if (header.Elements.empty() || p.Name.empty() || TypeSize(p.Type) == 0 ||
        (!p.CountType.empty() && TypeSize(p.CountType) == 0))
      {
        error = "'" + path + "': malformed or unsupported PLY property '" + line + "'";
        return false;
      }
      header.Elements.back().Properties.push_back(p);
    }
  }
  error = "'" + path + "': the PLY header has no end_header line";
  return false;
}

vtkSmartPointer<vtkPolyData> ReadPLYTriangleStrips(const std::string& path, const PLYHeader& header, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (data.size() < header.DataOffset)
  {
    error = "'" + path + "': the file ends in its header";
    return nullptr;
  }
  const PLYElement* vertex = header.Find("vertex");
  if (!vertex)
  {
    error = "'" + path + "' has no vertex element (elements: " + header.Describe() + ")";
    return nullptr;
  }
  ValueReader values(data.substr(header.DataOffset), header.Format);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  std::vector<long long> strip;
  const auto endStrip = [&]() {
    for (std::size_t k = 0; k + 2 < strip.size(); ++k)
    {
      long long t[3] = { strip[k], strip[k + 1], strip[k + 2] };
      if (k % 2 == 1)
      {
        std::swap(t[0], t[1]);
      }
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      {
        continue; // a join between strips
      }
      const vtkIdType ids[3] = { t[0], t[1], t[2] };
      triangles->InsertNextCell(3, ids);
    }
    strip.clear();
  };
  for (const PLYElement& e : header.Elements)
  {
    for (long long item = 0; item < e.Count; ++item)
    {
      double xyz[3] = { 0.0, 0.0, 0.0 };
      for (const PLYProperty& p : e.Properties)
      {
        double count = 1.0;
        if (!p.CountType.empty() && !values.Next(p.CountType, count))
        {
          error = "'" + path + "': the data ends inside element '" + e.Name + "'";
          return nullptr;
        }
        for (long long i = 0; i < static_cast<long long>(count); ++i)
        {
          double v = 0.0;
          if (!values.Next(p.Type, v))
          {
            error = "'" + path + "': the data ends inside element '" + e.Name + "'";
            return nullptr;
          }
          if (e.Name == "vertex" && p.CountType.empty())
          {
            const int axis = p.Name == "x" ? 0 : p.Name == "y" ? 1 : p.Name == "z" ? 2 : -1;
            if (axis >= 0)
            {
              xyz[axis] = v;
            }
          }
          else if (e.Name == "tristrips" && (p.Name == "vertex_indices" || p.Name == "vertex_index"))
          {
            const long long id = static_cast<long long>(v);
            if (id < 0)
            {
              endStrip();
            }
            else if (id >= vertex->Count)
            {
              error = "'" + path + "': a triangle strip uses vertex " + std::to_string(id) + " of " +
                std::to_string(vertex->Count);
              return nullptr;
            }
            else
            {
              strip.push_back(id);
            }
          }
        }
        if (e.Name == "tristrips")
        {
          endStrip(); // a list ends its last strip
        }
      }
      if (e.Name == "vertex")
      {
        points->InsertNextPoint(xyz);
      }
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  return mesh;
}
}
