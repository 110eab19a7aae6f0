#include "scenario_input.hpp"

#include <cstdio>
#include <stdexcept>

#include "scenario/loader.hpp"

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
  } catch (const sim::ProblemError& e) {
    // Placement and map problems carry their key: locate them like the loader's own.
    for (const sim::ScenarioIssue& issue : locator.locate(e.problems())) std::fprintf(stderr, "%s\n", issue.str().c_str());
  }
  return std::nullopt;
}

}  // namespace herdsim::app
