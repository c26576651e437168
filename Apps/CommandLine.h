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
#include <sstream>
#include <string>
#include <vector>

namespace meshsegapp
{
using Args = std::vector<std::string>;

/**
 * One option of a command. The parser accepts exactly the options of a
 * command's table, and `meshseg COMMAND --help` prints the same table, so
 * the two cannot drift apart.
 */
struct OptionSpec
{
  std::string Name;  ///< "--max-seeds"
  std::string Value; ///< the value's name in the help ("N"); empty for a flag
  std::string Help;  ///< what it does
  /// The accepted values, as help and error messages say them ("an integer
  /// from 1 to 1000"); "" when any text goes.
  std::string Range;
  std::string Default; ///< printed as the default ("" = none printed)
  /// Bounds checked by IntegerOption / NumberOption (inclusive; Min
  /// exclusive when MinExclusive).
  double Min = -HUGE_VAL;
  double Max = HUGE_VAL;
  bool MinExclusive = false;
  std::string Alias; ///< a short name ("-o"), or ""
};
using OptionTable = std::vector<OptionSpec>;

/// A number as the help prints defaults: shortest form, 6 significant digits.
inline std::string FormatNumber(double value)
{
  std::ostringstream os;
  os << value;
  return os.str();
}

/// An option with a value of any text.
inline OptionSpec Valued(std::string name, std::string value, std::string help, std::string def = std::string())
{
  OptionSpec o;
  o.Name = std::move(name);
  o.Value = std::move(value);
  o.Help = std::move(help);
  o.Default = std::move(def);
  return o;
}

/// An integer option in [lo, hi]; `range` says so in words.
inline OptionSpec Integer(std::string name, std::string value, std::string help, long long lo, long long hi,
  std::string range, std::string def = std::string())
{
  OptionSpec o = Valued(std::move(name), std::move(value), std::move(help), std::move(def));
  o.Min = static_cast<double>(lo);
  o.Max = static_cast<double>(hi);
  o.Range = std::move(range);
  return o;
}

/// A number option in [lo, hi] (or (lo, hi] when `loExclusive`).
inline OptionSpec Number(std::string name, std::string value, std::string help, double lo, double hi,
  bool loExclusive, std::string range, std::string def = std::string())
{
  OptionSpec o = Valued(std::move(name), std::move(value), std::move(help), std::move(def));
  o.Min = lo;
  o.Max = hi;
  o.MinExclusive = loExclusive;
  o.Range = std::move(range);
  return o;
}

/// A flag (an option without a value).
inline OptionSpec Flag(std::string name, std::string help)
{
  OptionSpec o;
  o.Name = std::move(name);
  o.Help = std::move(help);
  return o;
}

/// `option` with the short name `alias`.
inline OptionSpec WithAlias(OptionSpec option, std::string alias)
{
  option.Alias = std::move(alias);
  return option;
}

/// The `-o` / `--output` option, with what the file is.
inline OptionSpec OutputOption(const std::string& value, const std::string& help)
{
  return WithAlias(Valued("--output", value, help), "-o");
}

/// `a` followed by `b` (to build option tables from shared ones).
template <typename T>
std::vector<T> JoinLists(std::vector<T> a, const std::vector<T>& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// A command of the tool: its name, usage, help and option table.
struct CommandSpec
{
  std::string Name;        ///< "segment"
  std::string Arguments;   ///< what follows the name in the usage ("INPUT [options]")
  std::string Summary;     ///< one line, for meshseg --help
  std::string Description; ///< a paragraph, for meshseg COMMAND --help
  OptionTable Options;
};

/// Prints `command`'s usage, description and options with their ranges and
/// defaults.
inline void PrintCommandHelp(const CommandSpec& command, std::ostream& os)
{
  os << "usage: meshseg " << command.Name << " " << command.Arguments << "\n\n"
     << command.Summary << ".\n";
  if (!command.Description.empty())
  {
    os << "\n" << command.Description << "\n";
  }
  os << "\noptions:\n";
  std::vector<std::pair<std::string, std::string>> rows;
  std::size_t width = 0;
  for (const OptionSpec& o : command.Options)
  {
    std::string left = (o.Alias.empty() ? "" : o.Alias + ", ") + o.Name + (o.Value.empty() ? "" : " " + o.Value);
    std::string right = o.Help;
    if (!o.Range.empty())
    {
      right += " (" + o.Range + ")";
    }
    if (!o.Default.empty())
    {
      right += "; default " + o.Default;
    }
    width = std::max(width, left.size());
    rows.emplace_back(left, right);
  }
  rows.emplace_back("-h, --help", "print this help and exit");
  width = std::max<std::size_t>(width, 10);
  for (const auto& row : rows)
  {
    os << "  " << row.first << std::string(width + 2 - row.first.size(), ' ') << row.second << "\n";
  }
}

/// Option parser over a command's table: positional arguments, flags and
/// options with a value (`--name value` or `--name=value`).
class Options
{
public:
  Options(const Args& args, const OptionTable& table)
    : Table(table)
  {
    for (std::size_t i = 0; i < args.size(); ++i)
    {
      const std::string& a = args[i];
      if (a.size() > 1 && a[0] == '-' && !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.'))
      {
        std::string name = a;
        std::string value;
        const auto eq = a.find('=');
        const bool hasValue = eq != std::string::npos;
        if (hasValue)
        {
          name = a.substr(0, eq);
          value = a.substr(eq + 1);
        }
        const OptionSpec* spec = this->Find(name);
        if (!spec)
        {
          this->Error = "unknown option " + a + " (meshseg COMMAND --help lists the options)";
          return;
        }
        if (!spec->Value.empty())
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
          this->Values[spec->Name] = value;
        }
        else if (!hasValue)
        {
          this->Flags[spec->Name] = true;
        }
        else
        {
          this->Error = "option " + name + " takes no value";
          return;
        }
      }
      else
      {
        this->Positional.push_back(a);
      }
    }
  }

  /// The option named `name` (or aliased so), or null.
  const OptionSpec* Find(const std::string& name) const
  {
    for (const OptionSpec& o : this->Table)
    {
      if (o.Name == name || (!o.Alias.empty() && o.Alias == name))
      {
        return &o;
      }
    }
    return nullptr;
  }

  bool Has(const std::string& name) const { return this->Values.count(name) || this->Flags.count(name); }
  std::string Get(const std::string& name, const std::string& def = std::string()) const
  {
    auto it = this->Values.find(name);
    return it == this->Values.end() ? def : it->second;
  }

  OptionTable Table;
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

/// Fails with `command`'s usage line.
inline int UsageError(const CommandSpec& command)
{
  return Fail("usage: meshseg " + command.Name + " " + command.Arguments + " (meshseg " + command.Name +
    " --help lists the options)");
}

/// What a command needs of its arguments beyond its option table.
struct CommandNeeds
{
  /// MaximumInputs of a command that takes any number of inputs.
  static constexpr std::size_t AnyNumber = static_cast<std::size_t>(-1);

  std::size_t MinimumInputs = 1; ///< positional arguments, at least
  std::size_t MaximumInputs = 1; ///< and at most
  std::vector<std::string> Required; ///< valued options that must be given ("--output")
};

/// Thrown by ParseCommand when it refused the arguments (having printed
/// why); main returns Status.
struct CommandRefused
{
  int Status = 1;
};

/**
 * Reads `args` with `command`'s option table. On an unknown or malformed
 * option, or arguments that miss `needs`, prints the error (or the usage
 * line) and throws CommandRefused.
 */
inline Options ParseCommand(const Args& args, const CommandSpec& command, const CommandNeeds& needs = {})
{
  Options opt(args, command.Options);
  if (!opt.Error.empty())
  {
    throw CommandRefused{ Fail(opt.Error) };
  }
  bool complete = opt.Positional.size() >= needs.MinimumInputs && opt.Positional.size() <= needs.MaximumInputs;
  for (const std::string& name : needs.Required)
  {
    complete = complete && !opt.Get(name).empty();
  }
  if (!complete)
  {
    throw CommandRefused{ UsageError(command) };
  }
  return opt;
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

/// Parses a finite number; false on anything else.
inline bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value);
}

/**
 * Option `name` of `opt`, when given: one integer within the bounds of its
 * table entry, into `value`. False, with `error` "NAME must be RANGE, got
 * 'TEXT'", when it is not one; true (and `value` untouched) when the option
 * is absent.
 */
inline bool IntegerOption(const Options& opt, const std::string& name, std::optional<int>& value, std::string& error)
{
  const OptionSpec* spec = opt.Find(name);
  if (!spec || !opt.Has(name))
  {
    return true;
  }
  std::vector<long long> ints;
  if (!ParseIdList(opt.Get(name), ints) || ints.size() != 1 || static_cast<double>(ints[0]) < spec->Min ||
    static_cast<double>(ints[0]) > spec->Max)
  {
    error = name + " must be " + spec->Range + ", got '" + opt.Get(name) + "'";
    return false;
  }
  value = static_cast<int>(ints[0]);
  return true;
}

/// As IntegerOption, for a finite number.
inline bool NumberOption(const Options& opt, const std::string& name, std::optional<double>& value, std::string& error)
{
  const OptionSpec* spec = opt.Find(name);
  if (!spec || !opt.Has(name))
  {
    return true;
  }
  double v = 0.0;
  if (!ParseNumber(opt.Get(name), v) || v > spec->Max || v < spec->Min || (spec->MinExclusive && v == spec->Min))
  {
    error = name + " must be " + spec->Range + ", got '" + opt.Get(name) + "'";
    return false;
  }
  value = v;
  return true;
}
}

#endif
