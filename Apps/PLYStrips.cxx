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
#include <utility>

namespace meshsegapp
{
namespace
{
/// The type a PLY header names; false for a name it does not know.
bool ParseType(const std::string& t, PLYType& type)
{
  static const std::pair<const char*, PLYType> names[] = { { "char", PLYType::Int8 }, { "int8", PLYType::Int8 },
    { "uchar", PLYType::UInt8 }, { "uint8", PLYType::UInt8 }, { "short", PLYType::Int16 },
    { "int16", PLYType::Int16 }, { "ushort", PLYType::UInt16 }, { "uint16", PLYType::UInt16 },
    { "int", PLYType::Int32 }, { "int32", PLYType::Int32 }, { "uint", PLYType::UInt32 },
    { "uint32", PLYType::UInt32 }, { "float", PLYType::Float32 }, { "float32", PLYType::Float32 },
    { "double", PLYType::Float64 }, { "float64", PLYType::Float64 } };
  for (const auto& n : names)
  {
    if (t == n.first)
    {
      type = n.second;
      return true;
    }
  }
  return false;
}

/// Reads the values of a PLY file's data part one at a time, ascii or
/// binary, from `offset` bytes into `data` (which must outlive the reader).
class ValueReader
{
public:
  ValueReader(const std::string& data, std::size_t offset, const std::string& format)
    : Data(data)
    , Position(offset)
    , Ascii(format == "ascii")
    , Swap(format == "binary_big_endian")
  {
    if (this->Ascii)
    {
      this->Text.str(data.substr(offset));
    }
  }

  /// The next value of type `type`; false at the end of the data or on a
  /// value that is not a number.
  bool Next(PLYType type, double& value)
  {
    if (this->Ascii)
    {
      return static_cast<bool>(this->Text >> value);
    }
    switch (type)
    {
      case PLYType::Int8:
        return this->Binary<std::int8_t>(value);
      case PLYType::UInt8:
        return this->Binary<std::uint8_t>(value);
      case PLYType::Int16:
        return this->Binary<std::int16_t>(value);
      case PLYType::UInt16:
        return this->Binary<std::uint16_t>(value);
      case PLYType::Int32:
        return this->Binary<std::int32_t>(value);
      case PLYType::UInt32:
        return this->Binary<std::uint32_t>(value);
      case PLYType::Float32:
        return this->Binary<float>(value);
      case PLYType::Float64:
        return this->Binary<double>(value);
    }
    return false;
  }

private:
  template <class T>
  bool Binary(double& value)
  {
    if (this->Position + sizeof(T) > this->Data.size())
    {
      return false;
    }
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, this->Data.data() + this->Position, sizeof(T));
    this->Position += sizeof(T);
    if (this->Swap)
    {
      std::reverse(bytes, bytes + sizeof(T));
    }
    T x;
    std::memcpy(&x, bytes, sizeof(T));
    value = static_cast<double>(x);
    return true;
  }

  const std::string& Data;
  std::size_t Position;
  bool Ascii;
  bool Swap;
  std::istringstream Text;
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
      std::string type, countType;
      words >> type;
      if (type == "list")
      {
        p.List = true;
        words >> countType >> type;
      }
      words >> p.Name;
      if (header.Elements.empty() || p.Name.empty() || !ParseType(type, p.Type) ||
        (p.List && !ParseType(countType, p.CountType)))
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
  ValueReader values(data, header.DataOffset, header.Format);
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
        bool read = !p.List || values.Next(p.CountType, count);
        for (long long i = 0; read && i < static_cast<long long>(count); ++i)
        {
          double v = 0.0;
          read = values.Next(p.Type, v);
          if (!read)
          {
            break;
          }
          if (e.Name == "vertex" && !p.List)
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
        if (!read)
        {
          error = "'" + path + "': the data ends inside element '" + e.Name + "'";
          return nullptr;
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
