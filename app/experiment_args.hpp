#pragma once
// Command-line options shared by `herdsim experiment standalone|paper` and `herdsim compare`:
// the raw option text, its checks, and the commands that reproduce a run.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "flockid/methods.hpp"
#include "study/compare_runs.hpp"
#include "study/standalone_experiment.hpp"

namespace herdsim::app {

/// Options of the standalone experiment, as given.
struct StandaloneArgs {
  int sets = 10;
  std::string sizes = "6,10,20,40";
  std::string methods = flockid::methodNames(",");
  std::string algorithms = "run-scan,two-pass";
  std::uint64_t seed = 1;
  int repeats = 25;
  std::string scene_profile = "study";
  std::string flocks;  ///< "N" or "N-M"; empty: the profile's
  std::string strays;  ///< "N"; empty: the profile's
};

/// Adds --sets, --sizes, --methods, --algorithms, --seed, --repeats, --scene-profile,
/// --flocks and --strays to `cmd`.
void addStandaloneOptions(CLI::App* cmd, StandaloneArgs& args);

/// The checked options; throws CLI::ValidationError naming the option, or
/// std::runtime_error for a scene-profile file that cannot be read.
study::StandaloneOptions standaloneOptions(const StandaloneArgs& args);

/// Parses a comma-separated list of method names (CLI::ValidationError naming `option`).
std::vector<flockid::Method> parseMethods(const std::string& text, const std::string& option);

/// The `herdsim experiment standalone ...` command that reproduces `args` into `out`.
std::string standaloneCommand(const StandaloneArgs& args, const std::filesystem::path& out);

/// The bundled scenario `name` (e.g. "paper-40x40.yaml"), from the working directory or the
/// source tree.
std::string bundledScenario(const std::string& name);

/// The labelling `scenario` runs with, by name ("grid/run-scan", "exact", ...).
std::string scenarioLabelling(const sim::Scenario& scenario);

}  // namespace herdsim::app
