// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshSegXMLPolyDataReader.h"

#include "vtkDataArray.h"
#include "vtkDataCompressor.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkVariant.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

#include <cstdint>
#include <cstring>
#include <istream>
#include <limits>

vtkStandardNewMacro(vtkMeshSegXMLPolyDataReader);

//------------------------------------------------------------------------------
vtkMeshSegXMLArrayData::FileLayout vtkMeshSegXMLPolyDataReader::FindLayout()
{
  vtkMeshSegXMLArrayData::FileLayout layout;
  vtkXMLDataElement* root = this->XMLParser ? this->XMLParser->GetRootElement() : nullptr;
  if (!this->Stream || !root)
  {
    return layout;
  }
  layout.Stream = this->Stream;
  this->Stream->clear();
  this->Stream->seekg(0, std::ios::end);
  const std::streamoff end = this->Stream->tellg();
  layout.FileSize = end > 0 ? static_cast<std::uint64_t>(end) : 0;
  const char* headerType = root->GetAttribute("header_type");
  layout.HeaderWordSize = headerType && std::strcmp(headerType, "UInt64") == 0 ? 8 : 4;
  const char* byteOrder = root->GetAttribute("byte_order");
#ifdef VTK_WORDS_BIGENDIAN
  layout.BigEndian = !byteOrder || std::strcmp(byteOrder, "BigEndian") == 0;
#else
  layout.BigEndian = byteOrder && std::strcmp(byteOrder, "BigEndian") == 0;
#endif
  layout.AppendedDataPosition = this->XMLParser->GetAppendedDataPosition();
  vtkXMLDataElement* appended = root->FindNestedElementWithName("AppendedData");
  const char* encoding = appended ? appended->GetAttribute("encoding") : nullptr;
  layout.AppendedBase64 = !encoding || std::strcmp(encoding, "raw") != 0;
  vtkDataCompressor* compressor = this->XMLParser->GetCompressor();
  layout.MaxExpansion =
    compressor ? vtkMeshSegXMLArrayData::MaxExpansion(compressor->GetClassName()) : 0;
  return layout;
}

//------------------------------------------------------------------------------
bool vtkMeshSegXMLPolyDataReader::CheckComponents(
  vtkXMLDataElement* element, const std::string& what)
{
  // Creating an array, VTK allocates a tuple of doubles for its components.
  int components = 1;
  element->GetScalarAttribute("NumberOfComponents", components);
  if (this->Layout.Stream && components > 0 &&
    static_cast<std::uint64_t>(components) > this->Layout.FileSize)
  {
    vtkErrorMacro(<< what << " has " << components << " components, more than the file's "
                  << this->Layout.FileSize << " bytes");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegXMLPolyDataReader::CheckArray(
  vtkXMLDataElement* element, vtkIdType tuples, const std::string& what)
{
  if (!this->CheckComponents(element, what))
  {
    return false;
  }
  if (!this->Layout.Stream || tuples <= 0)
  {
    return true;
  }
  // VTK refuses an array of a type it does not know before it allocates.
  auto array = vtk::TakeSmartPointer(this->CreateArray(element));
  if (!array)
  {
    return true;
  }
  const std::uint64_t components = static_cast<std::uint64_t>(array->GetNumberOfComponents());
  const std::uint64_t count = static_cast<std::uint64_t>(tuples);
  const std::uint64_t values = count > std::numeric_limits<std::uint64_t>::max() / components
    ? std::numeric_limits<std::uint64_t>::max()
    : count * components;
  // A string takes at least one byte (its terminator), or one ascii word.
  const int valueSize = vtkDataArray::SafeDownCast(array) ? array->GetDataTypeSize() : 1;
  const vtkMeshSegXMLArrayData::Capacity capacity =
    vtkMeshSegXMLArrayData::Of(element, static_cast<std::uint64_t>(valueSize), this->Layout);
  if (!capacity.Problem.empty())
  {
    vtkErrorMacro(<< what << " cannot be read: " << capacity.Problem);
    return false;
  }
  if (values > capacity.Values)
  {
    const std::string shape = components > 1
      ? " (" + std::to_string(tuples) + " tuples of " + std::to_string(components) + " components)"
      : std::string();
    vtkErrorMacro(<< what << " must hold " << values << " values" << shape
                  << ", but its data holds at most " << capacity.Values);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkMeshSegXMLPolyDataReader::CheckCells(
  vtkXMLDataElement* cells, vtkIdType count, const char* kind)
{
  const std::string where = "piece " + std::to_string(this->Piece) + ": the " + kind;
  vtkXMLDataElement* eOffsets = cells ? this->FindDataArrayWithName(cells, "offsets") : nullptr;
  vtkXMLDataElement* eConnectivity =
    cells ? this->FindDataArrayWithName(cells, "connectivity") : nullptr;
  // VTK reads the offsets first, then looks for the connectivity; without
  // these arrays, or with offsets it cannot read, it refuses the cells before
  // it allocates their connectivity.
  if (!this->Layout.Stream || count <= 0 || !eOffsets)
  {
    return true;
  }
  if (!this->CheckArray(eOffsets, count, where + " offsets array"))
  {
    return false;
  }
  if (!eConnectivity)
  {
    return true;
  }
  auto offsets = vtk::TakeSmartPointer(vtkDataArray::SafeDownCast(this->CreateArray(eOffsets)));
  if (!offsets || offsets->GetNumberOfComponents() != 1)
  {
    return true;
  }
  offsets->SetNumberOfTuples(count);
  if (!this->ReadArrayValues(eOffsets, 0, offsets, 0, count))
  {
    return true;
  }
  double end = 0;
  for (vtkIdType i = 0; i < count; ++i)
  {
    const double offset = offsets->GetComponent(i, 0);
    if (!(offset >= end))
    {
      const std::string after =
        i > 0 ? " after " + offsets->GetVariantValue(i - 1).ToString() : std::string();
      vtkErrorMacro(<< where << " offsets must not decrease from 0, but offset " << i << " is "
                    << offsets->GetVariantValue(i).ToString() << after);
      return false;
    }
    end = offset;
  }
  const std::string last = offsets->GetVariantValue(count - 1).ToString();
  if (!this->CheckComponents(eConnectivity, where + " connectivity array"))
  {
    return false;
  }
  auto connectivity = vtk::TakeSmartPointer(this->CreateArray(eConnectivity));
  if (!connectivity)
  {
    return true;
  }
  const vtkMeshSegXMLArrayData::Capacity capacity = vtkMeshSegXMLArrayData::Of(
    eConnectivity, static_cast<std::uint64_t>(connectivity->GetDataTypeSize()), this->Layout);
  if (!capacity.Problem.empty())
  {
    vtkErrorMacro(<< where << " connectivity array cannot be read: " << capacity.Problem);
    return false;
  }
  if (end > static_cast<double>(capacity.Values))
  {
    vtkErrorMacro(<< where << " offsets end at " << last << ", so the connectivity array must hold "
                  << last << " values, but its data holds at most " << capacity.Values);
    return false;
  }
  vtkIdType announced = 0;
  if (eConnectivity->GetScalarAttribute("NumberOfTuples", announced) &&
    static_cast<double>(announced) != end)
  {
    vtkErrorMacro(<< where << " connectivity array announces NumberOfTuples " << announced
                  << ", but the offsets end at " << last);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkMeshSegXMLPolyDataReader::ReadPrimaryElement(vtkXMLDataElement* ePrimary)
{
  this->Layout = this->FindLayout();
  for (int i = 0; i < ePrimary->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* fieldData = ePrimary->GetNestedElement(i);
    if (std::strcmp(fieldData->GetName(), "FieldData") != 0)
    {
      continue;
    }
    for (int a = 0; a < fieldData->GetNumberOfNestedElements(); ++a)
    {
      vtkXMLDataElement* array = fieldData->GetNestedElement(a);
      const char* name = array->GetAttribute("Name");
      vtkIdType tuples = 0;
      array->GetScalarAttribute("NumberOfTuples", tuples);
      if (!this->CheckArray(
            array, tuples, std::string("the field data array '") + (name ? name : "") + "'"))
      {
        return 0;
      }
    }
  }
  return this->Superclass::ReadPrimaryElement(ePrimary);
}

//------------------------------------------------------------------------------
int vtkMeshSegXMLPolyDataReader::ReadPiece(vtkXMLDataElement* ePiece)
{
  if (!this->Superclass::ReadPiece(ePiece))
  {
    return 0;
  }
  const int piece = this->Piece;
  const std::string where = "piece " + std::to_string(piece) + ": the ";
  vtkXMLDataElement* points = this->PointElements ? this->PointElements[piece] : nullptr;
  for (int i = 0; points && i < points->GetNumberOfNestedElements(); ++i)
  {
    int components = 1;
    points->GetNestedElement(i)->GetScalarAttribute("NumberOfComponents", components);
    if (components != 3)
    {
      vtkErrorMacro("piece " << piece << ": the Points array has " << components
                             << " components; points have 3");
      return 0;
    }
    if (!this->CheckArray(
          points->GetNestedElement(i), this->NumberOfPoints[piece], where + "Points array"))
    {
      return 0;
    }
  }
  // The piece's cells, summed without overflow (VTK's own sum may wrap).
  const vtkIdType most = std::numeric_limits<vtkIdType>::max();
  vtkIdType cells = 0;
  for (const vtkIdType count : { this->NumberOfVerts[piece], this->NumberOfLines[piece],
         this->NumberOfStrips[piece], this->NumberOfPolys[piece] })
  {
    cells = count <= 0 ? cells : (cells > most - count ? most : cells + count);
  }
  struct Attributes
  {
    vtkXMLDataElement* Element;
    vtkIdType Tuples;
    const char* Kind;
  };
  for (const Attributes& data :
    { Attributes{ this->PointDataElements[piece], this->NumberOfPoints[piece], "point" },
      Attributes{ this->CellDataElements[piece], cells, "cell" } })
  {
    for (int a = 0; data.Element && a < data.Element->GetNumberOfNestedElements(); ++a)
    {
      vtkXMLDataElement* array = data.Element->GetNestedElement(a);
      const char* name = array->GetAttribute("Name");
      if (!this->CheckArray(
            array, data.Tuples, where + data.Kind + " data array '" + (name ? name : "") + "'"))
      {
        return 0;
      }
    }
  }
  const bool cellsFit =
    this->CheckCells(this->VertElements[piece], this->NumberOfVerts[piece], "Verts") &&
    this->CheckCells(this->LineElements[piece], this->NumberOfLines[piece], "Lines") &&
    this->CheckCells(this->StripElements[piece], this->NumberOfStrips[piece], "Strips") &&
    this->CheckCells(this->PolyElements[piece], this->NumberOfPolys[piece], "Polys");
  if (this->Stream)
  {
    this->Stream->clear();
  }
  return cellsFit ? 1 : 0;
}
