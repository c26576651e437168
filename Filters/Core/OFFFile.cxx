// SPDX-License-Identifier: BSD-3-Clause
#include "meshseg/OFFFile.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace meshseg
{
namespace
{
/// Line-oriented tokenizer over an OFF file: strips `#` comments and skips
/// blank lines; remembers the line number for error messages.
class OFFLines
{
public:
  explicit OFFLines(std::istream& in)
    : In(in)
  {
  }

  /// Next non-empty line (comment stripped) split into tokens; false at EOF.
  bool Next(std::vector<std::string>& tokens)
  {
    std::string line;
    while (std::getline(this->In, line))
    {
      ++this->LineNumber;
      const auto hash = line.find('#');
      if (hash != std::string::npos)
      {
        line.erase(hash);
      }
      tokens.clear();
      std::istringstream ss(line);
      std::string tok;
      while (ss >> tok)
      {
        tokens.push_back(tok);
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
  std::istream& In;
};

bool ParseInteger(const std::string& tok, long long& value)
{
  if (tok.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(tok.c_str(), &end, 10);
  // The whole token must be the number: a NUL byte in it (binary data) would
  // otherwise end the text strtoll sees, and "\0\0" would read as 0.
  return errno == 0 && end == tok.c_str() + tok.size();
}

bool ParseDouble(const std::string& tok, double& value)
{
  if (tok.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtod(tok.c_str(), &end);
  // ERANGE on underflow (denormals) is harmless; overflow gives inf, which the
  // caller rejects as non-finite. As above, the whole token must be the number.
  return end == tok.c_str() + tok.size();
}

/// True when the keyword is an OFF header: [ST][C][N][4][n]OFF.
bool IsOFFKeyword(const std::string& tok, bool& fourD, bool& nDim)
{
  fourD = false;
  nDim = false;
  if (tok.size() < 3 || tok.compare(tok.size() - 3, 3, "OFF") != 0)
  {
    return false;
  }
  std::string prefix = tok.substr(0, tok.size() - 3);
  if (prefix.rfind("ST", 0) == 0)
  {
    prefix.erase(0, 2);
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
  std::vector<std::string> tok;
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
      fail("4D OFF files (" + tok[0] + ") are not supported");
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
      fail("not an OFF file: expected the keyword OFF (or the counts), found '" + tok[0] + "'");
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
      fail("the edge count '" + tok[countStart + 2] + "' is not an integer");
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
  std::vector<std::string> tok;
  bool fourD = false, nDim = false;
  return lines.Next(tok) && IsOFFKeyword(tok[0], fourD, nDim);
}

} // namespace meshseg
