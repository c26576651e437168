// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/OFFFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace meshseg
{
namespace
{
/// Line-oriented tokenizer over an OFF file: strips `#` comments and skips
/// blank lines; remembers the line number for error messages. The tokens
/// are views into the current line, valid until the next call.
class OFFLines
{
public:
  explicit OFFLines(std::istream& in)
    : In(in)
  {
  }

  /// Next non-empty line (comment stripped) split into tokens at white
  /// space (as the C locale's isspace, which `istream >>` uses); false at EOF.
  bool Next(std::vector<std::string_view>& tokens)
  {
    while (std::getline(this->In, this->Line))
    {
      ++this->LineNumber;
      std::string_view rest(this->Line);
      rest = rest.substr(0, rest.find('#'));
      tokens.clear();
      std::size_t at = 0;
      while (at < rest.size())
      {
        while (at < rest.size() && IsSpace(rest[at]))
        {
          ++at;
        }
        const std::size_t start = at;
        while (at < rest.size() && !IsSpace(rest[at]))
        {
          ++at;
        }
        if (at > start)
        {
          tokens.push_back(rest.substr(start, at - start));
        }
      }
      if (!tokens.empty())
      {
        return true;
      }
    }
    return false;
  }

  long long LineNumber = 0;

private:
  static bool IsSpace(char c)
  {
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
  }

  std::istream& In;
  std::string Line;
};

/// strtoll's reading of a whole token in base 10 (an optional sign, then
/// digits), without its cost.
bool ParseInteger(std::string_view tok, long long& value)
{
  if (!tok.empty() && tok[0] == '+')
  {
    tok.remove_prefix(1);
    if (!tok.empty() && tok[0] == '-')
    {
      return false; // "+-5": strtoll reads no number there either
    }
  }
  if (tok.empty())
  {
    return false;
  }
  // The whole token must be the number: a NUL byte in it (binary data) must
  // not end it early, and "\0\0" must not read as 0.
  const auto [end, error] = std::from_chars(tok.data(), tok.data() + tok.size(), value);
  return error == std::errc() && end == tok.data() + tok.size();
}

/// strtod's reading of a whole token: from_chars where it reads the whole
/// token (the same, correctly rounded, value), else strtod itself (hex
/// floats, out-of-range values).
bool ParseDouble(std::string_view tok, double& value)
{
  std::string_view digits = tok;
  if (!digits.empty() && digits[0] == '+' && digits.size() > 1 && digits[1] != '-' && digits[1] != '+')
  {
    digits.remove_prefix(1);
  }
  if (!digits.empty())
  {
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc() && end == digits.data() + digits.size())
    {
      return true;
    }
  }
  if (tok.empty())
  {
    return false;
  }
  const std::string text(tok);
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  // ERANGE on underflow (denormals) is harmless; overflow gives inf, which the
  // caller rejects as non-finite. As above, the whole token must be the number.
  return end == text.c_str() + text.size();
}

/// True when the keyword is an OFF header: [ST][C][N][4][n]OFF.
bool IsOFFKeyword(std::string_view tok, bool& fourD, bool& nDim)
{
  fourD = false;
  nDim = false;
  if (tok.size() < 3 || tok.compare(tok.size() - 3, 3, "OFF") != 0)
  {
    return false;
  }
  std::string_view prefix = tok.substr(0, tok.size() - 3);
  if (prefix.rfind("ST", 0) == 0)
  {
    prefix.remove_prefix(2);
  }
  for (char c : prefix)
  {
    switch (c)
    {
      case 'C':
      case 'N':
        break;
      case '4':
        fourD = true;
        break;
      case 'n':
        nDim = true;
        break;
      default:
        return false;
    }
  }
  return true;
}

/// The caller's progress callback, or one that never stops.
bool Continue(const ProgressCallback& progress, double fraction)
{
  return !progress || progress(fraction);
}
} // namespace

/// Parses the whole stream; on failure, Error is set and the rest is
/// undefined. `progress` is called now and then with a fraction; it returns
/// false to abort.
void ParseOFF(std::istream& in, OFFMesh& mesh, const ProgressCallback& progress)
{
  OFFLines lines(in);
  std::vector<std::string_view> tok;
  auto fail = [&](const std::string& what) {
    std::ostringstream os;
    os << "line " << lines.LineNumber << ": " << what;
    mesh.Error = os.str();
  };

  if (!lines.Next(tok))
  {
    mesh.Error = "the file is empty (no OFF header and no counts)";
    return;
  }
  bool fourD = false, nDim = false;
  std::size_t countStart = 0;
  if (IsOFFKeyword(tok[0], fourD, nDim))
  {
    if (tok.size() > 1 && tok[1] == "BINARY")
    {
      fail("binary OFF files are not supported (ASCII only)");
      return;
    }
    if (fourD)
    {
      fail("4D OFF files (" + std::string(tok[0]) + ") are not supported");
      return;
    }
    countStart = 1;
    if (nDim)
    {
      // nOFF: the dimension comes next, on the same line or the next.
      std::size_t at = 1;
      if (tok.size() < 2)
      {
        if (!lines.Next(tok))
        {
          fail("nOFF header without a dimension");
          return;
        }
        at = 0;
      }
      long long dim = 0;
      if (!ParseInteger(tok[at], dim) || dim != 3)
      {
        fail("nOFF files are supported only with dimension 3");
        return;
      }
      countStart = at + 1;
    }
    if (tok.size() <= countStart)
    {
      if (!lines.Next(tok))
      {
        fail("missing the counts line (vertices faces edges) after the header");
        return;
      }
      countStart = 0;
    }
  }
  else
  {
    long long dummy = 0;
    if (!ParseInteger(tok[0], dummy))
    {
      fail("not an OFF file: expected the keyword OFF (or the counts), found '" + std::string(tok[0]) + "'");
      return;
    }
  }

  long long nv = -1, nf = -1;
  if (tok.size() < countStart + 2 || !ParseInteger(tok[countStart], nv) ||
    !ParseInteger(tok[countStart + 1], nf))
  {
    fail("expected the counts 'vertices faces [edges]'");
    return;
  }
  if (tok.size() > countStart + 2)
  {
    long long ne = 0;
    if (!ParseInteger(tok[countStart + 2], ne))
    {
      fail("the edge count '" + std::string(tok[countStart + 2]) + "' is not an integer");
      return;
    }
  }
  if (nv < 0 || nf < 0)
  {
    fail("negative vertex or face count");
    return;
  }
  constexpr long long maxCount = 2000000000LL;
  if (nv > maxCount || nf > maxCount)
  {
    fail("vertex or face count too large");
    return;
  }

  // Reserve with care: a corrupt count must not allocate gigabytes.
  mesh.Points.reserve(static_cast<std::size_t>(std::min<long long>(nv, 1 << 20)) * 3);
  const long long total = nv + nf;
  const long long stride = std::max<long long>(1, total / 100);
  for (long long i = 0; i < nv; ++i)
  {
    if (i % stride == 0 && !Continue(progress, static_cast<double>(i) / std::max<long long>(1, total)))
    {
      mesh.Error = "aborted";
      return;
    }
    if (!lines.Next(tok))
    {
      std::ostringstream os;
      os << "truncated file: " << i << " of " << nv << " vertices read";
      mesh.Error = os.str();
      return;
    }
    if (tok.size() < 3)
    {
      std::ostringstream os;
      os << "vertex " << i << " has " << tok.size() << " coordinates, 3 expected";
      fail(os.str());
      return;
    }
    for (int k = 0; k < 3; ++k)
    {
      double x = 0.0;
      if (!ParseDouble(tok[k], x))
      {
        std::ostringstream os;
        os << "vertex " << i << ": '" << tok[k] << "' is not a number";
        fail(os.str());
        return;
      }
      if (!std::isfinite(x))
      {
        std::ostringstream os;
        os << "vertex " << i << " has a non-finite coordinate (" << tok[k] << ")";
        fail(os.str());
        return;
      }
      mesh.Points.push_back(x);
    }
  }

  mesh.Offsets.reserve(static_cast<std::size_t>(std::min<long long>(nf, 1 << 20)) + 1);
  mesh.Connectivity.reserve(static_cast<std::size_t>(std::min<long long>(nf, 1 << 20)) * 3);
  for (long long f = 0; f < nf; ++f)
  {
    if ((nv + f) % stride == 0 &&
      !Continue(progress, static_cast<double>(nv + f) / std::max<long long>(1, total)))
    {
      mesh.Error = "aborted";
      return;
    }
    if (!lines.Next(tok))
    {
      std::ostringstream os;
      os << "truncated file: " << f << " of " << nf << " faces read";
      mesh.Error = os.str();
      return;
    }
    long long n = 0;
    if (!ParseInteger(tok[0], n))
    {
      std::ostringstream os;
      os << "face " << f << ": the vertex count '" << tok[0] << "' is not an integer";
      fail(os.str());
      return;
    }
    if (n < 3)
    {
      std::ostringstream os;
      os << "face " << f << " has " << n << " vertices; a face needs at least 3";
      fail(os.str());
      return;
    }
    if (static_cast<long long>(tok.size()) < n + 1)
    {
      std::ostringstream os;
      os << "face " << f << " announces " << n << " vertices but lists " << tok.size() - 1;
      fail(os.str());
      return;
    }
    for (long long k = 1; k <= n; ++k)
    {
      long long id = 0;
      if (!ParseInteger(tok[k], id))
      {
        std::ostringstream os;
        os << "face " << f << ": vertex index '" << tok[k] << "' is not an integer";
        fail(os.str());
        return;
      }
      if (id < 0 || id >= nv)
      {
        std::ostringstream os;
        os << "face " << f << ": vertex index " << id << " is out of range [0, " << nv << ")";
        fail(os.str());
        return;
      }
      mesh.Connectivity.push_back(static_cast<std::int64_t>(id));
    }
    mesh.Offsets.push_back(static_cast<std::int64_t>(mesh.Connectivity.size()));
  }
  if (lines.Next(tok))
  {
    std::ostringstream os;
    os << "data after the last of the " << nf << " faces (line " << lines.LineNumber
       << ") was ignored";
    mesh.Warning = os.str();
  }
}

bool IsOFFHeader(std::istream& in)
{
  OFFLines lines(in);
  std::vector<std::string_view> tok;
  bool fourD = false, nDim = false;
  return lines.Next(tok) && IsOFFKeyword(tok[0], fourD, nDim);
}

} // namespace meshseg
