// SPDX-License-Identifier: BSD-3-Clause
// Subcommands of the meshseg tool that live in their own files.
#ifndef meshseg_apps_Commands_h
#define meshseg_apps_Commands_h

#include "CommandLine.h"

#include "meshseg/BenchmarkScores.h"

#include "vtkType.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

class vtkMeshSegPointGuidedSegmentation;
class vtkMeshSegSegmentationMetrics;
class vtkObject;
class vtkPolyData;

namespace meshsegapp
{
/// meshseg evaluate MESH PRED.seg TRUTH.seg [...] [--json] [--match-segeval]
int CmdEvaluate(const Args& args);
CommandSpec EvaluateCommand();

/// meshseg seeds INPUT [...] -o OUT.vtp [--stats]
int CmdSeeds(const Args& args);
CommandSpec SeedsCommand();

/// meshseg segment INPUT [-o OUT.vtp] [--labels OUT.seg] [--split DIR] [...] [--stats]
int CmdSegment(const Args& args);
CommandSpec SegmentCommand();

/// meshseg benchmark DATADIR [--out DIR] [--seed-limit auto|by-model|by-category] [...]
int CmdBenchmark(const Args& args);
CommandSpec BenchmarkCommand();

/// meshseg split IN.vtp -o DIR [--format FORMAT]
int CmdSplit(const Args& args);
CommandSpec SplitCommand();

/// meshseg batch INPUTS... --out DIR [--jobs N] [segment options]
int CmdBatch(const Args& args);
CommandSpec BatchCommand();

/// The options of seeds, segment, benchmark and batch that set up the
/// filter (--max-seeds, --radius-factor, --paper, ...), with the defaults of
/// a new vtkMeshSegPointGuidedSegmentation.
const OptionTable& SegmentationOptions();

/// The segment options given in `opt`, as the arguments that give them again
/// ("--max-seeds", "8", "--paper", ...), in the table's order.
std::vector<std::string> GivenSegmentationOptions(const Options& opt);

/// `--segments K` (exactly K segments) of segment and batch.
OptionSpec SegmentCountOption();

/// `--format` of the pieces (split, segment --split, batch --split), with
/// what it applies to.
OptionSpec PieceFormatOption(const std::string& help);

/// The value of `--format` (default vtp); false with `error` when it is not
/// a format WriteMesh writes.
bool PieceFormat(const Options& opt, std::string& format, std::string& error);

/// The file name of the piece of label `label`: "segment-3.ply"
/// ("no-segment.ply" for a negative label).
std::string SegmentFileName(long long label, const std::string& format);

/**
 * Writes each segment of `labelled` (its cell array `arrayName`) into `dir`
 * (made when missing) as SegmentFileName(label, format); `files` counts
 * them. False with `error` on failure.
 */
bool WriteSegmentFiles(vtkPolyData* labelled, const std::string& dir, const std::string& format,
  const std::string& arrayName, int& files, std::string& error);

/// The value of vtkMeshSegMeshAlgorithm::GeodesicMethods named `name`
/// ("exact", "heat", "dijkstra"); false with a message naming `option`.
bool ParseGeodesicMethod(const std::string& option, const std::string& name, int& method, std::string& error);

/// Applies those options to `filter`; false with a message.
bool ConfigureSegmentation(const Options& opt, vtkMeshSegPointGuidedSegmentation* filter, std::string& error);

/// Counts in a vtkMeshSegPointGuidedSegmentation output.
struct SegmentationCounts
{
  long long Candidates = 0; ///< feature points
  long long Seeds = 0;
  long long Segments = 0;
};
SegmentationCounts CountSegmentation(vtkPolyData* result);

/// The output's stage names (spaces as '_') and seconds, without the total.
std::vector<std::pair<std::string, double>> StageSeconds(vtkPolyData* result);

/// The cell `SegmentId` of `result`, one label per face of `input` in its
/// order (polygon and strip cells; vertex and line cells are not faces).
bool FaceLabels(vtkPolyData* input, vtkPolyData* result, std::vector<int>& labels);

/**
 * Compares labellings on the mesh set in `metrics` (SetMesh), for the
 * benchmark library's scoring; throws meshseg::Error with VTK's message when
 * a comparison fails.
 */
meshseg::benchmark::CompareFunction CompareWith(vtkMeshSegSegmentationMetrics* metrics);

/// Runs `call` with `object`'s error events captured: on failure, returns
/// false with `error` set to the first message.
bool RunQuietly(const std::function<bool()>& call, vtkObject* object, std::string& error);
}

#endif
