#pragma once
// Integrated vs standalone flock identification (the study's Table II): run a scenario with
// labelling inside the simulation loop, record exactly what was handed to flockid every
// labelling tick, then replay those observations through flockid alone and compare labels,
// accuracy and time.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/scenario.hpp"

namespace herdsim::app {

/// What `herdsim compare` runs.
struct CompareOptions {
  int runs = 10;                          ///< seeds run.seed, run.seed+1, ...
  std::filesystem::path out_dir;          ///< compare.csv here; each run's outputs in runs/seed-S/
  std::string version;                    ///< herdsim version for summary.json
  bool quiet = false;                     ///< no progress lines
  const std::atomic<int>* stop = nullptr; ///< non-zero stops after the current run's tick
};

/// Labelling cost over many calls.
struct TimingStats {
  std::int64_t calls = 0;
  double total_us = 0.0;
  double mean_us = 0.0, p50_us = 0.0, p90_us = 0.0, p99_us = 0.0, max_us = 0.0;
};
/// Statistics of per-call times (nearest-rank percentiles).
TimingStats timingOf(std::vector<double> call_us);

/// Accuracy of one side over a run's labelling ticks (means over ticks).
struct SideAccuracy {
  double flock_identification = 0.0;         ///< Eq. 1 as written, %
  double strict_flock_identification = 0.0;  ///< strict Eq. 1, %
  double member_accuracy = 0.0;              ///< Eq. 2 as written, %
  double correct_flocks = 0.0;               ///< detected flocks equal to an actual flock
  double actual_flocks = 0.0;                ///< flocks of the ground truth
  double adjusted_rand = 0.0;                ///< ARI over all sheep
};

/// One seed's comparison.
struct RunComparison {
  std::uint64_t seed = 0;
  std::string outcome;                  ///< success | time_limit | interrupted
  std::int64_t ticks = 0;
  double sim_time = 0.0;                ///< s
  std::optional<double> time_to_goal;   ///< s
  double wall_seconds = 0.0;            ///< whole integrated run (all phases and outputs), s
  std::int64_t labelling_ticks = 0;     ///< ticks whose identify phase ran
  SideAccuracy integrated, standalone;
  TimingStats integrated_time;          ///< identify phase per view, inside the loop
  TimingStats standalone_time;          ///< the same calls replayed alone
  std::int64_t mismatches = 0;          ///< replayed calls whose labels or flock ids differ
};

/// Runs and replays `runs` seeds of `scenario`; writes out_dir/compare.csv and the runs'
/// outputs. Throws std::runtime_error on an output that cannot be written.
std::vector<RunComparison> compareRuns(const sim::Scenario& scenario, const CompareOptions& options);

/// compare.csv text: one row per run, then a `mean` row.
std::string compareCsv(const std::vector<RunComparison>& runs);

/// The Table II-style text table (integrated vs standalone), for the terminal and report.
std::string compareTable(const std::vector<RunComparison>& runs, bool markdown);

}  // namespace herdsim::app
