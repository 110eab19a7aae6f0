#pragma once
// Sweep files: a base scenario, parameters to vary and seeds to repeat, expanded into a plan
// of runs. The YAML stays in sim/src; callers get plain structs or a SweepError.
//
// A sweep file (see docs/sweeps.md for the full reference):
//
//   scenario: ../strombom-N50.yaml      # base scenario, relative to the sweep file
//   parameters:                         # grid axes, first one outermost; any scenario key path
//     sheep.count: [20, 50, 100]        # a list of values
//     sheep.model.n_nearest: {from: 1, to: 50, step: 1}   # or a range (step or count)
//   seeds: 10                           # seeds per point: a count (base_seed, base_seed+1, ...)
//   base_seed: 1                        #   or an explicit list [3, 7, 11]
//   set: {run.time_limit: 100}          # fixed overrides applied to every run (optional)
//   collect: [summary.time_to_goal]     # extra columns for sweep.csv (optional)
//
// Every problem is reported, all at once, as `file:line:col: key.path: message` (yaml-cpp
// marks, 1-based), including key paths that are not in the scenario schema (with a
// did-you-mean) and values of the wrong type for their key.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sim {

/// A position in a sweep file (1-based; 0 when there is none).
struct SweepMark {
  int line = 0;    ///< 1-based line
  int column = 0;  ///< 1-based column
};

/// One problem found in a sweep file, or in one of its grid points.
struct SweepIssue {
  std::string file;     ///< sweep file as given, or "--set k=v" for a command-line override
  SweepMark mark;       ///< where; {0, 0} when there is no position
  std::string key;      ///< key path inside the sweep file, e.g. "parameters.sheep.count"
  std::string message;  ///< what is wrong, and what would be right
  /// `file:line:col: key: message` (parts without a value are left out).
  std::string str() const;
};

/// Thrown with every issue found; what() is one issue per line.
class SweepError : public std::runtime_error {
 public:
  explicit SweepError(std::vector<SweepIssue> issues);
  /// The issues, in file order.
  const std::vector<SweepIssue>& issues() const { return issues_; }

 private:
  std::vector<SweepIssue> issues_;
};

/// One key of the scenario schema as the sweep loader needs it: the vocabulary of
/// sim::SchemaEntry (sim/scenario_loader.hpp), so the loader's schema can be passed straight in.
struct SweepKey {
  std::string path;  ///< e.g. "sheep.count"; list elements as "world.obstacles[].type"
  std::string type;  ///< "number", "integer", "bool", "string", "[x, y]", "[x, y, theta]",
                     ///< "a | b | c" (enum names), "section" or "list"
};

/// One axis of the grid.
struct SweepParameter {
  std::string key;                  ///< scenario key path, e.g. "sheep.model.n_nearest"
  std::vector<std::string> values;  ///< each as YAML flow text, exactly as passed to `--set key=value`
  std::vector<SweepMark> marks;     ///< where each value was written (a range: the range's mark)
  SweepMark key_mark;               ///< where the key was written
};

/// A parsed, checked sweep file.
struct SweepSpec {
  std::filesystem::path file;               ///< the sweep file (absolute, normalised)
  std::string file_label;                   ///< the sweep file as named in messages
  std::filesystem::path scenario;           ///< base scenario (absolute, normalised)
  std::vector<SweepParameter> parameters;   ///< grid axes, first one outermost
  std::vector<std::string> overrides;       ///< "key=value" applied to every run before the axes
  std::vector<std::uint64_t> seeds;         ///< seeds run at every point, in order
  std::vector<std::string> collect;         ///< extra sweep.csv columns (see sweep_results.hpp)
};

/// Reads and checks a sweep file against `schema` (the scenario's key paths). Throws
/// SweepError listing every problem; std::runtime_error when the file cannot be read.
SweepSpec loadSweepSpec(const std::filesystem::path& file, std::span<const SweepKey> schema);

/// As loadSweepSpec, from YAML text: `file_label` names it in messages, `base_dir` resolves
/// the relative scenario path.
SweepSpec parseSweepSpec(std::string_view yaml, std::string_view file_label,
                         const std::filesystem::path& base_dir, std::span<const SweepKey> schema);

/// Appends command-line overrides ("key=value") to spec.overrides after checking their key
/// paths and value types like the file's `set:` entries. Throws SweepError, each issue's
/// file reading "--set key=value".
void addSweepOverrides(SweepSpec& spec, std::span<const std::string> overrides,
                       std::span<const SweepKey> schema);

/// One point of the grid: one value per parameter.
struct SweepPoint {
  std::size_t index = 0;            ///< 0-based, row-major over the axes (last axis fastest)
  std::string id;                   ///< directory name, "p0000", "p0001", ... (fixed width per sweep)
  std::vector<std::string> values;  ///< one per SweepSpec::parameters entry
};

/// One run: a point and a seed.
struct SweepRun {
  std::size_t index = 0;   ///< 0-based: point index * seeds + seed position
  std::size_t point = 0;   ///< index into SweepPlan::points
  std::uint64_t seed = 0;  ///< run.seed of this run
};

/// The expanded sweep: every point and every run, in run-index order.
struct SweepPlan {
  SweepSpec spec;
  std::vector<SweepPoint> points;
  std::vector<SweepRun> runs;

  /// The run's directory relative to DIR/runs: "<point id>/<seed>".
  std::filesystem::path runPath(const SweepRun& run) const;
  /// Every `--set key=value` of the run, in the order they apply: spec.overrides, then the
  /// point's parameter values (the seed is passed separately, as `--seed`).
  std::vector<std::string> overrides(const SweepRun& run) const;
  /// A canonical JSON description of what the runs compute (scenario path and hash,
  /// parameters, overrides, seeds): DIR/sweep.json stores it and --resume / --collect /
  /// --shard refuse a directory whose sweep was different.
  std::string fingerprint() const;
};

/// Expands the grid: points in row-major order over the axes (the last parameter varies
/// fastest), each with every seed. A sweep without parameters has one point.
SweepPlan expandSweep(const SweepSpec& spec);

/// Checks one point's scenario: returns the problems as issues of the full scenario
/// (`file:line:col: key: message` or `--set k=v: key: message` strings), empty when valid.
using SweepPointValidator = std::function<std::vector<std::string>(const SweepPlan&, const SweepPoint&)>;

/// The outcome of validating every point before anything runs.
struct SweepValidation {
  /// Problems caused by one parameter value alone, located at that value in the sweep file:
  /// they make the sweep file itself invalid (nothing runs).
  std::vector<SweepIssue> file_issues;
  /// Points whose combination of values is invalid although each value alone is fine:
  /// their runs are recorded as `invalid` runs with this error, and the sweep goes on.
  std::vector<std::pair<std::size_t, std::string>> invalid_points;
};

/// Validates every point with `validator`. A parameter value whose own `--set key=value`
/// override is rejected at every point that uses it is a file issue at that value's mark
/// (reported once); any other issue marks just the failing points invalid (a combination,
/// e.g. more sheep than fit in the smaller arenas of the grid).
SweepValidation validateSweepPoints(const SweepPlan& plan, const SweepPointValidator& validator);

/// Edit-distance suggestion among `candidates` ("" when none is close enough).
std::string sweepDidYouMean(std::string_view word, std::span<const std::string> candidates);

}  // namespace sim
