#pragma once
// report.md of `herdsim experiment`: tables, figures, commands, seeds, version, machine, and
// the study's numbers beside ours.

#include <string>
#include <vector>

#include "compare_runs.hpp"
#include "figures.hpp"
#include "standalone_experiment.hpp"

namespace herdsim::app {

/// Everything the report shows.
struct ReportInput {
  std::string version;                    ///< herdsim version
  std::vector<std::string> commands;      ///< exact commands that produced the data
  StandaloneOptions standalone_options;
  std::vector<StandaloneRow> standalone;  ///< empty: no standalone section
  std::string compare_scenario;           ///< scenario path of the comparison (empty: none)
  std::vector<RunComparison> compare;
  std::vector<Figure> figures;
  double wall_seconds = 0.0;              ///< time the whole experiment took
};

/// One line describing this machine (CPU model, cores, kernel).
std::string machineDescription();

/// The report as Markdown (figures linked relative to the report's folder: figures/NAME).
std::string experimentReport(const ReportInput& input);

}  // namespace herdsim::app
