// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshSegWordScanner
 * @brief   Private to the legacy file checks (not wrapped, VTK-free): the
 *          blank-separated words of a stream, or its ints as `istream >>`
 *          reads them, read a block at a time, for passing over ascii data
 *          fast without storing it.
 *
 * Finish() puts the stream just after the last word or int read, where
 * `istream >>` would have left it.
 */
#ifndef vtkMeshSegWordScanner_h
#define vtkMeshSegWordScanner_h

#include <algorithm>
#include <cstdio>
#include <istream>
#include <limits>
#include <string>

class vtkMeshSegWordScanner
{
public:
  explicit vtkMeshSegWordScanner(std::istream& in)
    : In(in)
    , End(in.tellg())
    , BlockStart(End)
  {
  }

  /// The white space of `istream >>` in the C locale.
  static bool IsBlank(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

  /// Passes over the next word, keeping its first 32 characters in `text`
  /// when given; false at the end of the stream.
  bool Pass(std::string* text = nullptr)
  {
    if (text)
    {
      text->clear();
    }
    int c = this->Get();
    while (c != EOF && IsBlank(static_cast<char>(c)))
    {
      c = this->Advance();
    }
    if (c == EOF)
    {
      return false;
    }
    while (c != EOF && !IsBlank(static_cast<char>(c)))
    {
      if (text && text->size() < 32)
      {
        text->push_back(static_cast<char>(c));
      }
      c = this->Advance();
    }
    this->End = this->BlockStart + static_cast<std::streamoff>(this->At);
    return true;
  }

  /// The next int as `istream >> int` reads it in the C locale (blanks, a
  /// sign, digits up to the first other character); false where it fails.
  bool Int(long long& value)
  {
    int c = this->Get();
    while (c != EOF && IsBlank(static_cast<char>(c)))
    {
      c = this->Advance();
    }
    const bool negative = c == '-';
    if (c == '-' || c == '+')
    {
      c = this->Advance();
    }
    bool digits = false;
    value = 0;
    for (; c >= '0' && c <= '9'; c = this->Advance())
    {
      digits = true;
      value = std::min<long long>(value * 10 + (c - '0'), std::numeric_limits<int>::max() + 1LL);
    }
    this->End = this->BlockStart + static_cast<std::streamoff>(this->At);
    value = negative ? -value : value;
    return digits && value >= std::numeric_limits<int>::min() &&
      value <= std::numeric_limits<int>::max();
  }

  void Finish()
  {
    this->In.clear();
    this->In.seekg(this->End);
  }

private:
  int Get()
  {
    if (this->At == this->Length)
    {
      this->BlockStart += static_cast<std::streamoff>(this->Length);
      this->Length = static_cast<std::size_t>(
        std::max<std::streamsize>(this->In.read(this->Block, sizeof(this->Block)).gcount(), 0));
      this->At = 0;
    }
    return this->At < this->Length ? static_cast<unsigned char>(this->Block[this->At]) : EOF;
  }

  int Advance()
  {
    ++this->At;
    return this->Get();
  }

  std::istream& In;
  std::streamoff End;        ///< just after the last word passed
  std::streamoff BlockStart; ///< where Block starts in the stream
  char Block[1 << 16];
  std::size_t At = 0;
  std::size_t Length = 0;
};

#endif
