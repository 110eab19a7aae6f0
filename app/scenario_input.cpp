#include "scenario_input.hpp"

#include <cstdio>
#include <stdexcept>

#include "sim/scenario_loader.hpp"

namespace herdsim::app {

std::optional<LoadedScenario> loadScenarioOrReport(const std::string& file,
                                                   const std::vector<std::string>& overrides) {
  sim::ScenarioLocator locator;
  try {
    LoadedScenario loaded;
    loaded.scenario = sim::loadScenario(file, overrides, &locator);
    loaded.world = std::make_unique<sim::World>(loaded.scenario);
    return loaded;
  } catch (const sim::ScenarioError& e) {
    for (const sim::ScenarioIssue& issue : e.issues()) std::fprintf(stderr, "%s\n", issue.str().c_str());
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "%s\n", locator.locateMessage(e.what()).str().c_str());
  }
  return std::nullopt;
}

}  // namespace herdsim::app
