#pragma once
// Loading a scenario for a command: every loader error, and every World construction error
// (placement, map image) located at its YAML key, printed to stderr.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"
#include "sim/world.hpp"

namespace herdsim::app {

/// A scenario that loaded and whose World could be built.
struct LoadedScenario {
  sim::Scenario scenario;
  std::unique_ptr<sim::World> world;  ///< built once, so placement problems surface here
};

/// Loads `file` with `overrides` (`key.path=value`) and builds its World. On any error prints
/// each one as `file:line:col: key: message` and returns std::nullopt. `file` must be a
/// regular file of at most base::kMaxInputBytes (base::checkRegularFile), checked first.
std::optional<LoadedScenario> loadScenarioOrReport(const std::string& file,
                                                   const std::vector<std::string>& overrides);

}  // namespace herdsim::app
