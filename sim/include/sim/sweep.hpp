#pragma once
// `herdsim sweep`: load and check a sweep file, validate every grid point's scenario, then
// run the runs (locally with N child processes, one shard of them, or over MPI ranks) and
// rebuild DIR/sweep.csv, DIR/points.csv and the heat map from the run directories.
// See docs/sweeps.md for the user's view and docs/cluster.md for Slurm and MPI.

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "sim/sweep_runner.hpp"
#include "sim/sweep_spec.hpp"

namespace sim {

/// Everything `herdsim sweep` takes.
struct SweepOptions {
  std::filesystem::path sweep_file;      ///< SWEEP.yaml
  std::filesystem::path out_dir;         ///< DIR; empty: runs/sweep-<sweep file stem>
  std::size_t jobs = 0;                  ///< runs at a time; 0: every core (1 per rank with --mpi)
  bool resume = false;                   ///< continue a sweep in DIR (skip finished runs, redo partial ones)
  bool retry_failed = false;             ///< with --resume/--shard: redo failed and invalid runs too
  bool collect = false;                  ///< only rebuild the tables from DIR (all shards done)
  bool mpi = false;                      ///< distribute runs over MPI ranks
  bool frames = false;                   ///< let runs render frames (off by default)
  bool quiet = false;                    ///< no progress output
  bool dry_run = false;                  ///< check and print the plan; run nothing
  std::optional<std::size_t> shard;      ///< --shard I/N: I (resolved from $SLURM_ARRAY_TASK_ID if needed)
  std::size_t shards = 1;                ///< --shard I/N: N
  std::vector<std::string> overrides;    ///< --set key=value, applied to every run
  /// The command of one run; empty: the real `herdsim run` (this executable). Tests only.
  SweepCommand command;
  /// Outputs a run must write to count as ok (see SweepExecOptions).
  std::vector<std::string> required_outputs{"summary.json", "metrics.csv"};
};

/// Parses "I/N" or "N" (I then comes from $SLURM_ARRAY_TASK_ID minus $SLURM_ARRAY_TASK_MIN,
/// when set). Throws std::runtime_error with a user-facing message.
void parseShard(const std::string& text, SweepOptions& options);

/// Runs `herdsim sweep` with `options`; progress and messages go to `err`, the result summary
/// to `out`. Returns the exit status: 0 done (failed runs are recorded, not fatal); 1 a
/// user error (printed, every issue as file:line:col: key: message); 3 --collect found
/// unfinished runs (tables written with what is there); 128+signal when stopped by
/// SIGINT/SIGTERM (finished runs kept; --resume continues).
int runSweep(const SweepOptions& options, std::ostream& out, std::ostream& err);

}  // namespace sim
