#pragma once
// The study's standalone experiment (its Figures 6-8): flock identification on generated
// scene sets, every method on every scene, scored against the omniscient ground truth.

#include <cstdint>
#include <string>
#include <vector>

#include "flockid/metrics.hpp"
#include "flockid/point_labeller.hpp"

namespace herdsim::app {

/// What the standalone experiment runs.
struct StandaloneOptions {
  int sets = 10;                                  ///< scene sets per workspace size
  std::vector<int> sizes{6, 10, 20, 40};          ///< workspace sides, cells (1 cell = 1 m)
  std::vector<flockid::Method> methods{flockid::Method::Grid, flockid::Method::Exact,
                                       flockid::Method::CompactArea, flockid::Method::FlockBlobs,
                                       flockid::Method::PerceivedCentre};
  std::uint64_t seed = 1;                         ///< seed of the scene generator
  int repeats = 25;                               ///< timed calls per scene and method (median kept)
};

/// One scene scored with one method.
struct StandaloneRow {
  int size = 0;
  int set = 0;
  flockid::Method method = flockid::Method::Grid;
  flockid::PartitionMetrics metrics;
  double time_us = 0.0;  ///< median wall time of one labelling call, microseconds
};

/// The labelling configuration a method runs with on the generated scenes: the scene's
/// truth rule (1 m cells, comm range 1 m, 8-connectivity) with the method swapped in.
flockid::PointLabelConfig standaloneConfig(flockid::Method method);

/// Runs every method on every scene (sizes x sets, in that order; methods innermost).
std::vector<StandaloneRow> runStandalone(const StandaloneOptions& options);

/// standalone.csv: one row per scene x method.
std::string standaloneCsv(const std::vector<StandaloneRow>& rows);

/// standalone-summary.csv: per size x method, mean/min/max/std of every score and the time.
std::string standaloneSummaryCsv(const std::vector<StandaloneRow>& rows);

/// Mean, min, max and population standard deviation of a sample.
struct Spread {
  double mean = 0.0, min = 0.0, max = 0.0, std = 0.0;
};
/// Spread of `values` (all zero when empty).
Spread spreadOf(const std::vector<double>& values);

}  // namespace herdsim::app
