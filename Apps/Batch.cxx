// SPDX-License-Identifier: BSD-3-Clause
// meshseg batch INPUT_DIR_OR_FILES... --out DIR [--jobs N] [--split] [--force] [segment options]
//
// Segments many meshes, each in a process of its own (this tool's `segment`
// command), up to N at a time: a mesh that fails or crashes is recorded and
// the others go on. DIR gets <name>.vtp, <name>.seg, <name>.stats.json (the
// mark of a finished mesh, holding the options that made it: a second run
// with the same options skips it, one with other options redoes it) and
// summary.csv.
#include "CommandLine.h"
#include "Commands.h"
#include "MeshIO.h"
#include "TerminalProgress.h"

#include "vtkMeshSegPointGuidedSegmentation.h"
#include "vtkNew.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace meshsegapp
{
namespace
{
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// One mesh of the batch and what became of it.
struct Job
{
  std::string Input;
  std::string Name; ///< the input's file name without its extension
  std::uintmax_t Bytes = 0;
  std::string Status; ///< ok, skipped (done by an earlier run), failed
  std::string Error;
  std::string Options; ///< the options that shaped the results
  long long Faces = -1;
  long long Segments = -1;
  double Seconds = 0.0;
};

/// The meshes named by `inputs`: files as given, folders' mesh files (by
/// extension, sorted by name).
bool CollectInputs(const std::vector<std::string>& inputs, std::vector<Job>& jobs, std::string& error)
{
  for (const std::string& input : inputs)
  {
    std::error_code ec;
    std::vector<std::string> files;
    if (fs::is_directory(input, ec))
    {
      for (const auto& entry : fs::directory_iterator(input, ec))
      {
        const std::string path = entry.path().string();
        const std::string ext = Extension(path); // ReadMesh reads what WriteMesh writes
        if (entry.is_regular_file() && IsMeshFormat(ext))
        {
          files.push_back(path);
        }
      }
      std::sort(files.begin(), files.end());
    }
    else if (fs::is_regular_file(input, ec))
    {
      files.push_back(input);
    }
    else
    {
      error = "no file or folder '" + input + "'";
      return false;
    }
    for (const std::string& f : files)
    {
      Job job;
      job.Input = f;
      job.Name = fs::path(f).stem().string();
      job.Bytes = fs::file_size(f, ec);
      jobs.push_back(job);
    }
  }
  std::map<std::string, std::string> seen;
  for (const Job& job : jobs)
  {
    auto [it, inserted] = seen.emplace(job.Name, job.Input);
    if (!inserted)
    {
      error = "two inputs would write the same results '" + job.Name + "': " + it->second + " and " + job.Input;
      return false;
    }
  }
  if (jobs.empty())
  {
    error = "no meshes (.off .ply .obj .stl .vtp .vtk) in the inputs";
  }
  return error.empty();
}

std::string ReadFile(const std::string& path)
{
  std::ifstream is(path);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

/// The number after `"key": ` in the one-line JSON of `segment --stats`
/// (each key appears once), or `missing`.
double JsonNumber(const std::string& json, const std::string& key, double missing)
{
  const std::string tag = "\"" + key + "\": ";
  const auto at = json.find(tag);
  return at == std::string::npos ? missing : std::atof(json.c_str() + at + tag.size());
}

/// `text` as a JSON string, quotes included.
std::string JsonString(const std::string& text)
{
  std::string quoted = "\"";
  for (char c : text)
  {
    if (c == '"' || c == '\\')
    {
      quoted += '\\';
    }
    quoted += c;
  }
  return quoted + "\"";
}

/// The options recorded in a stats file by RecordOptions; false when the
/// file holds none (written by an older meshseg, or not by batch).
bool JsonOptions(const std::string& json, std::string& options)
{
  const std::string tag = "{\"options\": \"";
  if (json.compare(0, tag.size(), tag) != 0)
  {
    return false;
  }
  options.clear();
  for (std::size_t i = tag.size(); i < json.size(); ++i)
  {
    if (json[i] == '"')
    {
      return true;
    }
    if (json[i] == '\\' && i + 1 < json.size())
    {
      ++i;
    }
    options += json[i];
  }
  return false;
}

/// The counts, seconds and options of `job` from its stats file.
void ReadStats(Job& job, const std::string& statsFile)
{
  const std::string json = ReadFile(statsFile);
  job.Faces = static_cast<long long>(JsonNumber(json, "faces", -1.0));
  job.Segments = static_cast<long long>(JsonNumber(json, "segments", -1.0));
  job.Seconds = JsonNumber(json, "total", 0.0);
  JsonOptions(json, job.Options);
}

/// Puts `options` first in the one-object JSON file `path` (the output of
/// `segment --stats`); false when it cannot be rewritten.
bool RecordOptions(const std::string& path, const std::string& options)
{
  const std::string json = ReadFile(path);
  const auto brace = json.find('{');
  if (brace == std::string::npos)
  {
    return false;
  }
  const std::string rest = json.substr(brace + 1);
  const bool empty = rest.find_first_not_of(" \n}") == std::string::npos;
  std::ofstream os(path, std::ios::trunc);
  os << "{\"options\": " << JsonString(options) << (empty ? "" : ", ") << rest;
  return static_cast<bool>(os.flush());
}

/// The last non-empty line of `text`, without the tool's "meshseg: error: ".
std::string LastLine(const std::string& text)
{
  std::istringstream is(text);
  std::string line, last;
  while (std::getline(is, line))
  {
    if (!line.empty())
    {
      last = line;
    }
  }
  const std::string prefix = "meshseg: error: ";
  return last.compare(0, prefix.size(), prefix) == 0 ? last.substr(prefix.size()) : last;
}

std::string CsvField(const std::string& s)
{
  if (s.find_first_of(",\"\n") == std::string::npos)
  {
    return s;
  }
  std::string out = "\"";
  for (char c : s)
  {
    out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  }
  return out + "\"";
}

/// The running path of this program, to start its `segment` command.
std::string SelfPath()
{
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("meshseg") : self.string();
}

/// Where a job's results go in `out`.
struct JobFiles
{
  std::string Mesh, Labels, Stats, PartialStats, Errors, Pieces;
  JobFiles(const std::string& out, const std::string& name)
  {
    const fs::path dir(out);
    this->Mesh = (dir / (name + ".vtp")).string();
    this->Labels = (dir / (name + ".seg")).string();
    this->Stats = (dir / (name + ".stats.json")).string();
    this->PartialStats = (dir / (name + ".stats.json.partial")).string();
    this->Errors = (dir / (name + ".log")).string();
    this->Pieces = (dir / name).string();
  }
};

/// Starts `segment` on one mesh, its standard output (the --stats JSON) and
/// error into files; the child's pid, or -1 with `error`.
pid_t Start(const std::string& self, const std::vector<std::string>& args, const JobFiles& files, std::string& error)
{
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(self.c_str()));
  for (const std::string& a : args)
  {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, files.PartialStats.c_str(),
    O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, files.Errors.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
  {
    error = std::string("cannot start ") + self + ": " + std::strerror(rc);
    return -1;
  }
  return pid;
}

/// Records the outcome of a finished child in `job` (`seconds`: its wall
/// time, kept for a failed one; a finished one reports its own total).
void Finish(Job& job, const JobFiles& files, int status, double seconds)
{
  job.Seconds = seconds;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && RecordOptions(files.PartialStats, job.Options))
  {
    ReadStats(job, files.PartialStats); // its own total, as a skipped mesh reports it on the next run
    job.Status = "ok";
    // The rename marks the mesh finished: a run killed before it redoes the mesh.
    std::rename(files.PartialStats.c_str(), files.Stats.c_str());
    std::remove(files.Errors.c_str());
    return;
  }
  job.Status = "failed";
  job.Error = WIFSIGNALED(status) ? "crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
                                  : LastLine(ReadFile(files.Errors));
  if (job.Error.empty())
  {
    job.Error = "exit status " + std::to_string(WEXITSTATUS(status));
  }
  std::remove(files.PartialStats.c_str());
}

bool WriteSummary(const std::string& path, const std::vector<Job>& jobs)
{
  const std::string partial = path + ".partial";
  {
    std::ofstream os(partial);
    os << "name,input,faces,segments,seconds,status,error,options\n";
    for (const Job& j : jobs)
    {
      os << CsvField(j.Name) << "," << CsvField(j.Input) << "," << (j.Faces >= 0 ? std::to_string(j.Faces) : "")
         << "," << (j.Segments >= 0 ? std::to_string(j.Segments) : "") << "," << FormatNumber(j.Seconds) << ","
         << j.Status << "," << CsvField(j.Error) << "," << CsvField(j.Options) << "\n";
    }
    if (!os.flush())
    {
      return false;
    }
  }
  return std::rename(partial.c_str(), path.c_str()) == 0;
}
}

CommandSpec BatchCommand()
{
  return { "batch", "INPUT_DIR_OR_FILES... --out DIR [--jobs N] [--split] [--force] [segment options]",
    "segment many meshes, N at a time, resumable (--out DIR: meshes, labels, summary.csv)",
    "Each mesh (the files given, and the .off .ply .obj .stl .vtp .vtk files of the folders given) is\n"
    "segmented by `meshseg segment` in a process of its own; DIR gets <name>.vtp, <name>.seg,\n"
    "<name>.stats.json (with the options used) and summary.csv (name, input, faces, segments, seconds,\n"
    "status, error, options). A mesh whose results are newer than it and were made with the same\n"
    "segment options (--split and its --format included) is skipped unless --force.\n"
    "A mesh that fails is recorded with its error and the others go on; the exit status is then 1.",
    JoinLists(
      OptionTable{
        Valued("--out", "DIR", "the folder of the results (made when missing)"),
        Integer("--jobs", "N", "meshes segmented at the same time", 0, 256,
          "an integer from 0 (one per core) to 256", "1"),
        Flag("--split", "also write each mesh's segments as meshes of their own into DIR/<name>/"),
        PieceFormatOption("the pieces' format with --split"),
        Flag("--force", "segment again the meshes done by an earlier run"),
        SegmentCountOption(),
        Flag("--quiet", "no progress bar on the terminal, no line per mesh"),
      },
      SegmentationOptions()) };
}

int CmdBatch(const Args& args)
{
  const CommandSpec command = BatchCommand();
  const Options opt = ParseCommand(args, command, { 1, CommandNeeds::AnyNumber, { "--out" } });
  const std::string out = opt.Get("--out");
  std::string error;
  std::optional<int> jobsOption, segments;
  if (!IntegerOption(opt, "--jobs", jobsOption, error) || !IntegerOption(opt, "--segments", segments, error))
  {
    return Fail(error);
  }
  std::string format;
  if (!PieceFormat(opt, format, error))
  {
    return Fail(error);
  }
  if (opt.Has("--seeds"))
  {
    return Fail("--seeds names vertices of one mesh: it cannot be used with batch");
  }
  {
    vtkNew<vtkMeshSegPointGuidedSegmentation> probe; // the options, checked once
    if (!ConfigureSegmentation(opt, probe, error))
    {
      return Fail(error);
    }
  }
  std::vector<Job> jobs;
  if (!CollectInputs(opt.Positional, jobs, error))
  {
    return Fail(error);
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out))
  {
    return Fail("cannot create the folder '" + out + "'");
  }

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int parallel = std::max(1, std::min<int>(jobsOption ? (*jobsOption == 0 ? static_cast<int>(cores) : *jobsOption) : 1,
    static_cast<int>(jobs.size())));
  // The arguments of every `segment` run besides its input and outputs.
  std::vector<std::string> common = JoinLists({ "--stats", "--quiet" }, GivenSegmentationOptions(opt));
  if (segments)
  {
    common.insert(common.end(), { "--segments", std::to_string(*segments) });
  }
  if (!opt.Has("--threads"))
  {
    // The cores shared among the jobs (the results do not depend on it).
    common.insert(common.end(), { "--threads", std::to_string(std::max(1u, cores / static_cast<unsigned>(parallel))) });
  }

  // The options that shape the results, recorded beside each (--threads
  // does not change them).
  std::string options;
  for (std::size_t a = 2; a < common.size(); ++a)
  {
    if (common[a] == "--threads" && a + 1 < common.size())
    {
      ++a;
      continue;
    }
    options += (options.empty() ? "" : " ") + common[a];
  }
  if (opt.Has("--split"))
  {
    options += (options.empty() ? "" : " ") + std::string("--split --format ") + format;
  }

  // Skip what an earlier run finished with the same options; the rest,
  // largest first, so that the last meshes to start are small ones.
  std::vector<std::size_t> todo;
  std::uintmax_t totalBytes = 0, doneBytes = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i)
  {
    const JobFiles files(out, jobs[i].Name);
    std::string recorded;
    const bool done = !opt.Has("--force") && fs::exists(files.Stats, ec) && fs::exists(files.Mesh, ec) &&
      fs::exists(files.Labels, ec) && fs::last_write_time(files.Stats, ec) >= fs::last_write_time(jobs[i].Input, ec) &&
      JsonOptions(ReadFile(files.Stats), recorded) && recorded == options;
    jobs[i].Options = options;
    totalBytes += jobs[i].Bytes;
    if (done)
    {
      ReadStats(jobs[i], files.Stats);
      jobs[i].Status = "skipped";
      doneBytes += jobs[i].Bytes;
    }
    else
    {
      todo.push_back(i);
    }
  }
  std::stable_sort(todo.begin(), todo.end(), [&](std::size_t a, std::size_t b) { return jobs[a].Bytes > jobs[b].Bytes; });

  const bool quiet = opt.Has("--quiet");
  ProgressLine bar(quiet);
  const std::string self = SelfPath();
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0, finished = jobs.size() - todo.size(), failed = 0;
  const auto start = Clock::now();
  auto label = [&]() { return "meshseg batch " + std::to_string(finished) + "/" + std::to_string(jobs.size()); };
  auto fraction = [&]() { return totalBytes ? static_cast<double>(doneBytes) / static_cast<double>(totalBytes) : 0.0; };
  if (!quiet && !bar.Active() && finished > 0)
  {
    std::cout << "skipping " << finished << " mesh" << (finished == 1 ? "" : "es")
              << " done by an earlier run with the same options (--force to redo)\n";
  }
  while (next < todo.size() || !running.empty())
  {
    while (next < todo.size() && static_cast<int>(running.size()) < parallel)
    {
      Job& job = jobs[todo[next++]];
      const JobFiles files(out, job.Name);
      std::vector<std::string> a = { "segment", job.Input, "-o", files.Mesh, "--labels", files.Labels };
      if (opt.Has("--split"))
      {
        a.insert(a.end(), { "--split", files.Pieces, "--format", format });
      }
      a.insert(a.end(), common.begin(), common.end());
      const pid_t pid = Start(self, a, files, error);
      if (pid < 0)
      {
        job.Status = "failed";
        job.Error = error;
        ++finished;
        ++failed;
        continue;
      }
      running[pid] = { static_cast<std::size_t>(&job - jobs.data()), Clock::now() };
    }
    bar.Update(fraction(), label(), true);
    int status = 0;
    pid_t pid = 0;
    // On a terminal, the line's clock keeps ticking while the jobs run.
    while (bar.Active() && (pid = waitpid(-1, &status, WNOHANG)) == 0)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      bar.Update(fraction(), label());
    }
    if (!bar.Active())
    {
      pid = waitpid(-1, &status, 0);
    }
    if (pid < 0)
    {
      break; // no children left (cannot happen while `running` is not empty)
    }
    const auto it = running.find(pid);
    if (it == running.end())
    {
      continue;
    }
    Job& job = jobs[it->second.first];
    Finish(job, JobFiles(out, job.Name), status, std::chrono::duration<double>(Clock::now() - it->second.second).count());
    running.erase(it);
    ++finished;
    doneBytes += job.Bytes;
    failed += job.Status == "failed" ? 1 : 0;
    if (!quiet && !bar.Active())
    {
      std::cout << "[" << finished << "/" << jobs.size() << "] " << job.Name << ": "
                << (job.Status == "ok" ? std::to_string(job.Segments) + " segments, " + FormatNumber(job.Seconds) + " s"
                                       : "FAILED: " + job.Error)
                << std::endl;
    }
    else if (job.Status == "failed" && !quiet)
    {
      bar.Finish();
      std::cerr << "meshseg batch: " << job.Name << " failed: " << job.Error << "\n";
    }
  }
  bar.Update(fraction(), label(), true); // the last state, then the summary line
  bar.Finish();
  const std::string summary = (fs::path(out) / "summary.csv").string();
  if (!WriteSummary(summary, jobs))
  {
    return Fail("cannot write '" + summary + "'");
  }
  if (!quiet)
  {
    std::cout << jobs.size() - failed << " of " << jobs.size() << " meshes done ("
              << jobs.size() - todo.size() << " skipped) in "
              << FormatNumber(std::chrono::duration<double>(Clock::now() - start).count()) << " s with " << parallel
              << " job" << (parallel == 1 ? "" : "s") << "; summary: " << summary << "\n";
  }
  if (failed > 0)
  {
    std::cerr << "meshseg: error: " << failed << " of " << jobs.size() << " meshes failed (see " << summary << ")\n";
    return 1;
  }
  return 0;
}
}
