// SPDX-License-Identifier: BSD-3-Clause
// Command-line helpers of the meshseg tool: option parsing, errors, JSON.
#ifndef meshseg_apps_CommandLine_h
#define meshseg_apps_CommandLine_h

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace meshsegapp
{
using Args = std::vector<std::string>;

/// Minimal option parser: positional arguments and --flag [value].
class Options
{
public:
  /// `valued` lists the options that take a value.
  Options(const Args& args, const std::vector<std::string>& valued, const std::vector<std::string>& flags)
  {
    for (std::size_t i = 0; i < args.size(); ++i)
    {
      const std::string& a = args[i];
      if (a.size() > 1 && a[0] == '-' && !(a.size() > 1 && (std::isdigit(a[1]) || a[1] == '.')))
      {
        std::string name = a;
        std::string value;
        const auto eq = a.find('=');
        bool hasValue = false;
        if (eq != std::string::npos)
        {
          name = a.substr(0, eq);
          value = a.substr(eq + 1);
          hasValue = true;
        }
        if (std::find(valued.begin(), valued.end(), name) != valued.end())
        {
          if (!hasValue)
          {
            if (i + 1 >= args.size())
            {
              this->Error = "option " + name + " needs a value";
              return;
            }
            value = args[++i];
          }
          this->Values[name] = value;
        }
        else if (std::find(flags.begin(), flags.end(), name) != flags.end() && !hasValue)
        {
          this->Flags[name] = true;
        }
        else
        {
          this->Error = "unknown option " + a;
          return;
        }
      }
      else
      {
        this->Positional.push_back(a);
      }
    }
  }

  bool Has(const std::string& name) const { return this->Values.count(name) || this->Flags.count(name); }
  std::string Get(const std::string& name, const std::string& def = std::string()) const
  {
    auto it = this->Values.find(name);
    return it == this->Values.end() ? def : it->second;
  }

  std::vector<std::string> Positional;
  std::map<std::string, std::string> Values;
  std::map<std::string, bool> Flags;
  std::string Error;
};

inline int Fail(const std::string& message)
{
  std::cerr << "meshseg: error: " << message << "\n";
  return 1;
}

inline std::string JsonEscape(const std::string& s)
{
  std::string out;
  for (char c : s)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        }
        else
        {
          out += c;
        }
    }
  }
  return out;
}

/// Parses "1,5,9" into ids; false on anything else.
inline bool ParseIdList(const std::string& text, std::vector<long long>& ids)
{
  ids.clear();
  std::size_t start = 0;
  while (start <= text.size())
  {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(item.c_str(), &end, 10);
    if (item.empty() || errno != 0 || *end != '\0')
    {
      return false;
    }
    ids.push_back(v);
    start = comma + 1;
  }
  return !ids.empty();
}

/// `a` followed by `b` (to build option lists from shared ones).
inline std::vector<std::string> JoinLists(std::vector<std::string> a, const std::vector<std::string>& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// Parses a finite number; false on anything else.
inline bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value);
}

/**
 * Option `name` of `opt`, when given: one integer in [lo, hi] into `value`.
 * False, with `error` "NAME must be WHAT, got 'TEXT'", when it is not one;
 * true (and `value` untouched) when the option is absent.
 */
inline bool IntegerOption(const Options& opt, const std::string& name, long long lo, long long hi,
  const std::string& what, std::optional<int>& value, std::string& error)
{
  if (!opt.Has(name))
  {
    return true;
  }
  std::vector<long long> ints;
  if (!ParseIdList(opt.Get(name), ints) || ints.size() != 1 || ints[0] < lo || ints[0] > hi)
  {
    error = name + " must be " + what + ", got '" + opt.Get(name) + "'";
    return false;
  }
  value = static_cast<int>(ints[0]);
  return true;
}
}

#endif
